#include "vesvision_lua.hpp"

#include <lua.hpp>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <new>
#include <vector>

#include "engine_state_file.hpp"
#include "environment/solar_wind.hpp"
#include "io/nearest_name.hpp"
#include "physics/bodies/model_error.hpp"
#include "physics/common/number_text.hpp"

namespace ves::lua {

extern const char* const kVectorLuaSource;  // lua/lib/vector.lua, embedded at build time

namespace {

// Registry keys (their addresses are unique light userdata keys).
char kContextKey;
char kVectorKey;
char kOwnedContextKey;

constexpr const char* kBodyMeta = "vesvision.Body";
constexpr const char* kForceMeta = "vesvision.Force";

struct BodyUserdata {
  std::uint64_t id;
};
struct ForceUserdata {
  std::uint64_t id;
};

// An error whose message is complete ("vesX: ...").
class ArgumentError : public std::invalid_argument {
 public:
  using std::invalid_argument::invalid_argument;
};

// "unknown property 'mas' (did you mean 'mass'?); valid names: mass, radius, ..."
std::string unknown_name_message(const char* fname, const char* what, const std::string& name,
                                 const std::vector<const char*>& valid) {
  const std::string best =
      io::nearest_name(name, std::vector<std::string>(valid.begin(), valid.end())).name;
  std::string msg = std::string(fname) + ": unknown " + what + " '" + name + "'";
  msg += " (did you mean '" + best + "'?)";
  msg += "; valid names:";
  for (std::size_t i = 0; i < valid.size(); ++i) msg += std::string(i ? ", " : " ") + valid[i];
  return msg;
}

// --- reading Lua values ----------------------------------------------------------------------

const char* type_description(lua_State* L, int index) {
  if (luaL_getmetafield(L, index, "__name") == LUA_TSTRING) {
    const char* name = lua_tostring(L, -1);
    lua_pop(L, 1);
    return name;  // interned in the metatable, stays valid
  }
  if (lua_type(L, index) != LUA_TNIL && luaL_getmetafield(L, index, "__name") != LUA_TNIL)
    lua_pop(L, 1);
  return luaL_typename(L, index);
}

double number_value(lua_State* L, int index, const char* fname, const std::string& what) {
  if (lua_type(L, index) != LUA_TNUMBER)
    throw ArgumentError(
        std::string(fname) + ": " + what + " must be a number, got " + type_description(L, index) +
        (lua_type(L, index) == LUA_TSTRING ? " \"" + std::string(lua_tostring(L, index)) + "\""
                                           : std::string()));
  return lua_tonumber(L, index);
}

// A 3-vector {x, y, z} (plain table or Vector) at `index`.
Vec3 vector_value(lua_State* L, int index, const char* fname, const std::string& what) {
  index = lua_absindex(L, index);
  if (lua_type(L, index) != LUA_TTABLE)
    throw ArgumentError(std::string(fname) + ": " + what + " must be a 3-vector {x, y, z}, got " +
                        type_description(L, index));
  const lua_Unsigned n = lua_rawlen(L, index);
  if (n != 3)
    throw ArgumentError(std::string(fname) + ": " + what +
                        " must be a 3-vector {x, y, z}, got a table of length " +
                        std::to_string(n));
  Vec3 v;
  for (int i = 1; i <= 3; ++i) {
    lua_rawgeti(L, index, i);
    v[i - 1] = number_value(L, -1, fname, what + "[" + std::to_string(i) + "]");
    lua_pop(L, 1);
  }
  return v;
}

// Iterates a property table: calls handle(name, value_index) for each string key; a key that is
// not a string is an error.
template <typename Handler>
void for_each_property(lua_State* L, int table, const char* fname, const char* argname,
                       Handler handle) {
  table = lua_absindex(L, table);
  lua_pushnil(L);
  while (lua_next(L, table) != 0) {
    if (lua_type(L, -2) != LUA_TSTRING)
      throw ArgumentError(std::string(fname) + ": " + argname +
                          " must hold named entries (name = value), found a key of type " +
                          luaL_typename(L, -2));
    const std::string name = lua_tostring(L, -2);
    handle(name, lua_gettop(L));
    lua_pop(L, 1);
  }
}

void warn_once(ModelContext& ctx, const std::string& message) {
  if (!ctx.warned_once.insert(message).second) return;
  if (ctx.warn)
    ctx.warn(message);
  else
    std::cerr << "vesvision: warning: " << message << "\n";
}

// --- handles ------------------------------------------------------------------------------------

void push_body(lua_State* L, BodyHandle h) {
  auto* u = static_cast<BodyUserdata*>(lua_newuserdatauv(L, sizeof(BodyUserdata), 0));
  u->id = h.id;
  luaL_setmetatable(L, kBodyMeta);
}

void push_force(lua_State* L, ForceHandle h) {
  auto* u = static_cast<ForceUserdata*>(lua_newuserdatauv(L, sizeof(ForceUserdata), 0));
  u->id = h.id;
  luaL_setmetatable(L, kForceMeta);
}

// luaL_check*-style: "bad argument #arg to 'vesX' (body handle expected, got number)".
BodyHandle check_body(lua_State* L, int arg) {
  BodyHandle h;
  if (!is_body_handle(L, arg, &h)) luaL_typeerror(L, arg, "body handle");
  return h;
}

ForceHandle check_force(lua_State* L, int arg) {
  ForceHandle h;
  if (!is_force_handle(L, arg, &h)) luaL_typeerror(L, arg, "force handle");
  return h;
}

// A 3-vector argument, luaL_check* style for the type, then the contents.
Vec3 check_vector_arg(lua_State* L, int arg, const char* fname, const char* name) {
  luaL_checktype(L, arg, LUA_TTABLE);
  return vector_value(L, arg, fname,
                      std::string("argument #") + std::to_string(arg) + " (" + name + ")");
}

// --- the C boundary -----------------------------------------------------------------------------

// The engine's messages start with its own call name ("create_body: ..."); the Lua user sees
// the Lua function's name instead.
std::string engine_message(const char* fname, const std::string& what) {
  std::size_t i = 0;
  while (i < what.size() && (std::islower(static_cast<unsigned char>(what[i])) || what[i] == '_'))
    ++i;
  std::string rest = what;
  if (i > 0 && what.compare(i, 2, ": ") == 0) rest = what.substr(i + 2);
  return std::string(fname) + ": " + rest;
}

using Impl = int (*)(lua_State*, ModelContext&, const char*);

// Runs impl; a C++ exception becomes a Lua error after every C++ object of impl is gone.
// luaL_check* inside impl are used before any non-trivial C++ object is alive.
template <Impl impl, const char* fname>
int guarded(lua_State* L) {
  char message[4096];
  {
    auto* ctx = static_cast<ModelContext*>(lua_touserdata(L, lua_upvalueindex(1)));
    try {
      return impl(L, *ctx, fname);
    } catch (const ArgumentError& e) {
      std::snprintf(message, sizeof message, "%s", e.what());
    } catch (const ScriptError& e) {
      std::snprintf(message, sizeof message, "%s", e.what());
    } catch (const std::exception& e) {
      std::snprintf(message, sizeof message, "%s", engine_message(fname, e.what()).c_str());
    } catch (...) {
      std::snprintf(message, sizeof message, "%s: unknown C++ exception", fname);
    }
  }
  return luaL_error(L, "%s", message);
}

// --- Table 3 ------------------------------------------------------------------------------------

int set_window_title(lua_State* L, ModelContext& ctx, const char*) {
  const char* title = luaL_checkstring(L, 1);
  ctx.window_title = title;
  return 0;
}

int set_info_string(lua_State* L, ModelContext& ctx, const char*) {
  const char* info = luaL_checkstring(L, 1);
  ctx.info_string = info;
  return 0;
}

const std::vector<const char*> kParamNames = {
    "eps_rel", "eps_abs", "dt", "tmax", "rcamera", "gxx", "gyy", "gzz", "solarwind_startepoch",
    "planetGM"};

int set_params(lua_State* L, ModelContext& ctx, const char* fname) {
  luaL_checktype(L, 1, LUA_TTABLE);
  EngineParamsUpdate u;
  for_each_property(L, 1, fname, "argument #1 (params)", [&](const std::string& name, int v) {
    const std::string what = "parameter '" + name + "'";
    std::optional<double>* slot = nullptr;
    if (name == "eps_rel")
      slot = &u.eps_rel;
    else if (name == "eps_abs")
      slot = &u.eps_abs;
    else if (name == "dt")
      slot = &u.dt;
    else if (name == "tmax")
      slot = &u.tmax;
    else if (name == "rcamera")
      slot = &u.rcamera;
    else if (name == "gxx")
      slot = &u.gxx;
    else if (name == "gyy")
      slot = &u.gyy;
    else if (name == "gzz")
      slot = &u.gzz;
    else if (name == "solarwind_startepoch")
      slot = &u.solarwind_startepoch;
    else if (name == "planetGM")
      slot = &u.planetGM;
    else
      throw ArgumentError(unknown_name_message(fname, "parameter", name, kParamNames));
    *slot = number_value(L, v, fname, what);
  });
  ctx.engine.set_params(u);
  return 0;
}

int get_params(lua_State* L, ModelContext& ctx, const char*) {
  const EngineParams& p = ctx.engine.params();
  lua_createtable(L, 0, 10);
  const std::pair<const char*, double> values[] = {{"eps_rel", p.eps_rel},
                                                   {"eps_abs", p.eps_abs},
                                                   {"dt", p.dt_s},
                                                   {"tmax", p.tmax_s},
                                                   {"rcamera", p.rcamera_m},
                                                   {"gxx", p.gxx_s2},
                                                   {"gyy", p.gyy_s2},
                                                   {"gzz", p.gzz_s2},
                                                   {"solarwind_startepoch", p.solarwind_startepoch},
                                                   {"planetGM", p.planetGM_m3_s2}};
  for (const auto& [name, value] : values) {
    lua_pushnumber(L, value);
    lua_setfield(L, -2, name);
  }
  return 1;
}

const std::vector<const char*> kBodyTypes = {"box", "cylinder", "pointmass"};
const std::vector<const char*> kBodyProperties = {
    "mass",  "radius",      "height",     "boxsize",      "rCM",         "v",
    "omega", "rotateangle", "rotateaxis", "rotateangle2", "rotateaxis2", "colour"};

int create_body(lua_State* L, ModelContext& ctx, const char* fname) {
  luaL_checkstring(L, 1);
  const bool has_props = !lua_isnoneornil(L, 2);
  if (has_props) luaL_checktype(L, 2, LUA_TTABLE);
  const std::string type = lua_tostring(L, 1);
  if (std::find_if(kBodyTypes.begin(), kBodyTypes.end(),
                   [&](const char* t) { return type == t; }) == kBodyTypes.end())
    throw ArgumentError(unknown_name_message(fname, "body type", type, kBodyTypes));
  BodyProperties p;
  if (has_props) {
    for_each_property(L, 2, fname, "argument #2 (properties)", [&](const std::string& key, int v) {
      std::string name = key;
      if (name == "rotataeaxis2") {  // the seed's own misspelling, used by old scripts
        warn_once(ctx, std::string(fname) +
                           ": property 'rotataeaxis2' is read as 'rotateaxis2' (the seed's "
                           "misspelling); please rename it");
        name = "rotateaxis2";
      }
      const std::string what = "property '" + key + "'";
      if (name == "mass")
        p.mass = number_value(L, v, fname, what);
      else if (name == "radius")
        p.radius = number_value(L, v, fname, what);
      else if (name == "height")
        p.height = number_value(L, v, fname, what);
      else if (name == "boxsize")
        p.boxsize = vector_value(L, v, fname, what);
      else if (name == "rCM")
        p.rCM = vector_value(L, v, fname, what);
      else if (name == "v")
        p.v = vector_value(L, v, fname, what);
      else if (name == "omega")
        p.omega = vector_value(L, v, fname, what);
      else if (name == "rotateangle")
        p.rotateangle = number_value(L, v, fname, what);
      else if (name == "rotateaxis")
        p.rotateaxis = vector_value(L, v, fname, what);
      else if (name == "rotateangle2")
        p.rotateangle2 = number_value(L, v, fname, what);
      else if (name == "rotateaxis2")
        p.rotateaxis2 = vector_value(L, v, fname, what);
      else if (name == "colour")
        p.colour = vector_value(L, v, fname, what);
      else
        throw ArgumentError(unknown_name_message(fname, "property", key, kBodyProperties));
    });
  }
  const BodyHandle h = ctx.engine.create_body(type, p);
  push_body(L, h);
  return 1;
}

int get_body_data(lua_State* L, ModelContext& ctx, const char*) {
  const BodyHandle h = check_body(L, 1);
  const BodyData d = ctx.engine.body_data(h);
  const bool rigid = d.type != BodyType::kPointMass;
  lua_createtable(L, 0, rigid ? 15 : 8);
  lua_pushstring(L, body_type_name(d.type).c_str());
  lua_setfield(L, -2, "type");
  const std::pair<const char*, double> values[] = {
      {"mass", d.mass_kg}, {"x", d.r_m.x()},    {"y", d.r_m.y()},    {"z", d.r_m.z()},
      {"vx", d.v_m_s.x()}, {"vy", d.v_m_s.y()}, {"vz", d.v_m_s.z()}, {"qs", d.qs},
      {"qx", d.qx},        {"qy", d.qy},        {"qz", d.qz},        {"Lx", d.L_Nms.x()},
      {"Ly", d.L_Nms.y()}, {"Lz", d.L_Nms.z()}};
  const std::size_t n = rigid ? 14 : 7;
  for (std::size_t i = 0; i < n; ++i) {
    lua_pushnumber(L, values[i].second);
    lua_setfield(L, -2, values[i].first);
  }
  return 1;
}

int redefine_body_data(lua_State* L, ModelContext& ctx, const char* fname) {
  const BodyHandle h = check_body(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  BodyDataUpdate u;
  // Named entries x..Lz are set; other entries are ignored, as the seed specifies (so a table
  // from vesGetBodyData, with its type and mass, can be passed back).
  for_each_property(L, 2, fname, "argument #2 (data)", [&](const std::string& name, int v) {
    std::optional<double>* slot = nullptr;
    if (name == "x")
      slot = &u.x;
    else if (name == "y")
      slot = &u.y;
    else if (name == "z")
      slot = &u.z;
    else if (name == "vx")
      slot = &u.vx;
    else if (name == "vy")
      slot = &u.vy;
    else if (name == "vz")
      slot = &u.vz;
    else if (name == "qs")
      slot = &u.qs;
    else if (name == "qx")
      slot = &u.qx;
    else if (name == "qy")
      slot = &u.qy;
    else if (name == "qz")
      slot = &u.qz;
    else if (name == "Lx")
      slot = &u.Lx;
    else if (name == "Ly")
      slot = &u.Ly;
    else if (name == "Lz")
      slot = &u.Lz;
    if (slot) *slot = number_value(L, v, fname, "entry '" + name + "'");
  });
  ctx.engine.redefine_body_data(h, u);
  return 0;
}

const std::vector<const char*> kForceProperties = {"springconst",
                                                   "r0",
                                                   "r0dot",
                                                   "rel_lossmodulus",
                                                   "dampconst",
                                                   "longest_rateindependent_period",
                                                   "shortest_rateindependent_period"};

InteractionForceProperties force_properties(lua_State* L, int arg, const char* fname) {
  InteractionForceProperties p;
  const std::string argname = "argument #" + std::to_string(arg) + " (properties)";
  for_each_property(L, arg, fname, argname.c_str(), [&](const std::string& name, int v) {
    const std::string what = "property '" + name + "'";
    std::optional<double>* slot = nullptr;
    if (name == "springconst")
      slot = &p.springconst;
    else if (name == "r0")
      slot = &p.r0;
    else if (name == "r0dot")
      slot = &p.r0dot;
    else if (name == "rel_lossmodulus")
      slot = &p.rel_lossmodulus;
    else if (name == "dampconst")
      slot = &p.dampconst;
    else if (name == "longest_rateindependent_period")
      slot = &p.longest_rateindependent_period;
    else if (name == "shortest_rateindependent_period")
      slot = &p.shortest_rateindependent_period;
    else
      throw ArgumentError(unknown_name_message(fname, "property", name, kForceProperties));
    *slot = number_value(L, v, fname, what);
  });
  return p;
}

int define_interaction_force(lua_State* L, ModelContext& ctx, const char* fname) {
  const BodyHandle a = check_body(L, 1);
  const BodyHandle b = check_body(L, 2);
  luaL_checktype(L, 3, LUA_TTABLE);
  luaL_checktype(L, 4, LUA_TTABLE);
  const bool has_props = !lua_isnoneornil(L, 5);
  if (has_props) luaL_checktype(L, 5, LUA_TTABLE);
  const Vec3 rA = check_vector_arg(L, 3, fname, "rA");
  const Vec3 rB = check_vector_arg(L, 4, fname, "rB");
  const InteractionForceProperties p =
      has_props ? force_properties(L, 5, fname) : InteractionForceProperties{};
  const ForceHandle f = ctx.engine.define_interaction_force(a, b, rA, rB, p);
  push_force(L, f);
  return 1;
}

int redefine_interaction_force(lua_State* L, ModelContext& ctx, const char* fname) {
  const ForceHandle f = check_force(L, 1);
  luaL_checktype(L, 2, LUA_TTABLE);
  const InteractionForceProperties p = force_properties(L, 2, fname);
  ctx.engine.redefine_interaction_force(f, p);
  return 0;
}

int get_force_params(lua_State* L, ModelContext& ctx, const char*) {
  const ForceHandle f = check_force(L, 1);
  const InteractionForceParams p = ctx.engine.force_params(f);
  lua_createtable(L, 0, 7);
  const std::pair<const char*, double> values[] = {
      {"springconst", p.springconst_N_m},
      {"r0", p.r0_m},
      {"r0dot", p.r0dot_m_s},
      {"rel_lossmodulus", p.rel_lossmodulus},
      {"dampconst", p.dampconst_Ns_m},
      {"longest_rateindependent_period", p.longest_rateindependent_period_s},
      {"shortest_rateindependent_period", p.shortest_rateindependent_period_s}};
  for (const auto& [name, value] : values) {
    lua_pushnumber(L, value);
    lua_setfield(L, -2, name);
  }
  return 1;
}

int get_force_value(lua_State* L, ModelContext& ctx, const char*) {
  const ForceHandle f = check_force(L, 1);
  lua_pushnumber(L, ctx.engine.force_value(f));
  return 1;
}

int set_external_force(lua_State* L, ModelContext& ctx, const char* fname) {
  const BodyHandle h = check_body(L, 1);
  const Vec3 F = check_vector_arg(L, 2, fname, "F");
  ctx.engine.set_external_force(h, F);
  return 0;
}

int add_external_force(lua_State* L, ModelContext& ctx, const char* fname) {
  const BodyHandle h = check_body(L, 1);
  const Vec3 F = check_vector_arg(L, 2, fname, "F");
  ctx.engine.add_external_force(h, F);
  return 0;
}

int get_deltav(lua_State* L, ModelContext& ctx, const char*) {
  push_vector(L, ctx.engine.delta_v());
  return 1;
}

int get_time(lua_State* L, ModelContext& ctx, const char*) {
  lua_pushnumber(L, ctx.engine.time());
  return 1;
}

int get_solar_wind(lua_State* L, ModelContext& ctx, const char* fname) {
  const double t = luaL_checknumber(L, 1);
  if (!std::isfinite(t))
    throw ArgumentError(std::string(fname) + ": t = " + significant_digits_text(t, 17) +
                        " is not finite");
  if (!ctx.solar_wind) throw ArgumentError(std::string(fname) + ": no solar wind is configured");
  const SolarWindSample s = ctx.solar_wind->sample(ctx.engine.params().solarwind_startepoch + t);
  lua_pushnumber(L, s.density_m3);
  push_vector(L, s.velocity_m_s);
  return 2;
}

int dump_state(lua_State* L, ModelContext& ctx, const char*) {
  const char* path = luaL_checkstring(L, 1);
  write_engine_state(path, ctx.engine.state(), {ctx.info_string, ctx.window_title},
                     ctx.model_source);
  return 0;
}

int restore_state(lua_State* L, ModelContext& ctx, const char*) {
  const char* path = luaL_checkstring(L, 1);
  ScriptStrings strings;
  const EngineState s =
      read_engine_state(path, model_signature(ctx.engine.state().model), &strings);
  ctx.engine.restore_state(s);
  ctx.info_string = strings.info_string;
  ctx.window_title = strings.window_title;
  ++ctx.vesrestore_count;
  return 0;
}

// Names of the Lua functions (template arguments need linkage).
constexpr char kSetWindowTitle[] = "vesSetWindowTitle";
constexpr char kSetParams[] = "vesSetParams";
constexpr char kGetParams[] = "vesGetParams";
constexpr char kCreateBody[] = "vesCreateBody";
constexpr char kGetBodyData[] = "vesGetBodyData";
constexpr char kRedefineBodyData[] = "vesRedefineBodyData";
constexpr char kDefineForce[] = "vesDefineInteractionForce";
constexpr char kRedefineForce[] = "vesRedefineInteractionForce";
constexpr char kGetForceParams[] = "vesGetForceParams";
constexpr char kGetForceValue[] = "vesGetForceValue";
constexpr char kSetExternalForce[] = "vesSetExternalForce";
constexpr char kAddExternalForce[] = "vesAddExternalForce";
constexpr char kGetDeltav[] = "vesGetDeltav";
constexpr char kSetInfoString[] = "vesSetInfoString";
constexpr char kGetSolarWind[] = "vesGetSolarWind";
constexpr char kDumpState[] = "vesDumpState";
constexpr char kRestoreState[] = "vesRestoreState";
constexpr char kGetTime[] = "vesGetTime";

const luaL_Reg kFunctions[] = {
    {kSetWindowTitle, guarded<set_window_title, kSetWindowTitle>},
    {kSetParams, guarded<set_params, kSetParams>},
    {kGetParams, guarded<get_params, kGetParams>},
    {kCreateBody, guarded<create_body, kCreateBody>},
    {kGetBodyData, guarded<get_body_data, kGetBodyData>},
    {kRedefineBodyData, guarded<redefine_body_data, kRedefineBodyData>},
    {kDefineForce, guarded<define_interaction_force, kDefineForce>},
    {kRedefineForce, guarded<redefine_interaction_force, kRedefineForce>},
    {kGetForceParams, guarded<get_force_params, kGetForceParams>},
    {kGetForceValue, guarded<get_force_value, kGetForceValue>},
    {kSetExternalForce, guarded<set_external_force, kSetExternalForce>},
    {kAddExternalForce, guarded<add_external_force, kAddExternalForce>},
    {kGetDeltav, guarded<get_deltav, kGetDeltav>},
    {kSetInfoString, guarded<set_info_string, kSetInfoString>},
    {kGetSolarWind, guarded<get_solar_wind, kGetSolarWind>},
    {kDumpState, guarded<dump_state, kDumpState>},
    {kRestoreState, guarded<restore_state, kRestoreState>},
    {kGetTime, guarded<get_time, kGetTime>},
    {nullptr, nullptr}};

// --- handle metatables ------------------------------------------------------------------------

int body_tostring(lua_State* L) {
  lua_pushfstring(L, "body handle %I",
                  static_cast<lua_Integer>(static_cast<BodyUserdata*>(lua_touserdata(L, 1))->id));
  return 1;
}
int force_tostring(lua_State* L) {
  lua_pushfstring(L, "force handle %I",
                  static_cast<lua_Integer>(static_cast<ForceUserdata*>(lua_touserdata(L, 1))->id));
  return 1;
}
int body_eq(lua_State* L) {
  BodyHandle a, b;
  lua_pushboolean(L, is_body_handle(L, 1, &a) && is_body_handle(L, 2, &b) && a == b);
  return 1;
}
int force_eq(lua_State* L) {
  ForceHandle a, b;
  lua_pushboolean(L, is_force_handle(L, 1, &a) && is_force_handle(L, 2, &b) && a == b);
  return 1;
}

void make_handle_metatable(lua_State* L, const char* meta, const char* display_name,
                           lua_CFunction tostring, lua_CFunction eq) {
  luaL_newmetatable(L, meta);
  lua_pushstring(L, display_name);  // what luaL_typeerror prints ("got force handle")
  lua_setfield(L, -2, "__name");
  lua_pushcfunction(L, tostring);
  lua_setfield(L, -2, "__tostring");
  lua_pushcfunction(L, eq);
  lua_setfield(L, -2, "__eq");
  lua_pushliteral(L, "vesvision handle");
  lua_setfield(L, -2, "__metatable");  // scripts cannot change or read it
  lua_pop(L, 1);
}

int traceback_handler(lua_State* L) {
  const char* msg = lua_tostring(L, 1);
  if (msg == nullptr) {
    if (luaL_callmeta(L, 1, "__tostring") && lua_type(L, -1) == LUA_TSTRING) return 1;
    msg = lua_pushfstring(L, "(error object is a %s value)", luaL_typename(L, 1));
  }
  luaL_traceback(L, L, msg, 1);
  return 1;
}

// The engine's periodic task: the global vesPeriodicTask(t), if defined.
void call_periodic_task(lua_State* L, double t) {
  const int type = lua_getglobal(L, "vesPeriodicTask");
  if (type == LUA_TNIL) {
    lua_pop(L, 1);
    return;
  }
  if (type != LUA_TFUNCTION) {
    const std::string got = luaL_typename(L, -1);
    lua_pop(L, 1);
    throw ScriptError("vesPeriodicTask is a " + got + ", not a function");
  }
  lua_pushnumber(L, t);
  protected_call(L, 1, 0);
}

int owned_context_gc(lua_State* L) {
  static_cast<ModelContext*>(lua_touserdata(L, 1))->~ModelContext();
  return 0;
}

}  // namespace

ModelContext::ModelContext() : solar_wind(std::make_shared<ConstantSolarWind>(7.3e6, 400e3)) {}
ModelContext::~ModelContext() = default;

ModelContext* context_of(lua_State* L) {
  lua_rawgetp(L, LUA_REGISTRYINDEX, &kContextKey);
  auto* ctx = static_cast<ModelContext*>(lua_touserdata(L, -1));
  lua_pop(L, 1);
  return ctx;
}

bool is_body_handle(lua_State* L, int index, BodyHandle* out) {
  auto* u = static_cast<BodyUserdata*>(luaL_testudata(L, index, kBodyMeta));
  if (u && out) out->id = u->id;
  return u != nullptr;
}

bool is_force_handle(lua_State* L, int index, ForceHandle* out) {
  auto* u = static_cast<ForceUserdata*>(luaL_testudata(L, index, kForceMeta));
  if (u && out) out->id = u->id;
  return u != nullptr;
}

void push_vector(lua_State* L, const Vec3& v) {
  lua_createtable(L, 3, 0);
  for (int i = 0; i < 3; ++i) {
    lua_pushnumber(L, v[i]);
    lua_rawseti(L, -2, i + 1);
  }
  lua_rawgetp(L, LUA_REGISTRYINDEX, &kVectorKey);
  if (lua_istable(L, -1))
    lua_setmetatable(L, -2);
  else
    lua_pop(L, 1);
}

void protected_call(lua_State* L, int nargs, int nresults) {
  const int base = lua_gettop(L) - nargs;  // the function
  lua_pushcfunction(L, traceback_handler);
  lua_insert(L, base);
  const int status = lua_pcall(L, nargs, nresults, base);
  if (status != LUA_OK) {
    const char* m = lua_tostring(L, -1);
    std::string message = m ? m : "(error object is not a string)";
    lua_pop(L, 1);
    lua_remove(L, base);
    throw ScriptError(message);
  }
  lua_remove(L, base);
}

void open_vesvision(lua_State* L, ModelContext* context) {
  lua_pushlightuserdata(L, context);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &kContextKey);

