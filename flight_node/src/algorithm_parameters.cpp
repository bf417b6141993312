// NAME=VALUE algorithm parameters (algorithm_parameters.hpp).
#include "algorithm_parameters.hpp"

#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <sstream>
#include <stdexcept>

namespace ves::flight {

namespace {

bool is_name(const std::string& s) {
  if (s.empty() || std::isdigit(static_cast<unsigned char>(s[0]))) return false;
  for (char c : s)
    if (!std::isalnum(static_cast<unsigned char>(c)) && c != '_') return false;
  return true;
}

void add_one(const std::string& item, AlgorithmParameters& out) {
  const auto eq = item.find('=');
  const auto bad = [&](const std::string& why) {
    return std::invalid_argument("algorithm parameter '" + item + "': " + why);
  };
  if (eq == std::string::npos) throw bad("expected NAME=VALUE");
  const std::string name = item.substr(0, eq), value = item.substr(eq + 1);
  if (!is_name(name)) throw bad("NAME must be letters, digits and '_', not starting with a digit");
  errno = 0;
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || end != value.c_str() + value.size() || errno == ERANGE || !std::isfinite(x))
    throw bad("VALUE must be a finite number");
  if (!out.emplace(name, x).second) throw bad("'" + name + "' is given twice");
}

}  // namespace

AlgorithmParameters parse_algorithm_parameters(const std::vector<std::string>& items) {
  AlgorithmParameters out;
  for (const std::string& list : items) {
    std::stringstream ss(list);
    std::string item;
    while (std::getline(ss, item, ','))
      if (!item.empty()) add_one(item, out);
  }
  return out;
}

}  // namespace ves::flight
