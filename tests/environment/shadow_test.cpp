// Planetary shadow (environment/shadow.hpp) against the conical model of
// tests/validation/REFERENCES.md: R_sun = 696000 km, R_earth = 6378.137 km, 1 au = 149597870.7 km;
// umbra half-angle 0.26412 deg, penumbra 0.26901 deg (1e-4 deg), and the eclipse of a circular
// orbit.
#include "environment/shadow.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "environment/orbit.hpp"

namespace ves {
namespace {

constexpr double kDeg = 180.0 / 3.14159265358979323846;

TEST(Shadow, ConeHalfAngles) {
  const ShadowParams p;
  EXPECT_NEAR(umbra_half_angle_rad(p) * kDeg, 0.26412, 1e-4);
  EXPECT_NEAR(penumbra_half_angle_rad(p) * kDeg, 0.26901, 1e-4);
}

// Radial distance from the shadow axis at axial distance x behind the planet (+x) where the
// illuminated fraction crosses the level `edge` (0+ for the umbra, 1- for the penumbra).
double boundary_radius(double x, bool umbra, const ShadowParams& p) {
  double lo = 0.0, hi = 3.0 * p.planet_radius_m;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    const double f = illuminated_fraction(Vec3(x, mid, 0.0), p);
    const bool inside = umbra ? f == 0.0 : f < 1.0;
    if (inside) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return 0.5 * (lo + hi);
}

TEST(Shadow, IlluminatedFractionReproducesTheConesFromItsContacts) {
  const ShadowParams p;
  const double x1 = 1e8, x2 = 1e9;  // [m] behind the Earth (umbra apex ~1.38e9 m)
  const double umbra =
      std::atan((boundary_radius(x1, true, p) - boundary_radius(x2, true, p)) / (x2 - x1));
  const double pen =
      std::atan((boundary_radius(x2, false, p) - boundary_radius(x1, false, p)) / (x2 - x1));
  EXPECT_NEAR(umbra * kDeg, 0.26412, 1e-4);
  EXPECT_NEAR(pen * kDeg, 0.26901, 1e-4);
  // Umbra apex at R_e / sin(alpha) behind the planet.
  const double apex = p.planet_radius_m / std::sin(umbra_half_angle_rad(p));
  EXPECT_NEAR(boundary_radius(0.5 * apex, true, p) / (0.5 * apex * std::tan(umbra)), 1.0, 1e-6);
}

TEST(Shadow, PointsInsideAndOutside) {
  const ShadowParams p;
  const double re = p.planet_radius_m;
  EXPECT_EQ(illuminated_fraction(Vec3(-2 * re, 0, 0), p), 1.0);  // day side
  EXPECT_EQ(illuminated_fraction(Vec3(0, 2 * re, 0), p), 1.0);   // dawn/dusk, 1 R_e up
  EXPECT_EQ(illuminated_fraction(Vec3(2 * re, 0, 0), p), 0.0);   // behind: umbra
  EXPECT_EQ(illuminated_fraction(Vec3(2 * re, 0.99 * re, 0), p), 0.0);
  EXPECT_EQ(illuminated_fraction(Vec3(0.5 * re, 0, 0), p), 0.0);  // inside the planet
  // Beyond the umbra apex on the axis: annular eclipse, fraction 1 - (rho_p / rho_s)^2.
  const double x = 3e9;
  const double f = illuminated_fraction(Vec3(x, 0, 0), p);
  const double rho_p = std::asin(re / x),
               rho_s = std::asin(p.sun_radius_m / (p.sun_distance_m + x));
  EXPECT_NEAR(f, 1.0 - (rho_p / rho_s) * (rho_p / rho_s), 1e-12);
  EXPECT_GT(f, 0.0);
}

TEST(Shadow, PenumbraIsContinuousAndMonotoneAndHalfLitAtTheLimb) {
  const ShadowParams p;
  const double x = 4e8;
  const double r_in = boundary_radius(x, true, p), r_out = boundary_radius(x, false, p);
  double prev = -1.0;
  for (int i = 0; i <= 200; ++i) {
    const double r = r_in + (r_out - r_in) * i / 200.0;
    const double f = illuminated_fraction(Vec3(x, r, 0), p);
    EXPECT_GE(f, prev);
    if (i > 0) {
      EXPECT_LT(f - prev, 0.05);  // no jumps
    }
    prev = f;
  }
  // Where the planet's limb crosses the Sun's centre, a bit more than half of the disc is
  // visible (the planet's disc, 0.91 deg in radius here, is convex: 0.53).
  double lo = r_in, hi = r_out;
  for (int it = 0; it < 100; ++it) {
    const double mid = 0.5 * (lo + hi);
    const Vec3 pt(x, mid, 0);
    const Vec3 to_sun = Vec3(-p.sun_distance_m, 0, 0) - pt;
    const double theta = std::atan2(to_sun.cross(-pt).norm(), to_sun.dot(-pt));
    if (theta < std::asin(p.planet_radius_m / pt.norm())) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  const double half = illuminated_fraction(Vec3(x, lo, 0), p);
  EXPECT_GT(half, 0.5);
  EXPECT_LT(half, 0.6);
}

TEST(Shadow, EclipseFractionOfTheDefaultGravityGradientOrbit) {
  // 5000 km altitude in the ecliptic plane: the cylinder estimate asin(R_e / r) / pi, shortened
  // slightly by the converging umbra.
  const CircularOrbit orbit = CircularOrbit::from_altitude_km(5e3);
  const ShadowParams p;
  const int n = 20000;
  int dark = 0;
  for (int i = 0; i < n; ++i) {
    if (illuminated_fraction(orbit.position_m(orbit.period_s() * i / n), p) == 0.0) ++dark;
  }
  const double estimate = std::asin(p.planet_radius_m / orbit.radius_m()) / M_PI;
  EXPECT_NEAR(static_cast<double>(dark) / n / estimate, 1.0, 0.02);
  EXPECT_LT(static_cast<double>(dark) / n, estimate);
  EXPECT_EQ(illuminated_fraction(orbit.position_m(0.0), p), 1.0);                     // noon
  EXPECT_EQ(illuminated_fraction(orbit.position_m(0.5 * orbit.period_s()), p), 0.0);  // midnight
}

TEST(Shadow, BadParamsThrow) {
  ShadowParams p;
  p.planet_radius_m = -1.0;
  EXPECT_THROW(illuminated_fraction(Vec3(1e7, 0, 0), p), std::invalid_argument);
  EXPECT_THROW(illuminated_fraction(Vec3(NAN, 0, 0), ShadowParams{}), std::invalid_argument);
}

}  // namespace
}  // namespace ves
