// What sim_node's options ask of viewers: the seed Table 1 options record_frames and fog reach the
// Scene of both engines (StringSimulation and BodiesSimulation) unchanged, at their defaults and
// when set; the viewer decides from them (docs/viewer.md).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "bodies_simulation.hpp"
#include "io/options.hpp"
#include "string_simulation.hpp"

namespace ves::app {
namespace {

// Options of a small Lua model run (seed Table 5's two bodies), no event file, plus `settings`.
io::Options lua_options(const std::vector<std::string>& settings) {
  std::vector<std::string> args = {
      "--model=" + std::string(VES_SOURCE_DIR) + "/lua/examples/twobody.lua", "--eventfile="};
  for (const std::string& s : settings) args.push_back("--" + s);
  return test::options_from_command_line(args);
}

struct Case {
  std::vector<std::string> settings;
  bool record_frames;
  bool fog;
};
const std::vector<Case> kCases = {
    {{}, false, true},  // the registry's defaults
    {{"record_frames=true", "fog=false"}, true, false},
    {{"record_frames=false", "fog=true"}, false, true},
    {{"record_frames=true", "fog=true"}, true, true},
};

TEST(SceneViewerOptions, StringEngineSceneCarriesRecordFramesAndFog) {
  for (const Case& c : kCases) {
    std::vector<std::string> settings = {"Nw=4", "Np=10", "L0init=2000", "threads=1"};
    settings.insert(settings.end(), c.settings.begin(), c.settings.end());
    StringSimulation sim(test::make_options(settings), /*write_outputs=*/false);
    const SceneData scene = sim.scene(0);
    EXPECT_EQ(scene.record_frames, c.record_frames) << testing::PrintToString(c.settings);
    EXPECT_EQ(scene.fog, c.fog) << testing::PrintToString(c.settings);
  }
}

TEST(SceneViewerOptions, BodiesEngineSceneCarriesRecordFramesAndFog) {
  for (const Case& c : kCases) {
    BodiesSimulation sim(lua_options(c.settings), nullptr);
    const SceneData scene = sim.scene(0);
    EXPECT_EQ(scene.bodies.size(), 2u);
    EXPECT_EQ(scene.record_frames, c.record_frames) << testing::PrintToString(c.settings);
    EXPECT_EQ(scene.fog, c.fog) << testing::PrintToString(c.settings);
  }
}

}  // namespace
}  // namespace ves::app
