#include "physics/string/spacecraft_inertia.hpp"

#include <stdexcept>
#include <string>

namespace ves {

namespace {

// Rotation by the rotation vector phi (exact exponential map).
Quat quat_from_rotation_vector(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) return Quat::Identity();
  const Vec3 axis = phi / angle;
  return Quat(Eigen::AngleAxisd(angle, axis));
}

}  // namespace

SpacecraftInertia::SpacecraftInertia(const Mat3& tensor_kg_m2) : tensor_(tensor_kg_m2) {
  const std::string problem = inertia_tensor_problem(tensor_);
  if (!problem.empty())
    throw std::invalid_argument("SpacecraftInertia: the inertia tensor is invalid: " + problem);
  principal_ = principal_inertia(tensor_);
  axes_ = Quat(principal_.axes).normalized();
  const Vec3& m = principal_.moments_kg_m2;
  isotropic_ = inertia_is_diagonal(tensor_) && m.x() == m.y() && m.y() == m.z();
}

Vec3 SpacecraftInertia::omega_world(const Quat& attitude, const Vec3& L) const {
  const Mat3 R = attitude.toRotationMatrix();
  if (isotropic_) return R * (R.transpose() * L).cwiseQuotient(principal_.moments_kg_m2);
  const Mat3 A = R * principal_.axes;  // principal frame -> world
  return A * (A.transpose() * L).cwiseQuotient(principal_.moments_kg_m2);
}

double SpacecraftInertia::kinetic_energy_J(const Quat& attitude, const Vec3& L) const {
  return 0.5 * L.dot(omega_world(attitude, L));
}

Quat SpacecraftInertia::rotate_free(const Quat& attitude, const Vec3& L, double dt_s) const {
  if (isotropic_) {
    // omega parallel to L and constant: one exact rotation.
    const Mat3 R_old = attitude.toRotationMatrix();
    const Vec3 L_body = R_old.transpose() * L;
    const Vec3 omega_world = R_old * L_body.cwiseQuotient(principal_.moments_kg_m2);
    return (quat_from_rotation_vector(dt_s * omega_world) * attitude).normalized();
  }
  // Splitting of T = sum_i L_i^2 / (2 I_i): the flow of term i turns the body about principal
  // axis i by L_i / I_i * tau (L_i is constant under it), a rotation in the body frame, i.e. on
  // the right of the principal-frame attitude.
  Quat q = attitude * axes_;  // principal frame -> world
  const Vec3& I = principal_.moments_kg_m2;
  auto flow = [&](int axis, double tau) {
    const Vec3 L_principal = q.conjugate() * L;
    const double angle = L_principal[axis] / I[axis] * tau;
    q = q * Quat(Eigen::AngleAxisd(angle, Vec3::Unit(axis)));
  };
  const double h = 0.5 * dt_s;
  flow(0, h);
  flow(1, h);
  flow(2, dt_s);
  flow(1, h);
  flow(0, h);
  return (q * axes_.conjugate()).normalized();
}

}  // namespace ves
