// libFuzzer harness: the options of sim_node (sim_node/io/options.*). The input is either a
// configuration file (first byte even) or a command line (first byte odd: the rest split at NUL
// bytes into argv). Every source is then checked as sim_node does (combinations, values()).
// Property: the only error is OptionError, and it names the file (or "command line").
#include <cstdint>
#include <string>
#include <vector>

#include "fuzz_util.hpp"
#include "io/options.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  static const std::string path = ves::fuzz::temp_path("options.conf");
  const bool command_line = data[0] & 1;
  // Every option at its default, parsed once (the copy is what a fresh Options() holds).
  static const ves::io::Options defaults;
  ves::io::Options options = defaults;
  try {
    if (command_line) {
      std::vector<std::string> args{"sim_node"};
      std::string current;
      for (std::size_t i = 1; i < size; ++i) {
        if (data[i] == 0) {
          args.push_back(current);
          current.clear();
        } else {
          current.push_back(static_cast<char>(data[i]));
        }
      }
      args.push_back(current);
      std::vector<const char*> argv;
      for (const auto& a : args) argv.push_back(a.c_str());
      options.apply_command_line(static_cast<int>(argv.size()), argv.data());
    } else {
      ves::fuzz::write_bytes(path, data + 1, size - 1);
      options.load_file(path, true);
    }
    options.validate_combinations();
    (void)options.values();
  } catch (const ves::io::OptionError& e) {
    // Combination errors name the options and their origins, which are the file or the
    // command line too (or "default", when only defaults are involved: those never fail).
    ves::fuzz::require_mentions(e.what(), command_line ? "command line" : path);
  }
  return 0;
}
