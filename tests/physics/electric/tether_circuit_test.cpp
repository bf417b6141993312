// Tether current-voltage boundary value problem (tether_circuit.hpp): analytic ohmic drop
// (issue 4), an exact quadrature of the continuous BVP, second-order grid convergence, current
// conservation, the potentiometer, orientation and bad input.
#include "physics/electric/tether_circuit.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

#include "physics/electric/oml_current.hpp"

namespace ves {
namespace {

constexpr double kDensity = 7.3e6;  // [1/m^3]
constexpr double kVsc = 20e3;       // [V]

struct Tether {
  std::vector<double> seg, volt, cur;
  TetherCircuitInput in;
  Tether(double length_m, int n_points, double r_pot = 0.0) {
    seg.assign(n_points - 1, length_m / (n_points - 1));
    volt.assign(n_points, 0.0);
    cur.assign(n_points - 1, 0.0);
    in.n_points = n_points;
    in.segment_length_m = seg.data();
    in.uniform_density_m3 = kDensity;
    in.potentiometer_Ohm = r_pot;
  }
  TetherCircuitResult solve(const TetherElectricParams& p, double v_sc = kVsc) {
    return solve_tether_circuit(in, p, v_sc, volt.data(), cur.data());
  }
};

TetherElectricParams wire18() {
  TetherElectricParams p;
  p.wire_radius_m = 18e-6;
  return p;
}

// Exact continuous solution: with sigma the distance from the tip, V'' = R' a sqrt(V), V'(0) = 0
// integrates once to V'^2 = (4/3) R' a (V^1.5 - Vt^1.5), so the length needed to rise from Vt
// to Vr is L(Vt) = int_Vt^Vr dV / sqrt((4/3) R' a (V^1.5 - Vt^1.5)). With V = Vt + u^2 the
// integrand is smooth; composite Simpson.
double exact_length(double vt, double vr, double r_per_m, double a) {
  const int n = 4000;
  const double umax = std::sqrt(vr - vt);
  const double c = 4.0 / 3.0 * r_per_m * a;
  auto f = [&](double u) {
    const double v = vt + u * u;
    const double x = std::sqrt(v), y = std::sqrt(vt);
    const double g = (v + x * y + vt) / (x + y);  // (V^1.5 - Vt^1.5) / u^2
    return 2.0 / std::sqrt(c * g);
  };
  const double h = umax / n;
  double s = f(0.0) + f(umax);
  for (int i = 1; i < n; ++i) s += (i % 2 ? 4.0 : 2.0) * f(i * h);
  return s * h / 3.0;
}

// Tip potential of the exact solution of length L with root potential vr (R_pot = 0).
double exact_tip_voltage(double length_m, double vr, double r_per_m, double a) {
  double lo = 0.0, hi = vr;
  for (int it = 0; it < 200; ++it) {
    const double mid = 0.5 * (lo + hi);
    // A higher tip potential needs less rise to the root: L decreases with Vt.
    if (exact_length(mid, vr, r_per_m, a) > length_m) {
      lo = mid;
    } else {
      hi = mid;
    }
    if (hi - lo < 1e-12 * vr) break;
  }
  return 0.5 * (lo + hi);
}

TEST(TetherCircuit, DropApproachesUniformCollectionValueWhenSmall) {
  const TetherElectricParams p = wire18();
  const double r_per_m = tether_resistance_per_length_Ohm_per_m(p);
  const double j = oml_current_per_length_A_per_m(kVsc, kDensity, p.wire_radius_m);
  for (double length : {20e3, 100e3}) {
    Tether t(length, 30);
    const TetherCircuitResult r = t.solve(p);
    const double drop = r.root_voltage_V - r.tip_voltage_V;
    const double uniform = uniform_collection_ohmic_drop_V(r_per_m, j, length);
    // Self-consistent drop is smaller (j falls with V) by at most drop / (2 V).
    EXPECT_LT(drop, uniform);
    EXPECT_GT(drop, uniform * (1.0 - 0.5 * uniform / kVsc));
    if (length == 20e3) {
      EXPECT_NEAR(drop, 18.39, 0.05);
    } else {
      EXPECT_NEAR(drop / uniform, 1.0, 0.012);
    }
    EXPECT_EQ(r.root_voltage_V, kVsc);  // R_pot = 0
  }
}

TEST(TetherCircuit, MatchesExactQuadratureAndConvergesAtSecondOrder) {
  const TetherElectricParams p = wire18();
  const double r_per_m = tether_resistance_per_length_Ohm_per_m(p);
  const double a = oml_coefficient_A_per_m_sqrtV(kDensity, p.wire_radius_m);
  const double length = 100e3;
  const double vt_exact = exact_tip_voltage(length, kVsc, r_per_m, a);
  const double drop_exact = kVsc - vt_exact;
  const double i_root_exact =
      std::sqrt(4.0 / 3.0 * a / r_per_m * (std::pow(kVsc, 1.5) - std::pow(vt_exact, 1.5)));
  double prev_err = 0.0;
  for (int np : {16, 31, 61, 121}) {
    Tether t(length, np);
    const TetherCircuitResult r = t.solve(p);
    const double err = std::fabs((kVsc - r.tip_voltage_V) - drop_exact) / drop_exact;
    EXPECT_NEAR(r.root_current_A / i_root_exact, 1.0, 2e-3) << "Np " << np;
    if (np == 31) {
      EXPECT_LT(err, 2e-3);
    }
    if (prev_err > 0.0) {
      const double ratio = prev_err / err;  // halving h: about 4 for second order
      EXPECT_GT(ratio, 3.5) << "Np " << np;
      EXPECT_LT(ratio, 4.5) << "Np " << np;
    }
    prev_err = err;
  }
}

TEST(TetherCircuit, CurrentIsConservedAndOhmsLawHoldsPerSegment) {
  TetherElectricParams p = wire18();
  p.remote_unit_equivalent_length_m = 500.0;
  Tether t(100e3, 30, 2e5);
  const TetherCircuitResult r = t.solve(p);
  const double r_per_m = tether_resistance_per_length_Ohm_per_m(p);
  const double a1 = oml_coefficient_A_per_m_sqrtV(kDensity, p.wire_radius_m);
  const int n = t.in.n_points;
  const double h = t.seg[0];
  double collected = a1 * 500.0 * std::sqrt(t.volt[n - 1]);
  EXPECT_NEAR(r.remote_unit_current_A / collected, 1.0, 1e-14);
  for (int k = 0; k < n; ++k) {
    const double w = (k == 0 || k == n - 1) ? 0.5 * h : h;
    collected += w * a1 * std::sqrt(t.volt[k]);
  }
  EXPECT_NEAR(r.root_current_A / collected, 1.0, 1e-13);
  for (int k = 0; k + 1 < n; ++k) {
    EXPECT_NEAR((t.volt[k] - t.volt[k + 1]) / (r_per_m * h * t.cur[k]), 1.0, 1e-10);
    if (k > 0) {
      EXPECT_GT(t.cur[k - 1], t.cur[k]);  // current grows toward the root
    }
  }
  // Root boundary condition V_root = V_sc - I_root R_pot.
  EXPECT_NEAR(r.root_voltage_V + r.potentiometer_drop_V, kVsc, 1e-9 * kVsc);
  EXPECT_NEAR(r.potentiometer_drop_V, 2e5 * r.root_current_A, 1e-12);
}

TEST(TetherCircuit, PotentiometerDropGrowsWithResistance) {
  const TetherElectricParams p = wire18();
  double prev_drop = -1.0, prev_tip = 1e30, prev_current = 1e30;
  for (double r_pot : {0.0, 1e5, 1e6, 1e7, 1e8, 1e9}) {
    Tether t(20e3, 30, r_pot);
    const TetherCircuitResult r = t.solve(p);
    EXPECT_GT(r.potentiometer_drop_V, prev_drop) << r_pot;
    EXPECT_LT(r.tip_voltage_V, prev_tip) << r_pot;
    EXPECT_LT(r.root_current_A, prev_current) << r_pot;
    EXPECT_NEAR(r.root_voltage_V + r.potentiometer_drop_V, kVsc, 1e-9 * kVsc) << r_pot;
    EXPECT_LT(r.iterations, 60) << r_pot;
    prev_drop = r.potentiometer_drop_V;
    prev_tip = r.tip_voltage_V;
    prev_current = r.root_current_A;
  }
  // At 1e9 Ohm the potentiometer takes nearly the whole potential.
  EXPECT_GT(prev_drop, 0.9 * kVsc);
}

TEST(TetherCircuit, NonUniformGridAndTipFirstOrderAgree) {
  const TetherElectricParams p = wire18();
  const double length = 100e3;
  Tether fine(length, 401);
  const TetherCircuitResult rf = fine.solve(p);
  // Geometric grid, finer at the root.
  const int n = 60;
  std::vector<double> seg(n - 1);
  double sum = 0.0;
  for (int k = 0; k < n - 1; ++k) sum += seg[k] = std::pow(1.03, k);
  for (double& s : seg) s *= length / sum;
  std::vector<double> v(n), c(n - 1);
  TetherCircuitInput in;
  in.n_points = n;
  in.segment_length_m = seg.data();
  in.uniform_density_m3 = kDensity;
  const TetherCircuitResult r = solve_tether_circuit(in, p, kVsc, v.data(), c.data());
  EXPECT_NEAR(r.root_current_A / rf.root_current_A, 1.0, 1e-3);
  EXPECT_NEAR((kVsc - r.tip_voltage_V) / (kVsc - rf.tip_voltage_V), 1.0, 2e-3);

  // The same tether given tip first: bitwise the same solution, reversed.
  std::vector<double> seg_rev(seg.rbegin(), seg.rend()), v_rev(n), c_rev(n - 1);
  in.segment_length_m = seg_rev.data();
  in.order = TetherOrder::kTipFirst;
  const TetherCircuitResult rr = solve_tether_circuit(in, p, kVsc, v_rev.data(), c_rev.data());
  EXPECT_EQ(rr.root_current_A, r.root_current_A);
  for (int k = 0; k < n; ++k) EXPECT_EQ(v_rev[k], v[n - 1 - k]);
  for (int k = 0; k < n - 1; ++k) EXPECT_EQ(c_rev[k], c[n - 2 - k]);
}

TEST(TetherCircuit, PerPointDensityEqualsUniformAndScales) {
  const TetherElectricParams p = wire18();
  Tether t(20e3, 30);
  const TetherCircuitResult r0 = t.solve(p);
  std::vector<double> dens(30, kDensity);
  t.in.density_m3 = dens.data();
  EXPECT_EQ(t.solve(p).root_current_A, r0.root_current_A);
  for (double& d : dens) d *= 4.0;
  // 4x the current with 4x the ohmic drop (73 V of 20 kV): slightly less than 4x.
  const double ratio = t.solve(p).root_current_A / r0.root_current_A;
  EXPECT_LT(ratio, 4.0);
  EXPECT_GT(ratio, 4.0 * (1.0 - 4.0 * 18.4 / kVsc));
}

TEST(TetherCircuit, NoCollectionAtNonPositiveSpacecraftPotential) {
  const TetherElectricParams p = wire18();
  Tether t(20e3, 10);
  const TetherCircuitResult r = t.solve(p, -5.0);
  EXPECT_EQ(r.root_current_A, 0.0);
  for (double v : t.volt) EXPECT_EQ(v, -5.0);
  for (double c : t.cur) EXPECT_EQ(c, 0.0);
}

TEST(TetherCircuit, DeterministicBitwise) {
  const TetherElectricParams p = wire18();
  Tether a(100e3, 30, 3e6), b(100e3, 30, 3e6);
  a.solve(p);
  b.solve(p);
  EXPECT_EQ(a.volt, b.volt);
  EXPECT_EQ(a.cur, b.cur);
}

TEST(TetherCircuit, BadInputThrowsWithTheValue) {
  const TetherElectricParams p = wire18();
  Tether t(20e3, 10);
  t.seg[3] = -1.0;
  try {
    t.solve(p);
    FAIL() << "no throw";
  } catch (const std::invalid_argument& e) {
    EXPECT_NE(std::string(e.what()).find("segment_length_m[3] = -1"), std::string::npos)
        << e.what();
  }
  t.seg[3] = 100.0;
  EXPECT_THROW(t.solve(p, std::nan("")), std::invalid_argument);
  t.in.n_points = 1;
  EXPECT_THROW(t.solve(p), std::invalid_argument);
  t.in.n_points = 10;
  t.in.potentiometer_Ohm = -1.0;
  EXPECT_THROW(t.solve(p), std::invalid_argument);
  t.in.potentiometer_Ohm = 0.0;
  TetherElectricParams bad = p;
  bad.wire_radius_m = 0.0;
  EXPECT_THROW(t.solve(bad), std::invalid_argument);
}

}  // namespace
}  // namespace ves
