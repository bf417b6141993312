// E-sail thrust per length (esail_force.hpp, Janhunen 2009/2010) against
// tests/validation/REFERENCES.md: n = 7.3e6, v = 400 km/s, V0 = 20 kV -> 453.7 nN/m, V1 = 835.2 V
// (1e-4); dF/dz proportional to 1/r when n ~ 1/r^2.
#include "physics/electric/esail_force.hpp"

#include <gtest/gtest.h>

namespace ves {
namespace {

TEST(EsailForce, ReferenceThrustAndStoppingPotential) {
  EXPECT_NEAR(esail_stopping_potential_V(400e3) / 835.2, 1.0, 1e-4);
  const double f = esail_thrust_per_length_N_per_m(20e3, 7.3e6, 400e3, 400e3);
  EXPECT_NEAR(f / 453.7e-9, 1.0, 1e-4);
}

TEST(EsailForce, InverseDistanceScaling) {
  // Same voltage excess: thrust ~ sqrt(n) ~ 1/r.
  const double f1 = esail_thrust_per_length_N_per_m(20e3, 7.3e6, 400e3, 400e3);
  const double f2 = esail_thrust_per_length_N_per_m(20e3, 7.3e6 / 4.0, 400e3, 400e3);
  EXPECT_NEAR(f1 / f2, 2.0, 1e-12);
}

TEST(EsailForce, DirectionIsPerpendicularWindComponent) {
  const Vec3 e = Vec3(1.0, 1.0, 0.0).normalized();
  const Vec3 v(400e3, 0.0, 0.0);
  const Vec3 f = esail_force_per_length(e, v, 20e3, 7.3e6);
  EXPECT_NEAR(f.dot(e), 0.0, 1e-20);
  EXPECT_GT(f.x(), 0.0);
  EXPECT_TRUE(esail_force_per_length(Vec3::UnitX(), v, 20e3, 7.3e6).isZero());
  EXPECT_TRUE(esail_force_per_length(Vec3::UnitY(), v, 500.0, 7.3e6).isZero());  // V < V1
}

}  // namespace
}  // namespace ves
