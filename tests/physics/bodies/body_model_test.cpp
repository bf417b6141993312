// Unit tests of the bodies engine's model (body_model.hpp): inertia from shape, initial
// attitude, the right-hand side (forces, torques, hysteresis states, gravity), and bad input.
#include "physics/bodies/body_model.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "physics/bodies/bodies_test_util.hpp"
#include "physics/bodies/model_error.hpp"
#include "physics/bodies/rigid_body.hpp"

namespace {

using ves::test::box;
using ves::test::expect_error;
using ves::test::point;

using ves::BodyHandle;
using ves::BodyModel;
using ves::BodyProperties;
using ves::BodyType;
using ves::Vec3;

constexpr double kPi = 3.141592653589793;

std::vector<double> rhs(BodyModel& m, double t) {
  std::vector<double> d(m.dimension());
  m.derivative(t, m.state().data(), d.data());
  return d;
}

TEST(BodyModel, InertiaFromShape) {
  BodyModel m;
  const BodyHandle b = m.create_body(BodyType::kBox, box(12.0, Vec3(1.0, 2.0, 3.0)));
  const Vec3 ib = m.body_data(b).inertia_body_kgm2;
  EXPECT_DOUBLE_EQ(ib.x(), 13.0);  // m/12 (b^2 + c^2)
  EXPECT_DOUBLE_EQ(ib.y(), 10.0);
  EXPECT_DOUBLE_EQ(ib.z(), 5.0);
  BodyProperties c;
  c.mass = 12.0;
  c.radius = 1.0;
  c.height = 2.0;
  const BodyHandle cyl = m.create_body(BodyType::kCylinder, c);
  const Vec3 ic = m.body_data(cyl).inertia_body_kgm2;
  EXPECT_DOUBLE_EQ(ic.x(), 7.0);  // m (3 r^2 + h^2) / 12
  EXPECT_DOUBLE_EQ(ic.y(), 7.0);
  EXPECT_DOUBLE_EQ(ic.z(), 6.0);  // m r^2 / 2 about the axis (body z)
  EXPECT_EQ(m.dimension(), 26u);
}

TEST(BodyModel, TwoRotationsApplyInOrderAndOmegaRoundTrips) {
  BodyModel m;
  BodyProperties p = box(1.0, Vec3(1.0, 2.0, 3.0));
  p.rotateangle = kPi / 2;
  p.rotateaxis = Vec3(0, 0, 2);  // any length
  p.rotateangle2 = kPi / 2;
  p.rotateaxis2 = Vec3(1, 0, 0);
  p.omega = Vec3(0.1, -0.2, 0.3);
  const BodyHandle b = m.create_body(BodyType::kBox, p);
  const ves::BodyData d = m.body_data(b);
  const ves::Quat q(d.qs, d.qx, d.qy, d.qz);
  // First about z: body x -> world y; then about x: y -> z.
  EXPECT_LT((q * Vec3(1, 0, 0) - Vec3(0, 0, 1)).norm(), 1e-15);
  EXPECT_NEAR(q.norm(), 1.0, 1e-15);
  EXPECT_LT((d.omega_rad_s - Vec3(0.1, -0.2, 0.3)).norm(), 1e-15);
  // L = R I R^T omega
  const ves::Mat3 R = q.toRotationMatrix();
  const Vec3 L = R * d.inertia_body_kgm2.asDiagonal() * R.transpose() * Vec3(0.1, -0.2, 0.3);
  EXPECT_LT((d.L_Nms - L).norm(), 1e-15);
}

TEST(BodyModel, QuaternionDerivativeMatchesRotation) {
  // Body spinning about world z at w: q(t) = (cos(wt/2), 0, 0, sin(wt/2)).
  const double w = 0.7, t = 0.3;
  const double q[4] = {std::cos(w * t / 2), 0.0, 0.0, std::sin(w * t / 2)};
  double dq[4];
  ves::quaternion_derivative(q, Vec3(0, 0, w), dq);
  EXPECT_NEAR(dq[0], -w / 2 * std::sin(w * t / 2), 1e-15);
  EXPECT_NEAR(dq[3], w / 2 * std::cos(w * t / 2), 1e-15);
  EXPECT_EQ(dq[1], 0.0);
  EXPECT_EQ(dq[2], 0.0);
}

TEST(BodyModel, SpringForceIsCentralAndCannotPush) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(2.0, Vec3(0, 0, 0)));
  const BodyHandle b = m.create_body(BodyType::kPointMass, point(4.0, Vec3(3, 4, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 10.0;
  fp.r0 = 2.0;
  fp.r0dot = 0.5;
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp, 0.5);
  // r = 5, r0(t=2) = 3, tension = 10 * 2 = 20 N along (0.6, 0.8).
  EXPECT_DOUBLE_EQ(m.force_value(f, 2.0), 20.0);
  const std::vector<double> d = rhs(m, 2.0);
  EXPECT_NEAR(d[3], 20.0 * 0.6 / 2.0, 1e-14);
  EXPECT_NEAR(d[4], 20.0 * 0.8 / 2.0, 1e-14);
  EXPECT_NEAR(d[9], -20.0 * 0.6 / 4.0, 1e-14);
  EXPECT_NEAR(d[10], -20.0 * 0.8 / 4.0, 1e-14);
  // At t = 6, r0 = 5: exactly slack; later r0 > r: no force.
  EXPECT_EQ(m.force_value(f, 8.0), 0.0);
  const std::vector<double> d8 = rhs(m, 8.0);
  for (int i : {3, 4, 5, 9, 10, 11}) EXPECT_EQ(d8[static_cast<std::size_t>(i)], 0.0);
  // The defaults are those of seed Table 3.
  const ves::InteractionForceParams q =
      m.force_params(m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), {}, 0.5));
  EXPECT_EQ(q.springconst_N_m, 1e-3);
  EXPECT_EQ(q.r0_m, 0.0);
  EXPECT_EQ(q.r0dot_m_s, 0.0);
  EXPECT_EQ(q.rel_lossmodulus, 0.0);
  EXPECT_EQ(q.dampconst_Ns_m, 0.0);
  EXPECT_EQ(q.longest_rateindependent_period_s, 600.0);
}

