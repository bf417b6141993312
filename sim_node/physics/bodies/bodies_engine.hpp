// The bodies engine of VESVISION-v3: a BodyModel (bodies, interaction forces, gravity)
// advanced by DOP853, with the seed's periodic task, parameters and delta-v. The API mirrors
// seed Table 3 one to one (vesX -> x), for the Lua layer.
//
// Time stepping: step() calls the periodic task at the current time t, then integrates to
// t + dt with ves::Dop853 (continuing its step size and FSAL stage; the stage is invalidated
// whenever the model changed since the last step). External forces are constant during a step.
// Delta-v (vesGetDeltav): the accumulated velocity change of the centre of mass caused by the
// external (non-gravitational) forces, dv = integral of sum_i F_ext,i / M_total dt, summed
// exactly per step (the forces are constant in a step). Gravity and internal forces are not
// included: it is what an accelerometer-based thrust budget of the whole system would show.
#pragma once

#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "physics/bodies/body_model.hpp"
#include "physics/bodies/body_types.hpp"
#include "physics/integrators/dop853.hpp"

namespace ves {

// Everything needed to continue a run bitwise identically (dump/restore). The periodic task
// (a callback) is not part of it.
struct EngineState {
  double time_s = 0.0;
  std::uint64_t steps_done = 0;
  EngineParams params;
  Vec3 delta_v_m_s = Vec3::Zero();
  ModelSnapshot model;
  Dop853::CarriedState integrator;
};

class BodiesEngine {
 public:
  // Called with the current time [s] at the start of every step, before the integrator.
  using PeriodicTask = std::function<void(double t_s)>;
  // Receives each warning as it is given (the physics core prints nothing itself).
  using WarningHandler = std::function<void(const std::string& message)>;

  BodiesEngine();

  // --- seed Table 3 ---------------------------------------------------------------------
  // vesSetParams: only the named parameters change. Validates all before changing any.
  void set_params(const EngineParamsUpdate& update);
  const EngineParams& params() const { return params_; }
  // vesCreateBody: type "box", "cylinder" or "pointmass".
  BodyHandle create_body(const std::string& type, const BodyProperties& props);
  BodyHandle create_body(BodyType type, const BodyProperties& props);
  void destroy_body(BodyHandle body);  // also removes the forces attached to it
  BodyData body_data(BodyHandle body) const { return model_.body_data(body); }
  void redefine_body_data(BodyHandle body, const BodyDataUpdate& update);
  // vesDefineInteractionForce; rA, rB in the own frame of A and B [m]. A point mass has no
  // attitude: its offset is ignored (the force acts at its CM) and a warning is given the
  // first time this happens in the engine (ignored_point_mass_offsets() counts every case).
  ForceHandle define_interaction_force(BodyHandle a, BodyHandle b, const Vec3& rA_body_m,
                                       const Vec3& rB_body_m,
                                       const InteractionForceProperties& props);
  void redefine_interaction_force(ForceHandle force, const InteractionForceProperties& props);
  void destroy_interaction_force(ForceHandle force);
  InteractionForceParams force_params(ForceHandle force) const {
    return model_.force_params(force);
  }
  // vesGetForceValue: tension [N] now, attractive positive (never negative in this model).
  double force_value(ForceHandle force) const { return model_.force_value(force, time_s_); }
  void set_external_force(BodyHandle body, const Vec3& force_N);
  void add_external_force(BodyHandle body, const Vec3& force_N);
  // vesGetDeltav [m/s], see the header comment.
  Vec3 delta_v() const { return delta_v_; }
  // vesPeriodicTask. An empty function removes it.
  void set_periodic_task(PeriodicTask task) { periodic_task_ = std::move(task); }

  // --- warnings -------------------------------------------------------------------------
  // Warnings: an ignored point-mass attachment offset (once per engine), and DOP853's
  // stiffness detection ("the problem seems to become stiff at t = ...", each time Hairer's
  // test fires). Each is kept in warnings() and passed to the handler if one is set.
  void set_warning_handler(WarningHandler handler) { warning_handler_ = std::move(handler); }
  const std::vector<std::string>& warnings() const { return warnings_; }
  std::size_t ignored_point_mass_offsets() const { return ignored_point_mass_offsets_; }

  // --- time stepping --------------------------------------------------------------------
  double time() const { return time_s_; }
  std::uint64_t steps_done() const { return steps_done_; }
  // One step of params().dt (or dt_s): periodic task, then integration. A failed
  // integration (NaN, step size underflow, too many steps) throws ves::ModelError naming the
  // time and the body; the state before the integration (after the task) is kept and the
  // integrator restarts its step-size selection on the next call.
  void step();
  void step(double dt_s);
  // Steps of dt until time() >= t_end_s (the first tick at or after it).
  void run_until(double t_end_s);
  // run_until(tmax); throws if tmax < 0 (a run that never stops must be driven by step()).
  void run();
  bool finished() const { return params_.tmax_s >= 0.0 && time_s_ >= params_.tmax_s; }

  // --- access for diagnostics, outputs and dump/restore ----------------------------------
  const BodyModel& model() const { return model_; }
  const Dop853& integrator() const { return integrator_; }
  EngineState state() const;
  // Replaces everything (validated first; on error the engine is unchanged).
  void restore_state(const EngineState& state);
  // FNV-1a 64 (physics/common/fnv1a.hpp) of the time, state vector, delta-v and external
  // forces (bit patterns).
  std::uint64_t state_hash() const;

 private:
  Dop853Options integrator_options() const;
  void warn(const std::string& message);

  EngineParams params_;
  BodyModel model_;
  Dop853 integrator_;
  PeriodicTask periodic_task_;
  double time_s_ = 0.0;
  std::uint64_t steps_done_ = 0;
  Vec3 delta_v_ = Vec3::Zero();
  std::uint64_t integrated_revision_ = ~std::uint64_t{0};  // model revision the FSAL stage saw
  std::vector<double> backup_;                             // state before a step
  WarningHandler warning_handler_;
  std::vector<std::string> warnings_;
  std::size_t ignored_point_mass_offsets_ = 0;
};

}  // namespace ves
