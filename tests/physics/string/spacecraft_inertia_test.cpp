// The spacecraft rigid body of the string engine (spacecraft_inertia.hpp): torque-free rotation
// with a full inertia tensor against conservation laws and the analytic symmetric top, a spin
// about a principal axis against the analytic rotation, and the rule on the tensor.
#include "physics/string/spacecraft_inertia.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace ves {
namespace {

constexpr double kPi = 3.14159265358979323846;

// A fixed rotation that mixes all three axes (so every product of inertia is non-zero).
Mat3 mixing_rotation() {
  return (Eigen::AngleAxisd(0.7, Vec3(1.0, 2.0, 3.0).normalized()) *
          Eigen::AngleAxisd(-0.4, Vec3(-2.0, 0.5, 1.0).normalized()))
      .toRotationMatrix();
}

// The tensor with principal moments m on the axes of Q (columns), in the body frame.
Mat3 tensor_with_axes(const Mat3& Q, const Vec3& m) {
  const Mat3 I = Q * m.asDiagonal() * Q.transpose();
  return 0.5 * (I + I.transpose());  // exactly symmetric
}

struct FreeRun {
  double max_energy_error = 0.0;      // max |E - E0| / E0 over the run
  double max_energy_error_1st = 0.0;  // the same over the first tenth of the run only
  double max_omega_residual = 0.0;    // max |I_world omega - L| / |L|
  Quat attitude = Quat::Identity();
};

// n torque-free steps of h from attitude q0 with angular momentum L (world frame).
FreeRun run_free(const SpacecraftInertia& body, Quat q, const Vec3& L, double h, int n) {
  FreeRun r;
  const double E0 = body.kinetic_energy_J(q, L);
  for (int k = 1; k <= n; ++k) {
    q = body.rotate_free(q, L, h);
    const double err = std::abs(body.kinetic_energy_J(q, L) - E0) / E0;
    r.max_energy_error = std::max(r.max_energy_error, err);
    if (10 * k <= n) r.max_energy_error_1st = std::max(r.max_energy_error_1st, err);
    const Mat3 R = q.toRotationMatrix();
    const Vec3 L_from_omega = R * body.tensor_kg_m2() * R.transpose() * body.omega_world(q, L);
    r.max_omega_residual = std::max(r.max_omega_residual, (L_from_omega - L).norm() / L.norm());
  }
  r.attitude = q;
  return r;
}

TEST(SpacecraftInertia, TorqueFreeAsymmetricBodyConservesMomentumAndEnergy) {
  // A tumbling asymmetric body: moments 300, 500, 800 kg m^2 on mixed axes, L off every
  // principal axis (omega ~ 0.01 rad/s).
  const Mat3 I = tensor_with_axes(mixing_rotation(), Vec3(300.0, 500.0, 800.0));
  ASSERT_NE(I(0, 1), 0.0);
  const SpacecraftInertia body(I);
  EXPECT_FALSE(body.isotropic());
  const Vec3 L(2.0, -3.0, 4.5);  // [N m s]
  const Quat q0 = Quat(Eigen::AngleAxisd(0.3, Vec3::UnitY()));
  const double omega = body.omega_world(q0, L).norm();
  const double period = 2.0 * kPi / omega;
  // 200 rotation periods at 200 steps per period.
  const double h = period / 200.0;
  const int n = 200 * 200;
  const FreeRun r = run_free(body, q0, L, h, n);
  // omega is always the one of L at the current attitude (L is exact: no torque, it is fixed).
  EXPECT_LT(r.max_omega_residual, 1e-12);
  // Energy: a bounded error (2.2e-6 measured), no drift: the largest error of the whole run is
  // already reached in its first tenth (a drifting method's would grow ten-fold).
  EXPECT_LT(r.max_energy_error, 1e-5);
  EXPECT_GT(r.max_energy_error, 0.0);  // the splitting is not exact for this body
  EXPECT_LT(r.max_energy_error, 2.0 * r.max_energy_error_1st);
  // The attitude stays a unit quaternion.
  EXPECT_NEAR(r.attitude.norm(), 1.0, 1e-14);
  // The angular momentum in the body frame keeps its length (Casimir) exactly up to rounding.
  const Vec3 L_body = r.attitude.conjugate() * L;
  EXPECT_NEAR(L_body.norm(), L.norm(), 1e-12 * L.norm());
}

TEST(SpacecraftInertia, EnergyErrorIsSecondOrderInTheStep) {
  const SpacecraftInertia body(tensor_with_axes(mixing_rotation(), Vec3(300.0, 500.0, 800.0)));
  const Vec3 L(2.0, -3.0, 4.5);
  const Quat q0 = Quat::Identity();
  const double period = 2.0 * kPi / body.omega_world(q0, L).norm();
  const double e1 = run_free(body, q0, L, period / 100.0, 1000).max_energy_error;
  const double e2 = run_free(body, q0, L, period / 200.0, 2000).max_energy_error;
  EXPECT_GT(e1 / e2, 3.5);
  EXPECT_LT(e1 / e2, 4.5);
}

// Torque-free symmetric top (I1 = I2 != I3): in the principal frame omega_3 is constant and
// (omega_1, omega_2) turns at Omega = (I3 - I1) / I1 omega_3 (Euler's equations).
TEST(SpacecraftInertia, SymmetricTopPrecessesAtTheAnalyticRate) {
  const double I1 = 400.0, I3 = 700.0;
  const Mat3 Q = mixing_rotation();  // the principal axes in the body frame
  const SpacecraftInertia body(tensor_with_axes(Q, Vec3(I1, I1, I3)));
  const Vec3 w0_principal(0.004, 0.0, 0.02);  // [rad/s]
  const Quat q0 = Quat::Identity();
  // L in the world frame for omega = Q w0_principal at the identity attitude.
  const Vec3 L = body.tensor_kg_m2() * (Q * w0_principal);
  const double Omega = (I3 - I1) / I1 * w0_principal.z();
  const double t_end = 3.0 * 2.0 * kPi / Omega;  // three precession periods
  auto max_error = [&](int n) {
    const double h = t_end / n;
    Quat q = q0;
    double err = 0.0;
    for (int k = 1; k <= n; ++k) {
      q = body.rotate_free(q, L, h);
      const double t = k * h;
      const Vec3 w_analytic(w0_principal.x() * std::cos(Omega * t),
                            w0_principal.x() * std::sin(Omega * t), w0_principal.z());
      const Vec3 w_principal = Q.transpose() * (q.conjugate() * body.omega_world(q, L));
      err = std::max(err, (w_principal - w_analytic).norm() / w0_principal.norm());
    }
    return err;
  };
  const double e1 = max_error(3000), e2 = max_error(6000);
  EXPECT_LT(e1, 3e-4);      // 7.6e-5 measured
  EXPECT_GT(e1 / e2, 3.5);  // second order
  EXPECT_LT(e1 / e2, 4.5);
}

// A spin about a principal axis of a full tensor is a steady rotation about that axis:
// q(t) = exp(omega t e) q0 with omega = |L| / I_e.
TEST(SpacecraftInertia, SpinAboutAPrincipalAxisIsTheAnalyticRotation) {
  const Mat3 Q = mixing_rotation();
  const Vec3 moments(300.0, 500.0, 800.0);
  const SpacecraftInertia body(tensor_with_axes(Q, moments));
  for (int axis = 0; axis < 3; ++axis) {
    const Quat q0 = Quat(Eigen::AngleAxisd(0.25, Vec3(0.0, 1.0, 1.0).normalized()));
    const Vec3 e_world = q0 * Vec3(Q.col(axis));  // the principal axis in the world frame
    const double omega = 0.01;                    // [rad/s]
    const Vec3 L = moments[axis] * omega * e_world;
    // The intermediate axis is unstable (rounding grows as exp(0.005 t / s) here): a shorter run.
    const double h = 2.0, t_end = axis == 1 ? 600.0 : 6000.0;
    Quat q = q0;
    for (int k = 0; k < static_cast<int>(t_end / h); ++k) q = body.rotate_free(q, L, h);
    const Quat analytic = Quat(Eigen::AngleAxisd(omega * t_end, e_world)) * q0;
    EXPECT_LT(q.angularDistance(analytic), 1e-10) << "axis " << axis;
    EXPECT_LT((body.omega_world(q, L) - omega * e_world).norm(), 1e-12 * omega) << "axis " << axis;
  }
}

TEST(SpacecraftInertia, IsotropicBodyTurnsExactlyAboutItsAngularMomentum) {
  const SpacecraftInertia sphere(Mat3(200.0 * Mat3::Identity()));
  EXPECT_TRUE(sphere.isotropic());
  const Vec3 L(1.0, 2.0, -2.0);
  const Quat q0 = Quat(Eigen::AngleAxisd(1.0, Vec3::UnitZ()));
  Quat q = q0;
  for (int k = 0; k < 100; ++k) q = sphere.rotate_free(q, L, 10.0);
  const Quat analytic = Quat(Eigen::AngleAxisd(L.norm() / 200.0 * 1000.0, L.normalized())) * q0;
  EXPECT_LT(q.angularDistance(analytic), 1e-12);
}

TEST(SpacecraftInertia, UnphysicalTensorsAreRejectedWithTheReason) {
  auto reason = [](const Mat3& I) {
    try {
      SpacecraftInertia body(I);
    } catch (const std::invalid_argument& e) {
      return std::string(e.what());
    }
    return std::string();
  };
  Mat3 I = Vec3(1.0, 2.0, 3.0).asDiagonal();
  EXPECT_EQ(reason(I), "");  // a flat plate: I_z = I_x + I_y is allowed
  I = Vec3(1.0, 2.0, 3.5).asDiagonal();
  EXPECT_NE(reason(I).find("triangle inequalities"), std::string::npos) << reason(I);
  I = Vec3(1.0, 0.0, 1.0).asDiagonal();
  EXPECT_NE(reason(I).find("positive definite"), std::string::npos) << reason(I);
  I = Vec3(5.0, 5.0, 5.0).asDiagonal();
  I(0, 1) = 6.0, I(1, 0) = 6.0;  // eigenvalues -1, 11, 5
  EXPECT_NE(reason(I).find("positive definite"), std::string::npos) << reason(I);
  I = Vec3(5.0, 5.0, 5.0).asDiagonal();
  I(0, 2) = 1.0;  // I(2, 0) = 0
  EXPECT_NE(reason(I).find("symmetric"), std::string::npos) << reason(I);
  I(0, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_NE(reason(I).find("finite"), std::string::npos) << reason(I);
}

}  // namespace
}  // namespace ves
