// Restartable netCDF-4 state files of the bodies engine (vesDumpState / vesRestoreState): the
// whole ves::EngineState (time, parameters, delta-v, every body and interaction force with its
// parameters, hysteresis spectrum and internal states, external forces, the DOP853 carried
// state) plus the strings of the Lua layer (info string, window title), written with
// ves::io::StateFileWriter (atomic: PATH.part renamed over PATH) and read back bitwise.
//
// A file records a model signature (body types, masses, shapes and force topology, see
// model_signature()); reading it into a model with another signature is an error, as are a
// missing, truncated or foreign file (ves::io::StateFileError, message naming the file).
// Layout: docs/lua_api.md, section "State files".
#pragma once

#include <string>

#include "io/state_file.hpp"
#include "physics/bodies/bodies_engine.hpp"

namespace ves::lua {

// What the Lua layer stores besides the engine.
struct ScriptStrings {
  std::string info_string;
  std::string window_title;
};

// "N bodies (a pointmass, b box, c cylinder), M forces, structure 0123456789abcdef": the
// structure hash covers each body's id, type, mass and shape and each force's id, bodies and
// attachment points (what a script fixes when it builds the model; not the state).
std::string model_signature(const ModelSnapshot& model);

// Writes `state` to `path` (replacing it atomically). Throws ves::io::StateFileError.
void write_engine_state(const std::string& path, const EngineState& state,
                        const ScriptStrings& strings, const std::string& model_source);

// The same into / out of an open state file (a sim_node checkpoint holds it with the run's own
// variables).
void put_engine_state(io::StateFileWriter& w, const EngineState& state,
                      const ScriptStrings& strings, const std::string& model_source);
EngineState get_engine_state(const io::StateFileReader& r, const std::string& expected_signature,
                             ScriptStrings* strings);

// Reads `path`. If expected_signature is not empty, the file's signature must equal it.
// Throws ves::io::StateFileError (kind and message name what is wrong).
EngineState read_engine_state(const std::string& path, const std::string& expected_signature,
                              ScriptStrings* strings);

}  // namespace ves::lua
