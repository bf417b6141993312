// The string engine: the VESVISION-v2 E-sail tether rig as 1-D continuous strings.
//
// Model (docs/string_engine.md has the equations): each tether is a string with zero bending
// stiffness, axial stiffness EA, line density lambda, material damping, a rest length that
// follows the local temperature, and no compression. It is discretised on a grid fixed in the
// material coordinate xi = s / l(t) (s: unstretched arc length from the tip, l: deployed length),
// so that reeling at the root moves the grid through the material; the mass and momentum that
// cross grid faces (and leave or enter the reel) are written in flux form and accounted exactly.
// Time stepping: velocity Verlet (kick-drift-kick) in momentum form, one force evaluation per
// step, dt from the CFL condition on the longitudinal wave over the shortest segment.
//
// Topology: point 0 is the spacecraft (a point mass, holding the main reels), points 1..Nw are
// the Remote Units at the main tether tips (holding the auxiliary and extra reels), then one
// point per extra tether tip. Strings: main tethers 0..Nw-1 (spacecraft -> RU w), auxiliary
// tethers (RU w -> RU w+1, reel at RU w), extra tethers (RU w -> extra tip, reel at RU w).
//
// Frame: Sun-spacecraft axes (docs/architecture.md); internally positions are kept
// relative to a floating origin that is moved onto the spacecraft every 1024 steps, velocities
// are inertial. The rig starts in the y-z plane, spinning about +x (facing the nominal wind).
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "physics/common/vec3.hpp"
#include "physics/electric/charge_balance.hpp"
#include "physics/electric/coulomb_repulsion.hpp"
#include "physics/electric/electron_gun.hpp"
#include "physics/electric/tether_circuit.hpp"
#include "physics/string/hardware_faults.hpp"
#include "physics/string/planet_environment.hpp"
#include "physics/string/reel.hpp"
#include "physics/string/spacecraft_inertia.hpp"
#include "physics/string/string_params.hpp"
#include "physics/string/wind_provider.hpp"
#include "physics/thermal/wire_thermal.hpp"

