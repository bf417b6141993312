// Centrifugal tension of a steadily spinning tether with a tip mass
// (tests/validation/REFERENCES.md):
//   T(x) = Omega^2 [M L + lambda (L^2 - x^2) / 2],  x from the hub,
// within 1 % at Np = 30. The rig is spun up from rest by the engine's forced spin-up (so the
// profile comes out of the dynamics, not from the initial condition).
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

TEST(StringCentrifugal, TensionProfileAfterSpinUpWithin1Percent) {
  StringRigParams p;  // Table 1 defaults: 20 km, 0.3 kg Remote Units, 2500 s, 480 s spin-up
  p.Nw = 2;           // symmetric: the hub stays on the axis
  p.Np = 30;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  p.material_damping = 0.02;
  StringRig rig(p);
  rig.advance_to(p.t_forced_spinup + 100.0);
  const StringInfo& si = rig.string_info(0);
  const int n = si.n_nodes;
  const double L = p.L0init, lambda = si.lambda_kg_per_m, M = p.endmass;
  // Average over 400 s (residual longitudinal ringing averages out).
  std::vector<double> mean(size_t(n - 1), 0.0);
  double omega_mean = 0.0;
  const int samples = 400;
  for (int i = 1; i <= samples; ++i) {
    rig.advance_to(p.t_forced_spinup + 100.0 + i);
    for (int j = 0; j + 1 < n; ++j)
      mean[size_t(j)] += rig.state().tension_N[size_t(si.first_node + j)];
    omega_mean += rig.observables().spin_rate_rad_per_s;
  }
  omega_mean /= samples;
  EXPECT_NEAR(omega_mean * p.spinperiod / (2.0 * 3.14159265358979323846), 1.0, 0.01);
  double worst = 0.0;
  for (int j = 0; j + 1 < n; ++j) {
    const double x = (j + 0.5) * L / (n - 1);  // segment midpoint from the hub
    const double T_ref = omega_mean * omega_mean * (M * L + 0.5 * lambda * (L * L - x * x));
    const double rel = mean[size_t(j)] / samples / T_ref - 1.0;
    worst = std::max(worst, std::fabs(rel));
    EXPECT_NEAR(rel, 0.0, 0.01) << "segment " << j;
  }
  RecordProperty("worst_relative_error", std::to_string(worst));
  std::printf("centrifugal tension: worst relative error %.2e over %d segments\n", worst, n - 1);
}

TEST(StringCentrifugal, SteadySpinStartIsStationary) {
  StringRigParams p;
  p.Nw = 3;
  p.Np = 30;
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  p.t_forced_spinup = 0.0;   // start in the discrete equilibrium
  p.material_damping = 0.0;
  StringRig rig(p);
  const double T0 = rig.get_tension(0), Tt = rig.get_tip_tension(0);
  const double W = 2.0 * 3.14159265358979323846 / p.spinperiod;
  const double lambda = rig.string_info(0).lambda_kg_per_m;
  EXPECT_NEAR(T0 / (W * W * (p.endmass * p.L0init + 0.5 * lambda * p.L0init * p.L0init)), 1.0,
              0.01);
  rig.advance_to(1000.0);
  EXPECT_NEAR(rig.get_tension(0) / T0, 1.0, 1e-6);
  EXPECT_NEAR(rig.get_tip_tension(0) / Tt, 1.0, 1e-6);
}

}  // namespace
}  // namespace ves