TEST(BodyModel, ViscousDampingActsOnTheExtensionRateWhileTaut) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b =
      m.create_body(BodyType::kPointMass, point(1.0, Vec3(2, 0, 0), Vec3(0.5, 0.3, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 1.0;
  fp.r0 = 1.0;
  fp.dampconst = 4.0;
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp, 0.5);
  EXPECT_DOUBLE_EQ(m.force_value(f, 0.0), 1.0 + 4.0 * 0.5);  // only the line component
  // Contracting fast: the damping would push; the tether goes to zero tension instead.
  ves::BodyDataUpdate u;
  u.vx = -1.0;
  m.redefine_body_data(b, u);
  EXPECT_EQ(m.force_value(f, 0.0), 0.0);
  // Slack: no damping at all.
  u.x = 0.5;
  u.vx = 3.0;
  m.redefine_body_data(b, u);
  EXPECT_EQ(m.force_value(f, 0.0), 0.0);
}

TEST(BodyModel, OffCentreAttachmentGivesTorque) {
  BodyModel m;
  BodyProperties bp = box(1.0, Vec3(1, 1, 1));
  bp.rotateangle = kPi / 2;  // body x -> world y
  bp.rotateaxis = Vec3(0, 0, 1);
  const BodyHandle a = m.create_body(BodyType::kBox, bp);
  const BodyHandle b = m.create_body(BodyType::kPointMass, point(1.0, Vec3(3, 1, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 2.0;
  // Attachment at body (1,0,0) = world (0,1,0); the point mass is 3 m away along +x.
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3(1, 0, 0), Vec3::Zero(), fp, 0.5);
  EXPECT_NEAR(m.force_value(f, 0.0), 6.0, 1e-14);
  const std::vector<double> d = rhs(m, 0.0);
  // Force on the box (6,0,0) at arm (0,1,0): torque (0,0,-6).
  EXPECT_NEAR(d[3], 6.0, 1e-14);
  EXPECT_NEAR(d[10], 0.0, 1e-14);
  EXPECT_NEAR(d[11], 0.0, 1e-14);
  EXPECT_NEAR(d[12], -6.0, 1e-14);
  EXPECT_NEAR(d[13 + 3], -6.0, 1e-14);
}

TEST(BodyModel, AttachmentVelocityIncludesRotation) {
  BodyModel m;
  BodyProperties bp = box(1.0, Vec3(1, 1, 1));
  bp.omega = Vec3(0, 0, 2.0);  // arm (1,0,0) moves at (0,2,0)
  const BodyHandle a = m.create_body(BodyType::kBox, bp);
  const BodyHandle b = m.create_body(BodyType::kPointMass, point(1.0, Vec3(1, 3, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 1.0;
  fp.r0 = 1.0;
  fp.dampconst = 0.5;
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3(1, 0, 0), Vec3::Zero(), fp, 0.5);
  // e = 3 - 1 = 2, de/dt = -2 (the attachment approaches b): T = 2 - 1 = 1.
  EXPECT_NEAR(m.force_value(f, 0.0), 1.0, 1e-14);
}

TEST(BodyModel, MaxwellStatesFollowTheExtensionRate) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b =
      m.create_body(BodyType::kPointMass, point(1.0, Vec3(2, 0, 0), Vec3(0.25, 0, 0)));
  ves::InteractionForceProperties fp;
  fp.springconst = 3.0;
  fp.r0 = 1.0;
  fp.rel_lossmodulus = 0.05;
  fp.longest_rateindependent_period = 100.0;
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp, 1.0);
  const ves::ModelSnapshot s = m.snapshot();
  const ves::MaxwellSpectrum& spec = s.forces[0].spectrum;
  ASSERT_EQ(m.dimension(), 12u + spec.size());
  // Put known stretches into the Maxwell states.
  double hyst = 0.0;
  for (std::size_t i = 0; i < spec.size(); ++i) {
    m.state()[12 + i] = 0.01 * static_cast<double>(i + 1);
    hyst += spec.relative_stiffness[i] * 0.01 * static_cast<double>(i + 1);
  }
  EXPECT_NEAR(m.force_value(f, 0.0), 3.0 * (1.0 + hyst), 1e-14);
  const std::vector<double> d = rhs(m, 0.0);
  for (std::size_t i = 0; i < spec.size(); ++i)
    EXPECT_NEAR(d[12 + i], 0.25 - 0.01 * static_cast<double>(i + 1) / spec.relaxation_time_s[i],
                1e-14);
}

TEST(BodyModel, LinearGravityGradientTorqueMatchesEquivalentPointMasses) {
  // A box and eight corner point masses with the same second moments feel the same torque in
  // a linear field (the torque is linear in the second-moment tensor).
  const Vec3 size(1.0, 2.0, 3.0);
  const double mass = 8.0;
  BodyModel m;
  m.set_gravity(0.0, 1e-3, -2e-3, 5e-4);
  BodyProperties bp = box(mass, size, Vec3(10, 20, 30));
  bp.rotateangle = 0.7;
  bp.rotateaxis = Vec3(1, 2, 3);
  const BodyHandle b = m.create_body(BodyType::kBox, bp);
  const ves::BodyData d = m.body_data(b);
  const ves::Quat q(d.qs, d.qx, d.qy, d.qz);
  const std::vector<double> der = rhs(m, 0.0);
  const Vec3 torque(der[10], der[11], der[12]);
  Vec3 expected = Vec3::Zero();
  const Vec3 half = size / (2.0 * std::sqrt(3.0));  // corners with J = m a^2/12 per axis
  for (int i = 0; i < 8; ++i) {
    const Vec3 body(i & 1 ? half.x() : -half.x(), i & 2 ? half.y() : -half.y(),
                    i & 4 ? half.z() : -half.z());
    const Vec3 rho = q * body;
    const Vec3 r = Vec3(10, 20, 30) + rho;
    const Vec3 g(1e-3 * r.x(), -2e-3 * r.y(), 5e-4 * r.z());
    expected += rho.cross(mass / 8.0 * g);
  }
  EXPECT_GT(expected.norm(), 1e-4);
  EXPECT_LT((torque - expected).norm(), 1e-15 + 1e-12 * expected.norm());
}

TEST(BodyModel, PointGravityTorqueIsMacCullagh) {
  const double gm = 3.986e14, rn = 7e6;
  BodyModel m;
  m.set_gravity(gm, 0, 0, 0);
  BodyProperties bp = box(100.0, Vec3(1.0, 2.0, 10.0), Vec3(rn, 0, 0));
  bp.rotateangle = 0.3;
  bp.rotateaxis = Vec3(0, 1, 0);
  const BodyHandle b = m.create_body(BodyType::kBox, bp);
  (void)b;
  const std::vector<double> d = rhs(m, 0.0);
  // Tilted by 0.3 rad about y: tau_y = 3 GM / r^3 (Izz - Ixx) sin(theta) cos(theta) (sign from
  // rhat x I rhat with rhat = x).
  const Vec3 ib = ves::box_inertia(100.0, Vec3(1.0, 2.0, 10.0));
  const double expected =
      -3.0 * gm / (rn * rn * rn) * (ib.z() - ib.x()) * std::sin(0.3) * std::cos(0.3);
  EXPECT_NEAR(d[11], expected, 1e-12 * std::abs(expected));
  EXPECT_NEAR(d[10], 0.0, 1e-20);
  EXPECT_NEAR(d[3], -gm / (rn * rn), 1e-12);
}

TEST(BodyModel, BadInputIsRejectedAndChangesNothing) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b = m.create_body(BodyType::kPointMass, point(1.0, Vec3(1, 0, 0)));
  const std::vector<double> before = m.state();
  const std::uint64_t revision = m.revision();
  expect_error([&] { ves::parse_body_type("sphere", "create_body"); },
               {"create_body", "sphere", "pointmass"});
  expect_error([&] { m.create_body(BodyType::kPointMass, point(0.0, Vec3::Zero())); },
               {"create_body", "mass = 0"});
  expect_error([&] { m.create_body(BodyType::kPointMass, point(-1.0, Vec3::Zero())); },
               {"create_body", "mass = -1"});
  expect_error([&] { m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, NAN, 0))); },
               {"create_body", "rCM", "not finite"});
  expect_error([&] { m.create_body(BodyType::kBox, box(1.0, Vec3(1, 0, 1))); },
               {"create_body", "boxsize"});
  expect_error([&] { m.create_body(BodyType::kBox, point(1.0, Vec3::Zero())); },
               {"create_body", "boxsize is required"});
  BodyProperties cyl = point(1.0, Vec3::Zero());
  cyl.radius = 1.0;
  cyl.height = -2.0;
  expect_error([&] { m.create_body(BodyType::kCylinder, cyl); }, {"height = -2"});
  BodyProperties rot = box(1.0, Vec3(1, 1, 1));
  rot.rotateangle = 1.0;
  expect_error([&] { m.create_body(BodyType::kBox, rot); }, {"rotateangle", "rotateaxis"});
  rot.rotateaxis = Vec3::Zero();
  expect_error([&] { m.create_body(BodyType::kBox, rot); }, {"rotateaxis", "non-zero"});
  ves::BodyDataUpdate u;
  u.x = 5.0;
  u.vy = NAN;
  expect_error([&] { m.redefine_body_data(a, u); }, {"redefine_body_data", "vy", "not finite"});
  ves::InteractionForceProperties fp;
  fp.springconst = -1.0;
  expect_error([&] { m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp, 0.5); },
               {"define_interaction_force", "springconst = -1"});
  expect_error([&] { m.define_interaction_force(a, a, Vec3::Zero(), Vec3::Zero(), {}, 0.5); },
               {"same body"});
  expect_error(
      [&] { m.define_interaction_force(a, BodyHandle{77}, Vec3::Zero(), Vec3::Zero(), {}, 0.5); },
      {"define_interaction_force", "77", "not a known body"});
  EXPECT_EQ(m.state(), before);
  EXPECT_EQ(m.revision(), revision);
  EXPECT_EQ(m.body_count(), 2u);
  EXPECT_EQ(m.force_count(), 0u);
}