namespace ves {

enum class StringKind : int { kMain = 0, kAux = 1, kExtra = 2 };

// Static description of one string (fixed at construction).
struct StringInfo {
  StringKind kind = StringKind::kMain;
  int tether = 0;      // main tether index w it belongs to (aux: from RU w; extra: at RU w)
  int first_node = 0;  // offset in the node arrays
  int n_nodes = 0;     // grid points, both ends included
  int root_point = 0;  // point the root (reel end, xi = 1) is attached to
  int tip_point = 0;   // point the tip (xi = 0) is attached to
  int reel = 0;        // index of its reel
  double lambda_kg_per_m = 0.0;    // line density
  double EA_N = 0.0;               // axial stiffness
  double damping_N_s_per_m = 0.0;  // segment dashpot: material_damping * 2 sqrt(EA lambda)
  double initial_length_m = 0.0;
  double reel_speed_factor = 1.0;  // initial length / L0init (Table 2 aux/extra speed factor)
};

// Everything that evolves: copying it and restoring it continues bitwise identically.
struct StringRigState {
  double time_s = 0.0;
  std::int64_t step_count = 0;
  // Nodes of all strings, structure of arrays, each string contiguous.
  std::vector<double> x, y, z;        // position relative to the floating origin [m]
  std::vector<double> vx, vy, vz;     // inertial velocity [m/s]
  std::vector<double> fx, fy, fz;     // force at the current time (reused by the next kick) [N]
  std::vector<double> mass_kg;        // lumped node mass (0 for ends held by a point)
  std::vector<double> tension_N;      // tension of segment j..j+1, stored at node j
  std::vector<double> rest_factor;    // thermal rest-length factor of segment j..j+1 at node j
  std::vector<double> temperature_K;  // per node (hook for the thermal model)
  std::vector<double> potential_V;    // per node (hook for the electric model)
  std::vector<double> length_m;       // deployed (unstretched) length per string
  std::vector<char> root_attached;    // per string: 0 after a cut at the root
  // Per node j: the share of EA segment j..j+1 still has (1 intact; lower after a Hoytether
  // strand break; 0 once the segment is cut: then no tension crosses it).
  std::vector<double> segment_ea_factor;
  // Points (spacecraft, Remote Units, extra tips).
  std::vector<Vec3> point_r, point_v, point_f;
  std::vector<double> point_base_mass_kg;
  std::vector<Reel> reels;
  // Commands.
  std::vector<Vec3> thrust_vector_N;  // per Remote Unit, used when not in scalar mode
  std::vector<double> thrust_scalar_N;
  std::vector<char> thrust_scalar_mode;
  double additional_force_N_per_m = 0.0;  // set_additional_force: +z force per rest length
  // Bookkeeping and observables.
  Vec3 origin_offset_m = Vec3::Zero();    // floating origin in the inertial frame
  Vec3 impulse_thrust_Ns = Vec3::Zero();  // integral of E-sail + thruster + additional forces
  Vec3 impulse_total_Ns = Vec3::Zero();   // same plus the spin-up forcing
  Vec3 thrust_N = Vec3::Zero();           // current E-sail + thruster + additional force
  Vec3 external_N = Vec3::Zero();         // current total external force
  double spin_phase_rad = 0.0;            // unwrapped phase of the phase tether's tip about +x
  double revolution_mark_rad = 0.0;       // unwrapped phase at the last completed revolution
  double last_revolution_s = -1.0;        // time of that revolution (-1: none yet) [s]
  double spin_period_s = 0.0;             // duration of the last completed revolution (0: none)
  int phase_tether = 0;
  // Spacecraft rigid body (no back-reaction on the tethers).
  Quat sc_attitude = Quat::Identity();  // body -> Sun-spacecraft frame
  Vec3 sc_angmom_Nms = Vec3::Zero();    // angular momentum about its centre, world frame
  Vec3 sc_torque_Nm = Vec3::Zero();     // torque of the tethers at the current time
  // Electrodynamics: commands and the last circuit solution (docs/string_engine.md).
  double gun_current_A = 0.0;            // applied (clamped) electron gun current [A]
  double gun_voltage_V = 0.0;            // applied (clamped) electron gun voltage [V]
  std::vector<double> resistance_Ohm;    // per main tether: potentiometer setting [Ohm]
  double sc_potential_V = 0.0;           // spacecraft potential from the charge balance [V]
  double gun_escaping_A = 0.0;           // part of the beam that escapes [A]
  double collected_A = 0.0;              // total tether current [A]
  std::vector<double> tether_current_A;  // per main tether: root current [A]
  std::vector<double> potdrop_V;         // per main tether: potentiometer drop I R [V]
  double next_electric_s = 0.0;          // time of the next scheduled circuit solve [s]
  char electric_dirty = 1;               // a command changed: solve at the next step
  // Thermal model.
  double last_thermal_s = 0.0;  // time the temperatures refer to [s]
  double next_thermal_s = 0.0;  // time of the next scheduled update [s]
  // Coulomb repulsion: force per length per node, held between updates [N/m].
  std::vector<double> coulomb_fx, coulomb_fy, coulomb_fz;
  double next_coulomb_s = 0.0;
};

// Mean, minimum and maximum of a string's point temperatures.
struct TemperatureStats {
  double mean_K = 0.0, min_K = 0.0, max_K = 0.0;
};

// What the outputs need at one instant (computed on demand; allocates).
struct RigObservables {
  double time_s = 0.0;
  Vec3 delta_v_m_per_s = Vec3::Zero();  // accumulated thrust impulse / total mass
  Vec3 thrust_N = Vec3::Zero();
  double spin_period_s = 0.0;        // last completed revolution of the phase tether's tip
  double spin_rate_rad_per_s = 0.0;  // instantaneous, from the phase tether's tip
  std::vector<Vec3> tip_position_m;  // RU positions relative to the spacecraft
  std::vector<double> root_tension_N, tip_tension_N;
  std::vector<double> reel_outlet_m, reel_speed_m_per_s, reel_remaining_m;
  std::vector<int> reel_mode, reel_status;
  Quat sc_attitude = Quat::Identity();
  Vec3 sc_omega_rad_per_s = Vec3::Zero();  // world frame
  // Electrodynamics and temperatures (per main tether where a vector).
  double sc_potential_V = 0.0;                      // get_scpot
  double gun_current_A = 0.0, gun_voltage_V = 0.0;  // applied gun command
  double plasma_density_m3 = 0.0;                   // wind density now
  std::vector<double> potdrop_V, tether_current_A;
  std::vector<double> temperature_mean_K, temperature_min_K, temperature_max_K;
};

class StringRig {
 public:
  // Validates params (std::invalid_argument naming the option). wind: nullptr = ConstantWind
  // from nSW, vSW, r_AU, SWangle. planet: nullptr = deep space (no gravity gradient, no
  // shadow); environment/string_rig_environment.hpp makes one from the Table 1 options.
  explicit StringRig(const StringRigParams& params,
                     std::shared_ptr<const WindProvider> wind = nullptr,
                     std::shared_ptr<const PlanetEnvironment> planet = nullptr);

