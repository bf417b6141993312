// Approximate Coulomb repulsion between the charged tethers of one rig (option coulomb_repulsion).
//
// Model (docs/electric_model.md). Around a tether at potential V0 the plasma-screened potential
// is taken from Janhunen & Sandroos, Ann. Geophys. 25, 755 (2007):
//   V(r) = V0 ln(1 + (r0/r)^2) / ln(1 + (r0/r*)^2),
// with r* the effective electric radius of the multi-wire tether (option rwstar) and r0 the width
// of the potential structure (default 2 lambda_De). Near the wire (r << r0) this is the field of
// a line charge
//   q' = 4 pi eps0 V0 / ln(1 + (r0/r*)^2)   (~ 2 pi eps0 V0 / ln(r0/r*)),
// and the field magnitude at distance r is
//   E(r) = (q' / (2 pi eps0)) r0^2 / (r (r^2 + r0^2)),
// i.e. the infinite-line field 1/r inside the sheath, screened to 1/r^3 outside.
// The force per length on tether i at point p is q'_i(p) E_j(d) summed over the other tethers j,
// each treated as an infinite line through its point nearest to p (distance d, potential
// interpolated there), directed from that nearest point to p. The distance is softened,
// r^2 -> d^2 + r*^2, so coincident roots at the hub give a finite (zero) force.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

struct CoulombRepulsionParams {
  double effective_radius_m = 1e-3;       // rwstar [m]
  double electron_temperature_eV = 12.0;  // solar wind T_e at 1 au, for lambda_De [eV]
  double shielding_radius_m = 0.0;        // r0 [m]; <= 0: use 2 lambda_De(n, T_e)
};

// Electron Debye length sqrt(eps0 k T_e / (n e^2)) [m].
double electron_debye_length_m(double density_m3, double electron_temperature_eV);

// Potential-structure radius r0 [m] used with these parameters at density density_m3.
double coulomb_shielding_radius_m(const CoulombRepulsionParams& params, double density_m3);

// Line charge per length q' [C/m] of a tether at potential potential_V [V].
double tether_line_charge_C_per_m(double potential_V, double effective_radius_m,
                                  double shielding_radius_m);

// Screened field magnitude [V/m] of line charge q' [C/m] at distance distance_m [m] (softened
// by effective_radius_m as above).
double tether_line_field_V_per_m(double line_charge_C_per_m, double distance_m,
                                 double effective_radius_m, double shielding_radius_m);

// One tether as the Coulomb model sees it (plain caller-owned arrays).
struct TetherPolyline {
  int n_points = 0;                   // >= 2
  const Vec3* positions_m = nullptr;  // point positions [m]
  const double* voltage_V = nullptr;  // point potentials relative to the plasma [V]
};

// Force per length [N/m] on every point of tethers[target] from all other tethers, written to
// force_per_length_N_per_m (tethers[target].n_points entries). Cost O(Np * sum of other Np).
// Independent per target, so callers may run targets in parallel. No allocation.
void coulomb_force_per_length(int target, const TetherPolyline* tethers, int n_tethers,
                              const CoulombRepulsionParams& params, double density_m3,
                              Vec3* force_per_length_N_per_m);

}  // namespace ves
