// The electron gun that keeps the spacecraft (and thus the tethers) positive, and the
// potentiometer command limits: the hardware side of the seed's Table 2 set_gun_CV and
// set_resistance.
//
// Allowed gun operating region (seed Table 1 limits): 0 <= V <= gun_maxvoltage and
//   0 <= I <= I_max(V) = min(gun_maxcurrent, gun_perveance V^(3/2), gun_maxpower / V).
// Closest allowed command (our choice of metric, docs/electric_model.md): the voltage is kept
// (clamped into [0, gun_maxvoltage]) and the current is clamped into [0, I_max(V)]. Because every
// voltage in range is allowed with some current, this is always feasible; it keeps the voltage
// (which sets the tether potential, hence the thrust) and reduces the current, which is what the
// flight algorithm can best compensate. Table 2 return code: 0 if unchanged, 1 if clamped.
//
// Beam energy spread: electrons leave with kinetic energies uniformly distributed on
// [e V - dE, e V] with dE = max(gun_rel_energywidth e V, gun_min_energywidth) (the accelerating
// voltage bounds the energy from above; losses spread it downward). Electrons with energy below
// e V_sc cannot escape the spacecraft potential V_sc and return: the escaping fraction is
// clamp((V - V_sc) e / dE, 0, 1), so an equilibrium has V_sc <= V_gun.
#pragma once

#include "physics/common/command_code.hpp"

namespace ves {

struct ElectronGunLimits {
  double max_current_A = 0.05;         // gun_maxcurrent [A]
  double max_voltage_V = 4e4;          // gun_maxvoltage [V]
  double perveance_A_per_V1p5 = 6e-7;  // gun_perveance, I <= K V^(3/2) [A/V^1.5]
  double max_power_W = 400.0;          // gun_maxpower, I V <= P [W]
  double rel_energy_width = 0.02;      // gun_rel_energywidth, dE/E
  double min_energy_width_eV = 50.0;   // gun_min_energywidth [eV]
};

// Throws std::invalid_argument if a limit is negative or not finite (names the field).
void validate_gun_limits(const ElectronGunLimits& limits);

// Largest allowed current [A] at gun voltage voltage_V [V] (clamped into [0, max_voltage_V]).
double gun_max_current_A(const ElectronGunLimits& limits, double voltage_V);

// Moves (current_A, voltage_V) to the closest allowed command (see above) in place.
// Returns command_code::kOk (0) if the command was allowed as given, kClamped (1) if it was
// changed (Table 2 set_gun_CV).
// Throws std::invalid_argument for NaN or infinite input.
int clamp_gun_command(const ElectronGunLimits& limits, double* current_A, double* voltage_V);

// Beam energy width dE = max(rel * e V, min) [eV] for gun voltage voltage_V [V].
double gun_energy_width_eV(const ElectronGunLimits& limits, double voltage_V);

// Fraction of the beam that escapes a spacecraft at potential spacecraft_potential_V [V].
double gun_escape_fraction(const ElectronGunLimits& limits, double gun_voltage_V,
                           double spacecraft_potential_V);

// Table 2 set_resistance: clamps resistance_Ohm into [0, max_resistance_Ohm] in place and
// returns command_code::kOk (0) if unchanged, kClamped (1) if it was too large, kTooSmall (2)
// if it was too small. Throws for NaN.
int clamp_resistance(double max_resistance_Ohm, double* resistance_Ohm);

}  // namespace ves
