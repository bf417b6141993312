// Small vector types shared by the physics core.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ves {

using Vec3 = Eigen::Vector3d;  // a 3-vector; the unit is given where it is used
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // unit quaternion (w = s, x, y, z), body -> world rotation

}  // namespace ves
