// The string engine in Earth orbit (environment/string_rig_environment): gravity-gradient
// libration of a tethered pair against the analytic in-plane frequency sqrt(3) n (Beletsky &
// Levin, "Dynamics of Space Tether Systems", 1993), and the orbit's shadow cooling the tethers.
#include "environment/string_rig_environment.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A non-spinning pair: 1000 kg spacecraft and a 0.3 kg Remote Unit on a 20 km tether.
StringRigParams pair_params() {
  StringRigParams p;
  p.Nw = 1;
  p.Np = 10;
  p.spinperiod = 1e12;  // practically no spin
  p.t_forced_spinup = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;
  p.thermal_model = false;
  p.material_damping = 0.05;
  return p;
}

TEST(StringRigInOrbit, InPlaneLibrationAtSqrt3TimesTheOrbitRate) {
  const CircularOrbit orbit = CircularOrbit::from_altitude_km(5e3);  // gravitygradient_alt default
  const double n = orbit.mean_motion_rad_per_s();
  auto env = std::make_shared<OrbitRigEnvironment>(orbit, true, false);
  const StringRigParams p = pair_params();
  StringRig rig(p, nullptr, env);
  ASSERT_TRUE(rig.gravity_gradient_on());
  // Tether pitched by 0.1 rad from the local vertical r_hat(0) in the orbit plane, turning with
  // the orbit (rate n about the orbit normal +z), i.e. at rest in the orbiting frame.
  const double pitch0 = 0.1;
  const Vec3 up = orbit.position_m(0.0).normalized();
  const Vec3 u = Eigen::AngleAxisd(pitch0, Vec3::UnitZ()) * up;
  const Vec3 spin = n * orbit.normal();
  StringRigState& st = rig.mutable_state();
  const int n_nodes = rig.string_info(0).n_nodes;
  for (int k = 0; k < n_nodes; ++k) {
    const Vec3 r = (p.L0init * k / (n_nodes - 1)) * u;
    const Vec3 v = spin.cross(r);
    st.x[size_t(k)] = r.x(), st.y[size_t(k)] = r.y(), st.z[size_t(k)] = r.z();
    st.vx[size_t(k)] = v.x(), st.vy[size_t(k)] = v.y(), st.vz[size_t(k)] = v.z();
  }
  st.point_r[0].setZero(), st.point_v[0].setZero();
  st.point_r[1] = p.L0init * u, st.point_v[1] = spin.cross(st.point_r[1]);
  const Vec3 momentum0 = rig.total_momentum();
  // Pitch angle about +z relative to the local vertical; upward zero crossings give the period.
  const double period = 2.0 * kPi / (std::sqrt(3.0) * n);
  std::vector<double> crossings;
  double prev = pitch0, t_prev = 0.0;
  const double dt = 20.0;
  for (double t = dt; t <= 3.3 * period; t += dt) {
    rig.advance_to(t);
    const Vec3 d = (rig.point_position(1) - rig.point_position(0)).normalized();
    const Vec3 vert = orbit.position_m(t).normalized();
    const double pitch = std::atan2(vert.cross(d).z(), vert.dot(d));
    if (prev < 0.0 && pitch >= 0.0)
      crossings.push_back(t_prev + dt * (-prev) / (pitch - prev));  // linear interpolation
    prev = pitch, t_prev = t;
  }
  ASSERT_GE(crossings.size(), 3u);
  const double measured = (crossings.back() - crossings.front()) / (crossings.size() - 1);
  EXPECT_NEAR(measured / period, 1.0, 0.02) << measured << " s vs " << period << " s";
  // Momentum: the tidal forces sum to zero about the centre of mass (the pair was started
  // turning about the spacecraft, so it has a constant momentum of its own).
  EXPECT_LT((rig.total_momentum() - momentum0).norm(), 1e-6 * momentum0.norm());
  std::printf("libration period %.2f s, analytic %.2f s, momentum drift %.3g\n", measured, period,
              (rig.total_momentum() - momentum0).norm() / momentum0.norm());
}

TEST(StringRigInOrbit, TheOrbitsShadowCoolsTheTethers) {
  // Start 0.7 rad before local midnight: the shadow (cylinder approximation) begins at
  // theta = pi - asin(R_E / R).
  CircularOrbitParams op;
  op.altitude_m = 5e6;
  op.phase0_rad = kPi - 0.7;
  const CircularOrbit orbit(op);
  const double theta_in = kPi - std::asin(op.planet_radius_m / orbit.radius_m());
  const double t_in = (theta_in - op.phase0_rad) / orbit.mean_motion_rad_per_s();
  StringRigParams p;
  p.Nw = 3;
  p.Np = 10;
  p.L0init = 2000.0;
  p.spinperiod = 600.0;
  p.t_forced_spinup = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;
  StringRig rig(p, nullptr, std::make_shared<OrbitRigEnvironment>(orbit));
  const double t_lit = rig.string_temperature_stats(0).mean_K;
  rig.advance_to(t_in - 30.0);
  EXPECT_NEAR(rig.string_temperature_stats(0).mean_K / t_lit, 1.0, 1e-3);
  rig.advance_to(t_in + 300.0);
  EXPECT_LT(rig.string_temperature_stats(0).mean_K, 0.8 * t_lit);
  EXPECT_LT(rig.string_temperature_stats(0).max_K, 0.8 * t_lit);
}

TEST(StringRigInOrbit, FactoryFollowsTheOptions) {
  EXPECT_EQ(make_planet_environment(false, 5e3), nullptr);
  const auto env = make_planet_environment(true, 5e3);
  ASSERT_NE(env, nullptr);
  EXPECT_TRUE(env->has_gravity_gradient());
  const Mat3 G = env->gravity_gradient_per_s2(0.0);
  EXPECT_NEAR(G.trace(), 0.0, 1e-20);
  EXPECT_EQ(env->illuminated_fraction(0.0, Vec3::Zero()), 1.0);  // local noon
}

}  // namespace
}  // namespace ves
