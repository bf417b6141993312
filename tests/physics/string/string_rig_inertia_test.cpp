// The string rig's spacecraft rigid body with option sc_inertia (StringRigParams::sc_inertia):
// the default is the uniform sphere, a full tensor spins up with the rig consistently, a spin
// about a principal axis follows the analytic rotation, and bad tensors are rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <stdexcept>
#include <string>

#include "physics/string/string_rig.hpp"
#include "string_test_util.hpp"

namespace ves {
namespace {

using test::small_rig_params;
using test::state_hash;

constexpr double kPi = 3.14159265358979323846;

TEST(StringRigInertia, DefaultIsTheUniformSphereBitwise) {
  StringRigParams p = small_rig_params();
  p.scmass = 800.0;
  p.sc_radius = 1.3;
  StringRig by_default(p);
  p.sc_inertia = (0.4 * p.scmass * p.sc_radius * p.sc_radius) * Mat3::Identity();
  StringRig explicit_sphere(p);
  by_default.advance_to(200.0);
  explicit_sphere.advance_to(200.0);
  EXPECT_EQ(state_hash(by_default), state_hash(explicit_sphere));
  const RigObservables a = by_default.observables(), b = explicit_sphere.observables();
  EXPECT_EQ(a.sc_omega_rad_per_s, b.sc_omega_rad_per_s);
  EXPECT_EQ(a.sc_attitude.coeffs(), b.sc_attitude.coeffs());
  // The body really turned with the rig (so the comparison compares something).
  EXPECT_GT(a.sc_attitude.angularDistance(Quat::Identity()), 1.0);
}

TEST(StringRigInertia, FullTensorStartsSpinningWithTheRig) {
  StringRigParams p = small_rig_params();  // spun start about +x at 2 pi / spinperiod
  const Mat3 Q = Eigen::AngleAxisd(0.6, Vec3(1.0, -1.0, 2.0).normalized()).toRotationMatrix();
  const Mat3 I = Q * Vec3(300.0, 450.0, 600.0).asDiagonal() * Q.transpose();
  p.sc_inertia = 0.5 * (I + I.transpose());
  ASSERT_NE(p.sc_inertia(0, 1), 0.0);
  const StringRig rig(p);
  const double W = 2.0 * kPi / p.spinperiod;
  const RigObservables o = rig.observables();
  EXPECT_LT((o.sc_omega_rad_per_s - Vec3(W, 0.0, 0.0)).norm(), 1e-12 * W);
  // Its angular momentum is I omega, not the sphere's (off the spin axis for this tensor).
  EXPECT_LT((rig.state().sc_angmom_Nms - p.sc_inertia * Vec3(W, 0.0, 0.0)).norm(),
            1e-12 * W * p.sc_inertia.norm());
}

// Principal moments on the body axes with +x the axis of least inertia (a stable spin): the
// spun-up body turns about +x at the rig's rate, the attitude exp(W t x_hat). The tethers'
// torque (root forces at the surface, nearly radial in the steady spin) is tiny but not zero:
// it changes the spin rate by up to ~5e-8 W and the angle by ~3e-7 rad over two spin periods,
// exactly as it does for the default sphere.
TEST(StringRigInertia, SpinAboutAPrincipalAxisFollowsTheAnalyticRotation) {
  StringRigParams p = small_rig_params();
  p.sc_inertia = Vec3(300.0, 500.0, 700.0).asDiagonal();
  StringRig rig(p);
  const double W = 2.0 * kPi / p.spinperiod;
  const double t_end = 2.0 * p.spinperiod;
  rig.advance_to(t_end);
  const RigObservables o = rig.observables();
  // The body's x axis stays on the spin axis, and the rest is the rotation W t about it.
  EXPECT_LT((o.sc_attitude * Vec3::UnitX() - Vec3::UnitX()).norm(), 1e-12);
  const Quat analytic(Eigen::AngleAxisd(W * t_end, Vec3::UnitX()));
  EXPECT_LT(o.sc_attitude.angularDistance(analytic), 1e-6);
  EXPECT_LT((o.sc_omega_rad_per_s - Vec3(W, 0.0, 0.0)).norm(), 2e-7 * W);
}

TEST(StringRigInertia, UnphysicalTensorIsRejectedNamingTheOption) {
  StringRigParams p = small_rig_params();
  p.sc_inertia = Vec3(100.0, 100.0, 300.0).asDiagonal();  // 300 > 100 + 100
  try {
    StringRig rig(p);
    FAIL() << "no exception";
  } catch (const std::invalid_argument& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("sc_inertia"), std::string::npos) << what;
    EXPECT_NE(what.find("triangle inequalities"), std::string::npos) << what;
  }
  p.sc_inertia = Vec3(100.0, -1.0, 100.0).asDiagonal();
  EXPECT_THROW(StringRig rig(p), std::invalid_argument);
}

}  // namespace
}  // namespace ves
