#include "physics/bodies/bodies_engine.hpp"

#include <cmath>
#include <cstring>
#include <sstream>

#include "physics/bodies/model_error.hpp"
#include "physics/common/fnv1a.hpp"
#include "physics/common/number_text.hpp"

namespace ves {

namespace {

void require(bool ok, const char* call, const char* name, double value, const char* why) {
  if (!ok)
    throw ModelError(std::string(call) + ": " + name + " = " + significant_digits_text(value, 17) +
                     " " + why);
}

// Applies and validates a partial update over `base` (throws, naming `call`).
EngineParams resolve_params(const EngineParams& base, const EngineParamsUpdate& u,
                            const char* call) {
  EngineParams p = base;
  if (u.eps_rel) p.eps_rel = *u.eps_rel;
  if (u.eps_abs) p.eps_abs = *u.eps_abs;
  if (u.dt) p.dt_s = *u.dt;
  if (u.tmax) p.tmax_s = *u.tmax;
  if (u.rcamera) p.rcamera_m = *u.rcamera;
  if (u.gxx) p.gxx_s2 = *u.gxx;
  if (u.gyy) p.gyy_s2 = *u.gyy;
  if (u.gzz) p.gzz_s2 = *u.gzz;
  if (u.solarwind_startepoch) p.solarwind_startepoch = *u.solarwind_startepoch;
  if (u.planetGM) p.planetGM_m3_s2 = *u.planetGM;
  require(p.eps_rel > 0.0 && std::isfinite(p.eps_rel), call, "eps_rel", p.eps_rel,
          "must be positive and finite");
  require(p.eps_abs > 0.0 && std::isfinite(p.eps_abs), call, "eps_abs", p.eps_abs,
          "must be positive and finite");
  require(p.dt_s > 0.0 && std::isfinite(p.dt_s), call, "dt", p.dt_s, "must be positive and finite");
  require(std::isfinite(p.tmax_s), call, "tmax", p.tmax_s, "must be finite (-1: never stop)");
  require(std::isfinite(p.rcamera_m), call, "rcamera", p.rcamera_m, "must be finite");
  require(std::isfinite(p.gxx_s2), call, "gxx", p.gxx_s2, "must be finite");
  require(std::isfinite(p.gyy_s2), call, "gyy", p.gyy_s2, "must be finite");
  require(std::isfinite(p.gzz_s2), call, "gzz", p.gzz_s2, "must be finite");
  require(std::isfinite(p.solarwind_startepoch), call, "solarwind_startepoch",
          p.solarwind_startepoch, "must be finite");
  require(p.planetGM_m3_s2 >= 0.0 && std::isfinite(p.planetGM_m3_s2), call, "planetGM",
          p.planetGM_m3_s2, "must be non-negative and finite");
  return p;
}

}  // namespace

BodiesEngine::BodiesEngine() : integrator_(Dop853Options{}) {
  integrator_.set_options(integrator_options());
}

Dop853Options BodiesEngine::integrator_options() const {
  Dop853Options o = integrator_.options();
  o.rtol = params_.eps_rel;
  o.atol = params_.eps_abs;
  return o;
}

void BodiesEngine::set_params(const EngineParamsUpdate& update) {
  const EngineParams next = resolve_params(params_, update, "set_params");
  const bool tolerances_changed =
      next.eps_rel != params_.eps_rel || next.eps_abs != params_.eps_abs;
  params_ = next;
  if (tolerances_changed) integrator_.set_options(integrator_options());
  model_.set_gravity(params_.planetGM_m3_s2, params_.gxx_s2, params_.gyy_s2, params_.gzz_s2);
}

BodyHandle BodiesEngine::create_body(const std::string& type, const BodyProperties& props) {
  return model_.create_body(parse_body_type(type, "create_body"), props);
}

BodyHandle BodiesEngine::create_body(BodyType type, const BodyProperties& props) {
  return model_.create_body(type, props);
}

void BodiesEngine::destroy_body(BodyHandle body) {
  model_.destroy_body(body);
}

void BodiesEngine::redefine_body_data(BodyHandle body, const BodyDataUpdate& update) {
  model_.redefine_body_data(body, update);
}

ForceHandle BodiesEngine::define_interaction_force(BodyHandle a, BodyHandle b,
                                                   const Vec3& rA_body_m, const Vec3& rB_body_m,
                                                   const InteractionForceProperties& props) {
  // The hysteresis band reaches down to the periodic-task interval unless the script names it.
  const ForceHandle force =
      model_.define_interaction_force(a, b, rA_body_m, rB_body_m, props, params_.dt_s);
  // The model ignored the offsets of point masses (they have no attitude); say so once.
  const bool ignored_a =
      model_.body_data(a).type == BodyType::kPointMass && rA_body_m != Vec3::Zero();
  const bool ignored_b =
      model_.body_data(b).type == BodyType::kPointMass && rB_body_m != Vec3::Zero();
  if (ignored_a || ignored_b) {
    if (ignored_point_mass_offsets_++ == 0) {
      const Vec3& offset = ignored_a ? rA_body_m : rB_body_m;
      std::ostringstream m;
      m.precision(17);
      m << "define_interaction_force: " << (ignored_a ? "rA" : "rB") << " = {" << offset.x() << ", "
        << offset.y() << ", " << offset.z() << "} of point mass " << (ignored_a ? a : b).id
        << " (interaction force " << force.id
        << ") is ignored: a point mass has no attitude, so the force acts at its centre of mass "
           "(further such offsets are ignored without a warning)";
      warn(m.str());
    }
  }
  return force;
}

void BodiesEngine::warn(const std::string& message) {
  warnings_.push_back(message);
  if (warning_handler_) warning_handler_(message);
}

void BodiesEngine::redefine_interaction_force(ForceHandle force,
                                              const InteractionForceProperties& props) {
  model_.redefine_interaction_force(force, props);
}

void BodiesEngine::destroy_interaction_force(ForceHandle force) {
  model_.destroy_interaction_force(force);
}

void BodiesEngine::set_external_force(BodyHandle body, const Vec3& force_N) {
  model_.set_external_force(body, force_N, "set_external_force");
}

void BodiesEngine::add_external_force(BodyHandle body, const Vec3& force_N) {
  model_.add_external_force(body, force_N, "add_external_force");
}

void BodiesEngine::step() {
  step(params_.dt_s);
}

void BodiesEngine::step(double dt_s) {
  require(dt_s > 0.0 && std::isfinite(dt_s), "step", "dt", dt_s, "must be positive and finite");
  if (periodic_task_) periodic_task_(time_s_);
  if (model_.revision() != integrated_revision_) {
    integrator_.invalidate_rhs();
    integrated_revision_ = model_.revision();
  }
  std::vector<double>& y = model_.state();
  backup_.assign(y.begin(), y.end());
  const double t_start = time_s_;
  const double t_end = time_s_ + dt_s;
  double t = t_start;
  const int stiffness_warnings_before = integrator_.stiffness_warnings();
  const int status = integrator_.advance_to(model_, t, y.data(), t_end);
  if (integrator_.stiffness_warnings() > stiffness_warnings_before) {
    const std::string& m = integrator_.last_message();  // "... become stiff at t = T"
    warn("step: " +
         (m.find("stiff") != std::string::npos ? m + " s"
                                               : std::string("Dop853: the problem seems stiff")) +
         " (DOP853 stiffness detection, HNW IV.2: an explicit method needs many small steps "
         "here; check the stiffest spring or damper against the step size)");
  }
  std::optional<std::string> culprit = model_.find_nonfinite_body(y.data());
  if (status != Dop853::kSuccess || culprit) {
    if (!culprit) {  // the state is finite: look for the body whose derivative is not
      std::vector<double> dydt(y.size());
      model_.derivative(t, y.data(), dydt.data());
      culprit = model_.find_nonfinite_body(dydt.data());
    }
    std::copy(backup_.begin(), backup_.end(), y.begin());  // last good state
    integrator_.reset();
    integrator_.set_options(integrator_options());
    integrated_revision_ = ~std::uint64_t{0};
    throw ModelError("step: the integration from t = " + significant_digits_text(t_start, 17) +
                     " s to " + significant_digits_text(t_end, 17) +
                     " s failed near t = " + significant_digits_text(t, 17) + " s (DOP853 status " +
                     std::to_string(status) +
                     (integrator_.last_message().empty() ? "" : ": " + integrator_.last_message()) +
                     ")" + (culprit ? ", in " + *culprit : std::string()) +
                     "; the state at t = " + significant_digits_text(t_start, 17) + " s is kept");
  }
  const double total_mass = model_.total_mass_kg();
  if (total_mass > 0.0) delta_v_ += model_.total_external_force_N() * ((t - t_start) / total_mass);
  time_s_ = t_end;
  ++steps_done_;
}

void BodiesEngine::run_until(double t_end_s) {
  require(std::isfinite(t_end_s), "run_until", "t_end", t_end_s, "must be finite");
  const double slack = 1e-9 * params_.dt_s;  // a tick within this of t_end counts as reaching it
  while (time_s_ < t_end_s - slack) step();
}

void BodiesEngine::run() {
  require(params_.tmax_s >= 0.0, "run", "tmax", params_.tmax_s,
          "is negative (never stop): drive the engine with step() or run_until()");
  run_until(params_.tmax_s);
}

EngineState BodiesEngine::state() const {
  EngineState s;
  s.time_s = time_s_;
  s.steps_done = steps_done_;
  s.params = params_;
  s.delta_v_m_s = delta_v_;
  s.model = model_.snapshot();
  s.integrator = integrator_.carried_state();
  return s;
}

void BodiesEngine::restore_state(const EngineState& s) {
  const char* call = "restore_state";
  require(std::isfinite(s.time_s), call, "time", s.time_s, "must be finite");
  if (!s.delta_v_m_s.allFinite()) throw ModelError(std::string(call) + ": delta-v is not finite");
  EngineParamsUpdate all;
  all.eps_rel = s.params.eps_rel;
  all.eps_abs = s.params.eps_abs;
  all.dt = s.params.dt_s;
  all.tmax = s.params.tmax_s;
  all.rcamera = s.params.rcamera_m;
  all.gxx = s.params.gxx_s2;
  all.gyy = s.params.gyy_s2;
  all.gzz = s.params.gzz_s2;
  all.solarwind_startepoch = s.params.solarwind_startepoch;
  all.planetGM = s.params.planetGM_m3_s2;
  const EngineParams params = resolve_params(EngineParams{}, all, call);
  std::size_t dim = 0;
  for (const BodyRecord& b : s.model.bodies) dim += b.state.size();
  for (const ForceRecord& f : s.model.forces) dim += f.internal_state.size();
  if (s.integrator.fsal_valid && s.integrator.k1.size() != dim)
    throw ModelError(std::string(call) + ": the integrator's FSAL stage has " +
                     std::to_string(s.integrator.k1.size()) + " values for a state of " +
                     std::to_string(dim));
  model_.restore(s.model);  // validates; throws before changing anything
  params_ = params;
  model_.set_gravity(params_.planetGM_m3_s2, params_.gxx_s2, params_.gyy_s2, params_.gzz_s2);
  integrator_.set_options(integrator_options());
  integrator_.restore_carried_state(s.integrator);
  integrated_revision_ = model_.revision();  // the restored FSAL stage belongs to this state
  time_s_ = s.time_s;
  steps_done_ = s.steps_done;
  delta_v_ = s.delta_v_m_s;
}

std::uint64_t BodiesEngine::state_hash() const {
  Fnv1a64 h;
  h.add_value(time_s_);
  const std::vector<double>& y = model_.state();
  h.add_bytes(y.data(), y.size() * sizeof(double));
  h.add_bytes(delta_v_.data(), 3 * sizeof(double));
  for (const BodyHandle& b : model_.body_handles()) {
    const Vec3 f = model_.body_data(b).external_force_N;
    h.add_bytes(f.data(), 3 * sizeof(double));
  }
  return h.value();
}

}  // namespace ves
