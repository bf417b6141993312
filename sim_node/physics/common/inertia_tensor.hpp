// Rigid-body inertia tensors: the rule a physical tensor obeys and its principal axes.
//
// A tensor I [kg m^2] (about the centre of mass, in some body frame) is physical when it is
// finite, symmetric, positive definite and its principal moments satisfy the triangle
// inequalities I_a <= I_b + I_c (every body has I_a = int (r^2 - a^2) dm, so I_b + I_c - I_a =
// 2 int a^2 dm >= 0; equality for a flat plate). Header-only and dependency-free beyond Eigen so
// that the options parser (io/) can apply the same rule as the engine.
#pragma once

#include <Eigen/Eigenvalues>
#include <cmath>
#include <sstream>
#include <string>

#include "physics/common/vec3.hpp"

namespace ves {

// A tensor in its principal frame: I = axes * diag(moments) * axes^T.
struct PrincipalInertia {
  Vec3 moments_kg_m2 = Vec3::Zero();  // principal moments
  Mat3 axes = Mat3::Identity();       // columns: the principal axes in the body frame (det +1)
};

// True when every off-diagonal element is exactly zero (the body axes are principal).
inline bool inertia_is_diagonal(const Mat3& I) {
  return I(0, 1) == 0.0 && I(0, 2) == 0.0 && I(1, 0) == 0.0 && I(1, 2) == 0.0 && I(2, 0) == 0.0 &&
         I(2, 1) == 0.0;
}

// The principal moments and axes of a symmetric tensor. A diagonal tensor keeps its body axes
// and its diagonal exactly (no eigen-solver rounding); otherwise Eigen's symmetric solver
// (moments ascending), with an axis flipped if needed so that the axes form a rotation.
inline PrincipalInertia principal_inertia(const Mat3& I) {
  PrincipalInertia p;
  if (inertia_is_diagonal(I)) {
    p.moments_kg_m2 = I.diagonal();
    return p;
  }
  const Eigen::SelfAdjointEigenSolver<Mat3> solver(I);
  p.moments_kg_m2 = solver.eigenvalues();
  p.axes = solver.eigenvectors();
  if (p.axes.determinant() < 0.0) p.axes.col(2) = -p.axes.col(2);
  return p;
}

// "" if I is a physical inertia tensor (see the top of this file), otherwise the reason it is
// not, naming the offending values.
inline std::string inertia_tensor_problem(const Mat3& I) {
  if (!I.allFinite()) return "every component must be a finite number";
  for (int i = 0; i < 3; ++i)
    for (int j = i + 1; j < 3; ++j)
      if (I(i, j) != I(j, i)) {
        std::ostringstream os;
        os << "the tensor must be symmetric (element " << i << j << " = " << I(i, j) << ", element "
           << j << i << " = " << I(j, i) << ")";
        return os.str();
      }
  const Vec3 m = principal_inertia(I).moments_kg_m2;
  std::ostringstream moments;
  moments << "principal moments " << m.x() << ", " << m.y() << ", " << m.z() << " kg m^2";
  if (!(m.minCoeff() > 0.0)) return "the tensor must be positive definite (" + moments.str() + ")";
  // Triangle inequalities, with a rounding allowance for moments from the eigen-solver.
  const double slack = 1e-12 * m.sum();
  for (int a = 0; a < 3; ++a)
    if (m[a] > m[(a + 1) % 3] + m[(a + 2) % 3] + slack)
      return "the principal moments must satisfy the triangle inequalities I_a <= I_b + I_c (" +
             moments.str() + ")";
  return "";
}

}  // namespace ves
