# Lua 5.4 bindings of the bodies engine (VESVISION-v3, seed Tables 3-4) and the model runner
# (script, keys, dumps, built-in output). Outside the physics core.

# lua/lib/vector.lua is embedded so that Vector is preloaded without any search path.
file(READ ${CMAKE_CURRENT_SOURCE_DIR}/lib/vector.lua VES_VECTOR_LUA)
configure_file(vector_lua_source.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/vector_lua_source.cpp @ONLY)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS lib/vector.lua)

add_library(ves_lua STATIC
  vesvision_lua.cpp
  engine_state_file.cpp
  model_runner.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/vector_lua_source.cpp)
target_include_directories(ves_lua PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(ves_lua PUBLIC ves_bodies ves_io ves_environment PkgConfig::LUA)
ves_target_warnings(ves_lua)

