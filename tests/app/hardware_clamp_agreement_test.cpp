// The flight C API predicts the gun and potentiometer settings with idl/hardware_clamp.hpp
// (flight_node links no physics), while the sim, the authority, clamps with the physics core's
// electron gun model. Both implement the seed's Table 2 rules; this test pins them to the same
// values bit for bit, so set_gun_CV / set_resistance return what the sim really applies. The
// limits are the ones sim_node announces for the default options (app::hardware_limits), and
// the sim's gun limits are the engine's own (the same option values).
#include <gtest/gtest.h>

#include <cmath>

#include "flight_node/flight_test_limits.hpp"
#include "hardware_clamp.hpp"
#include "io/options.hpp"
#include "physics/electric/electron_gun.hpp"
#include "string_simulation.hpp"

namespace ves {
namespace {

TEST(HardwareClampAgreement, GunAndResistanceMatchThePhysicsModel) {
  const io::SimOptions options = io::Options().values();  // every option at its default
  const HardwareLimitsData flight = app::hardware_limits(options);
  ElectronGunLimits sim;
  sim.max_current_A = options.gun_maxcurrent;
  sim.max_voltage_V = options.gun_maxvoltage;
  sim.perveance_A_per_V1p5 = options.gun_perveance;
  sim.max_power_W = options.gun_maxpower;
  ASSERT_GT(flight.gun_maxpower_W, 0.0);  // the limits are really set
  // The flight-side tests state the same limits as their input (flight_test_limits.hpp).
  EXPECT_EQ(test::flight_test_limits(flight.nw), flight);
  int compared = 0, clamped = 0;
  for (double V = -5e3; V <= 6e4; V += 1234.5) {
    for (double I = -0.01; I <= 0.08; I += 0.00137) {
      const GunSetting f = clamp_gun(flight, I, V);
      double si = I, sv = V;
      const int code = clamp_gun_command(sim, &si, &sv);
      ASSERT_EQ(f.code, code) << "I = " << I << " V = " << V;
      ASSERT_EQ(f.current_A, si) << "I = " << I << " V = " << V;
      ASSERT_EQ(f.voltage_V, sv) << "I = " << I << " V = " << V;
      ++compared;
      clamped += code != 0;
    }
  }
  EXPECT_GT(clamped, 100);
  EXPECT_LT(clamped, compared);  // both accepted and clamped commands were compared

  for (double R : {-1.0, 0.0, 1.0, 3.3e5, 1e9, 2e9}) {
    const ClampedValue f = clamp_resistance(flight, R);
    double r = R;
    const int code = clamp_resistance(options.max_resistance, &r);
    EXPECT_EQ(f.code, code) << "R = " << R;
    EXPECT_EQ(f.value, r) << "R = " << R;
  }
}

}  // namespace
}  // namespace ves
