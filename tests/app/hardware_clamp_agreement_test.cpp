// The flight C API predicts the gun and potentiometer settings with idl/hardware_clamp.hpp
// (flight_node links no physics), while the sim, the authority, clamps with the physics core's
// electron gun model. Both implement the seed's Table 2 rules; this test pins them to the same
// values bit for bit, so set_gun_CV / set_resistance return what the sim really applies.
#include <gtest/gtest.h>

#include <cmath>

#include "hardware_clamp.hpp"
#include "physics/electric/electron_gun.hpp"

namespace ves {
namespace {

TEST(HardwareClampAgreement, GunAndResistanceMatchThePhysicsModel) {
  HardwareLimitsData flight;  // Table 1 defaults
  ElectronGunLimits sim;
  sim.max_current_A = flight.gun_maxcurrent_A;
  sim.max_voltage_V = flight.gun_maxvoltage_V;
  sim.perveance_A_per_V1p5 = flight.gun_perveance_A_V1_5;
  sim.max_power_W = flight.gun_maxpower_W;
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
    const int code = clamp_resistance(flight.max_resistance_Ohm, &r);
    EXPECT_EQ(f.code, code) << "R = " << R;
    EXPECT_EQ(f.value, r) << "R = " << R;
  }
}

}  // namespace
}  // namespace ves
