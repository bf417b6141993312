// The text form of an inertia tensor, as option sc_inertia takes it (docs/options.md):
//   ""                           no tensor (the engine's default body)
//   "Ixx,Iyy,Izz"                principal moments on the body axes
//   "Ixx,Iyy,Izz,Ixy,Ixz,Iyz"    the six independent elements of the symmetric tensor
// in kg m^2, body frame. Ixy is the tensor element I(x,y) = -int x y dm (not the product of
// inertia int x y dm). Spaces around the numbers are allowed.
#pragma once

#include <string>

#include "physics/common/vec3.hpp"

namespace ves::io {

// Returns "" and sets tensor_kg_m2 (zero for "") when text is a physical tensor
// (physics/common/inertia_tensor.hpp: finite, symmetric positive definite, triangle
// inequalities); otherwise the reason, and tensor_kg_m2 is left unchanged.
std::string parse_inertia_tensor_text(const std::string& text, Mat3& tensor_kg_m2);

}  // namespace ves::io
