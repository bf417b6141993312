// Linearised (tidal) gravity of a planet about the rig's centre of mass.
//
// In the frame whose origin falls freely with the centre of mass on its orbit (orbit.hpp), a
// point at offset d from the centre of mass feels, to first order in |d| / r,
//   g(d) = G d,   G = (GM / r^3) (3 r_hat r_hat^T - I),
// where r_hat is the direction from the planet to the centre of mass (the gravity-gradient
// tensor: symmetric, traceless, eigenvalues 2, -1, -1 times GM / r^3). On a circular orbit the
// tensor rotates with the orbit in our non-rotating axes. A rigid dumbbell on a circular orbit
// librates about the local vertical with in-plane (pitch) frequency sqrt(3) n and out-of-plane
// (roll) frequency 2 n (e.g. Beletsky & Levin, "Dynamics of Space Tether Systems", 1993).
#pragma once

#include "environment/orbit.hpp"
#include "physics/common/vec3.hpp"

namespace ves {

// Gravity-gradient tensor [1/s^2] at planet-centred position r_m [m] of a planet with GM.
Mat3 gravity_gradient_tensor(double gm_m3_s2, const Vec3& r_m);

// Tensor of the orbit at time t_s [s].
Mat3 gravity_gradient_tensor(const CircularOrbit& orbit, double t_s);

// Tidal accelerations [m/s^2] of n points at offsets d_m [m] from the centre of mass.
void gravity_gradient_accelerations(const Mat3& tensor_per_s2, int n_points, const Vec3* d_m,
                                    Vec3* acceleration_m_per_s2);

}  // namespace ves
