// Wire thermal model (wire_thermal.hpp): equilibrium in sunlight (REFERENCES.md: 295.65 K for
// alpha = eps, 1e-4), cooling in shadow against the analytic T(t) = (T0^-3 + 3 k t)^(-1/3),
// second-order convergence and unconditional stability of the step, thermal expansion (46.2 m).
#include "physics/thermal/wire_thermal.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <vector>

namespace ves {
namespace {

TEST(WireThermal, EquilibriumPerpendicularToSunlight) {
  WireThermalParams p;
  p.absorptivity = p.emissivity = 0.5;
  EXPECT_NEAR(wire_equilibrium_temperature_K(p, 1.0, 1.0) / 295.65, 1.0, 1e-4);
  // Closed form (alpha S / (pi eps sigma))^(1/4) with the default alpha/eps = 0.1/0.03.
  const WireThermalParams d;
  const double t =
      std::pow(0.1 * 1361.0 / (M_PI * 0.03 * constants::kStefanBoltzmann_W_m2K4), 0.25);
  EXPECT_NEAR(wire_equilibrium_temperature_K(d, 1.0, 1.0) / t, 1.0, 1e-14);
  EXPECT_NEAR(wire_temperature_rate_K_per_s(d, t, 1.0, 1.0), 0.0, 1e-12);
  // Angle, distance and shadow dependence.
  EXPECT_NEAR(wire_equilibrium_temperature_K(d, 0.5, 1.0) / t, std::pow(0.5, 0.25), 1e-14);
  WireThermalParams far = d;
  far.r_AU = 4.0;
  EXPECT_NEAR(wire_equilibrium_temperature_K(far, 1.0, 1.0) / t, 0.5, 1e-14);
  EXPECT_EQ(wire_equilibrium_temperature_K(d, 1.0, 0.0), 0.0);
}

TEST(WireThermal, HeatingConvergesToEquilibrium) {
  const WireThermalParams p;
  const double t_eq = wire_equilibrium_temperature_K(p, 1.0, 1.0);
  double t = 100.0;
  for (int i = 0; i < 5000; ++i) t = advance_wire_temperature_K(p, t, 1.0, 1.0, 1.0);
  EXPECT_NEAR(t / t_eq, 1.0, 1e-12);
}

// Analytic shadow cooling: dT/dt = -k T^4.
double analytic_cooling(double t0, double k, double time) {
  return std::pow(1.0 / (t0 * t0 * t0) + 3.0 * k * time, -1.0 / 3.0);
}

TEST(WireThermal, CoolingCurveInShadowMatchesAnalyticSolution) {
  const WireThermalParams p;
  const double k = wire_cooling_coefficient(p);
  const double t0 = wire_equilibrium_temperature_K(p, 1.0, 1.0);  // ~399 K in sunlight
  // Entering the umbra: 2000 s of shadow in 5 s engine steps.
  double t = t0;
  for (int i = 1; i <= 400; ++i) {
    t = advance_wire_temperature_K(p, t, 1.0, 0.0, 5.0);
    EXPECT_NEAR(t / analytic_cooling(t0, k, 5.0 * i), 1.0, 1e-13) << i;
  }
  // Time constant 1 / (4 k T0^3) is about 50 s for the default wire: it has cooled a lot.
  EXPECT_LT(t, 0.5 * t0);
}

// Reference by classical RK4 with tiny steps (independent of the closed-form stepping).
double rk4_reference(const WireThermalParams& p, double t0, double sine, double lit,
                     double duration) {
  const int n = 200000;
  const double h = duration / n;
  double t = t0;
  auto f = [&](double x) { return wire_temperature_rate_K_per_s(p, x, sine, lit); };
  for (int i = 0; i < n; ++i) {
    const double k1 = f(t), k2 = f(t + 0.5 * h * k1), k3 = f(t + 0.5 * h * k2), k4 = f(t + h * k3);
    t += h / 6.0 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  return t;
}

TEST(WireThermal, ExactStepInPenumbraAndWithBackgroundMatchesRk4) {
  WireThermalParams p;
  p.background_temperature_K = 3.0;
  for (double t0 : {50.0, 250.0, 600.0}) {
    for (double dt : {1.0, 30.0, 300.0}) {
      const double exact = advance_wire_temperature_K(p, t0, 0.8, 0.3, dt);
      EXPECT_NEAR(exact / rk4_reference(p, t0, 0.8, 0.3, dt), 1.0, 1e-11) << t0 << " " << dt;
    }
  }
}

TEST(WireThermal, OneLongStepEqualsManyShortOnes) {
  const WireThermalParams p;
  double t = 120.0;
  for (int i = 0; i < 1000; ++i) t = advance_wire_temperature_K(p, t, 1.0, 0.6, 0.1);
  EXPECT_NEAR(advance_wire_temperature_K(p, 120.0, 1.0, 0.6, 100.0) / t, 1.0, 1e-12);
}

TEST(WireThermal, TetherPointsFollowTheirOrientation) {
  const WireThermalParams p;
  // Points 0-2 along y (broadside to the Sun at -x), then turning to x (parallel to sunlight).
  std::vector<Vec3> pos = {{0, 0, 0},     {0, 100, 0},   {0, 200, 0},  {0, 300, 0},
                           {100, 300, 0}, {200, 300, 0}, {300, 300, 0}};
  std::vector<double> temp(pos.size(), 300.0);
  const Vec3 sun(-1.0, 0.0, 0.0);
  for (int i = 0; i < 20000; ++i)
    advance_tether_temperatures(p, static_cast<int>(pos.size()), pos.data(), sun, nullptr, 1.0,
                                temp.data());
  EXPECT_NEAR(temp[1] / wire_equilibrium_temperature_K(p, 1.0, 1.0), 1.0, 1e-10);
  EXPECT_LT(temp[5], 100.0);  // parallel to sunlight: no heating, keeps cooling
}

TEST(WireThermal, ThermalExpansion) {
  // 100 K on 20 km with 2.31e-5 -> 46.2 m (1e-6).
  const double l = thermal_rest_length_m(20e3, 393.0, 293.0, 2.31e-5);
  EXPECT_NEAR((l - 20e3) / 46.2, 1.0, 1e-6);
}

TEST(WireThermal, BadInputThrows) {
  WireThermalParams p;
  p.emissivity = 0.0;
  EXPECT_THROW(advance_wire_temperature_K(p, 300.0, 1.0, 1.0, 1.0), std::invalid_argument);
  const WireThermalParams ok;
  EXPECT_THROW(advance_wire_temperature_K(ok, 300.0, 1.0, 1.0, -1.0), std::invalid_argument);
  EXPECT_THROW(advance_wire_temperature_K(ok, std::nan(""), 1.0, 1.0, 1.0), std::invalid_argument);
}

}  // namespace
}  // namespace ves