  // ---- time stepping ----
  double stable_dt() const;  // CFL time step at the current lengths [s]
  // Advances to t_end in equal steps no longer than the CFL step; returns the step count.
  long advance_to(double t_end_s);
  void step(double dt_s);  // one step of the given size (dt <= stable_dt() is the caller's job)

  // ---- Table 2 reads (w: main tether index). Bad index: NaN, or a negative command_code
  // (command_code.hpp: kBadIndex for w outside 0..Nw-1, kUnavailable for no aux/extra reel at
  // Remote Unit w or, for the root direction, a cut tether). ----
  double get_time() const { return state_.time_s; }
  int get_tether_tip_direction(int w, Vec3& unit) const;
  int get_tether_root_direction(int w, Vec3& unit) const;
  double get_tension(int w) const;  // root tension [N]
  double get_tip_tension(int w) const;
  double get_tether_outlet_length(int w) const;
  double get_tether_remaining_length(int w) const;
  double get_auxtether_outlet_length(int w) const;
  double get_auxtether_remaining_length(int w) const;
  double get_extratether_outlet_length(int w) const;
  double get_extratether_remaining_length(int w) const;
  double get_reel_command_timeremain(int w) const;
  int get_reel_mode(int w) const;  // 1..4 (ReelMode), or a negative command_code
  int get_auxreel_mode(int w) const;
  int get_extrareel_mode(int w) const;
  int get_reel_status(int w) const;  // ReelStatus
  bool tether_cut(int w) const;

