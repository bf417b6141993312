// The mechanical model of the bodies engine (VESVISION-v3): point masses and rigid bodies joined
// by central interaction forces, under external forces and gravity, as one ODE system
// y' = f(t, y) for ves::Dop853. The time stepping, periodic task and parameters live in
// ves::BodiesEngine (bodies_engine.hpp); this class is the right-hand side and the model data.
//
// State vector layout (fixed by creation order, so it is reproducible):
//   for each body, in creation order:   r [m] (3), v [m/s] (3)
//                                        rigid bodies also: q = (s,x,y,z) (4), L [N m s] (3)
//   then for each interaction force with hysteresis, in creation order: s_1..s_M [m]
//   (the Maxwell element stretches, see hysteresis.hpp).
//
// Equations (world frame, CM of each body):
//   dr/dt = v,  dv/dt = (F_ext + F_int) / m + g(r),
//   g(r) = -GM r / |r|^3 + (gxx x, gyy y, gzz z),
//   dq/dt = 1/2 (0, omega) (x) q,  omega = R I^-1 R^T L,  dL/dt = tau_int + tau_gravity.
// Interaction force between world points pA = rA_cm + R_A rA, pB = rB_cm + R_B rB:
//   d = pB - pA, r = |d|, u = d / r, e = r - (r0 + r0dot t), de/dt = u.(vpB - vpA) - r0dot,
//   taut (e > 0):  T = max(0, k e + D de/dt + k sum_i w_i s_i),  slack: T = 0,
//   d s_i / dt = (taut ? de/dt : 0) - s_i / tau_i,
//   force on A = +T u, on B = -T u; torques (R_A rA) x (T u) and (R_B rB) x (-T u).
// Gravity acts on each body's CM; rigid bodies also get the gravity-gradient torque of both
// fields: tau = 3 GM / r^3 rhat x (I_w rhat) + (I_yz (gyy-gzz), I_xz (gzz-gxx), I_xy (gxx-gyy))
// (I_w the world-frame inertia tensor; MacCullagh's second-order expansion for point gravity).
//
// Determinism: each force writes its own contribution into a per-force buffer; each body then
// sums its contributions in increasing force order. The result does not depend on the number
// of OpenMP threads.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <unordered_map>
#include <vector>

#include "physics/bodies/body_types.hpp"
#include "physics/bodies/hysteresis.hpp"
#include "physics/common/vec3.hpp"
#include "physics/integrators/stepper.hpp"

namespace ves {

// One body as stored in a dump (state = r, v [, q, L] in the state-vector order above).
struct BodyRecord {
  std::uint64_t id = 0;
  BodyType type = BodyType::kPointMass;
  double mass_kg = 0.0;
  Vec3 boxsize_m = Vec3::Zero();  // box only
  double radius_m = 0.0;          // cylinder only
  double height_m = 0.0;          // cylinder only
  Vec3 colour = Vec3(1.0, 1.0, 1.0);
  Vec3 external_force_N = Vec3::Zero();
  std::vector<double> state;  // 6 (point mass) or 13 (rigid body) values
};

// One interaction force as stored in a dump.
struct ForceRecord {
  std::uint64_t id = 0;
  std::uint64_t body_a = 0, body_b = 0;  // body ids
  Vec3 rA_body_m = Vec3::Zero(), rB_body_m = Vec3::Zero();
  InteractionForceParams params;
  MaxwellSpectrum spectrum;            // empty without hysteresis
  std::vector<double> internal_state;  // the Maxwell stretches s_i [m], spectrum.size() values
};

// Everything of the model; together with the engine's time, parameters and integrator state
// it continues a run bitwise identically.
struct ModelSnapshot {
  std::vector<BodyRecord> bodies;  // in creation (state-vector) order
  std::vector<ForceRecord> forces;
  std::uint64_t next_body_id = 1, next_force_id = 1;
};

class BodyModel final : public OdeSystem {
 public:
  BodyModel() = default;

  // --- bodies ---------------------------------------------------------------------------
  BodyHandle create_body(BodyType type, const BodyProperties& props);
  // Removes the body and every interaction force attached to it.
  void destroy_body(BodyHandle body);
  BodyData body_data(BodyHandle body) const;
  void redefine_body_data(BodyHandle body, const BodyDataUpdate& update);
  bool is_alive(BodyHandle body) const { return body_index_.count(body.id) != 0; }
  std::vector<BodyHandle> body_handles() const;  // live bodies in creation order

  // --- interaction forces ---------------------------------------------------------------
  // default_shortest_period_s: the short end of the hysteresis band unless props name it.
  // rA (rB) is ignored (stored as zero: the force acts at the CM) when A (B) is a point mass.
  ForceHandle define_interaction_force(BodyHandle a, BodyHandle b, const Vec3& rA_body_m,
                                       const Vec3& rB_body_m,
                                       const InteractionForceProperties& props,
                                       double default_shortest_period_s);
  // Only the named properties change. If the hysteresis band or loss factor changes, the
  // spectrum is refitted; the Maxwell states are kept when their number is unchanged and
  // reset to zero otherwise.
  void redefine_interaction_force(ForceHandle force, const InteractionForceProperties& props);
  void destroy_interaction_force(ForceHandle force);
  InteractionForceParams force_params(ForceHandle force) const;
  // Tension [N] (attractive positive) at time t in the current state. The model's tension is
  // never negative (a tether cannot push).
  double force_value(ForceHandle force, double t) const;
  bool is_alive(ForceHandle force) const { return force_index_.count(force.id) != 0; }
  std::vector<ForceHandle> force_handles() const;

