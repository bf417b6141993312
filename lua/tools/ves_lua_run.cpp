// ves_lua_run: a small driver of the Lua model runner (the same options as
// `sim_node --model FILE.lua`), used by the tests and handy for running models without DDS.
#include "model_runner.hpp"

int main(int argc, char** argv) {
  return ves::lua::run_model_main(argc, argv);
}
