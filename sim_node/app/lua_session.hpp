// A bodies-engine Lua model run as a physics server (VESVISION-v3 under sim_node's pacing):
// `sim_node --model FILE.lua [model options] [--pacing realtime --speed S]
//  [--publish_scene true --scene_rate R --domain_id N --partition P --dds_profile X]`.
//
// The Lua layer (lua/model_runner.hpp) knows nothing of DDS or wall clocks; this wrapper hangs
// a per-tick hook on ModelRunner::run() that
//   - paces the run to the wall clock against the absolute schedule
//     t_wall = t0 + (t_sim - t_start) / speed (pacing realtime; no drift accumulates),
//   - publishes Scene samples (bodies, info string, window title, rcamera, time, delta-v) and
//     Status at scene_rate per wall second over ves::dds::SimBridge,
//   - takes the UserRequests (keys) of viewers, passes each to ModelRunner::handle_key()
//     (vesKeypressHandler first, then the key table's default) and answers with an Event
//     {kind "key_handled" | "key_unhandled", text = the key} (what viewer_node waits for).
// Keys are also taken while the realtime pacing sleeps, so an answer never waits for a long
// step. Lock-step pacing does not exist for Lua models: a bodies-engine model has no flight
// algorithm to wait for (`--pacing lockstep` is a usage error).
#pragma once

#include "environment/solar_wind.hpp"

#include <string>
#include <vector>

#include "io/options.hpp"
#include "messages.hpp"
#include "model_runner.hpp"

namespace ves::app {

// The pacing/DDS options of a Lua run (same names, types, defaults and rules as the string
// engine's options in io/options.hpp).
struct LuaSessionOptions {
  std::string pacing = "free";         // realtime | free
  double speed = 1.0;                  // [1] simulated seconds per wall second (realtime)
  std::string publish_scene = "auto";  // auto (realtime: yes, free: no) | true | false
  double scene_rate = 10.0;            // [1/s] Scene samples per wall second
  int domain_id = 0;
  std::string partition = "vesvision";
  std::string dds_profile = "ves_local";
  std::string qos_file;  // "" -> the built-in idl/vesvision_qos.xml
  // The solar wind vesGetSolarWind samples: constant nSW, vSW by default; --realsw true for
  // OMNI data (then yyyymmdd, hhmm, omni_dir apply as for the string engine).
  SolarWindOptions solar_wind = [] {
    SolarWindOptions w;
    w.realsw = false;
    return w;
  }();
  bool scene_enabled() const {
    return publish_scene == "true" || (publish_scene == "auto" && pacing == "realtime");
  }
  // Anything to do beyond ModelRunner::run() (else the run is exactly the plain Lua run).
  bool needed() const { return pacing == "realtime" || scene_enabled(); }
};

// Splits a Lua run's arguments (after the program name) into the session options (above; as
// `--name value` or `--name=value`) and the rest, which goes to lua::parse_run_options().
// Each session value is checked with the option registry's rule. Throws io::OptionError
// naming the option and the value; `--pacing lockstep` is rejected with the reason.
LuaSessionOptions split_session_options(int argc, char** argv, std::vector<std::string>* rest);

// The help text of the session options (appended to lua::model_usage()).
std::string lua_session_usage();

// The Scene of a bodies-engine model now: every live body (type, size, colour, attitude,
// world-frame position), info string, window title, rcamera, time, steps done as tick,
// delta-v and the solar wind direction at the model's time.
SceneData lua_model_scene(lua::ModelRunner& runner);

// `sim_node --model FILE.lua ...`: parses, then runs plain (lua::ModelRunner::run) or under
// the session; returns the exit status of lua::RunStatus (2 for bad options).
int run_lua_main(int argc, char** argv);

}  // namespace ves::app