TEST(BodyModel, DestroyedBodiesAndTheirForcesAreGone) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b = m.create_body(BodyType::kBox, box(1.0, Vec3(1, 1, 1), Vec3(1, 0, 0)));
  const BodyHandle c = m.create_body(BodyType::kPointMass, point(1.0, Vec3(2, 0, 0)));
  ves::InteractionForceProperties fp;
  fp.rel_lossmodulus = 0.02;
  const ves::ForceHandle fab = m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), fp, 1);
  const ves::ForceHandle fac = m.define_interaction_force(a, c, Vec3::Zero(), Vec3::Zero(), fp, 1);
  m.state()[m.dimension() - 1] = 0.125;  // a Maxwell state of fac
  m.destroy_body(b);
  EXPECT_FALSE(m.is_alive(b));
  EXPECT_FALSE(m.is_alive(fab));
  EXPECT_TRUE(m.is_alive(fac));
  EXPECT_EQ(m.body_data(c).r_m.x(), 2.0);
  EXPECT_EQ(m.state().back(), 0.125);
  expect_error([&] { m.body_data(b); }, {"body_data", "destroyed body"});
  expect_error([&] { m.force_value(fab, 0.0); }, {"force_value", "destroyed interaction force"});
  expect_error([&] { m.define_interaction_force(b, c, Vec3::Zero(), Vec3::Zero(), {}, 1); },
               {"define_interaction_force", "destroyed body"});
}

