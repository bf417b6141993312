// sim_node: the vesvision physics server.
//
//   sim_node [--option=value ...]              the string engine (VESVISION-v2 rig), options of
//                                              seed Table 1 and docs/options.md
//   sim_node --model FILE.lua [--option ...]   the bodies engine (VESVISION-v3) with a Lua
//                                              model (docs/lua_api.md)
//   sim_node --restore OUTPUT.checkpoint.nc    continue a checkpointed run of either engine
// Both engines read the same options (command line, configuration file) and run under the same
// run layer (pacer.hpp): pacing, DDS, event scripts, checkpoints, progress and summary.
#include <exception>
#include <iostream>
#include <memory>
#include <string>

#include "bodies_simulation.hpp"
#include "checkpoint.hpp"
#include "environment/solar_wind.hpp"
#include "io/event_script.hpp"
#include "io/options.hpp"
#include "pacer.hpp"
#include "string_simulation.hpp"

namespace {

// What differs between the engines, for --help.
const char* kEngineNotes =
    "\nEngines. The string engine (default) runs the Table 1 rig. The bodies engine runs a Lua\n"
    "model (--model FILE.lua, or model = FILE.lua in the configuration file; engine = bodies).\n"
    "Both take the same options where they apply; for a Lua model:\n"
    "  tmax, dt_output  default to the script's tmax and dt (vesSetParams)\n"
    "  output           nothing is written unless output is given (FILE.csv: CSV only,\n"
    "                   FILE.nc: netCDF only, else both); events go to OUTPUT.events.csv\n"
    "  realsw           defaults to false: vesGetSolarWind samples the constant nSW, vSW\n"
    "  pacing           free or realtime (a Lua model has no Table 2 flight interface yet)\n"
    "  eventfile, key   keys, messages, requests and stop (tether commands and faults act on\n"
    "                   the string engine's rig and are refused)\n"
    "  restore          a run checkpoint, or a vesDumpState file of the model\n"
    "  the rig options of seed Table 1 do not apply (the script defines the model).\n"
    "Exit status: 0 done, 1 error, 2 bad options or event script, 3 flight node lost\n"
    "(flight_lost_policy stop), 4 the bodies engine blew up, 128+N after signal N.\n";

}  // namespace

int main(int argc, char** argv) {
  using namespace ves;
  using namespace ves::app;
  try {
    io::Options options = io::load_options(argc, argv);
    if (options.help_requested()) {
      std::cout << io::options_help_text("sim_node") << kEngineNotes;
      return kExitOk;
    }
    // A restore: the checkpoint's options are taken over (checkpoint.hpp).
    std::unique_ptr<io::StateFileReader> checkpoint;
    std::unique_ptr<PacerResume> resume;
    const std::string restore = options.get<std::string>("restore");
    if (!restore.empty()) {
      checkpoint = std::make_unique<io::StateFileReader>(restore);
      if (checkpoint->has_attribute("checkpoint_format") || options.values().engine != "bodies") {
        const CheckpointRunPart run = read_run_part(*checkpoint);
        adopt_checkpoint_options(options, run.options_text, restore);
        options.validate_combinations();
        if (options.values().engine != run.engine)
          throw io::OptionError("checkpoint '" + restore + "' is of the " + run.engine +
                                " engine, this run is of the " + options.values().engine);
        resume = std::make_unique<PacerResume>();
        resume->tick = run.tick;
        resume->tick_origin_s = run.tick_origin_s;
        resume->next_checkpoint_s = run.next_checkpoint_s;
        resume->flight_state = run.flight_state;
        resume->flight_algorithm = run.flight_algorithm;
        resume->from_path = restore;
      } else {
        checkpoint.reset();  // a Lua model's vesDumpState file: BodiesSimulation reads it
      }
    }
    const io::SimOptions o = options.values();
    std::unique_ptr<SimEngine> engine;
    if (o.engine == "bodies") {
      engine = std::make_unique<BodiesSimulation>(options, checkpoint.get());
      set_signal_interrupt_hook(&lua::ModelRunner::interrupt_async);
    } else {
      engine = std::make_unique<StringSimulation>(o, true, checkpoint.get());
    }
    checkpoint.reset();
    return run_paced(*engine, options, resume.get());
  } catch (const io::OptionError& e) {
    std::cerr << "sim_node: " << e.what() << "\n(sim_node --help lists every option)\n";
    return kExitUsage;
  } catch (const io::EventScriptError& e) {
    std::cerr << "sim_node: " << e.what() << "\n";
    return kExitUsage;
  } catch (const io::StateFileError& e) {
    std::cerr << "sim_node: " << e.what() << "\n";
    return kExitError;
  } catch (const SolarWindDataMissing& e) {
    std::cerr << "sim_node: " << e.what() << "\n";
    return kExitError;
  } catch (const std::exception& e) {
    std::cerr << "sim_node: error: " << e.what() << "\n";
    return kExitError;
  }
}
