#include "environment/gravity_gradient.hpp"

#include <sstream>
#include <stdexcept>

namespace ves {

Mat3 gravity_gradient_tensor(double gm_m3_s2, const Vec3& r_m) {
  const double r = r_m.norm();
  if (!(r > 0.0) || !r_m.allFinite() || !(gm_m3_s2 >= 0.0)) {
    std::ostringstream msg;
    msg << "gravity_gradient_tensor: r = (" << r_m.transpose() << ") m, GM = " << gm_m3_s2
        << " (need a finite non-zero position and GM >= 0)";
    throw std::invalid_argument(msg.str());
  }
  const Vec3 u = r_m / r;
  return (gm_m3_s2 / (r * r * r)) * (3.0 * u * u.transpose() - Mat3::Identity());
}

Mat3 gravity_gradient_tensor(const CircularOrbit& orbit, double t_s) {
  return gravity_gradient_tensor(orbit.params().gm_m3_s2, orbit.position_m(t_s));
}

void gravity_gradient_accelerations(const Mat3& tensor_per_s2, int n_points, const Vec3* d_m,
                                    Vec3* acceleration_m_per_s2) {
  if (n_points < 0 || (n_points > 0 && (d_m == nullptr || acceleration_m_per_s2 == nullptr))) {
    std::ostringstream msg;
    msg << "gravity_gradient_accelerations: n_points = " << n_points << " with null arrays";
    throw std::invalid_argument(msg.str());
  }
  for (int k = 0; k < n_points; ++k) acceleration_m_per_s2[k] = tensor_per_s2 * d_m[k];
}

}  // namespace ves