  // ---- Table 2 commands: command_code values (the C API's VES_* numbers); never throw on bad
  // input. kOk; kClamped / kTooSmall: the limit above / below was used; kInvalid: NaN or
  // infinite value; kBadIndex: w outside 0..Nw-1; kUnavailable: no aux/extra reel at Remote
  // Unit w, or the tether is cut. Rejections change nothing. ----
  int set_reel_speed(int w, double v_m_per_s, double t_s);
  int set_auxreel_speed(int w, double v_m_per_s, double t_s);
  int set_extrareel_speed(int w, double v_m_per_s, double t_s);
  int change_tether_length(int w, double dL_m, double t_s);
  int change_auxtether_length(int w, double dL_m, double t_s);
  int change_extratether_length(int w, double dL_m, double t_s);
  int set_thrust_scalar(int w, double F_N);  // along the direction of rotation at RU w
  int set_thrust_vector(int w, const Vec3& F_N);
  int set_additional_force(double dFds_N_per_m);
  int cut_tether(int w);  // sever main tether w at its root
  // Severs main tether w at the grid node nearest to arc length s_m from the root (a node
  // 1..n-3; the last segment is cut by lose_remote_unit): the outer part flies off with its
  // Remote Unit, the inner part stays on the reel, which stops and refuses commands
  // (kUnavailable: one grid per tether cannot reel a broken string). s_m <= 0 is cut_tether.
  // Mass and momentum are conserved (no node moves or changes mass). Returns kOk, kBadIndex,
  // kUnavailable (already cut) or kInvalid (s_m not finite or beyond the tip).
  int cut_tether_at(int w, double s_m);
  // Remote Unit w breaks off its tether (the last segment is cut): the tether end is free,
  // the Remote Unit's mass leaves with it; the camera no longer finds it (tip direction
  // kUnavailable). Same codes as cut_tether_at.
  int lose_remote_unit(int w);
  // The arc length from the root of tether w's cut [m] (its remaining length): 0 for a root
  // cut, NaN when it is not cut.
  double cut_position_m(int w) const;
  bool remote_unit_lost(int w) const;
  // Scales the EA of every intact segment of tether w by factor (0, 1] (a strand break).
  int scale_tether_ea(int w, double factor);
  // ---- hardware faults (docs/faults.md; set by sim_node's fault schedule, not in the state:
  // it sets them again after a restore). kOk, or kBadIndex for w outside 0..Nw-1. ----
  // The main reel of tether w (Reel::set_fault; `restoring`: after restore_state).
  int set_reel_fault(int w, const ReelFault& fault, bool restoring = false);
  // Gun, potentiometer and thruster faults (vectors: empty or one per tether; else
  // std::invalid_argument). The circuits are solved again at the next step unless `restoring`.
  void set_hardware_faults(const HardwareFaults& faults, bool restoring = false);
  const HardwareFaults& hardware_faults() const { return faults_; }
  // What the faulty hardware really does with the commands: the gun's beam (I, V) and the
  // potentiometer resistance of tether w (+inf when open) [A, V, Ohm].
  void effective_gun(double& I_A, double& V_V) const;
  double effective_resistance(int w) const;

  // ---- electrodynamics (Table 2). Commands take effect at the next step (or update_electrics).
  // set_gun_CV: clamps (I, V) to the gun limits (electron_gun.hpp), stores and returns the
  // values applied in I and V; kOk if unchanged, kClamped if clamped, kInvalid for NaN/inf.
  int set_gun_CV(double& I_A, double& V_V);
  // set_resistance: clamps R into [0, max_resistance]; kOk, kClamped (too large), kTooSmall,
  // kBadIndex / kInvalid (NaN; nothing changed).
  int set_resistance(int w, double& R_Ohm);
  double get_potdrop(int w) const;         // I_root R_pot of main tether w [V] (NaN: bad w)
  double get_tether_current(int w) const;  // root current of main tether w [A]
  double get_resistance(int w) const;      // potentiometer setting [Ohm]
  double get_scpot() const { return state_.sc_potential_V; }       // spacecraft potential [V]
  double get_gun_current() const { return state_.gun_current_A; }  // applied [A]
  double get_gun_voltage() const { return state_.gun_voltage_V; }  // applied [V]
  double get_gun_escaping_current() const { return state_.gun_escaping_A; }  // [A]
  double get_collected_current() const { return state_.collected_A; }        // [A]
  double get_plasma_density() const { return wind_now_.density_m3; }         // [1/m^3]
  // Solves the circuits now (otherwise done at the electric_dt cadence and after commands).
  void update_electrics();

  // ---- thermal and other environment observables ----
  TemperatureStats string_temperature_stats(int s) const;  // throws std::out_of_range
  TemperatureStats get_tether_temperature(int w) const { return string_temperature_stats(w); }
  // Coulomb force per length held at node k of string s [N/m] (zero unless coulomb_repulsion).
  Vec3 coulomb_force_per_length(int s, int k) const;
  bool gravity_gradient_on() const { return gravity_on_; }

