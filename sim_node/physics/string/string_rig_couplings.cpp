// StringRig, environment couplings: the electric and thermal model parameters, the per-step
// environment update (gravity-gradient tensor, thermal model, tether circuits with the charge
// balance, Coulomb repulsion) and the thermal rest lengths. The forces they produce (and the
// E-sail force of the wind, set_wind) are applied in string_rig_step.cpp (forces_string).
#include <algorithm>
#include <cmath>

#include "physics/string/string_rig.hpp"

namespace ves {

// Parameters of the electric and thermal models from the rig options.
void StringRig::setup_environment_models() {
  const StringRigParams& p = params_;
  electric_params_.wire_radius_m = p.rw;
  electric_params_.resistivity_Ohm_m = p.resistivity;
  gun_limits_.max_current_A = p.gun_maxcurrent;
  gun_limits_.max_voltage_V = p.gun_maxvoltage;
  gun_limits_.perveance_A_per_V1p5 = p.gun_perveance;
  gun_limits_.max_power_W = p.gun_maxpower;
  gun_limits_.rel_energy_width = p.gun_rel_energywidth;
  gun_limits_.min_energy_width_eV = p.gun_min_energywidth;
  validate_gun_limits(gun_limits_);
  // One wire of the Hoytether per string kind (each wire is heated and cools on its own).
  const double rw_rel[3] = {1.0, p.rwauxrel, p.rwextrarel};
  const double rho_rel[3] = {1.0, p.rhowauxrel, p.rhowextrarel};
  thermal_params_.resize(3);
  for (int k = 0; k < 3; ++k) {
    WireThermalParams& t = thermal_params_[size_t(k)];
    t.absorptivity = p.thermal_alpha;
    t.emissivity = p.thermal_epsilon;
    t.wire_radius_m = p.rw * rw_rel[k];
    t.density_kg_m3 = p.rhow * rho_rel[k];
    t.specific_heat_J_kgK = p.wire_heat_capacity;
    t.solar_constant_W_m2 = p.solar_constant;
    t.r_AU = p.r_AU;
    validate_wire_thermal_params(t);
  }
}

void StringRig::recompute_rest_factors(int s) {
  const StringInfo& si = strings_[size_t(s)];
  StringRigState& st = state_;
  for (int j = 0; j + 1 < si.n_nodes; ++j) {
    const size_t i = size_t(si.first_node + j);
    const double t_seg = 0.5 * (st.temperature_K[i] + st.temperature_K[i + 1]);
    // A warmer wire is longer at rest: rest = ds (1 + alpha (T - T_ref)).
    st.rest_factor[i] = 1.0 + params_.thermal_expansion * (t_seg - params_.thermal_T_ref);
  }
}

// Centre of mass relative to the floating origin, from the free nodes (advanced by drift_dt at
// their current velocity: the drift of the coming half step) and the points (already moved).
Vec3 StringRig::centre_of_mass_relative(const double* point_masses, double drift_dt) const {
  const StringRigState& st = state_;
  double m = 0.0;
  Vec3 c = Vec3::Zero();
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    const int k0 = st.root_attached[s] ? 1 : 0;
    for (int k = k0; k < si.n_nodes - 1; ++k) {
      const size_t i = size_t(si.first_node + k);
      const double mi = st.mass_kg[i];
      m += mi;
      c += mi * Vec3(st.x[i] + drift_dt * st.vx[i], st.y[i] + drift_dt * st.vy[i],
                     st.z[i] + drift_dt * st.vz[i]);
    }
  }
  for (size_t p = 0; p < st.point_r.size(); ++p) {
    m += point_masses[p];
    c += point_masses[p] * st.point_r[p];
  }
  return c / m;
}

// Called once per step (serially) before the forces at t_new are evaluated: the gravity-gradient
// tensor every step, the temperatures, tether circuits and Coulomb forces at their cadences.
void StringRig::update_environment(double t_new, double dt) {
  StringRigState& st = state_;
  const StringRigParams& p = params_;
  if (gravity_on_ || (p.thermal_model && planet_)) {
    compute_point_masses(st.length_m.data(), scratch_pm_.data());
    gg_cm_ = centre_of_mass_relative(scratch_pm_.data(), dt);
  }
  if (gravity_on_) gg_tensor_ = planet_->gravity_gradient_per_s2(t_new);
  if (p.thermal_model && t_new >= st.next_thermal_s) update_thermal(t_new, false);
  if (p.electric_model && (st.electric_dirty || t_new >= st.next_electric_s))
    solve_electrics(t_new);
  if (p.coulomb_repulsion && t_new >= st.next_coulomb_s) update_coulomb(t_new);
}