  // --- external forces and gravity ------------------------------------------------------
  void set_external_force(BodyHandle body, const Vec3& force_N, const char* call);
  void add_external_force(BodyHandle body, const Vec3& force_N, const char* call);
  Vec3 total_external_force_N() const;  // sum over bodies, fixed order
  double total_mass_kg() const;
  void set_gravity(double planet_gm_m3_s2, double gxx_s2, double gyy_s2, double gzz_s2);

  // --- the ODE system -------------------------------------------------------------------
  std::size_t dimension() const override { return y_.size(); }
  void derivative(double t, const double* y, double* dydt) override;
  std::vector<double>& state() { return y_; }
  const std::vector<double>& state() const { return y_; }
  // Counts every change of the model other than the state vector (forces, bodies, gravity):
  // the engine invalidates the integrator's first-same-as-last stage when it changed.
  std::uint64_t revision() const { return revision_; }

  // --- diagnostics (for tests, outputs and error messages) ------------------------------
  // Kinetic energy (translation + rotation) [J].
  double kinetic_energy_J() const;
  // Elastic energy of springs and Maxwell elements plus gravity potential (incl. the
  // second-order orientation term of rigid bodies) at time t [J].
  double potential_energy_J(double t) const;
  Vec3 linear_momentum() const;                          // [kg m/s]
  Vec3 centre_of_mass() const;                           // [m]
  Vec3 angular_momentum_about(const Vec3& point) const;  // orbital + spin [N m s]
  // The first body (creation order) whose state or derivative slice in `values` is not
  // finite; empty optional if none. The returned string describes it ("body id 3 (box)").
  std::optional<std::string> find_nonfinite_body(const double* values) const;
  std::size_t body_count() const { return bodies_.size(); }
  std::size_t force_count() const { return forces_.size(); }

  // --- dump / restore --------------------------------------------------------------------
  ModelSnapshot snapshot() const;
  // Replaces the whole model; validates first (ves::ModelError, model unchanged, on bad data).
  void restore(const ModelSnapshot& snapshot);

 private:
  struct Body {
    std::uint64_t id = 0;
    BodyType type = BodyType::kPointMass;
    double mass_kg = 0.0;
    Vec3 boxsize_m = Vec3::Zero();
    double radius_m = 0.0, height_m = 0.0;
    Vec3 inertia_body_kgm2 = Vec3::Zero();  // principal moments; zero for point masses
    Vec3 colour = Vec3(1.0, 1.0, 1.0);
    Vec3 external_force_N = Vec3::Zero();
    std::size_t offset = 0;  // into y_
    bool rigid() const { return type != BodyType::kPointMass; }
    std::size_t dim() const { return rigid() ? 13 : 6; }
  };
  struct Force {
    std::uint64_t id = 0;
    std::size_t a = 0, b = 0;  // body indices (rebuilt on destroy)
    Vec3 rA_body_m = Vec3::Zero(), rB_body_m = Vec3::Zero();
    InteractionForceParams params;
    MaxwellSpectrum spectrum;
    std::size_t offset = 0;  // of the Maxwell states in y_
  };
  struct Kinematics {
    Mat3 R = Mat3::Identity();  // body -> world
    Vec3 omega = Vec3::Zero();  // world frame [rad/s]
  };
  struct ForceResult {
    double tension_N = 0.0;
    Vec3 force_on_a_N = Vec3::Zero();
    Vec3 torque_on_a_Nm = Vec3::Zero();
    Vec3 torque_on_b_Nm = Vec3::Zero();
  };

  std::size_t body_index(BodyHandle body, const char* call) const;
  std::size_t force_index(ForceHandle force, const char* call) const;
  Kinematics kinematics(const Body& body, const double* y) const;
  // Evaluates force f; writes Maxwell-state derivatives to dsdt if non-null.
  ForceResult evaluate_force(const Force& f, double t, const double* y, const Kinematics& ka,
                             const Kinematics& kb, double* dsdt) const;
  Vec3 gravity_acceleration(const Vec3& r) const;
  Vec3 gravity_torque(const Body& body, const Vec3& r, const Mat3& R) const;
  // Rebuilds y_ and the offsets from per-object states (used by destroy/restore/relayout).
  void relayout(std::vector<Body> bodies, std::vector<Force> forces,
                const std::vector<std::vector<double>>& body_states,
                const std::vector<std::vector<double>>& force_states);
  void rebuild_indices();
  void prepare_scratch();
  std::size_t bodies_end() const;

  std::vector<Body> bodies_;
  std::vector<Force> forces_;
  std::vector<double> y_;
  std::unordered_map<std::uint64_t, std::size_t> body_index_, force_index_;
  std::uint64_t next_body_id_ = 1, next_force_id_ = 1;
  std::uint64_t revision_ = 0;
  double planet_gm_ = 0.0, gxx_ = 0.0, gyy_ = 0.0, gzz_ = 0.0;

  // Scratch of derivative(), sized lazily when the structure changed (no allocation per call).
  bool scratch_valid_ = false;
  std::vector<Kinematics> kin_;
  std::vector<ForceResult> force_results_;
  std::vector<std::size_t> incidence_start_;  // CSR: body -> (force index * 2 + side)
  std::vector<std::size_t> incidence_;
};

}  // namespace ves