  // ---- hooks for the thermal and electric models: per-point arrays of string string_index
  // (n = its point count). command_code: kOk, kBadIndex (no such string), kInvalid (NULL, wrong
  // n, a non-finite value or a temperature <= 0 K; nothing changed). ----
  int set_string_temperature(int string_index, const double* T_K, int n);
  int set_string_potential(int string_index, const double* V, int n);

  // ---- observables and diagnostics ----
  RigObservables observables() const;
  int string_count() const { return static_cast<int>(strings_.size()); }
  const StringInfo& string_info(int s) const { return strings_.at(static_cast<size_t>(s)); }
  int main_string(int w) const { return w; }
  int aux_string(int w) const;    // -1 if none
  int extra_string(int w) const;  // -1 if none
  int point_count() const { return static_cast<int>(state_.point_r.size()); }
  Vec3 node_position(int s, int k) const;  // inertial [m]
  Vec3 node_velocity(int s, int k) const;
  Vec3 point_position(int p) const { return state_.point_r.at(size_t(p)) + state_.origin_offset_m; }
  Vec3 point_velocity(int p) const { return state_.point_v.at(size_t(p)); }
  double point_mass(int p) const;
  double total_mass() const;         // nodes + points (incl. stored tether) [kg]
  Vec3 total_momentum() const;       // [kg m/s]
  Vec3 centre_of_mass() const;       // inertial [m]
  Vec3 angular_momentum_cm() const;  // about the centre of mass [kg m^2/s]
  double kinetic_energy() const;
  double elastic_energy() const;
  const StringRigParams& params() const { return params_; }

  // ---- dump / restore ----
  const StringRigState& state() const { return state_; }
  StringRigState& mutable_state() { return state_; }  // tests and initial conditions
  // Throws std::invalid_argument if the sizes do not match this rig's topology.
  void restore_state(const StringRigState& s);

 private:
  // The implementation is split by stage: string_rig_topology.cpp (construction, initial state,
  // restore_state), string_rig_step.cpp (the time step), string_rig_couplings.cpp (environment
  // models), string_rig_commands.cpp (Table 2 reads and commands, observables).

  // ---- string_rig_topology.cpp ----
  void build_topology();
  void initial_state();
  void initialise_steady_spin(double omega_rad_per_s);  // [rad/s] about +x

  // ---- string_rig_step.cpp ----
  void sync_slaved_nodes();
  void sync_string_ends(int s);
  void compute_point_masses(const double* lengths, double* out) const;
  void advance_reel(int s, double dt);
  void step_point_masses();
  void kick_strings(int s, double h, const double* l_from, const double* l_to);
  void drift_string(int s, double dt);
  void forces_string(int s);
  void run_steps(long n_steps, double dt);
  double stable_dt_over(double span_s) const;
  void update_spin_phase(double dt);
  void points_kick(double h, const double* m_from, const double* m_to);
  void points_forces();
  void finish_step(double dt);
  double spinup_omega_dot(double t) const;
  void set_wind(const WindSample& w);

  // ---- string_rig_couplings.cpp ----
  void setup_environment_models();
  void recompute_rest_factors(int s);
  Vec3 centre_of_mass_relative(const double* point_masses, double drift_dt) const;
  void update_environment(double t_new, double dt);
  void update_thermal(double t_new, bool initial);
  void solve_electrics(double t);
  void update_coulomb(double t);

  // ---- string_rig_commands.cpp ----
  int reel_index(StringKind kind, int w) const;
  int cut_segment(int w) const;  // the first cut segment of main string w, -1 if none
  int cut_segment_at(int w, int j);