  make_handle_metatable(L, kBodyMeta, "body handle", body_tostring, body_eq);
  make_handle_metatable(L, kForceMeta, "force handle", force_tostring, force_eq);

  // Vector: run lua/lib/vector.lua (it sets the globals Vector, Normalise, ...).
  if (luaL_loadbuffer(L, kVectorLuaSource, std::strlen(kVectorLuaSource), "=vector.lua") !=
      LUA_OK) {
    std::string message = lua_tostring(L, -1);
    lua_pop(L, 1);
    throw ScriptError("vector.lua: " + message);
  }
  protected_call(L, 0, 1);
  lua_pushvalue(L, -1);
  lua_rawsetp(L, LUA_REGISTRYINDEX, &kVectorKey);
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  lua_pushvalue(L, -2);
  lua_setfield(L, -2, "vector");
  lua_pop(L, 2);

  // The library table, each function with the context as upvalue; also as globals.
  luaL_newlibtable(L, kFunctions);
  lua_pushlightuserdata(L, context);
  luaL_setfuncs(L, kFunctions, 1);
  for (const luaL_Reg* f = kFunctions; f->name; ++f) {
    lua_getfield(L, -1, f->name);
    lua_setglobal(L, f->name);
  }
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  lua_pushvalue(L, -2);
  lua_setfield(L, -2, "vesvision");
  lua_pop(L, 2);