TEST(BodyModel, RedefineBodyDataIsPartialAndRenormalises) {
  BodyModel m;
  const BodyHandle b = m.create_body(BodyType::kBox, box(1.0, Vec3(1, 2, 3), Vec3(1, 2, 3)));
  ves::BodyDataUpdate u;
  u.y = -7.0;
  u.qs = 2.0;  // q = (2, 0, 0, 0) -> renormalised to identity
  u.Lz = 0.5;
  m.redefine_body_data(b, u);
  const ves::BodyData d = m.body_data(b);
  EXPECT_EQ(d.r_m, Vec3(1, -7, 3));
  EXPECT_EQ(d.qs, 1.0);
  EXPECT_EQ(d.L_Nms, Vec3(0, 0, 0.5));
  ves::BodyDataUpdate zero;
  zero.qs = 0.0;
  expect_error([&] { m.redefine_body_data(b, zero); }, {"redefine_body_data", "|q|"});
}

TEST(BodyModel, RedefiningTheBandKeepsOrResetsTheMaxwellStates) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b = m.create_body(BodyType::kPointMass, point(1.0, Vec3(1, 0, 0)));
  const ves::ForceHandle f = m.define_interaction_force(a, b, Vec3::Zero(), Vec3::Zero(), {}, 1);
  EXPECT_EQ(m.dimension(), 12u);
  ves::InteractionForceProperties fp;
  fp.rel_lossmodulus = 0.02;
  m.redefine_interaction_force(f, fp);
  const std::size_t n = m.dimension() - 12;
  EXPECT_GE(n, 6u);
  m.state()[12] = 0.5;
  fp.rel_lossmodulus = 0.03;  // same band: states kept
  m.redefine_interaction_force(f, fp);
  EXPECT_EQ(m.state()[12], 0.5);
  EXPECT_EQ(m.force_params(f).rel_lossmodulus, 0.03);
  ves::InteractionForceProperties k;
  k.springconst = 5.0;  // only k changes
  m.redefine_interaction_force(f, k);
  EXPECT_EQ(m.force_params(f).springconst_N_m, 5.0);
  EXPECT_EQ(m.force_params(f).rel_lossmodulus, 0.03);
  fp.rel_lossmodulus = 0.0;
  m.redefine_interaction_force(f, fp);
  EXPECT_EQ(m.dimension(), 12u);
}

