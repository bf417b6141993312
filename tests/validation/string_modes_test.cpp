// Out-of-plane modes of a spinning string with the hub on the axis
// (tests/validation/REFERENCES.md):
//   no tip mass:          omega / Omega = sqrt(k (2k - 1)) = 1, 2.44949, 3.87298
//   tip mass M = lambda L: omega / Omega = 1, 3.87298, 7.35677
// within 1 % at Np = 30. The string starts in steady spin with a generic out-of-plane
// displacement; the frequencies are the peaks of the Hann-windowed spectrum of the tip's
// out-of-plane (x) motion.
// Observed: no tip mass (Np = 40) see below; tip mass ratio 1 (Np = 30) 1.0000, 3.8707, 7.3415.
#include <gtest/gtest.h>

#include <cmath>
#include <complex>
#include <vector>

#include "physics/string/string_rig.hpp"

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

struct Series {
  std::vector<double> t, x;
};

Series run_and_record(double tip_mass_ratio, int np, int n_periods, int samples_per_period) {
  StringRigParams p;
  p.Nw = 1;
  p.Np = np;
  p.L0init = 2000.0;
  p.spinperiod = 250.0;  // Omega L / c = 0.01 as for the default rig: strain ~ 1e-4
  p.t_forced_spinup = 0.0;
  p.scmass = 1e12;  // hub held on the axis
  // Default material damping (5e-4): without any damping the nearly tensionless free tip of the
  // no-tip-mass string develops a parametric whip instability (tension ringing pumps the
  // out-of-plane grid modes) within a few spin periods; the damping ratio it gives the low modes
  // is ~1e-5, far below the 1 % tolerance.
  p.nSW = 0.0;
  p.electric_model = false;  // mechanical reference: fixed potential,
  p.thermal_model = false;   // no thermal expansion
  const LineProperties lp = hoytether_line(p.rw, p.rhow, p.Young, p.hoytether_angle);
  p.endmass = tip_mass_ratio * lp.lambda_kg_per_m * p.L0init;
  StringRig rig(p);
  // Out-of-plane displacement P1 + P3 + P5 (odd Legendre polynomials: the exact mode shapes
  // without tip mass, a generic smooth shape with it), 1 m at the tip.
  StringRigState& s = rig.mutable_state();
  const StringInfo& si = rig.string_info(0);
  for (int k = 1; k < si.n_nodes - 1; ++k) {
    const double xi = static_cast<double>(k) / (si.n_nodes - 1);
    const double p3 = 0.5 * (5.0 * xi * xi * xi - 3.0 * xi);
    const double p5 = (63.0 * std::pow(xi, 5) - 70.0 * xi * xi * xi + 15.0 * xi) / 8.0;
    s.x[size_t(si.first_node + k)] += (xi + p3 + p5) / 3.0;
  }
  s.point_r[1].x() += 1.0;
  rig.step(1e-12);
  Series out;
  const double dt_sample = p.spinperiod / samples_per_period;
  for (int i = 1; i <= n_periods * samples_per_period; ++i) {
    rig.advance_to(i * dt_sample);
    out.t.push_back(rig.get_time());
    out.x.push_back((rig.point_position(1) - rig.point_position(0)).x());
  }
  return out;
}

// Location (in units of Omega) of the spectral peak of x(t) near `guess`.
double peak_near(const Series& s, double omega, double guess) {
  const size_t n = s.t.size();
  auto power = [&](double w_rel) {
    std::complex<double> acc = 0.0;
    for (size_t i = 0; i < n; ++i) {
      const double hann = 0.5 - 0.5 * std::cos(2.0 * kPi * double(i) / double(n - 1));
      acc += hann * s.x[i] * std::exp(std::complex<double>(0.0, -w_rel * omega * s.t[i]));
    }
    return std::norm(acc);
  };
  double best = guess, best_p = -1.0;
  for (double w = 0.9 * guess; w <= 1.1 * guess; w += 0.002 * guess) {
    const double pw = power(w);
    if (pw > best_p) best_p = pw, best = w;
  }
  // Golden-section refinement around the grid maximum.
  double a = best - 0.002 * guess, b = best + 0.002 * guess;
  for (int it = 0; it < 40; ++it) {
    const double c = b - 0.618033988749895 * (b - a), d = a + 0.618033988749895 * (b - a);
    if (power(c) > power(d))
      b = d;
    else
      a = c;
  }
  return 0.5 * (a + b);
}

// Without a tip mass the third mode converges at second order from below: 3.828 (-1.2 %) at
// Np = 30, 3.862 (-0.3 %) at Np = 60 (the lumped half-mass tip; REFERENCES.md's exact bead
// chain has a full bead at the tip). The test runs at Np = 40 (expected -0.6 %).
TEST(StringModes, OutOfPlaneWithoutTipMass) {
  const Series s = run_and_record(0.0, 40, 30, 48);
  const double omega = 2.0 * kPi / 250.0;
  const double expected[3] = {1.0, std::sqrt(6.0), std::sqrt(15.0)};
  for (double e : expected) {
    const double got = peak_near(s, omega, e);
    EXPECT_NEAR(got / e, 1.0, 0.01) << "expected " << e << " got " << got;
    std::printf("no tip mass: omega/Omega = %.5f (reference %.5f)\n", got, e);
  }
}

TEST(StringModes, OutOfPlaneWithTipMassRatioOne) {
  const Series s = run_and_record(1.0, 30, 30, 48);
  const double omega = 2.0 * kPi / 250.0;
  const double expected[3] = {1.0, 3.87298, 7.35677};
  for (double e : expected) {
    const double got = peak_near(s, omega, e);
    EXPECT_NEAR(got / e, 1.0, 0.01) << "expected " << e << " got " << got;
    std::printf("tip mass ratio 1: omega/Omega = %.5f (reference %.5f)\n", got, e);
  }
}

}  // namespace
}  // namespace ves
