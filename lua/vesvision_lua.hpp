// Lua 5.4 bindings of the bodies engine: the VESVISION-v3 API of seed Table 3 (vesCreateBody,
// vesDefineInteractionForce, ...), written the way Lua writes its own libraries (luaL_check*,
// one luaL_Reg table, luaopen_vesvision). The functions are also set as globals, because the
// seed's scripts call them so; the Vector utility (lua/lib/vector.lua) is preloaded.
//
// Handles: bodies and forces are full userdata with the metatables "vesvision.Body" and
// "vesvision.Force" (__name "body handle" / "force handle"), so passing anything else gives
// "bad argument #N to 'vesX' (body handle expected, got ...)". A handle holds the engine id;
// ids are never reused, so a handle survives vesRestoreState of a dump of the same model.
//
// Errors: every wrong argument is a Lua error "FILE:LINE: vesX: what is wrong" (the C++ engine's
// ves::ModelError and every other exception are caught at the C boundary and turned into Lua
// errors; nothing C++ unwinds through Lua). Unknown property names get the nearest valid name.
// Reference: docs/lua_api.md.
#pragma once

#include <functional>
#include <memory>
#include <set>
#include <stdexcept>
#include <string>

#include "physics/bodies/bodies_engine.hpp"

struct lua_State;

namespace ves {
class SolarWind;
}

namespace ves::lua {

// A Lua error that reached C++ (syntax or runtime error of a script, an error in
// vesPeriodicTask or vesKeypressHandler): the message is "FILE:LINE: message" followed by the
// Lua traceback.
class ScriptError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Everything the bindings act on. Owned by the host (ModelRunner) or, for a plain
// `require "vesvision"`, by the Lua state itself.
struct ModelContext {
  ModelContext();
  ~ModelContext();

  BodiesEngine engine;
  std::string window_title = "Virtual Electric Sail";  // vesSetWindowTitle
  std::string info_string;                             // vesSetInfoString
  std::string model_source;                            // the script's path (recorded in dumps)
  // vesGetSolarWind: sampled at solarwind_startepoch + t. Default: ConstantSolarWind with the
  // seed's nSW = 7.3e6 1/m^3, vSW = 400 km/s along +x.
  std::shared_ptr<const SolarWind> solar_wind;
  // Warnings (e.g. the alias rotataeaxis2); default prints "vesvision: warning: ..." to stderr.
  std::function<void(const std::string&)> warn;
  std::set<std::string> warned_once;  // each distinct warning is given once
  int vesrestore_count = 0;           // how many times vesRestoreState succeeded
};

// Registers `context` (not owned) in L, opens the library (global functions and the table
// package.loaded.vesvision), preloads Vector and installs the periodic-task bridge: every engine
// step calls the global vesPeriodicTask(t) if it is a function; its Lua errors come out of
// BodiesEngine::step() as ScriptError. Call once per Lua state, after luaL_openlibs.
void open_vesvision(lua_State* L, ModelContext* context);

// The context registered in L, or nullptr.
ModelContext* context_of(lua_State* L);

// Pushes a Vector {x, y, z} (with the Vector metatable) onto L.
void push_vector(lua_State* L, const Vec3& v);

// Calls `nargs` arguments on the stack below... : pcall with a traceback handler; on error
// throws ScriptError with "message\nstack traceback: ...". The function and its arguments must
// be on the stack (function first).
void protected_call(lua_State* L, int nargs, int nresults);

// Whether the value at `index` is a body / force handle; its engine id.
bool is_body_handle(lua_State* L, int index, BodyHandle* out);
bool is_force_handle(lua_State* L, int index, ForceHandle* out);

}  // namespace ves::lua

// The standard entry (require "vesvision"): uses the registered context, or creates one owned by
// the Lua state. Returns the library table.
extern "C" int luaopen_vesvision(lua_State* L);