// Thermal model (wire_thermal.hpp): exact update of every point's temperature over
// [last_thermal_s, t_new] with the illumination of the interval's middle and the current wire
// directions held constant; the rest lengths follow (recompute_rest_factors). initial: set every
// point to its equilibrium instead.
void StringRig::update_thermal(double t_new, bool initial) {
  StringRigState& st = state_;
  const double dt_th = t_new - st.last_thermal_s;
  const double t_mid = initial ? t_new : 0.5 * (t_new + st.last_thermal_s);
  const Vec3 sun_unit(-1.0, 0.0, 0.0);  // toward the Sun in the Sun-spacecraft frame
  if (planet_ && initial) {
    compute_point_masses(st.length_m.data(), scratch_pm_.data());
    gg_cm_ = centre_of_mass_relative(scratch_pm_.data(), 0.0);
  }
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    const int n = si.n_nodes;
    const size_t off = size_t(si.first_node);
    Vec3* pos = scratch_pos_.data() + off;
    double* lit = scratch_lit_.data() + off;
    for (int k = 0; k < n; ++k) {
      pos[k] = Vec3(st.x[off + size_t(k)], st.y[off + size_t(k)], st.z[off + size_t(k)]);
      lit[k] = planet_ ? planet_->illuminated_fraction(t_mid, pos[k] - gg_cm_) : 1.0;
    }
    const WireThermalParams& tp = thermal_params_[size_t(static_cast<int>(si.kind))];
    double* T = st.temperature_K.data() + off;
    if (initial) {
      for (int k = 0; k < n; ++k) {
        const int a = k > 0 ? k - 1 : 0, b = k < n - 1 ? k + 1 : n - 1;
        const Vec3 d = pos[b] - pos[a];
        const double sine = d.norm() > 0.0 ? wire_sun_sine(d / d.norm(), sun_unit) : 1.0;
        T[k] = wire_equilibrium_temperature_K(tp, sine, lit[k]);
        // A wire in full shadow has no equilibrium above 0 K: start it at the reference.
        if (!(T[k] > 0.0)) T[k] = params_.thermal_T_ref;
      }
    } else if (dt_th > 0.0) {
      advance_tether_temperatures(tp, n, pos, sun_unit, lit, dt_th, T);
    }
    recompute_rest_factors(static_cast<int>(s));
  }
  st.last_thermal_s = t_new;
  st.next_thermal_s = t_new + params_.thermal_dt;
}

// Electrodynamics: every attached main tether's BVP (tether_circuit.hpp) on its own grid with
// uniform segments of its deployed length, closed by the charge balance with the electron gun
// (charge_balance.hpp); the point potentials go straight into potential_V, which the E-sail
// force reads point by point. Cut tethers float at the plasma potential (0 V, no current).
void StringRig::solve_electrics(double t) {
  StringRigState& st = state_;
  const double density = wind_now_.density_m3;
  int n = 0;
  for (int w = 0; w < params_.Nw; ++w) {
    const StringInfo& si = strings_[size_t(w)];
    const size_t off = size_t(si.first_node);
    const double R_Ohm = effective_resistance(w);
    if (!st.root_attached[size_t(w)] || std::isinf(R_Ohm)) {
      // Cut, or an open potentiometer: the tether floats near the plasma potential (taken as
      // 0; a floating wire sits a few kT_e/e below it) and carries no current. The drop over
      // an open potentiometer is the spacecraft potential (set after the solve).
      for (int k = 0; k < si.n_nodes; ++k) st.potential_V[off + size_t(k)] = 0.0;
      st.tether_current_A[size_t(w)] = 0.0;
      st.potdrop_V[size_t(w)] = 0.0;
      continue;
    }
    // Cut beyond the root: only the inner part (nodes 0..j) is in the circuit; the outer part
    // floats (potential 0, as a cut tether).
    const int cut_j = cut_segment(w);
    const int n_points = cut_j < 0 ? si.n_nodes : cut_j + 1;
    for (int k = n_points; k < si.n_nodes; ++k) st.potential_V[off + size_t(k)] = 0.0;
    double* seg = circuit_segment_m_.data() + off;
    const double ds = st.length_m[size_t(w)] / (si.n_nodes - 1);
    for (int k = 0; k + 1 < si.n_nodes; ++k) seg[k] = ds;
    TetherCircuitInput& in = circuit_in_[size_t(n)];
    in.n_points = n_points;
    in.segment_length_m = seg;
    in.density_m3 = nullptr;
    in.uniform_density_m3 = density;
    in.potentiometer_Ohm = R_Ohm;
    in.order = TetherOrder::kRootFirst;  // node 0 is the root
    circuit_voltage_[size_t(n)] = st.potential_V.data() + off;
    circuit_tether_[size_t(n)] = w;
    ++n;
  }
  GunCommand gun;
  effective_gun(gun.current_A, gun.voltage_V);
  const ChargeBalanceResult r =
      solve_charge_balance(circuit_in_.data(), n, electric_params_, gun_limits_, gun,
                           circuit_voltage_.data(), nullptr, circuit_out_.data());
  st.sc_potential_V = r.spacecraft_potential_V;
  st.gun_escaping_A = r.escaping_gun_current_A;
  st.collected_A = r.collected_current_A;
  for (int i = 0; i < n; ++i) {
    const int w = circuit_tether_[size_t(i)];
    st.tether_current_A[size_t(w)] = circuit_out_[size_t(i)].root_current_A;
    st.potdrop_V[size_t(w)] = circuit_out_[size_t(i)].potentiometer_drop_V;
  }
  for (int w = 0; w < params_.Nw; ++w)
    if (st.root_attached[size_t(w)] && std::isinf(effective_resistance(w)))
      st.potdrop_V[size_t(w)] = st.sc_potential_V;
  st.electric_dirty = 0;
  st.next_electric_s = t + params_.electric_dt;
}

