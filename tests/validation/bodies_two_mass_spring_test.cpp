// Validation: two point masses on a spring (r0 = 0, F = -k r, seed Table 5's model) move as an
// isotropic harmonic oscillator in the relative coordinate: r(t) = A cos(w t) x + (u0/w)
// sin(w t) y, w = sqrt(k / mu), mu = m1 m2 / (m1 + m2); the CM moves uniformly. Checked
// against this analytic solution at every tick over 10 periods (period and amplitudes).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bodies/bodies_engine.hpp"

namespace {

TEST(BodiesValidation, TwoMassesOnASpringFollowTheAnalyticSolution) {
  const double m1 = 1.0, m2 = 3.0, k = 2.0, amp = 0.7, u0 = 0.25;
  const double mu = m1 * m2 / (m1 + m2);
  const double w = std::sqrt(k / mu);
  const double period = 2.0 * 3.141592653589793 / w;
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-11;
  p.eps_abs = 1e-13;
  p.dt = period / 16.0;
  e.set_params(p);
  const ves::Vec3 vcm(0.01, -0.02, 0.03);
  // Relative coordinate r = r2 - r1 = (amp, 0, 0), relative velocity (0, u0, 0).
  ves::BodyProperties a, b;
  a.mass = m1;
  a.rCM = ves::Vec3(-amp * m2 / (m1 + m2), 0, 0);
  a.v = vcm - ves::Vec3(0, u0 * m2 / (m1 + m2), 0);
  b.mass = m2;
  b.rCM = ves::Vec3(amp * m1 / (m1 + m2), 0, 0);
  b.v = vcm + ves::Vec3(0, u0 * m1 / (m1 + m2), 0);
  const ves::BodyHandle ha = e.create_body("pointmass", a);
  const ves::BodyHandle hb = e.create_body("pointmass", b);
  ves::InteractionForceProperties f;
  f.springconst = k;
  const ves::ForceHandle hf =
      e.define_interaction_force(ha, hb, ves::Vec3::Zero(), ves::Vec3::Zero(), f);
  double worst = 0.0;
  for (int tick = 1; tick <= 160; ++tick) {
    e.step();
    const double t = e.time();
    const ves::Vec3 r = e.body_data(hb).r_m - e.body_data(ha).r_m;
    const ves::Vec3 expected(amp * std::cos(w * t), u0 / w * std::sin(w * t), 0.0);
    worst = std::max(worst, (r - expected).norm() / amp);
    const ves::Vec3 cm = (m1 * e.body_data(ha).r_m + m2 * e.body_data(hb).r_m) / (m1 + m2);
    EXPECT_LT((cm - vcm * t).norm(), 1e-12);
    // The readable force value is k r (attractive positive).
    EXPECT_NEAR(e.force_value(hf), k * r.norm(), 1e-12);
  }
  // 10 periods: the relative position matches the analytic solution to 1e-8 of the amplitude.
  EXPECT_LT(worst, 1e-8);
  // After exactly 10 periods the state is back at its start (period and amplitude).
  EXPECT_NEAR(e.time(), 10.0 * period, 1e-12);
  const ves::Vec3 r = e.body_data(hb).r_m - e.body_data(ha).r_m;
  EXPECT_NEAR(r.x(), amp, 1e-8);
  EXPECT_NEAR(r.y(), 0.0, 1e-8);
  RecordProperty("max_relative_error", std::to_string(worst));
}

}  // namespace
