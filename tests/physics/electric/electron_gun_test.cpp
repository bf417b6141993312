// Electron gun limits and Table 2 return codes (electron_gun.hpp): power and perveance limits
// respected, closest allowed command (voltage kept, current reduced), beam energy width.
#include "physics/electric/electron_gun.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>

namespace ves {
namespace {

TEST(ElectronGun, AllowedCommandIsKeptWithCodeZero) {
  const ElectronGunLimits lim;
  double i = 0.01, v = 20e3;  // 200 W, perveance limit 1.7 A
  EXPECT_EQ(clamp_gun_command(lim, &i, &v), 0);
  EXPECT_EQ(i, 0.01);
  EXPECT_EQ(v, 20e3);
}

TEST(ElectronGun, PowerLimit) {
  const ElectronGunLimits lim;
  double i = 0.05, v = 20e3;  // 1000 W requested
  EXPECT_EQ(clamp_gun_command(lim, &i, &v), 1);
  EXPECT_EQ(v, 20e3);
  EXPECT_NEAR(i, 0.02, 1e-15);  // 400 W / 20 kV
}

TEST(ElectronGun, PerveanceLimit) {
  const ElectronGunLimits lim;
  double i = 0.05, v = 1000.0;
  EXPECT_EQ(clamp_gun_command(lim, &i, &v), 1);
  EXPECT_EQ(v, 1000.0);
  EXPECT_NEAR(i, 6e-7 * std::pow(1000.0, 1.5), 1e-15);  // 18.97 mA
}

TEST(ElectronGun, VoltageAndCurrentRangeAndSigns) {
  const ElectronGunLimits lim;
  double i = 0.04, v = 5e4;
  EXPECT_EQ(clamp_gun_command(lim, &i, &v), 1);
  EXPECT_EQ(v, 4e4);
  EXPECT_NEAR(i, 0.01, 1e-15);  // 400 W at 40 kV
  i = -1.0;
  v = -3.0;
  EXPECT_EQ(clamp_gun_command(lim, &i, &v), 1);
  EXPECT_EQ(i, 0.0);
  EXPECT_EQ(v, 0.0);
  i = 0.1;
  v = 10e3;  // current limit 0.05 wins over power 0.04? no: power 400/1e4 = 0.04
  clamp_gun_command(lim, &i, &v);
  EXPECT_NEAR(i, 0.04, 1e-15);
  i = 0.1;
  v = 5e3;  // current limit 0.05 (perveance 0.212, power 0.08)
  clamp_gun_command(lim, &i, &v);
  EXPECT_NEAR(i, 0.05, 1e-15);
}

TEST(ElectronGun, SweepRespectsEveryLimitAndIsTheClosestAtFixedVoltage) {
  const ElectronGunLimits lim;
  for (int a = 0; a <= 60; ++a) {
    for (int b = 0; b <= 60; ++b) {
      const double i_cmd = -0.01 + 0.08 * a / 60.0;
      const double v_cmd = -1e3 + 5e4 * b / 60.0;
      double i = i_cmd, v = v_cmd;
      const int code = clamp_gun_command(lim, &i, &v);
      EXPECT_GE(i, 0.0);
      EXPECT_LE(i, lim.max_current_A);
      EXPECT_GE(v, 0.0);
      EXPECT_LE(v, lim.max_voltage_V);
      EXPECT_LE(i * v, lim.max_power_W * (1.0 + 1e-14));
      EXPECT_LE(i, lim.perveance_A_per_V1p5 * std::pow(v, 1.5) * (1.0 + 1e-14) + 1e-300);
      const bool allowed = i_cmd >= 0.0 && v_cmd >= 0.0 && v_cmd <= lim.max_voltage_V &&
                           i_cmd <= gun_max_current_A(lim, v_cmd);
      EXPECT_EQ(code, allowed ? 0 : 1);
      if (allowed) {
        EXPECT_EQ(i, i_cmd);
        EXPECT_EQ(v, v_cmd);
      }
      EXPECT_EQ(v, std::fmin(std::fmax(v_cmd, 0.0), lim.max_voltage_V));
      EXPECT_EQ(i, std::fmin(std::fmax(i_cmd, 0.0), gun_max_current_A(lim, v)));
    }
  }
}

TEST(ElectronGun, NanCommandThrows) {
  const ElectronGunLimits lim;
  double i = std::nan(""), v = 1e3;
  EXPECT_THROW(clamp_gun_command(lim, &i, &v), std::invalid_argument);
  ElectronGunLimits bad;
  bad.max_power_W = -1.0;
  i = 0.01;
  EXPECT_THROW(clamp_gun_command(bad, &i, &v), std::invalid_argument);
}

TEST(ElectronGun, EnergyWidthAndEscapeFraction) {
  const ElectronGunLimits lim;
  EXPECT_NEAR(gun_energy_width_eV(lim, 20e3), 400.0, 1e-12);  // 2 % of 20 keV
  EXPECT_EQ(gun_energy_width_eV(lim, 1e3), 50.0);             // minimum width
  EXPECT_EQ(gun_escape_fraction(lim, 20e3, 20e3), 0.0);
  EXPECT_EQ(gun_escape_fraction(lim, 20e3, 25e3), 0.0);
  EXPECT_EQ(gun_escape_fraction(lim, 20e3, 19.6e3), 1.0);
  EXPECT_NEAR(gun_escape_fraction(lim, 20e3, 19.8e3), 0.5, 1e-12);
  EXPECT_EQ(gun_escape_fraction(lim, 20e3, 0.0), 1.0);
}

TEST(Potentiometer, SetResistanceCodes) {
  double r = 5e5;
  EXPECT_EQ(clamp_resistance(1e9, &r), 0);
  EXPECT_EQ(r, 5e5);
  r = 2e9;
  EXPECT_EQ(clamp_resistance(1e9, &r), 1);
  EXPECT_EQ(r, 1e9);
  r = -4.0;
  EXPECT_EQ(clamp_resistance(1e9, &r), 2);
  EXPECT_EQ(r, 0.0);
  r = INFINITY;
  EXPECT_EQ(clamp_resistance(1e9, &r), 1);
  r = std::nan("");
  EXPECT_THROW(clamp_resistance(1e9, &r), std::invalid_argument);
}

}  // namespace
}  // namespace ves
