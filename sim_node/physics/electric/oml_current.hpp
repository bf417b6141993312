// Orbital-motion-limited (OML) electron collection by a thin positive wire, and the wire's
// ohmic resistance per length.
//
// OML current per length of a cylinder of radius r_w at potential V > 0 above the plasma, in the
// high-potential limit e V >> k T_e (Janhunen et al., Rev. Sci. Instrum. 81, 111301 (2010),
// sect. on the electron current; tests/validation/REFERENCES.md):
//   dI/ds = e n (2 r_w) sqrt(2 e V / m_e),   and 0 for V <= 0 (ion collection neglected).
// The collecting radius is the physical wire radius r_w (option rw), NOT the effective electric
// radius rwstar: the current is carried by electrons that reach the metal surface, whereas rwstar
// describes the far field of the multi-wire tether (line charge, Coulomb repulsion).
#pragma once

#include <cmath>

#include "physics/electric/esail_force.hpp"

namespace ves {

namespace constants {
// Electrical resistivity of aluminium at 20 C [Ohm m] (CRC Handbook of Chemistry and Physics,
// "Electrical resistivity of pure metals": 2.65e-8 Ohm m at 293 K).
constexpr double kAluminiumResistivity_Ohm_m = 2.65e-8;
}  // namespace constants

// Coefficient a such that the OML current per length is a * sqrt(V): a = e n 2 r_w sqrt(2e/m_e)
// [A m^-1 V^-1/2].
inline double oml_coefficient_A_per_m_sqrtV(double density_m3, double wire_radius_m) {
  using namespace constants;
  return kElementaryCharge_C * density_m3 * 2.0 * wire_radius_m *
         std::sqrt(2.0 * kElementaryCharge_C / kElectronMass_kg);
}

// OML electron current per length [A/m] collected by a wire of radius wire_radius_m [m] at
// potential potential_V [V] (relative to the plasma) in plasma density density_m3 [1/m^3].
inline double oml_current_per_length_A_per_m(double potential_V, double density_m3,
                                             double wire_radius_m) {
  if (!(potential_V > 0.0) || !(density_m3 > 0.0)) return 0.0;
  return oml_coefficient_A_per_m_sqrtV(density_m3, wire_radius_m) * std::sqrt(potential_V);
}

// Ohmic resistance per length R' = rho / (pi r_w^2) [Ohm/m] of a solid round wire.
inline double wire_resistance_per_length_Ohm_per_m(double resistivity_Ohm_m, double wire_radius_m) {
  return resistivity_Ohm_m / (constants::kPi * wire_radius_m * wire_radius_m);
}

// Root-to-tip ohmic drop [V] of a wire of length L that collects a uniform current per length
// I' [A/m]: integral of R' I(s) ds with I(s) = I' (L - s) gives R' I' L^2 / 2.
inline double uniform_collection_ohmic_drop_V(double resistance_per_length_Ohm_per_m,
                                              double current_per_length_A_per_m, double length_m) {
  return 0.5 * resistance_per_length_Ohm_per_m * current_per_length_A_per_m * length_m * length_m;
}

}  // namespace ves
