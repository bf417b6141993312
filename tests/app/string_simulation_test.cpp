// What StringSimulation::scene() tells viewers (the info panel of docs/viewer.md): the wind's
// date only for real wind, the rig's measured rotation period (not a tick or step time), the
// potdrops the potentiometers read (the same values flight software senses), and an info line
// without this machine's absolute data path.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include "app_test_util.hpp"
#include "environment/omni_test_util.hpp"
#include "string_simulation.hpp"

namespace ves::app {
namespace {

const std::vector<std::string> kSmallRig = {"Nw=4", "Np=10", "L0init=2000", "threads=1",
                                            "eventfile="};

std::vector<std::string> small_rig_with(std::vector<std::string> settings) {
  settings.insert(settings.begin(), kSmallRig.begin(), kSmallRig.end());
  return settings;
}

TEST(StringSimulationScene, ConstantWindHasNoDate) {
  StringSimulation sim(test::make_options(kSmallRig), /*write_outputs=*/false);
  const SceneData scene = sim.scene(0);
  // 0 makes the viewer say the wind is not dated data (it used to show 2000-01-01 here).
  EXPECT_EQ(scene.solar_wind_epoch_s, 0.0);
  EXPECT_EQ(scene.info.rfind("constant solar wind", 0), 0u) << scene.info;
}

TEST(StringSimulationScene, RealWindCarriesItsDateAndNoAbsoluteDataPath) {
  // Two days of 2001 in a temporary folder, like a data folder on some other machine.
  const std::filesystem::path dir = ves::test::temp_dir("scene_real_wind");
  std::string text;
  for (int m = 0; m < 2 * 1440; ++m)
    text += ves::test::hro_record(2001, 1 + m / 1440, (m / 60) % 24, m % 60, 420.0, NAN, NAN, NAN,
                                  6.0) +
            "\n";
  ves::test::write_file(dir / "omni_min2001.asc", text);
  StringSimulation sim(test::make_options(small_rig_with({"realsw=true", "omni_dir=" + dir.string(),
                                                          "yyyymmdd=20010102", "hhmm=0130"})),
                       /*write_outputs=*/false);
  const SceneData scene = sim.scene(0);
  EXPECT_EQ(scene.solar_wind_epoch_s, 978393600.0 + 5400.0);  // 2001-01-02 01:30 UTC
  EXPECT_EQ(scene.info.rfind("real solar wind", 0), 0u) << scene.info;
  EXPECT_EQ(scene.info.find(dir.string()), std::string::npos) << scene.info;
  EXPECT_NE(scene.info.find("OMNI files in .../" + dir.filename().string()), std::string::npos)
      << scene.info;
}

TEST(StringSimulationScene, RotationPeriodAndPotdropsAreTheRigsMeasuredValues) {
  // The reference algorithm spins the rig up to 2500 s and turns the gun on: after two
  // revolutions the scene shows the last measured revolution and non-zero potdrops.
  StringSimulation sim(test::make_options(small_rig_with({"spinperiod=2500"})),
                       /*write_outputs=*/false);
  test::run_free(sim, "reference", 6000.0);
  const SceneData scene = sim.scene(1200);
  const RigObservables ob = sim.rig().observables();
  EXPECT_EQ(scene.spin_period_s, ob.spin_period_s);
  EXPECT_NEAR(scene.spin_period_s, 2500.0, 0.1 * 2500.0);  // a revolution, not a tick (5 s)
  const SensorsData sensed = sim.sensors(1200);            // noise-free (sensor_noise = 0)
  ASSERT_EQ(scene.potdrops_V.size(), sensed.tethers.size());
  for (std::size_t w = 0; w < sensed.tethers.size(); ++w)
    EXPECT_EQ(scene.potdrops_V[w], sensed.tethers[w].potdrop_V) << "tether " << w;
  EXPECT_GT(ob.gun_voltage_V, 0.0);
  EXPECT_GT(*std::max_element(scene.potdrops_V.begin(), scene.potdrops_V.end()), 0.0);
}

}  // namespace
}  // namespace ves::app
