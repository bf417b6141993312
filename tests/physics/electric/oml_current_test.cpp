// OML current and wire resistance against the references of tests/validation/REFERENCES.md and
// issue 4 (ohmic drop R' I' L^2 / 2 of one 18 um aluminium wire at 20 kV in 7.3 cm^-3).
#include "physics/electric/oml_current.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace ves {
namespace {

TEST(OmlCurrent, ReferenceValueAt12p5MicronRadius) {
  // tests/validation/REFERENCES.md: r_w = 12.5 um, V = 20 kV, n = 7.3e6 -> 2.4525 nA/m (1e-4).
  const double j = oml_current_per_length_A_per_m(20e3, 7.3e6, 12.5e-6);
  EXPECT_NEAR(j / 2.4525e-9, 1.0, 1e-4);
}

TEST(OmlCurrent, ZeroForNonPositivePotentialOrDensity) {
  EXPECT_EQ(oml_current_per_length_A_per_m(0.0, 7.3e6, 1.8e-5), 0.0);
  EXPECT_EQ(oml_current_per_length_A_per_m(-100.0, 7.3e6, 1.8e-5), 0.0);
  EXPECT_EQ(oml_current_per_length_A_per_m(2e4, 0.0, 1.8e-5), 0.0);
}

TEST(OmlCurrent, ScalesAsSqrtVoltageAndLinearlyInDensityAndRadius) {
  const double j0 = oml_current_per_length_A_per_m(5e3, 7.3e6, 1.8e-5);
  EXPECT_NEAR(oml_current_per_length_A_per_m(20e3, 7.3e6, 1.8e-5) / j0, 2.0, 1e-14);
  EXPECT_NEAR(oml_current_per_length_A_per_m(5e3, 3 * 7.3e6, 1.8e-5) / j0, 3.0, 1e-14);
  EXPECT_NEAR(oml_current_per_length_A_per_m(5e3, 7.3e6, 3.6e-5) / j0, 2.0, 1e-14);
}

// The "18 um" is the wire RADIUS (seed option rw = 1.8e-5 "wire radius"): only that
// reproduces "about 18 V at 20 km and 460 V at 100 km".
TEST(OhmicDrop, UniformCollectionDropFor18MicronRadiusWire) {
  const double rw = 18e-6;
  const double r_per_m =
      wire_resistance_per_length_Ohm_per_m(constants::kAluminiumResistivity_Ohm_m, rw);
  EXPECT_NEAR(r_per_m, 26.034, 1e-3);  // 2.65e-8 / (pi (18e-6)^2) Ohm/m
  const double j = oml_current_per_length_A_per_m(20e3, 7.3e6, rw);
  const double drop20 = uniform_collection_ohmic_drop_V(r_per_m, j, 20e3);
  const double drop100 = uniform_collection_ohmic_drop_V(r_per_m, j, 100e3);
  EXPECT_NEAR(drop20, 18.0, 0.5);              // "about 18 V": 18.39 V
  EXPECT_NEAR(drop100, 460.0, 2.0);            // "460 V": 459.7 V
  EXPECT_NEAR(drop100 / drop20, 25.0, 1e-12);  // L^2 scaling

  // With 18 um as the diameter the drop would be twice as large (R' x4, I' x1/2): not the
  // quoted numbers.
  const double rd = 9e-6;
  const double drop20_diam = uniform_collection_ohmic_drop_V(
      wire_resistance_per_length_Ohm_per_m(constants::kAluminiumResistivity_Ohm_m, rd),
      oml_current_per_length_A_per_m(20e3, 7.3e6, rd), 20e3);
  EXPECT_NEAR(drop20_diam / drop20, 2.0, 1e-12);
  EXPECT_GT(std::fabs(drop20_diam - 18.0), 10.0);
}

}  // namespace
}  // namespace ves
