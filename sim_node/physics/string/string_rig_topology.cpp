// StringRig, construction: topology (strings, points, reels, spacecraft body), the initial
// state (geometry, masses, temperatures, spin equilibrium, forces at t = 0) and restore_state.
#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "physics/string/string_rig.hpp"
#include "physics/string/string_rig_internal.hpp"

namespace ves {

using string_rig_internal::kPi;
using string_rig_internal::node_weight;

StringRig::StringRig(const StringRigParams& params, std::shared_ptr<const WindProvider> wind,
                     std::shared_ptr<const PlanetEnvironment> planet)
    : params_(params), wind_(std::move(wind)), planet_(std::move(planet)) {
  validate_string_rig_params(params_);
  if (!wind_)
    wind_ = std::make_shared<ConstantWind>(params_.nSW, params_.vSW, params_.r_AU, params_.SWangle);
  gravity_on_ = planet_ != nullptr && planet_->has_gravity_gradient();
  spin_rate_target_ = 2.0 * kPi / params_.spinperiod;
  setup_environment_models();
  build_topology();
  initial_state();
}

void StringRig::build_topology() {
  const StringRigParams& p = params_;
  const int Nw = p.Nw;
  const LineProperties main_line = hoytether_line(p.rw, p.rhow, p.Young, p.hoytether_angle);
  const LineProperties aux_line = hoytether_line(p.rw * p.rwauxrel, p.rhow * p.rhowauxrel,
                                                 p.Young * p.Youngauxrel, p.hoytether_angle);
  const LineProperties extra_line = hoytether_line(p.rw * p.rwextrarel, p.rhow * p.rhowextrarel,
                                                   p.Young * p.Youngextrarel, p.hoytether_angle);
  auto make = [&](StringKind kind, int w, int n, int root, int tip, const LineProperties& lp,
                  double length) {
    StringInfo si;
    si.kind = kind;
    si.tether = w;
    si.n_nodes = n;
    si.root_point = root;
    si.tip_point = tip;
    si.lambda_kg_per_m = lp.lambda_kg_per_m;
    si.EA_N = lp.EA_N;
    si.damping_N_s_per_m = p.material_damping * 2.0 * std::sqrt(lp.EA_N * lp.lambda_kg_per_m);
    si.initial_length_m = length;
    si.reel_speed_factor = length / p.L0init;
    return si;
  };
  // Points: spacecraft, Remote Units, then extra tips (appended below).
  state_.point_base_mass_kg.assign(static_cast<size_t>(1 + Nw), 0.0);
  state_.point_base_mass_kg[0] = p.scmass;
  std::vector<double> ru_mass(static_cast<size_t>(Nw));
  for (int w = 0; w < Nw; ++w) {
    ru_mass[size_t(w)] = p.endmass * (w == 1 ? p.endmass1_factor : 1.0);
    // Tip enhancement: half the Remote Unit mass stays at the tip, half is carried by the next
    // node inward, i.e. the line density of the outermost segment is raised (needs Np >= 3).
    const bool enhance = !p.endmassmethod_explicit && p.Np >= 3;
    state_.point_base_mass_kg[size_t(1 + w)] =
        enhance ? 0.5 * ru_mass[size_t(w)] : ru_mass[size_t(w)];
  }
  for (int w = 0; w < Nw; ++w)
    strings_.push_back(make(StringKind::kMain, w, p.Np, 0, 1 + w, main_line, p.L0init));
  aux_of_tether_.assign(size_t(Nw), -1);
  extra_of_tether_.assign(size_t(Nw), -1);
  if (p.auxtethers && Nw >= 2) {
    const double aux_len = p.auxtether_lengthcoeff * 2.0 * kPi * p.L0init / Nw;
    const int n_aux =
        p.Npaux == -1
            ? std::max(3, static_cast<int>(std::lround((p.Np - 1) * aux_len / p.L0init)) + 1)
            : p.Npaux;
    for (int w = 0; w < Nw; ++w) {
      if (p.exclude_auxtether1 && w == 1) continue;
      aux_of_tether_[size_t(w)] = static_cast<int>(strings_.size());
      strings_.push_back(
          make(StringKind::kAux, w, n_aux, 1 + w, 1 + (w + 1) % Nw, aux_line, aux_len));
    }
  }
  if (p.extratethers) {
    const double extra_len = p.extratether_rel_length * p.L0init;
    const int n_extra =
        std::max(2, static_cast<int>(std::lround((p.Np - 1) * p.extratether_rel_length)) + 1);
    for (int w = 0; w < Nw; ++w) {
      if (p.exclude_extratether1 && w == 1) continue;
      const int tip_point = static_cast<int>(state_.point_base_mass_kg.size());
      state_.point_base_mass_kg.push_back(p.extraendmass);
      extra_of_tether_[size_t(w)] = static_cast<int>(strings_.size());
      strings_.push_back(
          make(StringKind::kExtra, w, n_extra, 1 + w, tip_point, extra_line, extra_len));
    }
  }
  // Node layout, reels and node-carried point masses.
  int offset = 0;
  for (size_t s = 0; s < strings_.size(); ++s) {
    strings_[s].first_node = offset;
    strings_[s].reel = static_cast<int>(s);
    offset += strings_[s].n_nodes;
  }
  node_extra_mass_.assign(size_t(offset), 0.0);
  for (const StringInfo& si : strings_) {
    if (si.kind == StringKind::kAux && p.auxmidmass > 0.0)
      node_extra_mass_[size_t(si.first_node + (si.n_nodes - 1) / 2)] += p.auxmidmass;
    if (si.kind == StringKind::kMain && !p.endmassmethod_explicit && p.Np >= 3)
      node_extra_mass_[size_t(si.first_node + si.n_nodes - 2)] += 0.5 * ru_mass[size_t(si.tether)];
  }
  for (const StringInfo& si : strings_) {
    ReelLimits lim;
    const double f = si.reel_speed_factor;
    lim.min_speed_m_per_s = p.reel_minspeed * f;
    lim.max_speed_m_per_s = p.reel_maxspeed * f;
    lim.max_acc_m_per_s2 = p.reel_maxacc * f;
    // Options reel_capacity / reel_stored_init (main reel; others scaled by f): the reel carries
    // outlet + stored = initial length + stored_init; it is full when the stored length reaches
    // the capacity or the outlet the leader length.
    const double total = si.initial_length_m + p.reel_stored_init * f;
    lim.capacity_m = total;
    lim.min_outlet_m = std::max(total - p.reel_capacity * f, p.reel_min_leader * f);
    state_.reels.emplace_back(lim, si.initial_length_m);
    reel_point_.push_back(si.root_point);
    reel_string_.push_back(static_cast<int>(reel_string_.size()));
  }
  // Spacecraft rigid body: tethers attached on the surface, in the initial root directions.
  for (int w = 0; w < Nw; ++w) {
    const double phi = 2.0 * kPi * w / Nw;
    attach_body_.push_back(p.sc_radius * Vec3(0.0, std::cos(phi), std::sin(phi)));
  }
  // Inertia: option sc_inertia (body frame, checked by validate_string_rig_params), or by
  // default a uniform sphere of mass scmass and radius sc_radius, 2/5 m R^2 on every axis.
  const double sphere_kg_m2 = 0.4 * p.scmass * p.sc_radius * p.sc_radius;
  sc_inertia_ = SpacecraftInertia(p.sc_inertia.isZero() ? Mat3(sphere_kg_m2 * Mat3::Identity())
                                                        : p.sc_inertia);
}

void StringRig::initial_state() {
  const StringRigParams& p = params_;
  const size_t n_nodes = node_extra_mass_.size();
  const size_t n_str = strings_.size();
  const size_t n_pts = state_.point_base_mass_kg.size();
  StringRigState& st = state_;
  for (auto* v : {&st.x, &st.y, &st.z, &st.vx, &st.vy, &st.vz, &st.fx, &st.fy, &st.fz, &st.mass_kg,
                  &st.tension_N})
    v->assign(n_nodes, 0.0);
  st.rest_factor.assign(n_nodes, 1.0);
  st.segment_ea_factor.assign(n_nodes, 1.0);
  st.temperature_K.assign(n_nodes, p.thermal_T_ref);
  st.potential_V.assign(n_nodes, 0.0);
  for (auto* v : {&st.coulomb_fx, &st.coulomb_fy, &st.coulomb_fz}) v->assign(n_nodes, 0.0);
  st.resistance_Ohm.assign(size_t(p.Nw), 0.0);
  st.tether_current_A.assign(size_t(p.Nw), 0.0);
  st.potdrop_V.assign(size_t(p.Nw), 0.0);
  circuit_in_.resize(size_t(p.Nw));
  circuit_out_.resize(size_t(p.Nw));
  circuit_voltage_.resize(size_t(p.Nw));
  circuit_tether_.resize(size_t(p.Nw));
  circuit_segment_m_.assign(n_nodes, 0.0);
  scratch_pos_.assign(n_nodes, Vec3::Zero());
  scratch_lit_.assign(n_nodes, 1.0);
  scratch_pm_.assign(n_pts, 0.0);
  coulomb_lines_.resize(size_t(p.Nw));
  coulomb_subset_.resize(size_t(p.Nw));
  coulomb_out_.assign(size_t(p.Np), Vec3::Zero());
  // Initial gun command: tether_voltage with the given (or the largest allowed) current.
  {
    double I = p.gun_initial_current >= 0.0 ? p.gun_initial_current : p.gun_maxcurrent;
    double V = p.tether_voltage;
    clamp_gun_command(gun_limits_, &I, &V);
    st.gun_current_A = I;
    st.gun_voltage_V = V;
  }
  st.length_m.resize(n_str);
  st.root_attached.assign(n_str, 1);
  st.point_r.assign(n_pts, Vec3::Zero());
  st.point_v.assign(n_pts, Vec3::Zero());
  st.point_f.assign(n_pts, Vec3::Zero());
  st.thrust_vector_N.assign(size_t(p.Nw), Vec3::Zero());
  st.thrust_scalar_N.assign(size_t(p.Nw), 0.0);
  st.thrust_scalar_mode.assign(size_t(p.Nw), 0);
  slots_.assign(n_str, EndSlots{});
  for (auto* v : {&len_prev_, &len_half_, &len_next_}) v->assign(n_str, 0.0);
  for (auto* v : {&pm_prev_, &pm_half_, &pm_next_}) v->assign(n_pts, 0.0);
  for (auto* v : {&ox_, &oy_, &oz_}) v->assign(n_nodes, 0.0);
  flux_.assign(3 * n_nodes, 0.0);
  for (auto* v : {&seg_x_, &seg_y_, &seg_z_, &seg_ex_, &seg_ey_, &seg_ez_}) v->assign(n_nodes, 0.0);
  point_thrust_.assign(n_pts, Vec3::Zero());
  point_flux_.assign(n_pts, Vec3::Zero());

  // Geometry: main tether w radial in the y-z plane at angle phi_w from +y.
  auto dir = [&](int w) {
    const double phi = 2.0 * kPi * w / p.Nw;
    return Vec3(0.0, std::cos(phi), std::sin(phi));
  };
  for (int w = 0; w < p.Nw; ++w) st.point_r[size_t(1 + w)] = p.L0init * dir(w);
  for (size_t s = 0; s < n_str; ++s) {
    const StringInfo& si = strings_[s];
    st.length_m[s] = si.initial_length_m;
    const Vec3 d = dir(si.tether);
    for (int k = 0; k < si.n_nodes; ++k) {
      const double frac = static_cast<double>(k) / (si.n_nodes - 1);  // 0 at root
      Vec3 r;
      if (si.kind == StringKind::kMain) {
        r = frac * p.L0init * d;
      } else if (si.kind == StringKind::kExtra) {
        r = (p.L0init + frac * si.initial_length_m) * d;
        if (k == si.n_nodes - 1) st.point_r[size_t(si.tip_point)] = r;
      } else {  // auxiliary: circular arc through the tips, or the straight chord
        const double phi0 = 2.0 * kPi * si.tether / p.Nw;
        const double phi = phi0 + frac * 2.0 * kPi / p.Nw;
        if (p.circular_initial_auxtethers)
          r = p.L0init * Vec3(0.0, std::cos(phi), std::sin(phi));
        else
          r = (1.0 - frac) * st.point_r[size_t(si.root_point)] +
              frac * st.point_r[size_t(si.tip_point)];
      }
      const size_t i = size_t(si.first_node + k);
      st.x[i] = r.x();
      st.y[i] = r.y();
      st.z[i] = r.z();
      if (si.kind == StringKind::kMain) st.potential_V[i] = p.tether_voltage;
    }
  }
  // Masses at the initial lengths.
  compute_point_masses(st.length_m.data(), pm_next_.data());
  for (size_t s = 0; s < n_str; ++s) {
    const StringInfo& si = strings_[s];
    for (int k = 1; k < si.n_nodes - 1; ++k) {
      const size_t i = size_t(si.first_node + k);
      st.mass_kg[i] =
          si.lambda_kg_per_m * st.length_m[s] * node_weight(k, si.n_nodes) + node_extra_mass_[i];
    }
  }
  // Temperatures at t = 0: every point at its equilibrium in the initial geometry (thermal
  // model on), so the rest lengths start consistent; then the spin equilibrium uses them.
  sync_slaved_nodes();
  if (p.thermal_model) update_thermal(0.0, true);
  // Spun start: the discrete centrifugal equilibrium. Forced spin-up: straight and at rest, but
  // each segment at its thermal rest length (a warm wire is longer than L0init: at 1 au the
  // default wire is ~0.25 % longer, 4.9 m on 2 km, far more than the ~3e-5 centrifugal strain, so
  // a rig laid out at L0init would start slack and bounce radially in slack-snap cycles).
  if (p.t_forced_spinup <= 0.0)
    initialise_steady_spin(spin_rate_target_);
  else if (p.thermal_model)
    initialise_steady_spin(0.0);
  sync_slaved_nodes();
  // Forces at t = 0 (the first kick uses them).
  set_wind(wind_->sample(0.0));
  omega_dot_now_ = spinup_omega_dot(0.0);
  update_environment(0.0, 0.0);
  for (size_t s = 0; s < n_str; ++s) forces_string(static_cast<int>(s));
  points_forces();
  st.phase_tether = 0;
  const Vec3 tip0 = st.point_r[1] - st.point_r[0];
  st.spin_phase_rad = std::atan2(tip0.z(), tip0.y());
  st.revolution_mark_rad = st.spin_phase_rad;
  // A rig that starts spun counts its first revolution from t = 0; one spun up from rest
  // reports a period only after a whole revolution at speed.
  st.last_revolution_s = params_.t_forced_spinup > 0.0 ? -1.0 : 0.0;
}

// Starts the rig spinning at 2 pi / spinperiod about +x in the discrete centrifugal equilibrium
// of each radial chain (main tether, Remote Unit, extra tether), found by fixed-point iteration
// on the tension T_j = Omega^2 sum_{outer} m_i rho_i and the stretch rho_{j+1} - rho_j =
// rest_j (1 + T_j / EA_j). Auxiliary tethers are scaled to the new tip radius. omega = 0: the
// chains straight, at rest, every segment at its (thermal) rest length.
void StringRig::initialise_steady_spin(double omega_rad_per_s) {
  const StringRigParams& p = params_;
  StringRigState& st = state_;
  const double W = omega_rad_per_s;
  std::vector<double> m, rest, ea, rho;
  std::vector<size_t> node;  // node index per chain element (SIZE_MAX: a point)
  std::vector<int> point;
  std::vector<double> ru_radius(size_t(p.Nw), p.L0init);
  for (int w = 0; w < p.Nw; ++w) {
    m.clear(), rest.clear(), ea.clear(), node.clear(), point.clear();
    const StringInfo& sm = strings_[size_t(w)];
    auto add_string = [&](const StringInfo& si, int tip_point) {
      const double ds = si.initial_length_m / (si.n_nodes - 1);
      for (int k = 1; k < si.n_nodes; ++k) {
        const size_t i = size_t(si.first_node + k);
        const bool is_tip = k == si.n_nodes - 1;
        m.push_back(is_tip ? pm_next_[size_t(tip_point)] : st.mass_kg[i]);
        node.push_back(is_tip ? SIZE_MAX : i);
        point.push_back(is_tip ? tip_point : -1);
        rest.push_back(ds * st.rest_factor[size_t(si.first_node + k - 1)]);
        ea.push_back(si.EA_N);
      }
    };
    add_string(sm, sm.tip_point);
    const int es = extra_of_tether_[size_t(w)];
    if (es >= 0) add_string(strings_[size_t(es)], strings_[size_t(es)].tip_point);
    const size_t ne = m.size();
    rho.assign(ne, 0.0);
    double r = 0.0;
    for (size_t j = 0; j < ne; ++j) rho[j] = (r += rest[j]);
    for (int iter = 0; iter < 60; ++iter) {
      double outer = 0.0;  // sum of m_i rho_i outside segment j
      std::vector<double> tension(ne);
      for (size_t j = ne; j-- > 0;) {
        outer += m[j] * rho[j];
        tension[j] = W * W * outer;
      }
      r = 0.0;
      for (size_t j = 0; j < ne; ++j) rho[j] = (r += rest[j] * (1.0 + tension[j] / ea[j]));
    }
    const double phi = 2.0 * kPi * w / p.Nw;
    const Vec3 d(0.0, std::cos(phi), std::sin(phi));
    for (size_t j = 0; j < ne; ++j) {
      const Vec3 pos = rho[j] * d;
      const Vec3 vel = W * Vec3::UnitX().cross(pos);
      if (node[j] != SIZE_MAX) {
        st.x[node[j]] = pos.x(), st.y[node[j]] = pos.y(), st.z[node[j]] = pos.z();
        st.vx[node[j]] = vel.x(), st.vy[node[j]] = vel.y(), st.vz[node[j]] = vel.z();
      } else {
        st.point_r[size_t(point[j])] = pos;
        st.point_v[size_t(point[j])] = vel;
      }
    }
    ru_radius[size_t(w)] = st.point_r[size_t(1 + w)].norm();
  }
  for (const StringInfo& si : strings_) {
    if (si.kind != StringKind::kAux) continue;
    const double scale =
        0.5 * (ru_radius[size_t(si.tether)] + ru_radius[size_t((si.tether + 1) % p.Nw)]) / p.L0init;
    for (int k = 1; k < si.n_nodes - 1; ++k) {
      const size_t i = size_t(si.first_node + k);
      const Vec3 pos = scale * Vec3(st.x[i], st.y[i], st.z[i]);
      const Vec3 vel = W * Vec3::UnitX().cross(pos);
      st.x[i] = pos.x(), st.y[i] = pos.y(), st.z[i] = pos.z();
      st.vx[i] = vel.x(), st.vy[i] = vel.y(), st.vz[i] = vel.z();
    }
  }
  // The spacecraft body spins with the rig: omega = W x_hat at the initial (identity) attitude,
  // so L = I omega = W times the first column of the body tensor.
  st.sc_angmom_Nms = W * sc_inertia_.tensor_kg_m2().col(0);
}

void StringRig::restore_state(const StringRigState& s) {
  const StringRigState& c = state_;
  if (s.x.size() != c.x.size() || s.point_r.size() != c.point_r.size() ||
      s.reels.size() != c.reels.size() || s.length_m.size() != c.length_m.size() ||
      s.thrust_vector_N.size() != c.thrust_vector_N.size() || s.vx.size() != c.vx.size() ||
      s.fx.size() != c.fx.size() || s.mass_kg.size() != c.mass_kg.size() ||
      s.tension_N.size() != c.tension_N.size() || s.rest_factor.size() != c.rest_factor.size() ||
      s.temperature_K.size() != c.temperature_K.size() ||
      s.potential_V.size() != c.potential_V.size() ||
      s.root_attached.size() != c.root_attached.size() ||
      s.segment_ea_factor.size() != c.segment_ea_factor.size() ||
      s.resistance_Ohm.size() != c.resistance_Ohm.size() ||
      s.tether_current_A.size() != c.tether_current_A.size() ||
      s.potdrop_V.size() != c.potdrop_V.size() || s.coulomb_fx.size() != c.coulomb_fx.size() ||
      s.coulomb_fy.size() != c.coulomb_fy.size() || s.coulomb_fz.size() != c.coulomb_fz.size())
    throw std::invalid_argument(
        "StringRig::restore_state: the state's array sizes do not match this rig's topology "
        "(different Nw, Np, Npaux, auxtethers or extratethers)");
  // Every scratch array is recomputed before it is read in the next step, so the state alone
  // determines the continuation.
  state_ = s;
  set_wind(wind_->sample(state_.time_s));  // for get_plasma_density before the next step
}

}  // namespace ves
