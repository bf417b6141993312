#include "run_state.hpp"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <sstream>
#include <stdexcept>

#include "physics/common/number_text.hpp"

namespace ves::campaign {

namespace fs = std::filesystem;

const char* run_status_name(RunStatus s) {
  switch (s) {
    case RunStatus::kPending:
      return "pending";
    case RunStatus::kPartial:
      return "partial";
    case RunStatus::kDone:
      return "done";
    case RunStatus::kFailed:
      return "failed";
  }
  return "?";
}

void write_text_file(const std::string& path, const std::string& text) {
  const std::string part = path + ".part";
  {
    std::ofstream out(part, std::ios::binary | std::ios::trunc);
    out << text;
    if (!out.flush()) throw std::runtime_error("cannot write " + part);
  }
  fs::rename(part, path);
}

RunState read_run_state(const std::string& folder, const std::vector<std::string>& quantities) {
  RunState s;
  std::ifstream status(folder + "/status");
  std::string first;
  if (status && std::getline(status, first)) {
    if (first == "done") {
      s.status = RunStatus::kDone;
      std::map<std::string, double> values;
      std::ifstream in(folder + "/summary.csv");
      std::string line;
      while (std::getline(in, line)) {
        const std::size_t comma = line.find(',');
        if (comma != std::string::npos)
          values[line.substr(0, comma)] = std::strtod(line.c_str() + comma + 1, nullptr);
      }
      for (const std::string& q : quantities)
        s.quantities.push_back(values.count(q) ? values[q]
                                               : std::numeric_limits<double>::quiet_NaN());
      return s;
    }
    s.status = RunStatus::kFailed;
    std::ostringstream rest;
    rest << status.rdbuf();
    s.error = rest.str();
    while (!s.error.empty() && s.error.back() == '\n') s.error.pop_back();
    return s;
  }
  if (fs::exists(folder + "/run.checkpoint.nc")) s.status = RunStatus::kPartial;
  return s;
}

std::string folder_mismatch(const std::string& folder, const std::string& command) {
  std::ifstream in(folder + "/command");
  std::string stored;
  if (!in || !std::getline(in, stored) || stored == command) return "";
  return folder + " holds a run with other options (" + stored +
         "); the campaign file changed: give it another output_dir, or delete the folder";
}

void write_run_done(const std::string& folder, const std::vector<std::string>& names,
                    const std::vector<double>& values) {
  std::string text;
  for (std::size_t i = 0; i < names.size(); ++i)
    text += names[i] + "," + exact_number_text(values[i]) + "\n";
  write_text_file(folder + "/summary.csv", text);
  write_text_file(folder + "/status", "done\n");
}

void write_run_failed(const std::string& folder, const std::string& error) {
  write_text_file(folder + "/status", "failed\n" + error + "\n");
}

}  // namespace ves::campaign
