#include "physics/bodies/demo_scenarios.hpp"

#include <cmath>
#include <string>

#include "physics/bodies/bodies_engine.hpp"
#include "physics/bodies/model_error.hpp"

namespace ves::bodies_demo {

ChainResult spinning_chain(const SpinningChainOptions& o) {
  if (o.beads < 1)
    throw ModelError("spinning_chain: beads = " + std::to_string(o.beads) + " must be at least 1");
  if (!(o.duration_s > 0.0) || !(o.output_interval_s > 0.0))
    throw ModelError("spinning_chain: duration_s and output_interval_s must be positive");
  BodiesEngine engine;
  EngineParamsUpdate params;
  params.dt = o.output_interval_s;
  params.eps_rel = 1e-9;
  params.eps_abs = 1e-9;
  engine.set_params(params);
  const int n = o.beads;
  const double omega = o.spin_rate_rad_s;
  BodyProperties hub;
  hub.mass = 1e15;  // effectively fixed
  std::vector<BodyHandle> bodies{engine.create_body("pointmass", hub)};
  std::vector<ForceHandle> springs;
  for (int j = 1; j <= n; ++j) {
    // Equilibrium tension of segment j: the centrifugal pull of the beads outboard of it.
    const double tension =
        o.bead_mass_kg * omega * omega * o.spacing_m * 0.5 * (n * (n + 1.0) - j * (j - 1.0));
    BodyProperties bead;
    bead.mass = o.bead_mass_kg;
    // Tilt (out-of-plane mode 1): the straight chain rotated by theta about -y, lengths kept.
    const double theta = std::asin(o.out_of_plane_tip_m / (n * o.spacing_m));
    const double x = j * o.spacing_m * std::cos(theta);
    bead.rCM = Vec3(x, 0.0, j * o.spacing_m * std::sin(theta));
    bead.v = Vec3(0.0, omega * x, 0.0);
    bodies.push_back(engine.create_body("pointmass", bead));
    InteractionForceProperties spring;
    spring.springconst = o.spring_stiffness_N_m;
    spring.r0 = o.spacing_m - tension / o.spring_stiffness_N_m;  // equilibrium length = spacing
    spring.rel_lossmodulus = o.rel_lossmodulus;
    springs.push_back(engine.define_interaction_force(bodies[static_cast<std::size_t>(j - 1)],
                                                      bodies[static_cast<std::size_t>(j)],
                                                      Vec3::Zero(), Vec3::Zero(), spring));
  }
  ChainResult result;
  result.expected_root_tension_N =
      o.bead_mass_kg * omega * omega * o.spacing_m * 0.5 * n * (n + 1.0);
  auto sample = [&] {
    ChainSample s;
    s.t_s = engine.time();
    s.tip_position_m = engine.body_data(bodies.back()).r_m;
    s.root_tension_N = engine.force_value(springs.front());
    s.kinetic_energy_J = engine.model().kinetic_energy_J();
    s.angular_momentum_z_Nms = engine.model().angular_momentum_about(Vec3::Zero()).z();
    result.samples.push_back(s);
  };
  sample();
  while (engine.time() < o.duration_s - 1e-9 * o.output_interval_s) {
    engine.step();
    sample();
  }
  result.function_evaluations = engine.integrator().counters().n_function_evals;
  return result;
}

}  // namespace ves::bodies_demo
