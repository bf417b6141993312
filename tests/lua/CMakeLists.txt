# Tests of the Lua bindings, the model runner and the example scripts (lua/).
ves_add_tests(${CMAKE_CURRENT_SOURCE_DIR} LABEL lua LIBS ves_lua)
# The runner tests start sim_node as a separate process (dump in one, restore in another).
if(TARGET lua_runner_test)
  target_compile_definitions(lua_runner_test PRIVATE VES_LUA_RUN="$<TARGET_FILE:sim_node>")
  add_dependencies(lua_runner_test sim_node)
endif()
