// The demo scenario runs, keeps its equilibrium root tension and angular momentum, and its
// tip oscillates out of plane (tilt mode) at about the spin rate.
#include "physics/bodies/demo_scenarios.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "physics/bodies/model_error.hpp"

namespace {

TEST(DemoScenarios, SpinningChain) {
  ves::bodies_demo::SpinningChainOptions o;
  o.duration_s = 2.0 * 3.141592653589793 / o.spin_rate_rad_s;  // one spin period
  o.output_interval_s = o.duration_s / 40.0;
  const ves::bodies_demo::ChainResult r = ves::bodies_demo::spinning_chain(o);
  ASSERT_EQ(r.samples.size(), 41u);
  // Tilted rigidly, the chain's tension is that of the plane equilibrium to O(tilt^2).
  EXPECT_NEAR(r.samples.front().root_tension_N / r.expected_root_tension_N, 1.0, 1e-3);
  EXPECT_NEAR(r.samples.back().angular_momentum_z_Nms / r.samples.front().angular_momentum_z_Nms,
              1.0, 1e-6);
  // Mode 1 has the spin frequency: after one spin period the tip's z is back near its start.
  EXPECT_NEAR(r.samples.back().tip_position_m.z(), o.out_of_plane_tip_m, 0.05);
  EXPECT_LT(r.samples[20].tip_position_m.z(), -0.9 * o.out_of_plane_tip_m);
  o.beads = 0;
  EXPECT_THROW(ves::bodies_demo::spinning_chain(o), ves::ModelError);
}

}  // namespace