TEST(BodyModel, SnapshotRestoresExactlyAndRejectsBadData) {
  BodyModel m;
  const BodyHandle a = m.create_body(BodyType::kPointMass, point(1.0, Vec3(0, 0, 0)));
  const BodyHandle b = m.create_body(BodyType::kBox, box(1.0, Vec3(1, 1, 1), Vec3(1, 0, 0)));
  ves::InteractionForceProperties fp;
  fp.rel_lossmodulus = 0.02;
  m.define_interaction_force(a, b, Vec3::Zero(), Vec3(0, 0.2, 0), fp, 1);
  m.set_external_force(b, Vec3(1, 2, 3), "test");
  const ves::ModelSnapshot s = m.snapshot();
  BodyModel copy;
  copy.restore(s);
  EXPECT_EQ(copy.state(), m.state());
  EXPECT_EQ(rhs(copy, 1.5), rhs(m, 1.5));
  ves::ModelSnapshot bad = s;
  bad.forces[0].body_b = 99;
  expect_error([&] { copy.restore(bad); }, {"restore", "99"});
  bad = s;
  bad.bodies[1].state.pop_back();
  expect_error([&] { copy.restore(bad); }, {"restore", "state values"});
  EXPECT_EQ(copy.state(), m.state());  // unchanged by the failed restores
}

}  // namespace
