// Gravity gradient on a circular orbit (environment/gravity_gradient.hpp, orbit.hpp): tensor
// properties and the libration of a tethered pair against the analytic rigid-dumbbell
// frequencies sqrt(3) n (in-plane) and 2 n (out-of-plane), integrated with RK4 in the test.
#include "environment/gravity_gradient.hpp"

#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <cmath>
#include <vector>

namespace ves {
namespace {

TEST(GravityGradient, TensorIsSymmetricTracelessWithEigenvalues2AndMinus1) {
  const CircularOrbit orbit = CircularOrbit::from_altitude_km(5e3);
  const double n2 = orbit.mean_motion_rad_per_s() * orbit.mean_motion_rad_per_s();
  for (double t : {0.0, 1234.5, 7000.0}) {
    const Mat3 g = gravity_gradient_tensor(orbit, t);
    EXPECT_NEAR((g - g.transpose()).norm(), 0.0, 1e-20);
    EXPECT_NEAR(g.trace(), 0.0, 1e-18);
    Eigen::SelfAdjointEigenSolver<Mat3> es(g);
    EXPECT_NEAR(es.eigenvalues()(0) / n2, -1.0, 1e-12);
    EXPECT_NEAR(es.eigenvalues()(1) / n2, -1.0, 1e-12);
    EXPECT_NEAR(es.eigenvalues()(2) / n2, 2.0, 1e-12);
    // Radially outward offsets are pulled out (2 n^2 d), cross-track pushed in (-n^2 d).
    const Vec3 r_hat = orbit.position_m(t).normalized();
    Vec3 d[2] = {100.0 * r_hat, 100.0 * orbit.normal()}, acc[2];
    gravity_gradient_accelerations(g, 2, d, acc);
    EXPECT_NEAR((acc[0] - 2.0 * n2 * d[0]).norm(), 0.0, 1e-12 * n2 * 100);
    EXPECT_NEAR((acc[1] + n2 * d[1]).norm(), 0.0, 1e-12 * n2 * 100);
  }
}

TEST(GravityGradient, OrbitGeometry) {
  const CircularOrbit orbit = CircularOrbit::from_altitude_km(5e3);
  EXPECT_NEAR(orbit.radius_m(), 11378137.0, 1e-6);
  EXPECT_NEAR(orbit.period_s(), 2 * M_PI * std::sqrt(std::pow(11378137.0, 3) / 3.986004418e14),
              1e-6);
  EXPECT_NEAR(orbit.position_m(0.0).normalized().x(), -1.0, 1e-15);  // noon: sunward
  EXPECT_NEAR(orbit.position_m(0.5 * orbit.period_s()).normalized().x(), 1.0, 1e-12);
  EXPECT_NEAR(orbit.position_m(123.0).dot(orbit.velocity_m_per_s(123.0)), 0.0, 1e-3);
  EXPECT_NEAR(orbit.position_m(55.0).z(), 0.0, 1e-9);  // ecliptic plane by default
  CircularOrbitParams bad;
  bad.altitude_m = -1.0;
  EXPECT_THROW(CircularOrbit{bad}, std::invalid_argument);
}

// Relative vector d = r2 - r1 of two equal masses joined by a stiff spring (rest length l0,
// spring frequency ws): d'' = G(t) d - ws^2 (|d| - l0) d / |d|, in non-rotating axes.
struct Pair {
  const CircularOrbit& orbit;
  double ws2, l0;
  void rhs(double t, const Vec3& d, const Vec3& v, Vec3* dd, Vec3* dv) const {
    const double len = d.norm();
    *dd = v;
    *dv = gravity_gradient_tensor(orbit, t) * d - ws2 * (len - l0) / len * d;
  }
};

// Integrates and returns the mean period of the angle signal angle(t, d) from its upward zero
// crossings.
template <class Angle>
double libration_period(const CircularOrbit& orbit, const Vec3& d0, double orbits, Angle angle) {
  const double n = orbit.mean_motion_rad_per_s();
  const double ws = 100.0 * n;
  const double l0 = 1e3 / (1.0 + 3.0 * n * n / (ws * ws));  // pre-stretched for 3 n^2 tension
  Pair pair{orbit, ws * ws, l0};
  const double h = 0.05 / ws;
  const int steps = static_cast<int>(orbits * orbit.period_s() / h);
  Vec3 d = d0, v = n * orbit.normal().cross(d0);  // co-rotating with the orbit
  double prev = angle(0.0, d), t = 0.0;
  std::vector<double> ups;
  for (int i = 0; i < steps; ++i) {
    Vec3 k1d, k1v, k2d, k2v, k3d, k3v, k4d, k4v;
    pair.rhs(t, d, v, &k1d, &k1v);
    pair.rhs(t + 0.5 * h, d + 0.5 * h * k1d, v + 0.5 * h * k1v, &k2d, &k2v);
    pair.rhs(t + 0.5 * h, d + 0.5 * h * k2d, v + 0.5 * h * k2v, &k3d, &k3v);
    pair.rhs(t + h, d + h * k3d, v + h * k3v, &k4d, &k4v);
    d += h / 6.0 * (k1d + 2 * k2d + 2 * k3d + k4d);
    v += h / 6.0 * (k1v + 2 * k2v + 2 * k3v + k4v);
    t += h;
    const double a = angle(t, d);
    if (prev < 0.0 && a >= 0.0) ups.push_back(t - h * a / (a - prev));
    prev = a;
  }
  EXPECT_GE(ups.size(), 3u);
  return (ups.back() - ups.front()) / (ups.size() - 1);
}

TEST(GravityGradient, TetheredPairLibratesAtSqrt3nInPlaneAnd2nOutOfPlane) {
  const CircularOrbit orbit = CircularOrbit::from_altitude_km(5e3);
  const double n = orbit.mean_motion_rad_per_s();
  const Vec3 nrm = orbit.normal();
  const Vec3 r0 = orbit.position_m(0.0).normalized();
  const double tilt = 0.05;  // [rad] small libration amplitude

  // In-plane pitch: start tilted within the orbit plane from the local vertical.
  const Vec3 d_in = 1e3 * (std::cos(tilt) * r0 + std::sin(tilt) * nrm.cross(r0));
  const double t_in = libration_period(orbit, d_in, 3.0, [&](double t, const Vec3& d) {
    const Vec3 rh = orbit.position_m(t).normalized();
    return std::atan2(rh.cross(d).dot(nrm), rh.dot(d));
  });
  EXPECT_NEAR((2 * M_PI / t_in) / (std::sqrt(3.0) * n), 1.0, 1e-2);

  // Out-of-plane roll: start tilted out of the orbit plane.
  const Vec3 d_out = 1e3 * (std::cos(tilt) * r0 + std::sin(tilt) * nrm);
  const double t_out = libration_period(
      orbit, d_out, 3.0, [&](double, const Vec3& d) { return std::asin(d.normalized().dot(nrm)); });
  EXPECT_NEAR((2 * M_PI / t_out) / (2.0 * n), 1.0, 1e-2);
}

}  // namespace
}  // namespace ves
