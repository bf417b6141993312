// Approximate Coulomb repulsion between tethers (coulomb_repulsion.hpp): line charge, the
// two-line force, screening, sign, and the order of magnitude for the default 70-tether rig.
#include "physics/electric/coulomb_repulsion.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/electric/esail_force.hpp"

namespace ves {
namespace {

using constants::kEps0_F_per_m;
using constants::kPi;

std::vector<Vec3> straight(const Vec3& start, const Vec3& dir, double length, int n) {
  std::vector<Vec3> p(n);
  for (int k = 0; k < n; ++k) p[k] = start + (length * k / (n - 1)) * dir;
  return p;
}

TEST(CoulombRepulsion, DebyeLengthAndLineCharge) {
  // sqrt(eps0 * 12 eV / (7.3e6 e)) = 9.5312 m
  EXPECT_NEAR(electron_debye_length_m(7.3e6, 12.0), 9.5312, 1e-4);
  const CoulombRepulsionParams p;
  const double r0 = coulomb_shielding_radius_m(p, 7.3e6);
  EXPECT_NEAR(r0, 2.0 * 9.5312, 2e-4);
  const double q = tether_line_charge_C_per_m(20e3, 1e-3, r0);
  // 4 pi eps0 V / ln(1 + (r0/r*)^2) ~ 2 pi eps0 V / ln(r0/r*) for r0 >> r*.
  EXPECT_NEAR(q / (2 * kPi * kEps0_F_per_m * 20e3 / std::log(r0 / 1e-3)), 1.0, 1e-8);
  EXPECT_NEAR(q, 1.13e-7, 0.01e-7);  // [C/m]
}

TEST(CoulombRepulsion, TwoParallelTethersRepelWithTheLineForce) {
  const CoulombRepulsionParams p;
  const double d = 5.0, v = 20e3, n = 7.3e6;
  const auto a = straight(Vec3::Zero(), Vec3::UnitX(), 10e3, 30);
  const auto b = straight(Vec3(0.0, d, 0.0), Vec3::UnitX(), 10e3, 30);
  std::vector<double> va(30, v), vb(30, v);
  TetherPolyline t[2] = {{30, a.data(), va.data()}, {30, b.data(), vb.data()}};
  std::vector<Vec3> f(30);
  coulomb_force_per_length(0, t, 2, p, n, f.data());
  const double r0 = coulomb_shielding_radius_m(p, n);
  const double q = tether_line_charge_C_per_m(v, 1e-3, r0);
  const double expected = q * q / (2 * kPi * kEps0_F_per_m) * r0 * r0 / (d * (d * d + r0 * r0));
  for (int k = 0; k < 30; ++k) {
    EXPECT_LT(f[k].y(), 0.0);  // pushed away from tether 1 (which is at +y)
    EXPECT_NEAR(f[k].y() / -expected, 1.0, 1e-6);
    EXPECT_NEAR(f[k].x(), 0.0, 1e-12 * expected);
  }
  // Opposite charges attract; an uncharged tether feels nothing.
  std::vector<double> vneg(30, -v), vzero(30, 0.0);
  t[1].voltage_V = vneg.data();
  coulomb_force_per_length(0, t, 2, p, n, f.data());
  EXPECT_GT(f[10].y(), 0.0);
  t[0].voltage_V = vzero.data();
  coulomb_force_per_length(0, t, 2, p, n, f.data());
  EXPECT_EQ(f[10].y(), 0.0);
}

TEST(CoulombRepulsion, ScreenedBeyondThePotentialStructure) {
  const CoulombRepulsionParams p;
  const double r0 = coulomb_shielding_radius_m(p, 7.3e6);
  const double q = 1e-7;
  // Inside: 1/r. Outside: 1/r^3.
  const double e1 = tether_line_field_V_per_m(q, 0.01 * r0, 1e-3, r0);
  const double e2 = tether_line_field_V_per_m(q, 0.02 * r0, 1e-3, r0);
  EXPECT_NEAR(e1 / e2, 2.0, 2e-3);
  const double e3 = tether_line_field_V_per_m(q, 20 * r0, 1e-3, r0);
  const double e4 = tether_line_field_V_per_m(q, 40 * r0, 1e-3, r0);
  EXPECT_NEAR(e3 / e4, 8.0, 0.03);
  EXPECT_EQ(tether_line_field_V_per_m(q, 0.0, 1e-3, r0), 0.0);  // softened at the hub
}

// Default rig: 70 tethers of 20 km, 20 kV, 7.3 cm^-3, flat in the y-z plane; force on tether 0.
std::vector<Vec3> default_rig_force(int np, double* first_point_s) {
  const int nw = 70;
  const double length = 20e3, v = 20e3, n = 7.3e6;
  std::vector<std::vector<Vec3>> pos(nw);
  std::vector<double> volt(np, v);
  std::vector<TetherPolyline> t(nw);
  for (int w = 0; w < nw; ++w) {
    const double phi = 2 * kPi * w / nw;
    pos[w] = straight(Vec3::Zero(), Vec3(0.0, std::cos(phi), std::sin(phi)), length, np);
    t[w] = {np, pos[w].data(), volt.data()};
  }
  std::vector<Vec3> f(np);
  coulomb_force_per_length(0, t.data(), nw, CoulombRepulsionParams{}, n, f.data());
  *first_point_s = pos[0][1].norm();
  return f;
}

TEST(CoulombRepulsion, DefaultRigIsOutwardSymmetricAndOfTheExpectedSize) {
  const double n = 7.3e6, v = 20e3;
  double s = 0.0;
  const std::vector<Vec3> f = default_rig_force(30, &s);  // tether 0 lies along +y
  for (std::size_t k = 1; k < f.size(); ++k) {
    EXPECT_NEAR(f[k].z(), 0.0, 1e-9 * f[k].norm() + 1e-30);  // azimuthal parts cancel
    EXPECT_GT(f[k].y(), 0.0);                                // net push outward
  }
  EXPECT_EQ(f[0].norm(), 0.0);  // all roots coincide at the hub
  // Order of magnitude: the two nearest neighbours (dphi = 2 pi / 70) are lines at distance
  // d = s sin(dphi); their forces project on the tether with sin(dphi). Farther neighbours add
  // less (screened 1/d^3: at most zeta(2) - 1 = 65 %) plus the hub region of the far tethers.
  const CoulombRepulsionParams p;
  const double r0 = coulomb_shielding_radius_m(p, n);
  const double q = tether_line_charge_C_per_m(v, 1e-3, r0);
  const double dphi = 2 * kPi / 70;
  const double d = s * std::sin(dphi);  // 61.8 m at s = 690 m
  const double nn =
      2 * std::sin(dphi) * q * q / (2 * kPi * kEps0_F_per_m) * r0 * r0 / (d * (d * d + r0 * r0));
  EXPECT_GT(f[1].y() / nn, 1.0);
  EXPECT_LT(f[1].y() / nn, 2.0);

  // On a finer grid (167 m spacing) the force falls monotonically from the hub region, where
  // most of the 69 other tethers are within a few r0 (the bundle pushes at most like
  // 69 q'^2 / (2 pi eps0 s)), to nothing mid-tether.
  const std::vector<Vec3> fine = default_rig_force(121, &s);
  const double bundle = 69 * q * q / (2 * kPi * kEps0_F_per_m * s);
  EXPECT_GT(fine[1].norm(), 0.02 * bundle);
  EXPECT_LT(fine[1].norm(), bundle);
  for (int k = 2; k <= 60; ++k) EXPECT_LT(fine[k].norm(), fine[k - 1].norm()) << k;
  EXPECT_GT(fine[1].norm(), 1e-7);  // s = 167 m: a few uN/m
  EXPECT_LT(fine[1].norm(), 1e-4);
  EXPECT_LT(fine[60].norm(), 1e-9);  // mid-tether (10 km): negligible
}

TEST(CoulombRepulsion, BadInputThrows) {
  const auto a = straight(Vec3::Zero(), Vec3::UnitX(), 1e3, 5);
  std::vector<double> va(5, 1e3);
  TetherPolyline t[1] = {{5, a.data(), va.data()}};
  std::vector<Vec3> f(5);
  EXPECT_THROW(coulomb_force_per_length(1, t, 1, {}, 7.3e6, f.data()), std::invalid_argument);
  EXPECT_THROW(coulomb_force_per_length(0, t, 1, {}, 0.0, f.data()), std::invalid_argument);
}

}  // namespace
}  // namespace ves
