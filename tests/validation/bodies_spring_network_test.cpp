// Validation: a free network of point masses and rigid bodies joined by springs with
// off-centre attachments (no damping, no external force, no gravity). Internal forces are
// central and equal and opposite: linear momentum is conserved to round-off, angular momentum
// about the centre of mass and the energy to a bound set by the integrator tolerance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "physics/bodies/bodies_engine.hpp"

namespace {

using ves::Vec3;

TEST(BodiesValidation, FreeSpringNetworkConservesMomenta) {
  ves::BodiesEngine e;
  ves::EngineParamsUpdate p;
  p.eps_rel = 1e-10;
  p.eps_abs = 1e-12;
  p.dt = 0.5;
  e.set_params(p);
  std::vector<ves::BodyHandle> b;
  for (int i = 0; i < 8; ++i) {
    ves::BodyProperties q;
    q.mass = 1.0 + 0.3 * i;
    q.rCM = Vec3(std::cos(0.8 * i) * 3.0, std::sin(0.8 * i) * 3.0, 0.4 * std::sin(2.1 * i));
    q.v = Vec3(0.1 * std::sin(1.3 * i), 0.2 * std::cos(0.7 * i), 0.05 * i);
    if (i % 3 == 0) {
      q.boxsize = Vec3(0.5, 0.3, 0.2);
      q.omega = Vec3(0.1 * i, -0.2, 0.3);
      b.push_back(e.create_body("box", q));
    } else if (i % 3 == 1) {
      q.radius = 0.2;
      q.height = 0.6;
      q.omega = Vec3(0.0, 0.4, 0.1 * i);
      b.push_back(e.create_body("cylinder", q));
    } else {
      b.push_back(e.create_body("pointmass", q));
    }
  }
  for (int i = 0; i < 8; ++i)
    for (int j : {i + 1, i + 3}) {
      if (j >= 8) continue;
      ves::InteractionForceProperties f;
      f.springconst = 2.0 + 0.5 * i;
      f.r0 = 1.5;
      // Off-centre attachments on rigid bodies (every body but i % 3 == 2).
      const Vec3 ra = i % 3 == 2 ? Vec3::Zero() : Vec3(0.1, -0.05, 0.02);
      const Vec3 rb = j % 3 == 2 ? Vec3::Zero() : Vec3(-0.08, 0.03, 0.1);
      e.define_interaction_force(b[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(j)], ra,
                                 rb, f);
    }
  const ves::BodyModel& m = e.model();
  const Vec3 p0 = m.linear_momentum();
  const Vec3 h0 = m.angular_momentum_about(m.centre_of_mass());
  const double e0 = m.kinetic_energy_J() + m.potential_energy_J(0.0);
  const double p_scale = 10.0;  // sum of m |v| is of this order
  double worst_p = 0.0, worst_h = 0.0, worst_e = 0.0;
  for (int i = 0; i < 100; ++i) {
    e.step();
    worst_p = std::max(worst_p, (m.linear_momentum() - p0).norm() / p_scale);
    worst_h =
        std::max(worst_h, (m.angular_momentum_about(m.centre_of_mass()) - h0).norm() / h0.norm());
    worst_e =
        std::max(worst_e, std::abs(m.kinetic_energy_J() + m.potential_energy_J(e.time()) - e0) /
                              std::abs(e0));
  }
  EXPECT_LT(worst_p, 1e-13);  // round-off
  EXPECT_LT(worst_h, 1e-7);   // tolerance-bound (eps_rel 1e-10 over 50 s)
  EXPECT_LT(worst_e, 1e-7);
  EXPECT_GT(worst_h, 0.0);
  RecordProperty("momentum", std::to_string(worst_p));
  RecordProperty("angular_momentum", std::to_string(worst_h));
  RecordProperty("energy", std::to_string(worst_e));
  std::printf("worst relative drift: momentum %.3g, angular momentum %.3g, energy %.3g\n", worst_p,
              worst_h, worst_e);
}

}  // namespace
