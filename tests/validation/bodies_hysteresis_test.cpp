// Validation of the rate-independent damping (rel_lossmodulus = eta): a mass between two
// pre-stretched hysteretic springs (heavy anchors) oscillates freely; the log decrement gives
// the loss factor, eta_measured = -ln(E_{n+1} / E_n) / (2 pi) with E ~ A^2 at successive
// maxima, i.e. the energy lost per cycle is 1 - exp(-2 pi eta) ~ 2 pi eta of the stored energy.
// Requirement (issue 2): independent of the period within 10 % for periods 1 s .. 600 s
// (the default longest_rateindependent_period) and matching eta.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "physics/bodies/bodies_engine.hpp"

namespace {

using ves::Vec3;

double measured_loss_factor(double period_s, double eta) {
  const double pi = 3.141592653589793;
  const double mass = 1.0;
  const double k = mass * 2.0 * pi * pi / (period_s * period_s);  // 2 springs: w^2 = 2k/m
  const double half_span = 10.0, r0 = 5.0;                        // pre-stretch 5 m
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-10;
  p.eps_abs = 1e-12;
  p.dt = period_s / 100.0;
  e.set_params(p);
  ves::BodyProperties anchor;
  anchor.mass = 1e18;
  anchor.rCM = Vec3(-half_span, 0, 0);
  const ves::BodyHandle left = e.create_body("pointmass", anchor);
  anchor.rCM = Vec3(half_span, 0, 0);
  const ves::BodyHandle right = e.create_body("pointmass", anchor);
  ves::BodyProperties bob;
  bob.mass = mass;
  bob.v = Vec3(0.5 * 2.0 * pi / period_s, 0, 0);  // amplitude 0.5 m, springs stay taut
  const ves::BodyHandle m = e.create_body("pointmass", bob);
  ves::InteractionForceProperties f;
  f.springconst = k;
  f.r0 = r0;
  f.rel_lossmodulus = eta;
  f.shortest_rateindependent_period = 1.0;  // the band of the requirement: 1 s .. 600 s
  e.define_interaction_force(left, m, Vec3::Zero(), Vec3::Zero(), f);
  e.define_interaction_force(m, right, Vec3::Zero(), Vec3::Zero(), f);
  // Maxima of x(t), refined by a parabola through the three samples around each.
  std::vector<double> peaks;
  double x2 = 0.0, x1 = 0.0;
  int n = 0;
  while (peaks.size() < 6) {
    e.step();
    const double x0 = e.body_data(m).r_m.x();
    if (n >= 2 && x1 > x2 && x1 >= x0 && x1 > 0.0) {
      const double curvature = x2 - 2.0 * x1 + x0;
      const double shift = 0.5 * (x2 - x0) / curvature;
      peaks.push_back(x1 - 0.25 * (x2 - x0) * shift);
    }
    x2 = x1;
    x1 = x0;
    ++n;
  }
  // Skip the first cycle (start-up transient of the Maxwell elements), average the rest.
  const double decrement = std::log(peaks[1] / peaks.back()) / (peaks.size() - 2);
  return 2.0 * decrement / (2.0 * pi);  // energy ~ A^2
}

TEST(BodiesValidation, HystereticLossPerCycleIsIndependentOfThePeriod) {
  const double eta = 0.02;  // seed Table 6's rel_lossmodulus
  std::vector<double> measured;
  for (double period : {1.0, 10.0, 100.0, 600.0}) {
    const double q = measured_loss_factor(period, eta);
    measured.push_back(q);
    EXPECT_NEAR(q / eta, 1.0, 0.05) << "period " << period << " s: eta " << q;
    RecordProperty("eta_at_" + std::to_string(static_cast<int>(period)) + "s", std::to_string(q));
    std::printf("period %6.1f s: measured loss factor %.5f (eta %.3f), loss per cycle %.4f\n",
                period, q, eta, 1.0 - std::exp(-2.0 * 3.141592653589793 * q));
  }
  const auto [lo, hi] = std::minmax_element(measured.begin(), measured.end());
  EXPECT_LT(*hi / *lo, 1.10);
}

TEST(BodiesValidation, NoHysteresisMeansNoLoss) {
  EXPECT_NEAR(measured_loss_factor(10.0, 0.0), 0.0, 1e-6);
}

}  // namespace
