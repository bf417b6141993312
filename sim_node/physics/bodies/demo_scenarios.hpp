// Ready-made bodies-engine scenarios for the sim_node main job (no I/O: they return data).
#pragma once

#include <vector>

#include "physics/common/vec3.hpp"

namespace ves::bodies_demo {

struct SpinningChainOptions {
  int beads = 10;  // point masses in the chain
  double bead_mass_kg = 1.0;
  double spacing_m = 10.0;        // distance between beads (and hub to first bead)
  double spin_rate_rad_s = 0.05;  // Omega about +z
  double spring_stiffness_N_m = 1e3;
  double rel_lossmodulus = 0.02;    // hysteresis of the springs
  double out_of_plane_tip_m = 1.0;  // initial out-of-plane displacement of the tip (mode 1)
  double duration_s = 600.0;
  double output_interval_s = 5.0;  // one sample per periodic task (the engine's dt)
};

// One output sample.
struct ChainSample {
  double t_s = 0.0;
  Vec3 tip_position_m = Vec3::Zero();
  double root_tension_N = 0.0;  // tension of the hub-to-first-bead spring
  double kinetic_energy_J = 0.0;
  double angular_momentum_z_Nms = 0.0;
};

struct ChainResult {
  std::vector<ChainSample> samples;
  double expected_root_tension_N = 0.0;  // m Omega^2 a N (N+1) / 2 (equilibrium)
  long function_evaluations = 0;
};

// A chain of equal beads on springs from a very heavy hub at the origin, spinning in the x-y
// plane, with a tilt (out-of-plane mode 1) perturbation: the tip oscillates out of plane at
// the spin rate while the hysteresis slowly damps it. Throws ves::ModelError on bad options.
ChainResult spinning_chain(const SpinningChainOptions& options);

}  // namespace ves::bodies_demo
