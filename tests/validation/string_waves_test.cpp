// Wave speeds on a taut string (tests/validation/REFERENCES.md): longitudinal sqrt(E/rho) = 5164
// m/s for E = 7.2e10 Pa, rho = 2700 kg/m^3, transverse sqrt(T/lambda), both within 1 %. Measured
// from the period of the fundamental standing wave of a string held at both ends (by very
// large end masses): omega = pi c / L. The Hoytether line (hoytether_angle 30 deg) is checked
// against its documented effective properties.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

StringRigParams taut_string_params(double hoy_angle) {
  StringRigParams p;
  p.Nw = 1;
  p.Np = 30;
  p.L0init = 2000.0;
  p.hoytether_angle = hoy_angle;
  p.scmass = 1e12;  // held ends
  p.endmass = 1e12;
  p.spinperiod = 1e15;  // no spin
  p.t_forced_spinup = 0.0;
  p.material_damping = 0.0;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  return p;
}

// Stretches the (y-directed) tether by strain eps and adds the displacement shape u(s) along
// `axis`; returns the rig ready to go.
void prepare(StringRig& rig, double eps, int axis, double amplitude) {
  StringRigState& s = rig.mutable_state();
  const StringInfo& si = rig.string_info(0);
  const double L = rig.params().L0init;
  for (int k = 0; k < si.n_nodes; ++k) {
    const size_t i = size_t(si.first_node + k);
    const double xi = static_cast<double>(k) / (si.n_nodes - 1);
    s.y[i] = (1.0 + eps) * xi * L;
    const double u = amplitude * std::sin(kPi * xi);
    (axis == 1 ? s.y[i] : s.z[i]) += u;
  }
  s.point_r[1] = Vec3(0.0, (1.0 + eps) * L, 0.0);
  rig.step(1e-12);  // forces for the new positions
}

// Period of the middle node's displacement from zero crossings.
double measured_period(StringRig& rig, int axis, double rest_position, int crossings_wanted) {
  const StringInfo& si = rig.string_info(0);
  const int mid = (si.n_nodes - 1) / 2;
  const double dt = rig.stable_dt();
  auto coord = [&] {
    const Vec3 r = rig.node_position(0, mid);
    return (axis == 1 ? r.y() : r.z()) - rest_position;
  };
  double prev = coord(), t_prev = rig.get_time();
  std::vector<double> crossings;
  while (static_cast<int>(crossings.size()) < crossings_wanted) {
    rig.step(dt);
    const double now = coord();
    if ((prev > 0.0) != (now > 0.0)) crossings.push_back(t_prev + dt * prev / (prev - now));
    prev = now;
    t_prev = rig.get_time();
  }
  return 2.0 * (crossings.back() - crossings.front()) / (crossings.size() - 1);
}

TEST(StringWaves, LongitudinalWaveSpeedIsSqrtEOverRho) {
  StringRig rig(taut_string_params(0.0));  // angle 0: two parallel lines, c = sqrt(E/rho)
  const double eps = 1e-3, L = 2000.0;
  const int mid = (rig.string_info(0).n_nodes - 1) / 2;
  const double rest_y = (1.0 + eps) * L * mid / (rig.string_info(0).n_nodes - 1);
  prepare(rig, eps, 1, 0.2 * eps * L / kPi);  // strain amplitude 0.2 eps: stays taut
  const double period = measured_period(rig, 1, rest_y, 9);
  const double c = 2.0 * L / period;  // omega = pi c / L in the material coordinate
  EXPECT_NEAR(c / 5164.0, 1.0, 0.01) << "c = " << c;
  EXPECT_NEAR(c / std::sqrt(7.2e10 / 2700.0), 1.0, 0.002);
  std::printf("longitudinal wave speed %.1f m/s (sqrt(E/rho) = %.1f)\n", c,
              std::sqrt(7.2e10 / 2700.0));
}

TEST(StringWaves, TransverseWaveSpeedIsSqrtTOverLambda) {
  StringRig rig(taut_string_params(0.0));
  const double eps = 1e-3, L = 2000.0;
  prepare(rig, eps, 2, 0.5);  // small: the stretch from the slope adds (pi A / 2 L)^2 / eps
  const StringInfo& si = rig.string_info(0);
  const double T = si.EA_N * eps;
  const double lambda_actual = si.lambda_kg_per_m / (1.0 + eps);  // per stretched length
  const double period = measured_period(rig, 2, 0.0, 9);
  const double c = 2.0 * (1.0 + eps) * L / period;  // physical length of the string
  EXPECT_NEAR(c / std::sqrt(T / lambda_actual), 1.0, 0.01) << "c = " << c;
  std::printf("transverse wave speed %.3f m/s (sqrt(T/lambda) = %.3f)\n", c,
              std::sqrt(T / lambda_actual));
}

TEST(StringWaves, HoytetherLineProperties) {
  const LineProperties lp = hoytether_line(1.8e-5, 2700.0, 7.2e10, 30.0);
  const double area = kPi * 1.8e-5 * 1.8e-5, c30 = std::cos(kPi / 6.0);
  EXPECT_NEAR(lp.lambda_kg_per_m / (2700.0 * area * (1.0 + 1.0 / c30)), 1.0, 1e-14);
  EXPECT_NEAR(lp.EA_N / (7.2e10 * area * (1.0 + c30 * c30 * c30)), 1.0, 1e-14);
  StringRig rig(taut_string_params(30.0));
  const double eps = 1e-3, L = 2000.0;
  const int mid = (rig.string_info(0).n_nodes - 1) / 2;
  const double rest_y = (1.0 + eps) * L * mid / (rig.string_info(0).n_nodes - 1);
  prepare(rig, eps, 1, 0.2 * eps * L / kPi);
  const double c = 2.0 * L / measured_period(rig, 1, rest_y, 7);
  EXPECT_NEAR(c / lp.wave_speed_m_per_s(), 1.0, 0.01);
}

}  // namespace
}  // namespace ves
