// E-sail force on a whole tether from its local potential profile: esail_force.hpp's force per
// length evaluated at every point with that point's own tether potential (so the potentiometer
// and the ohmic drop reduce the thrust) and the local tether direction.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

// Unit tangent of point k of a polyline of n_points positions (central difference inside, one-
// sided at the ends). Throws std::invalid_argument if the two points used coincide.
Vec3 tether_unit_tangent(int n_points, const Vec3* positions_m, int k);

// Length [m] owned by point k: half of each adjacent segment (the weights of the circuit model).
double tether_point_length_m(int n_points, const double* segment_length_m, int k);

// Total E-sail force [N] on the tether; writes the force per length [N/m] of each point to
// force_per_length_N_per_m (n_points entries) when it is not null. segment_length_m are the
// n_points-1 lengths used as integration weights, voltage_V the point potentials [V] relative to
// the plasma, wind_velocity the solar wind velocity [m/s], density_m3 [1/m^3]. Any point order.
Vec3 tether_esail_force_N(int n_points, const Vec3* positions_m, const double* segment_length_m,
                          const double* voltage_V, const Vec3& wind_velocity_m_per_s,
                          double density_m3, Vec3* force_per_length_N_per_m);

}  // namespace ves
