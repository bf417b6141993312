// Validation: a torque-free rigid box. (1) A generic tumble conserves the energy, the angular
// momentum vector (world frame) and the quaternion norm. (2) A spin about the intermediate axis
// is unstable with growth rate w2 sqrt((I2-I1)(I3-I2)/(I1 I3)) (linearised Euler equations);
// for I = (1,2,3) that is 0.57735 w2 (tests/validation/REFERENCES.md; 1 %).
#include <gtest/gtest.h>

#include <cmath>

#include "physics/bodies/bodies_engine.hpp"

namespace {

using ves::Vec3;

// Box edges a^2 = 2, b^2 = 1, c^2 = 1e-4 with m = 12: I = (1.0001, 2.0001, 3) ~ (1, 2, 3).
const Vec3 kBoxSize(std::sqrt(2.0), 1.0, 1e-2);

TEST(BodiesValidation, TorqueFreeRigidBodyConservesEnergyAndMomentum) {
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-11;
  p.eps_abs = 1e-13;
  p.dt = 1.0;
  e.set_params(p);
  ves::BodyProperties b;
  b.mass = 12.0;
  b.boxsize = kBoxSize;
  b.omega = Vec3(0.3, 1.0, -0.6);
  b.rotateangle = 0.4;
  b.rotateaxis = Vec3(1, 1, 0);
  const ves::BodyHandle h = e.create_body("box", b);
  const double e0 = e.model().kinetic_energy_J();
  const Vec3 l0 = e.body_data(h).L_Nms;
  double worst_q = 0.0;
  for (int i = 0; i < 100; ++i) {
    e.step();
    const std::vector<double>& y = e.model().state();
    worst_q = std::max(
        worst_q, std::abs(std::sqrt(y[6] * y[6] + y[7] * y[7] + y[8] * y[8] + y[9] * y[9]) - 1.0));
  }
  EXPECT_LT(std::abs(e.model().kinetic_energy_J() / e0 - 1.0), 1e-9);
  EXPECT_EQ(e.body_data(h).L_Nms, l0);  // dL/dt = 0 exactly without torques
  EXPECT_LT(worst_q, 1e-9);             // the stored quaternion stays unit to the tolerance
}

TEST(BodiesValidation, IntermediateAxisInstabilityGrowthRate) {
  const double w2 = 0.8;
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-12;
  p.eps_abs = 1e-16;
  p.dt = 0.25;
  e.set_params(p);
  ves::BodyProperties b;
  b.mass = 12.0;
  b.boxsize = kBoxSize;
  b.omega = Vec3(1e-11, w2, 1e-11);  // body = world axes initially
  const ves::BodyHandle h = e.create_body("box", b);
  const Vec3 inertia = e.body_data(h).inertia_body_kgm2;
  const double i1 = inertia.x(), i2 = inertia.y(), i3 = inertia.z();
  const double predicted = w2 * std::sqrt((i2 - i1) * (i3 - i2) / (i1 * i3));
  // The perturbation in body axes: omega_body = R^T omega_world.
  auto perturbation = [&] {
    const ves::BodyData d = e.body_data(h);
    const ves::Quat q(d.qs, d.qx, d.qy, d.qz);
    const Vec3 wb = q.conjugate() * d.omega_rad_s;
    return std::hypot(wb.x(), wb.z() * std::sqrt(i3 / i1));
  };
  // Let the decaying mode die out, then measure while the perturbation is still linear.
  e.run_until(6.0 / predicted);
  const double t1 = e.time(), a1 = perturbation();
  e.run_until(t1 + 8.0 / predicted);
  const double t2 = e.time(), a2 = perturbation();
  ASSERT_LT(a2, 1e-4 * w2);  // still in the linear regime
  const double measured = std::log(a2 / a1) / (t2 - t1);
  EXPECT_NEAR(measured / predicted, 1.0, 0.01);
  // For I = (1, 2, 3) the reference is 0.57735 w2; this box is within 1e-4 of it.
  EXPECT_NEAR(predicted / w2, 0.57735, 1e-4);
  EXPECT_NEAR(measured / w2, 0.57735, 0.01 * 0.57735);
  RecordProperty("growth_rate_over_w2", std::to_string(measured / w2));
}

}  // namespace
