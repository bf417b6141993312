#include "physics/electric/tether_thrust.hpp"

#include <sstream>
#include <stdexcept>

#include "physics/electric/esail_force.hpp"

namespace ves {

Vec3 tether_unit_tangent(int n_points, const Vec3* positions_m, int k) {
  const int a = k > 0 ? k - 1 : 0;
  const int b = k < n_points - 1 ? k + 1 : n_points - 1;
  const Vec3 d = positions_m[b] - positions_m[a];
  const double len = d.norm();
  if (!(len > 0.0)) {
    std::ostringstream msg;
    msg << "tether_unit_tangent: points " << a << " and " << b
        << " coincide (no tether direction at point " << k << ")";
    throw std::invalid_argument(msg.str());
  }
  return d / len;
}

double tether_point_length_m(int n_points, const double* segment_length_m, int k) {
  double w = 0.0;
  if (k > 0) w += 0.5 * segment_length_m[k - 1];
  if (k < n_points - 1) w += 0.5 * segment_length_m[k];
  return w;
}

Vec3 tether_esail_force_N(int n_points, const Vec3* positions_m, const double* segment_length_m,
                          const double* voltage_V, const Vec3& wind_velocity_m_per_s,
                          double density_m3, Vec3* force_per_length_N_per_m) {
  if (n_points < 2 || positions_m == nullptr || segment_length_m == nullptr ||
      voltage_V == nullptr) {
    std::ostringstream msg;
    msg << "tether_esail_force_N: n_points = " << n_points
        << " (needs >= 2) or a null positions/segment/voltage array";
    throw std::invalid_argument(msg.str());
  }
  Vec3 total = Vec3::Zero();
  for (int k = 0; k < n_points; ++k) {
    const Vec3 e = tether_unit_tangent(n_points, positions_m, k);
    const Vec3 f = esail_force_per_length(e, wind_velocity_m_per_s, voltage_V[k], density_m3);
    if (force_per_length_N_per_m != nullptr) force_per_length_N_per_m[k] = f;
    total += tether_point_length_m(n_points, segment_length_m, k) * f;
  }
  return total;
}

}  // namespace ves
