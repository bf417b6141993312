// Both engines take the options of one registry (issue: one run layer): every option a Lua
// model uses is accepted by a bodies-engine run given explicitly, and every option by a
// string-engine run; a Lua run names the rig options it ignores.
#include <gtest/gtest.h>

#include <sstream>

#include "app_test_util.hpp"
#include "bodies_simulation.hpp"

namespace ves::app {
namespace {

// Options with `names` set explicitly (command line) to their defaults, plus `extra`.
io::Options explicit_defaults(const std::vector<std::string>& names,
                              const std::vector<std::pair<std::string, std::string>>& extra) {
  io::Options o;
  for (const std::string& n : names) o.set(n, io::find_option(n)->default_text, "command line");
  for (const auto& [n, v] : extra) o.set(n, v, "command line");
  o.validate_combinations();
  return o;
}

// Options that select or name things the tests set themselves.
bool set_by_the_test(const std::string& name) {
  return name == "model" || name == "engine" || name == "restore" || name == "config" ||
         name == "output" || name == "eventfile" || name == "realsw";
}

TEST(EngineOptions, ALuaModelTakesEveryOptionThatAppliesToIt) {
  const auto dir = test::temp_dir("engine_options_lua");
  test::write_file(dir / "m.lua",
                   "vesSetParams({dt=0.5})\n"
                   "a = vesCreateBody('pointmass', {mass=1, rCM={1,0,0}, v={0,1,0}})\n");
  std::vector<std::string> names;
  for (const io::OptionSpec& spec : io::option_registry())
    if (spec.applies_to_bodies && !set_by_the_test(spec.name)) names.push_back(spec.name);
  ASSERT_GT(names.size(), 20u);
  const io::Options o = explicit_defaults(names, {{"model", (dir / "m.lua").string()},
                                                  {"tmax", "2"},
                                                  {"output", (dir / "out").string()},
                                                  {"eventfile", ""}});
  testing::internal::CaptureStderr();
  BodiesSimulation sim(o, nullptr);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_EQ(err.find("ignores it"), std::string::npos) << err;
  EXPECT_EQ(sim.end_time_s(), 2.0);
  EXPECT_EQ(sim.tick_s(), 0.5);
  sim.advance_to(2.0);
  sim.finish();
  EXPECT_NE(test::read_file(dir / "out.csv").find("_r[0] [m]"), std::string::npos)
      << test::read_file(dir / "out.csv").substr(0, 200);
}

TEST(EngineOptions, ALuaModelSaysWhichRigOptionItIgnores) {
  const auto dir = test::temp_dir("engine_options_ignored");
  test::write_file(dir / "m.lua", "a = vesCreateBody('pointmass', {mass=1})\n");
  const io::Options o =
      explicit_defaults({}, {{"model", (dir / "m.lua").string()}, {"Np", "12"}, {"eventfile", ""}});
  testing::internal::CaptureStderr();
  BodiesSimulation sim(o, nullptr);
  const std::string err = testing::internal::GetCapturedStderr();
  EXPECT_NE(err.find("option Np (command line) describes the string engine's rig"),
            std::string::npos)
      << err;
  sim.finish();
}

TEST(EngineOptions, TheStringEngineTakesEveryOption) {
  const auto dir = test::temp_dir("engine_options_string");
  std::vector<std::string> names;
  for (const io::OptionSpec& spec : io::option_registry())
    if (!set_by_the_test(spec.name)) names.push_back(spec.name);
  const io::Options o = explicit_defaults(names, {{"realsw", "false"},
                                                  {"eventfile", ""},
                                                  {"output", (dir / "s").string()},
                                                  {"Nw", "4"},
                                                  {"Np", "6"},
                                                  {"tmax", "10"}});
  StringSimulation sim(o.values());
  sim.advance_to(10.0);
  sim.finish();
  EXPECT_EQ(sim.time(), 10.0);
}

}  // namespace
}  // namespace ves::app
