// Helpers of the Lua tests: run code in a ModelRunner and read Lua values back.
#pragma once

#include <lua.hpp>

#include <sstream>
#include <stdexcept>
#include <string>

#include "model_runner.hpp"

namespace ves::lua::test {

// Evaluates `return EXPR` in the runner's Lua state and returns the number.
inline double eval_number(ModelRunner& r, const std::string& expr) {
  lua_State* L = r.lua();
  const std::string code = "return " + expr;
  if (luaL_dostring(L, code.c_str()) != LUA_OK) {
    std::string m = lua_tostring(L, -1);
    lua_pop(L, 1);
    throw std::runtime_error("eval_number(" + expr + "): " + m);
  }
  if (lua_type(L, -1) != LUA_TNUMBER) {
    lua_pop(L, 1);
    throw std::runtime_error("eval_number(" + expr + "): not a number");
  }
  const double v = lua_tonumber(L, -1);
  lua_pop(L, 1);
  return v;
}

inline std::string eval_string(ModelRunner& r, const std::string& expr) {
  lua_State* L = r.lua();
  const std::string code = "return tostring(" + expr + ")";
  if (luaL_dostring(L, code.c_str()) != LUA_OK) {
    std::string m = lua_tostring(L, -1);
    lua_pop(L, 1);
    throw std::runtime_error("eval_string(" + expr + "): " + m);
  }
  std::string v = lua_tostring(L, -1);
  lua_pop(L, 1);
  return v;
}

// The ScriptError message of running `code`, or "" if it ran.
inline std::string error_of(ModelRunner& r, const std::string& code) {
  try {
    r.load_string(code, "test.lua");
  } catch (const ScriptError& e) {
    return e.what();
  }
  return "";
}

}  // namespace ves::lua::test
