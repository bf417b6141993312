// E-sail thrust per unit length of a charged tether in the solar wind.
// Reference: P. Janhunen, "Increased electric sail thrust through removal of trapped shielding
// electrons by orbit chaotisation due to spacecraft body", Ann. Geophys. 27, 3089 (2009), and
// Janhunen et al., Rev. Sci. Instrum. 81, 111301 (2010):
//   dF/dz = 0.18 max(0, V0 - V1) sqrt(eps0 m_p n) v_perp,   e V1 = m_p v^2 / 2,
// directed along the solar wind velocity component perpendicular to the tether.
#pragma once

#include <algorithm>
#include <cmath>

#include "physics/common/vec3.hpp"

namespace ves {

namespace constants {
constexpr double kEps0_F_per_m = 8.8541878128e-12;       // vacuum permittivity [F/m]
constexpr double kProtonMass_kg = 1.67262192369e-27;     // [kg]
constexpr double kElectronMass_kg = 9.1093837015e-31;    // [kg]
constexpr double kElementaryCharge_C = 1.602176634e-19;  // [C]
constexpr double kPi = 3.14159265358979323846;
}  // namespace constants

// Stopping potential V1 = m_p v^2 / (2 e) [V] for solar wind speed v [m/s].
inline double esail_stopping_potential_V(double speed_m_per_s) {
  using namespace constants;
  return kProtonMass_kg * speed_m_per_s * speed_m_per_s / (2.0 * kElementaryCharge_C);
}

// Magnitude of the thrust per length [N/m] for tether potential V0 [V] relative to the plasma,
// plasma density n [1/m^3], wind speed v [m/s] (which sets V1) and perpendicular speed v_perp.
inline double esail_thrust_per_length_N_per_m(double tether_potential_V, double density_m3,
                                              double speed_m_per_s, double v_perp_m_per_s) {
  using namespace constants;
  const double v1 = esail_stopping_potential_V(speed_m_per_s);
  const double excess_V = std::max(0.0, tether_potential_V - v1);
  return 0.18 * excess_V * std::sqrt(kEps0_F_per_m * kProtonMass_kg * std::max(0.0, density_m3)) *
         v_perp_m_per_s;
}

// Force per length vector [N/m] on a tether element with unit direction e, in wind velocity v.
inline Vec3 esail_force_per_length(const Vec3& e_unit, const Vec3& wind_velocity_m_per_s,
                                   double tether_potential_V, double density_m3) {
  const Vec3 v_perp = wind_velocity_m_per_s - wind_velocity_m_per_s.dot(e_unit) * e_unit;
  const double vp = v_perp.norm();
  if (vp <= 0.0) return Vec3::Zero();
  const double f = esail_thrust_per_length_N_per_m(tether_potential_V, density_m3,
                                                   wind_velocity_m_per_s.norm(), vp);
  return (f / vp) * v_perp;
}

}  // namespace ves
