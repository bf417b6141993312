// The spacecraft's rigid body in the string engine: its inertia tensor and the torque-free
// rotation over one step (the rig integrates the attitude without back-reaction on the tethers:
// L += tau dt/2, free rotation over dt with L fixed, L += tau dt/2; docs/string_engine.md).
//
// State: the attitude q (body -> Sun-spacecraft frame) and the angular momentum L about the
// centre of mass in the world frame; omega = R I^-1 R^T L.
//
// Free rotation:
//   - isotropic tensor (all principal moments equal, e.g. the default uniform sphere): omega is
//     parallel to L and constant, so one rotation by omega dt is the exact flow;
//   - otherwise the splitting of the kinetic energy T = sum_i L_i^2 / (2 I_i) in the principal
//     frame into its three terms, each flow an exact rotation about one principal axis,
//     composed symmetrically (axis 0 for dt/2, 1 for dt/2, 2 for dt, 1 for dt/2, 0 for dt/2;
//     McLachlan 1993, Dullweber, Leimkuhler & McLachlan 1997): second order, |L| and L exact,
//     the energy error bounded (no drift).
#pragma once

#include "physics/common/inertia_tensor.hpp"
#include "physics/common/vec3.hpp"

namespace ves {

class SpacecraftInertia {
 public:
  SpacecraftInertia() = default;  // a unit isotropic body
  // tensor_kg_m2: about the centre of mass, body frame. Throws std::invalid_argument with the
  // reason if it is not physical (inertia_tensor_problem).
  explicit SpacecraftInertia(const Mat3& tensor_kg_m2);

  const Mat3& tensor_kg_m2() const { return tensor_; }
  const PrincipalInertia& principal() const { return principal_; }
  bool isotropic() const { return isotropic_; }

  // Angular velocity [rad/s] (world frame) of a body at attitude q with angular momentum L
  // [N m s] (world frame).
  Vec3 omega_world(const Quat& attitude, const Vec3& angmom_world_Nms) const;
  // Rotational kinetic energy L . omega / 2 [J].
  double kinetic_energy_J(const Quat& attitude, const Vec3& angmom_world_Nms) const;
  // The attitude after a torque-free rotation over dt_s with angular momentum L (normalised).
  Quat rotate_free(const Quat& attitude, const Vec3& angmom_world_Nms, double dt_s) const;

 private:
  Mat3 tensor_ = Mat3::Identity();
  PrincipalInertia principal_;    // moments and axes (body frame <- principal frame)
  Quat axes_ = Quat::Identity();  // principal_.axes as a quaternion
  bool isotropic_ = true;
};

}  // namespace ves
