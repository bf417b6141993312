// Helpers shared by the StringRig translation units (string_rig_*.cpp); not part of the engine's
// interface. Small and inline so that the hot loops of string_rig_step.cpp inline them.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves::string_rig_internal {

constexpr double kPi = 3.14159265358979323846;

// Material weight of grid node k of n (share of the deployed length it represents).
inline double node_weight(int k, int n) {
  const double w = 1.0 / static_cast<double>(n - 1);
  return (k == 0 || k == n - 1) ? 0.5 * w : w;
}

inline Vec3 unit_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

}  // namespace ves::string_rig_internal
