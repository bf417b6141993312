// Rigid-body kinematics of the bodies engine: inertia from shape, the initial attitude from two
// axis-angle rotations, the quaternion derivative.
//
// Conventions: q = (s, x, y, z) rotates body -> world, r_world = R(q) r_body. Angular momentum L
// about the CM is stored in the world frame; omega_world = R I^-1 R^T L with I the principal
// (diagonal) body inertia. dq/dt = 1/2 (0, omega_world) (x) q (Hamilton product; world-frame
// angular velocity multiplies from the left).
#pragma once

#include <cmath>

#include "physics/common/vec3.hpp"

namespace ves {

// Solid box of edge lengths (a, b, c) along body x, y, z: I = m/12 (b^2+c^2, a^2+c^2, a^2+b^2).
inline Vec3 box_inertia(double mass_kg, const Vec3& boxsize_m) {
  const Vec3 s2 = boxsize_m.cwiseProduct(boxsize_m);
  return mass_kg / 12.0 * Vec3(s2.y() + s2.z(), s2.x() + s2.z(), s2.x() + s2.y());
}

// Solid cylinder of radius r and height h, axis along body z:
// Izz = m r^2 / 2, Ixx = Iyy = m (3 r^2 + h^2) / 12.
inline Vec3 cylinder_inertia(double mass_kg, double radius_m, double height_m) {
  const double ixx = mass_kg * (3.0 * radius_m * radius_m + height_m * height_m) / 12.0;
  return Vec3(ixx, ixx, 0.5 * mass_kg * radius_m * radius_m);
}

// Rotation by angle_rad about axis (world frame; normalised here, must be non-zero).
inline Quat axis_angle_quaternion(double angle_rad, const Vec3& axis) {
  const Vec3 n = axis.normalized();
  const double h = 0.5 * angle_rad;
  return Quat(std::cos(h), std::sin(h) * n.x(), std::sin(h) * n.y(), std::sin(h) * n.z());
}

// dq/dt = 1/2 (0, w) (x) q for a world-frame angular velocity w; q = (s, x, y, z) in q4[0..3].
inline void quaternion_derivative(const double* q4, const Vec3& omega_world, double* dq4) {
  const double s = q4[0], x = q4[1], y = q4[2], z = q4[3];
  const double wx = omega_world.x(), wy = omega_world.y(), wz = omega_world.z();
  dq4[0] = 0.5 * (-wx * x - wy * y - wz * z);
  dq4[1] = 0.5 * (wx * s + wy * z - wz * y);
  dq4[2] = 0.5 * (wy * s + wz * x - wx * z);
  dq4[3] = 0.5 * (wz * s + wx * y - wy * x);
}

// The rotation matrix of q4 = (s, x, y, z) after normalising it (the stored quaternion drifts
// off unit norm by the integration error; it is normalised wherever it is read).
inline Mat3 rotation_from_state(const double* q4) {
  Quat q(q4[0], q4[1], q4[2], q4[3]);
  q.normalize();
  return q.toRotationMatrix();
}

}  // namespace ves
