// Spacecraft floating potential from the current balance of the electron gun and the tethers.
//
// The spacecraft (gun anode, tether roots through their potentiometers) charges to the potential
// V_sc at which the electron current collected by all tethers equals the part of the gun beam
// that escapes (electron_gun.hpp):
//   G(V_sc) = sum_i I_root,i(V_sc) - I_gun f_esc(V_gun, V_sc) = 0.
// Each I_root,i is the self-consistent tether BVP (tether_circuit.hpp) and strictly increases
// with V_sc > 0 while f_esc decreases, so the root is unique on [0, V_gun]; it is found by the
// Illinois variant of regula falsi with a bisection safeguard, to |dV| <= 1e-12 V_gun.
// Photoemission and the spacecraft body's own collection are neglected (docs/electric_model.md).
#pragma once

#include "physics/electric/electron_gun.hpp"
#include "physics/electric/tether_circuit.hpp"

namespace ves {

struct GunCommand {
  double current_A = 0.0;  // emitted beam current (already clamped to the limits) [A]
  double voltage_V = 0.0;  // accelerating voltage [V]
};

struct ChargeBalanceResult {
  double spacecraft_potential_V = 0.0;   // V_sc (get_scpot) [V]
  double collected_current_A = 0.0;      // sum of tether root currents [A]
  double escaping_gun_current_A = 0.0;   // beam current that leaves [A]
  double returning_gun_current_A = 0.0;  // beam current that falls back [A]
  int evaluations = 0;                   // number of all-tether solves
};

// Solves the balance for n_tethers tethers. voltage_V[i] (n_points of tether i) receives tether
// i's potential profile, segment_current_A[i] (may be null, or entries null) its segment
// currents, tether_results[i] (may be null) its summary; all buffers are the caller's.
// Throws std::invalid_argument on bad input.
ChargeBalanceResult solve_charge_balance(const TetherCircuitInput* tethers, int n_tethers,
                                         const TetherElectricParams& params,
                                         const ElectronGunLimits& limits, const GunCommand& gun,
                                         double* const* voltage_V, double* const* segment_current_A,
                                         TetherCircuitResult* tether_results);

}  // namespace ves
