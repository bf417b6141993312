// Self-consistent current and voltage along one charged E-sail tether.
//
// The tether is a 1-D conductor on the caller's point grid (arbitrary segment lengths). With s the
// arc length from the root (reel exit, s = 0) to the tip (s = L) and I(s) >= 0 the conventional
// current flowing outward in the wire (= the electron current collected between s and the tip):
//   dV/ds = -R' I,   dI/ds = -j(V(s), n(s)),   j = OML current per length (oml_current.hpp),
//   I(L) = I_RU(V(L))                (Remote Unit collection, optional; 0 by default),
//   V(0) = V_sc - I(0) R_pot         (potentiometer between spacecraft and tether root),
// with R' = resistivity / (pi r_w^2). See docs/electric_model.md.
//
// Discretisation (finite volume on the point grid): point k owns the length w_k = half of each
// adjacent segment and collects C_k = w_k j(V_k, n_k); the current in segment k (between points k
// and k+1, root side first) is the sum of C_m for all points m beyond it plus I_RU, and
//   V_{k+1} = V_k - R' l_k I_seg(k).
// For a uniform j this is the midpoint rule of int R' j (L - s) ds and reproduces R' j L^2 / 2
// exactly. The BVP is solved by shooting on the tip potential V_tip: marching from the tip gives
// V_root(V_tip) and I_root(V_tip); the residual V_root + R_pot I_root - V_sc is strictly
// increasing in V_tip, so a safeguarded Newton iteration (derivative propagated along the march,
// bisection fallback) on [0, V_sc] converges to machine precision in O(Np) work per iteration.
#pragma once

namespace ves {

// Which end of the caller's arrays is the root (the spacecraft end).
enum class TetherOrder { kRootFirst, kTipFirst };

// Material and collection parameters shared by all tethers.
struct TetherElectricParams {
  double wire_radius_m = 1.8e-5;                 // OML collecting radius r_w (option rw) [m]
  double resistivity_Ohm_m = 2.65e-8;            // aluminium at 20 C [Ohm m]
  double remote_unit_equivalent_length_m = 0.0;  // RU collects like this much wire at V_tip [m]
};

// One tether's geometry and environment, as plain arrays owned by the caller.
struct TetherCircuitInput {
  int n_points = 0;                          // >= 2
  const double* segment_length_m = nullptr;  // n_points - 1 segment lengths [m], each > 0
  const double* density_m3 = nullptr;        // per-point plasma density [1/m^3], or nullptr
  double uniform_density_m3 = 0.0;           // used when density_m3 == nullptr [1/m^3]
  double potentiometer_Ohm = 0.0;            // control resistor, >= 0 [Ohm]
  TetherOrder order = TetherOrder::kRootFirst;
};

struct TetherCircuitResult {
  double root_current_A = 0.0;         // current through the potentiometer [A]
  double root_voltage_V = 0.0;         // tether potential at the root [V]
  double tip_voltage_V = 0.0;          // tether potential at the tip [V]
  double potentiometer_drop_V = 0.0;   // I_root R_pot (get_potdrop) [V]
  double remote_unit_current_A = 0.0;  // collected by the Remote Unit [A]
  int iterations = 0;                  // shooting iterations used
};

// Resistance per length R' = resistivity / (pi r_w^2) [Ohm/m].
double tether_resistance_per_length_Ohm_per_m(const TetherElectricParams& params);

// Solves the tether BVP for spacecraft potential spacecraft_potential_V [V] (relative to the
// plasma). Writes the potential of every point to voltage_V[n_points] and, when
// segment_current_A is not null, the current of every segment to segment_current_A[n_points-1]
// (both in the caller's order). No allocation. Throws std::invalid_argument on bad input.
// For V_sc <= 0 nothing is collected: V = V_sc everywhere and all currents are 0.
TetherCircuitResult solve_tether_circuit(const TetherCircuitInput& input,
                                         const TetherElectricParams& params,
                                         double spacecraft_potential_V, double* voltage_V,
                                         double* segment_current_A);

}  // namespace ves