  StringRigParams params_;
  std::shared_ptr<const WindProvider> wind_;
  std::shared_ptr<const PlanetEnvironment> planet_;
  bool gravity_on_ = false;
  std::vector<StringInfo> strings_;
  std::vector<int> aux_of_tether_, extra_of_tether_;  // string index or -1
  std::vector<int> reel_point_;                       // point holding each reel
  std::vector<int> reel_string_;                      // string on each reel
  std::vector<double> node_extra_mass_;               // point masses carried by nodes [kg]
  double spin_rate_target_ = 0.0;                     // 2 pi / spinperiod [rad/s]
  Vec3 spin_axis_ = Vec3::UnitX();
  std::vector<Vec3> attach_body_;  // tether attachment on the spacecraft surface (body) [m]
  SpacecraftInertia sc_inertia_;   // spacecraft rigid body (option sc_inertia or the sphere)
  StringRigState state_;

  // Scratch (sized at construction; never reallocated in the step loop).
  struct EndSlots {
    Vec3 root_force = Vec3::Zero();  // force on the attached root point [N]
    Vec3 tip_force = Vec3::Zero();   // force on the attached tip point [N]
    Vec3 root_flux = Vec3::Zero();   // momentum carried into the root point this half step [Ns]
    Vec3 tip_flux = Vec3::Zero();    // same for the tip point [Ns]
    Vec3 external = Vec3::Zero();    // external force on the string [N]
    Vec3 thrust = Vec3::Zero();      // E-sail + additional part of it [N]
  };
  std::vector<EndSlots> slots_;
  std::vector<double> len_prev_, len_half_, len_next_;  // per string, this step
  std::vector<double> pm_prev_, pm_half_, pm_next_;     // point masses at those lengths
  std::vector<double> ox_, oy_, oz_;                    // positions before the drift
  std::vector<double> flux_;                            // per node: face momentum, 3 per node
  std::vector<Vec3> point_thrust_;                      // thruster force per point
  std::vector<Vec3> point_flux_;                        // momentum fluxes into each point [Ns]
  std::vector<double> seg_x_, seg_y_, seg_z_;           // per segment: tension force [N]
  std::vector<double> seg_ex_, seg_ey_, seg_ez_;        // per segment: half the E-sail force [N]
  WindSample wind_now_;
  double esail_coefficient_ = 0.0;  // K: E-sail force per length = K (V - V1)_+ v_perp
  double esail_v1_ = 0.0;           // stopping potential [V]
  Vec3 spin_axis_now_ = Vec3::UnitX();
  double omega_dot_now_ = 0.0;
  Vec3 thrust_prev_ = Vec3::Zero(), external_prev_ = Vec3::Zero();
  // Environment models (fixed at construction) and their scratch.
  TetherElectricParams electric_params_;
  ElectronGunLimits gun_limits_;
  std::vector<WireThermalParams> thermal_params_;  // per string kind (main, aux, extra)
  std::vector<TetherCircuitInput> circuit_in_;
  std::vector<TetherCircuitResult> circuit_out_;
  std::vector<double*> circuit_voltage_;
  std::vector<int> circuit_tether_;
  std::vector<double> circuit_segment_m_;      // per node: uniform segment length of its string
  std::vector<Vec3> scratch_pos_;              // per node: positions (thermal, Coulomb)
  std::vector<double> scratch_lit_;            // per node: illuminated fraction
  std::vector<double> scratch_pm_;             // per point: masses
  std::vector<TetherPolyline> coulomb_lines_;  // per main tether
  std::vector<TetherPolyline> coulomb_subset_;
  std::vector<Vec3> coulomb_out_;
  HardwareFaults faults_;          // set by set_hardware_faults (not part of the state)
  Mat3 gg_tensor_ = Mat3::Zero();  // gravity-gradient tensor at the force time [1/s^2]
  Vec3 gg_cm_ = Vec3::Zero();      // centre of mass at the force time (floating origin) [m]
};

}  // namespace ves