  context->engine.set_periodic_task([L](double t) { call_periodic_task(L, t); });
  // The engine's warnings (ignored point-mass offsets, DOP853 stiffness) reach the user, named
  // by the Lua function where there is one.
  context->engine.set_warning_handler([context](const std::string& message) {
    const std::string engine_call = "define_interaction_force: ";
    if (message.compare(0, engine_call.size(), engine_call) == 0)
      warn_once(*context, engine_message(kDefineForce, message));
    else
      warn_once(*context, message);
  });
}

}  // namespace ves::lua

extern "C" int luaopen_vesvision(lua_State* L) {
  using ves::lua::ModelContext;
  if (ves::lua::context_of(L) == nullptr) {
    // A plain interpreter: the context lives in a userdata anchored in the registry.
    void* memory = lua_newuserdatauv(L, sizeof(ModelContext), 0);
    ModelContext* ctx = nullptr;
    try {
      ctx = new (memory) ModelContext();
    } catch (...) {
      return luaL_error(L, "vesvision: cannot create the model context");
    }
    lua_createtable(L, 0, 1);
    lua_pushcfunction(L, ves::lua::owned_context_gc);
    lua_setfield(L, -2, "__gc");
    lua_setmetatable(L, -2);
    lua_rawsetp(L, LUA_REGISTRYINDEX, &ves::lua::kOwnedContextKey);
    char message[1024] = "";
    try {
      ves::lua::open_vesvision(L, ctx);
    } catch (const std::exception& e) {
      std::snprintf(message, sizeof message, "%s", e.what());
    }
    if (message[0]) return luaL_error(L, "%s", message);
  }
  luaL_getsubtable(L, LUA_REGISTRYINDEX, LUA_LOADED_TABLE);
  lua_getfield(L, -1, "vesvision");
  return 1;
}