void StringRig::update_electrics() {
  if (params_.electric_model) solve_electrics(state_.time_s);
}

// Coulomb repulsion (coulomb_repulsion.hpp) between the attached main tethers: each target
// feels its coulomb_neighbours nearest tethers on each side in index order (the azimuthal order
// of the rig; the screened field falls as 1/r^3 beyond r0, so farther tethers add little).
void StringRig::update_coulomb(double t) {
  StringRigState& st = state_;
  const int Nw = params_.Nw;
  const double density = wind_now_.density_m3;
  CoulombRepulsionParams cp;
  cp.effective_radius_m = params_.rwstar;
  cp.electron_temperature_eV = params_.electron_temperature_eV;
  cp.shielding_radius_m = params_.coulomb_shielding_radius;
  for (auto* v : {&st.coulomb_fx, &st.coulomb_fy, &st.coulomb_fz})
    std::fill(v->begin(), v->end(), 0.0);
  st.next_coulomb_s = t + params_.coulomb_dt;
  // Without plasma (and no fixed r0) the Debye length is undefined: no force.
  if (!(density > 0.0) && !(cp.shielding_radius_m > 0.0)) return;
  for (int w = 0; w < Nw; ++w) {
    const StringInfo& si = strings_[size_t(w)];
    const size_t off = size_t(si.first_node);
    for (int k = 0; k < si.n_nodes; ++k)
      scratch_pos_[off + size_t(k)] =
          Vec3(st.x[off + size_t(k)], st.y[off + size_t(k)], st.z[off + size_t(k)]);
    coulomb_lines_[size_t(w)] =
        TetherPolyline{si.n_nodes, scratch_pos_.data() + off, st.potential_V.data() + off};
  }
  const int K = std::min(params_.coulomb_neighbours, (Nw - 1) / 2);
  const bool all = 2 * params_.coulomb_neighbours + 1 >= Nw;
  for (int w = 0; w < Nw; ++w) {
    if (!st.root_attached[size_t(w)]) continue;
    int m = 0;
    coulomb_subset_[size_t(m++)] = coulomb_lines_[size_t(w)];
    if (all) {
      for (int j = 0; j < Nw; ++j)
        if (j != w && st.root_attached[size_t(j)])
          coulomb_subset_[size_t(m++)] = coulomb_lines_[size_t(j)];
    } else {
      for (int d = 1; d <= K; ++d)
        for (int j : {(w + d) % Nw, (w - d + Nw) % Nw})
          if (st.root_attached[size_t(j)]) coulomb_subset_[size_t(m++)] = coulomb_lines_[size_t(j)];
    }
    if (m < 2) continue;
    ::ves::coulomb_force_per_length(0, coulomb_subset_.data(), m, cp, density, coulomb_out_.data());
    const size_t off = size_t(strings_[size_t(w)].first_node);
    for (int k = 0; k < strings_[size_t(w)].n_nodes; ++k) {
      st.coulomb_fx[off + size_t(k)] = coulomb_out_[size_t(k)].x();
      st.coulomb_fy[off + size_t(k)] = coulomb_out_[size_t(k)].y();
      st.coulomb_fz[off + size_t(k)] = coulomb_out_[size_t(k)].z();
    }
  }
}

}  // namespace ves
