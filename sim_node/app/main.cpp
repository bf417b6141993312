// sim_node: the vesvision physics server.
//
//   sim_node [--option=value ...]        the string engine (VESVISION-v2 rig), options of
//                                        seed Table 1 and docs/options.md
//   sim_node --model FILE.lua [...]      the bodies engine (VESVISION-v3) with a Lua model
//                                        (docs/lua_api.md), free or paced to the wall
//                                        clock, Scene for viewers (lua_session.hpp)
#include <cstring>
#include <exception>
#include <iostream>
#include <string>

#include "environment/solar_wind.hpp"
#include "io/event_script.hpp"
#include "io/options.hpp"
#include "lua_session.hpp"
#include "run_string.hpp"

namespace {

bool is_lua_model_run(int argc, char** argv) {
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--model" || a.rfind("--model=", 0) == 0) return true;
    if (a.size() > 4 && a.compare(a.size() - 4, 4, ".lua") == 0 && a[0] != '-') return true;
  }
  return false;
}

}  // namespace

int main(int argc, char** argv) {
  using namespace ves;
  if (is_lua_model_run(argc, argv)) return app::run_lua_main(argc, argv);
  try {
    const io::Options options = io::load_options(argc, argv);
    if (options.help_requested()) {
      std::cout << io::options_help_text("sim_node")
                << "\nLua models (bodies engine): sim_node --model FILE.lua --help\n";
      return app::kExitOk;
    }
    return app::run_string(options);
  } catch (const io::OptionError& e) {
    std::cerr << "sim_node: " << e.what() << "\n(sim_node --help lists every option)\n";
    return app::kExitUsage;
  } catch (const SolarWindDataMissing& e) {
    std::cerr << "sim_node: " << e.what() << "\n";
    return app::kExitError;
  } catch (const io::EventScriptError& e) {
    std::cerr << "sim_node: " << e.what() << "\n";
    return app::kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "sim_node: error: " << e.what() << "\n";
    return app::kExitError;
  }
}
