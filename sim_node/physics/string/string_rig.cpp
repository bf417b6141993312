#include "physics/string/string_rig.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>
#include <string>

#include "physics/electric/esail_force.hpp"

namespace ves {

namespace {

constexpr double kPi = 3.14159265358979323846;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr std::int64_t kRecentreEvery = 1024;  // steps between floating-origin moves

// Material weight of grid node k of n (share of the deployed length it represents).
inline double node_weight(int k, int n) {
  const double w = 1.0 / static_cast<double>(n - 1);
  return (k == 0 || k == n - 1) ? 0.5 * w : w;
}

Vec3 unit_or_zero(const Vec3& v) {
  const double n = v.norm();
  return n > 0.0 ? Vec3(v / n) : Vec3::Zero();
}

// Rotation by the rotation vector phi (exact exponential map).
Quat quat_from_rotation_vector(const Vec3& phi) {
  const double angle = phi.norm();
  if (angle == 0.0) return Quat::Identity();
  const Vec3 axis = phi / angle;
  return Quat(Eigen::AngleAxisd(angle, axis));
}

}  // namespace

// ============================================================================ construction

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
  const double sphere = 0.4 * p.scmass * p.sc_radius * p.sc_radius;  // uniform sphere
  sc_inertia_ = p.sc_inertia.isZero() ? Vec3(sphere, sphere, sphere) : p.sc_inertia;
  for (int i = 0; i < 3; ++i)
    if (!(sc_inertia_[i] > 0.0))
      throw std::invalid_argument(
          "StringRigParams: option sc_inertia has a zero component: "
          "give all three principal moments or none");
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
  // The spacecraft body spins with the rig.
  st.sc_angmom_Nms = Vec3(sc_inertia_.x() * W, 0.0, 0.0);
}

// ============================================================================ helpers

void StringRig::compute_point_masses(const double* lengths, double* out) const {
  const size_t n_pts = state_.point_base_mass_kg.size();
  for (size_t p = 0; p < n_pts; ++p) out[p] = state_.point_base_mass_kg[p];
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    const double half_cell = si.lambda_kg_per_m * lengths[s] * node_weight(0, si.n_nodes);
    if (state_.root_attached[s]) out[si.root_point] += half_cell;
    out[si.tip_point] += half_cell;
    // Tether still on the reel.
    const Reel& reel = state_.reels[size_t(si.reel)];
    out[reel_point_[size_t(si.reel)]] +=
        si.lambda_kg_per_m * (reel.limits().capacity_m - lengths[s]);
  }
}

double StringRig::point_mass(int p) const {
  std::vector<double> m(state_.point_base_mass_kg.size());
  compute_point_masses(state_.length_m.data(), m.data());
  return m.at(size_t(p));
}

void StringRig::sync_slaved_nodes() {
  StringRigState& st = state_;
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    auto copy = [&](size_t i, int p) {
      const Vec3& r = st.point_r[size_t(p)];
      const Vec3& v = st.point_v[size_t(p)];
      st.x[i] = r.x(), st.y[i] = r.y(), st.z[i] = r.z();
      st.vx[i] = v.x(), st.vy[i] = v.y(), st.vz[i] = v.z();
    };
    if (st.root_attached[s]) copy(size_t(si.first_node), si.root_point);
    copy(size_t(si.first_node + si.n_nodes - 1), si.tip_point);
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

void StringRig::set_wind(const WindSample& w) {
  wind_now_ = w;
  // Janhunen's coefficient 0.18 sqrt(eps0 m_p n) and stopping potential V1 (esail_force.hpp):
  // esail_thrust_per_length_N_per_m(V, n, v, v_perp) = K (V - V1)_+ v_perp.
  const double speed = w.velocity_m_per_s.norm();
  esail_v1_ = esail_stopping_potential_V(speed);
  esail_coefficient_ =
      w.density_m3 > 0.0 && speed > 0.0
          ? 0.18 * std::sqrt(constants::kEps0_F_per_m * constants::kProtonMass_kg * w.density_m3)
          : 0.0;
}

double StringRig::spinup_omega_dot(double t) const {
  const double T = params_.t_forced_spinup;
  if (!(T > 0.0) || t >= T || t < 0.0) return 0.0;
  // Omega(t) = Omega_f S(t/T), S(x) = x^3 (10 - 15 x + 6 x^2): C^2-smooth start and end.
  const double x = t / T;
  return spin_rate_target_ / T * 30.0 * x * x * (1.0 - x) * (1.0 - x);
}

// ============================================================================ environment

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
    if (!st.root_attached[size_t(w)]) {
      for (int k = 0; k < si.n_nodes; ++k) st.potential_V[off + size_t(k)] = 0.0;
      st.tether_current_A[size_t(w)] = 0.0;
      st.potdrop_V[size_t(w)] = 0.0;
      continue;
    }
    double* seg = circuit_segment_m_.data() + off;
    const double ds = st.length_m[size_t(w)] / (si.n_nodes - 1);
    for (int k = 0; k + 1 < si.n_nodes; ++k) seg[k] = ds;
    TetherCircuitInput& in = circuit_in_[size_t(n)];
    in.n_points = si.n_nodes;
    in.segment_length_m = seg;
    in.density_m3 = nullptr;
    in.uniform_density_m3 = density;
    in.potentiometer_Ohm = st.resistance_Ohm[size_t(w)];
    in.order = TetherOrder::kRootFirst;  // node 0 is the root
    circuit_voltage_[size_t(n)] = st.potential_V.data() + off;
    circuit_tether_[size_t(n)] = w;
    ++n;
  }
  const GunCommand gun{st.gun_current_A, st.gun_voltage_V};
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

// ============================================================================ the step

// Moves every reel over the two half steps of [t, t + dt] (exactly) and records the deployed
// lengths and point masses at t, t + dt/2 and t + dt.
void StringRig::advance_reels(double dt) {
  StringRigState& st = state_;
  const double h = 0.5 * dt;
  for (size_t s = 0; s < strings_.size(); ++s) {
    len_prev_[s] = st.length_m[s];
    Reel& reel = st.reels[size_t(strings_[s].reel)];
    if (!st.root_attached[s] || reel.state().status == ReelStatus::kDetached) {
      len_half_[s] = len_next_[s] = st.length_m[s];
      continue;
    }
    reel.advance(st.time_s, h);
    len_half_[s] = reel.state().outlet_m;
    reel.advance(st.time_s + h, h);
    len_next_[s] = reel.state().outlet_m;
    st.length_m[s] = len_next_[s];
  }
  compute_point_masses(len_prev_.data(), pm_prev_.data());
  compute_point_masses(len_half_.data(), pm_half_.data());
  compute_point_masses(len_next_.data(), pm_next_.data());
}

void StringRig::kick_strings(int s, double h, const double* l_from, const double* l_to) {
  const StringInfo& si = strings_[size_t(s)];
  StringRigState& st = state_;
  const int n = si.n_nodes;
  const size_t off = size_t(si.first_node);
  double* vx = st.vx.data() + off;
  double* vy = st.vy.data() + off;
  double* vz = st.vz.data() + off;
  const double* fx = st.fx.data() + off;
  const double* fy = st.fy.data() + off;
  const double* fz = st.fz.data() + off;
  double* m = st.mass_kg.data() + off;
  const int k0 = st.root_attached[size_t(s)] ? 1 : 0;
  const int k1 = n - 1;  // tip held by its point: free nodes are k0 .. k1-1
  EndSlots& slot = slots_[size_t(s)];
  const double lf = l_from[s], lt = l_to[s];
  if (lf == lt) {
    // No reeling: plain velocity-Verlet half kick.
    for (int k = k0; k < k1; ++k) {
      const double hm = h / m[k];
      vx[k] += hm * fx[k];
      vy[k] += hm * fy[k];
      vz[k] += hm * fz[k];
    }
    slot.root_flux.setZero();
    slot.tip_flux.setZero();
    return;
  }
  // Reeling: momentum form with the face fluxes of the moving grid. Face f lies between nodes
  // f-1 and f at xi_f = 1 - (f - 1/2)/(n-1); the mass lambda dl xi_f crosses it from the root
  // side to the tip side, carrying the face velocity (v_{f-1} + v_f)/2.
  const double lam = si.lambda_kg_per_m;
  const double dl = lt - lf;
  double* q = flux_.data() + 3 * off;
  for (int f = 1; f < n; ++f) {
    const double xi = 1.0 - (f - 0.5) / (n - 1);
    const double mu = 0.5 * lam * dl * xi;
    q[3 * f + 0] = mu * (vx[f - 1] + vx[f]);
    q[3 * f + 1] = mu * (vy[f - 1] + vy[f]);
    q[3 * f + 2] = mu * (vz[f - 1] + vz[f]);
  }
  const double* extra = node_extra_mass_.data() + off;
  for (int k = k0; k < k1; ++k) {
    const double w = node_weight(k, n);
    const double m_old = lam * lf * w + extra[k];
    const double m_new = lam * lt * w + extra[k];
    const double in_x = k > 0 ? q[3 * k + 0] : 0.0;
    const double in_y = k > 0 ? q[3 * k + 1] : 0.0;
    const double in_z = k > 0 ? q[3 * k + 2] : 0.0;
    vx[k] = (m_old * vx[k] + h * fx[k] + in_x - q[3 * (k + 1) + 0]) / m_new;
    vy[k] = (m_old * vy[k] + h * fy[k] + in_y - q[3 * (k + 1) + 1]) / m_new;
    vz[k] = (m_old * vz[k] + h * fz[k] + in_z - q[3 * (k + 1) + 2]) / m_new;
    m[k] = m_new;
  }
  slot.root_flux = k0 == 1 ? Vec3(-q[3], -q[4], -q[5]) : Vec3::Zero();
  slot.tip_flux = Vec3(q[3 * (n - 1) + 0], q[3 * (n - 1) + 1], q[3 * (n - 1) + 2]);
}

void StringRig::points_kick(double h, const double* m_from, const double* m_to) {
  StringRigState& st = state_;
  const size_t n_pts = st.point_r.size();
  for (size_t p = 0; p < n_pts; ++p) point_flux_[p].setZero();
  for (size_t s = 0; s < strings_.size(); ++s) {
    if (st.root_attached[s]) point_flux_[size_t(strings_[s].root_point)] += slots_[s].root_flux;
    point_flux_[size_t(strings_[s].tip_point)] += slots_[s].tip_flux;
  }
  for (size_t p = 0; p < n_pts; ++p)
    st.point_v[p] = (m_from[p] * st.point_v[p] + h * st.point_f[p] + point_flux_[p]) / m_to[p];
}

void StringRig::drift_string(int s, double dt) {
  const StringInfo& si = strings_[size_t(s)];
  StringRigState& st = state_;
  const int n = si.n_nodes;
  const size_t off = size_t(si.first_node);
  double* x = st.x.data() + off;
  double* y = st.y.data() + off;
  double* z = st.z.data() + off;
  const double* vx = st.vx.data() + off;
  const double* vy = st.vy.data() + off;
  const double* vz = st.vz.data() + off;
  const bool reeling = len_prev_[size_t(s)] != len_next_[size_t(s)];
  double* ox = ox_.data() + off;
  double* oy = oy_.data() + off;
  double* oz = oz_.data() + off;
  if (reeling)
    for (int k = 0; k < n; ++k) ox[k] = x[k], oy[k] = y[k], oz[k] = z[k];
  const int k0 = st.root_attached[size_t(s)] ? 1 : 0;
  for (int k = k0; k < n - 1; ++k) {
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    z[k] += dt * vz[k];
  }
  auto hold = [&](int k, int p) {
    const Vec3& r = st.point_r[size_t(p)];
    const Vec3& v = st.point_v[size_t(p)];
    x[k] = r.x(), y[k] = r.y(), z[k] = r.z();
    st.vx[off + size_t(k)] = v.x(), st.vy[off + size_t(k)] = v.y(), st.vz[off + size_t(k)] = v.z();
  };
  if (k0 == 1) hold(0, si.root_point);
  hold(n - 1, si.tip_point);
  if (!reeling) return;
  // Grid motion through the material: dr_k/dt = v_k + xi_k l_dot dr/ds, with dr/ds centred at
  // the mid-step positions: the shift is (n-1-k) (dl / l_mid) (r_{k-1} - r_{k+1}) / 2.
  const double ratio = (len_next_[size_t(s)] - len_prev_[size_t(s)]) / len_half_[size_t(s)];
  double* c = flux_.data() + 3 * off;
  for (int k = 1; k < n - 1; ++k) {
    const double a = 0.25 * (n - 1 - k) * ratio;  // 1/2 for the centred difference, 1/2 for mid
    c[3 * k + 0] = a * (ox[k - 1] + x[k - 1] - ox[k + 1] - x[k + 1]);
    c[3 * k + 1] = a * (oy[k - 1] + y[k - 1] - oy[k + 1] - y[k + 1]);
    c[3 * k + 2] = a * (oz[k - 1] + z[k - 1] - oz[k + 1] - z[k + 1]);
  }
  for (int k = std::max(1, k0); k < n - 1; ++k) {
    x[k] += c[3 * k + 0];
    y[k] += c[3 * k + 1];
    z[k] += c[3 * k + 2];
  }
}

void StringRig::forces_string(int s) {
  const StringInfo& si = strings_[size_t(s)];
  StringRigState& st = state_;
  const int n = si.n_nodes;
  const size_t off = size_t(si.first_node);
  const double* x = st.x.data() + off;
  const double* y = st.y.data() + off;
  const double* z = st.z.data() + off;
  const double* vx = st.vx.data() + off;
  const double* vy = st.vy.data() + off;
  const double* vz = st.vz.data() + off;
  double* fx = st.fx.data() + off;
  double* fy = st.fy.data() + off;
  double* fz = st.fz.data() + off;
  double* tension = st.tension_N.data() + off;
  const double* rest_factor = st.rest_factor.data() + off;
  const double ds = st.length_m[size_t(s)] / (n - 1);  // segment length in material [m]
  const double EA = si.EA_N, cd = si.damping_N_s_per_m;
  // Per segment: tension (elastic + damping, tethers cannot push) and the E-sail force of
  // Janhunen's formula (esail_force.hpp), dF/ds = K (V - V1)_+ v_perp with K = 0.18
  // sqrt(eps0 m_p n) and v_perp = v - (v.e) e, evaluated algebraically without |v_perp|. The
  // segment forces go to scratch first (a branch-free loop the compiler can vectorise), then
  // to the nodes.
  const double vwx = wind_now_.velocity_m_per_s.x(), vwy = wind_now_.velocity_m_per_s.y(),
               vwz = wind_now_.velocity_m_per_s.z();
  const double* pot = st.potential_V.data() + off;
  double* gx = seg_x_.data() + off;
  double* gy = seg_y_.data() + off;
  double* gz = seg_z_.data() + off;
  double* ex = seg_ex_.data() + off;
  double* ey = seg_ey_.data() + off;
  double* ez = seg_ez_.data() + off;
  const double K = esail_coefficient_, V1 = esail_v1_;
  for (int j = 0; j + 1 < n; ++j) {
    const double dx = x[j + 1] - x[j], dy = y[j + 1] - y[j], dz = z[j + 1] - z[j];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv_len = 1.0 / std::max(len, 1e-300);
    const double rest = ds * rest_factor[j];
    const double rate =
        (dx * (vx[j + 1] - vx[j]) + dy * (vy[j + 1] - vy[j]) + dz * (vz[j + 1] - vz[j])) * inv_len;
    const double taut = len > rest ? 1.0 : 0.0;
    const double T = taut * std::max(0.0, EA * (len / rest - 1.0) + cd * rate);
    tension[j] = T;
    const double g = T * inv_len;
    gx[j] = g * dx, gy[j] = g * dy, gz[j] = g * dz;
    // E-sail: half of the segment's force to each end node.
    const double excess = std::max(0.0, 0.5 * (pot[j] + pot[j + 1]) - V1);
    const double c = 0.5 * K * excess * len;
    const double vd = (vwx * dx + vwy * dy + vwz * dz) * inv_len * inv_len;
    ex[j] = c * (vwx - vd * dx), ey[j] = c * (vwy - vd * dy), ez[j] = c * (vwz - vd * dz);
  }
  // Node forces: tension of the outer segment minus that of the inner one, plus the E-sail
  // halves of both.
  fx[0] = gx[0] + ex[0], fy[0] = gy[0] + ey[0], fz[0] = gz[0] + ez[0];
  for (int k = 1; k < n - 1; ++k) {
    fx[k] = (gx[k] - gx[k - 1]) + (ex[k] + ex[k - 1]);
    fy[k] = (gy[k] - gy[k - 1]) + (ey[k] + ey[k - 1]);
    fz[k] = (gz[k] - gz[k - 1]) + (ez[k] + ez[k - 1]);
  }
  fx[n - 1] = -gx[n - 2] + ex[n - 2], fy[n - 1] = -gy[n - 2] + ey[n - 2],
         fz[n - 1] = -gz[n - 2] + ez[n - 2];
  tension[n - 1] = 0.0;
  Vec3 thrust = Vec3::Zero();
  if (K > 0.0)
    for (int j = 0; j + 1 < n; ++j) thrust += 2.0 * Vec3(ex[j], ey[j], ez[j]);
  // Additional +z force per rest length (set_additional_force).
  if (st.additional_force_N_per_m != 0.0) {
    const double fz_half = 0.5 * st.additional_force_N_per_m * ds;
    for (int j = 0; j + 1 < n; ++j) {
      fz[j] += fz_half;
      fz[j + 1] += fz_half;
    }
    thrust.z() += st.additional_force_N_per_m * st.length_m[size_t(s)];
  }
  Vec3 external = thrust;
  // Coulomb repulsion (held per node between updates): force per length times the node's share
  // of the deployed length; internal to the rig in reality, booked as external here because the
  // approximate model does not balance exactly.
  if (params_.coulomb_repulsion && si.kind == StringKind::kMain) {
    const double* cx = st.coulomb_fx.data() + off;
    const double* cy = st.coulomb_fy.data() + off;
    const double* cz = st.coulomb_fz.data() + off;
    const double l = st.length_m[size_t(s)];
    for (int k = 0; k < n; ++k) {
      const double w = l * node_weight(k, n);
      fx[k] += w * cx[k], fy[k] += w * cy[k], fz[k] += w * cz[k];
      external += w * Vec3(cx[k], cy[k], cz[k]);
    }
  }
  // Gravity gradient: m G (r - r_cm) on every free node (the end points get theirs in
  // points_forces), G and r_cm at the force time (update_environment).
  if (gravity_on_) {
    const double* m = st.mass_kg.data() + off;
    const int k0 = st.root_attached[size_t(s)] ? 1 : 0;
    const Mat3& G = gg_tensor_;
    for (int k = k0; k < n - 1; ++k) {
      const Vec3 f = m[k] * (G * (Vec3(x[k], y[k], z[k]) - gg_cm_));
      fx[k] += f.x(), fy[k] += f.y(), fz[k] += f.z();
      external += f;
    }
  }
  // Forced spin-up: angular acceleration Omega_dot about +x through the spacecraft, applied to
  // every free node as the force m Omega_dot (x_hat cross (r - r_sc)).
  if (omega_dot_now_ != 0.0) {
    const Vec3& rs = st.point_r[0];
    const double* m = st.mass_kg.data() + off;
    const int k0 = st.root_attached[size_t(s)] ? 1 : 0;
    for (int k = k0; k < n - 1; ++k) {
      const double a = m[k] * omega_dot_now_;
      const double fy_s = -a * (z[k] - rs.z()), fz_s = a * (y[k] - rs.y());
      fy[k] += fy_s;
      fz[k] += fz_s;
      external.y() += fy_s;
      external.z() += fz_s;
    }
  }
  EndSlots& slot = slots_[size_t(s)];
  slot.root_force = st.root_attached[size_t(s)] ? Vec3(fx[0], fy[0], fz[0]) : Vec3::Zero();
  slot.tip_force = Vec3(fx[n - 1], fy[n - 1], fz[n - 1]);
  slot.thrust = thrust;
  slot.external = external;
}

void StringRig::points_forces() {
  StringRigState& st = state_;
  const size_t n_pts = st.point_r.size();
  for (size_t p = 0; p < n_pts; ++p) st.point_f[p].setZero();
  Vec3 thrust = Vec3::Zero(), external = Vec3::Zero();
  for (size_t s = 0; s < strings_.size(); ++s) {
    if (st.root_attached[s]) st.point_f[size_t(strings_[s].root_point)] += slots_[s].root_force;
    st.point_f[size_t(strings_[s].tip_point)] += slots_[s].tip_force;
    thrust += slots_[s].thrust;
    external += slots_[s].external;
  }
  // Rig spin axis from the Remote Units' angular momentum about the spacecraft.
  Vec3 h = Vec3::Zero();
  for (int w = 0; w < params_.Nw; ++w)
    h += (st.point_r[size_t(1 + w)] - st.point_r[0])
             .cross(st.point_v[size_t(1 + w)] - st.point_v[0]);
  spin_axis_now_ = h.norm() > 0.0 ? Vec3(h / h.norm()) : Vec3::UnitX();
  // Remote Unit thrusters.
  for (int w = 0; w < params_.Nw; ++w) {
    Vec3 F = st.thrust_vector_N[size_t(w)];
    if (st.thrust_scalar_mode[size_t(w)]) {
      const Vec3 d = unit_or_zero(st.point_r[size_t(1 + w)] - st.point_r[0]);
      F = st.thrust_scalar_N[size_t(w)] * unit_or_zero(spin_axis_now_.cross(d));
    }
    st.point_f[size_t(1 + w)] += F;
    thrust += F;
    external += F;
  }
  // Forced spin-up on the points (the spacecraft itself is on the axis).
  if (omega_dot_now_ != 0.0) {
    for (size_t p = 1; p < n_pts; ++p) {
      const Vec3 r = st.point_r[p] - st.point_r[0];
      const Vec3 F = pm_half_[p] * omega_dot_now_ * Vec3(0.0, -r.z(), r.y());
      st.point_f[p] += F;
      external += F;
    }
  }
  if (gravity_on_) {
    for (size_t p = 0; p < n_pts; ++p) {
      const Vec3 F = scratch_pm_[p] * (gg_tensor_ * (st.point_r[p] - gg_cm_));
      st.point_f[p] += F;
      external += F;
    }
  }
  st.thrust_N = thrust;
  st.external_N = external;
}

void StringRig::update_spin_phase(double dt) {
  StringRigState& st = state_;
  int w0 = -1;
  for (int w = 0; w < params_.Nw; ++w)
    if (st.root_attached[size_t(w)]) {
      w0 = w;
      break;
    }
  if (w0 < 0) return;
  const Vec3 r = st.point_r[size_t(1 + w0)] - st.point_r[0];
  const double phi = std::atan2(r.z(), r.y());
  if (w0 != st.phase_tether) {  // tracked tether was cut: restart the measurement
    st.phase_tether = w0;
    st.spin_phase_rad = phi;
    st.revolution_mark_rad = phi;
    st.last_revolution_s = -1.0;
    return;
  }
  const double dphi = std::remainder(phi - std::remainder(st.spin_phase_rad, 2.0 * kPi), 2.0 * kPi);
  const double old_phase = st.spin_phase_rad;
  const double new_phase = old_phase + dphi;
  // A revolution is complete when the unwrapped phase has moved a whole turn (either sense)
  // away from the last mark; jitter about a mark never counts, unlike a test on crossings of
  // multiples of 2 pi.
  const double advance = new_phase - st.revolution_mark_rad;
  if (std::abs(advance) >= 2.0 * kPi && dphi != 0.0) {
    const double target = st.revolution_mark_rad + std::copysign(2.0 * kPi, advance);
    const double t_cross = st.time_s - dt + dt * (target - old_phase) / dphi;  // interpolated
    if (st.last_revolution_s >= 0.0) st.spin_period_s = t_cross - st.last_revolution_s;
    st.last_revolution_s = t_cross;
    st.revolution_mark_rad = target;
  }
  st.spin_phase_rad = new_phase;
}

void StringRig::finish_step(double dt) {
  StringRigState& st = state_;
  const double h = 0.5 * dt;
  // Impulse of the external forces, with the trapezoidal weights of the two half kicks (so the
  // rig's momentum changes by exactly this much).
  st.impulse_thrust_Ns += h * (thrust_prev_ + st.thrust_N);
  st.impulse_total_Ns += h * (external_prev_ + st.external_N);
  // Spacecraft attitude (no back-reaction): torque of the root forces about its centre, with the
  // tethers attached on the surface; L += tau dt/2, rotate by omega dt, L += tau dt/2.
  const Mat3 R_old = st.sc_attitude.toRotationMatrix();
  st.sc_angmom_Nms += h * st.sc_torque_Nm;
  const Vec3 L_body = R_old.transpose() * st.sc_angmom_Nms;
  const Vec3 omega_world = R_old * L_body.cwiseQuotient(sc_inertia_);
  st.sc_attitude = (quat_from_rotation_vector(dt * omega_world) * st.sc_attitude).normalized();
  const Mat3 R = st.sc_attitude.toRotationMatrix();
  Vec3 torque = Vec3::Zero();
  for (int w = 0; w < params_.Nw; ++w)
    if (st.root_attached[size_t(w)])
      torque += (R * attach_body_[size_t(w)]).cross(slots_[size_t(w)].root_force);
  st.sc_torque_Nm = torque;
  st.sc_angmom_Nms += h * torque;
  st.time_s += dt;
  ++st.step_count;
  update_spin_phase(dt);
  // Floating origin: move it onto the spacecraft now and then (an exact translation).
  if (st.step_count % kRecentreEvery == 0) {
    const Vec3 shift = st.point_r[0];
    st.origin_offset_m += shift;
    for (Vec3& r : st.point_r) r -= shift;
    const size_t n = st.x.size();
    for (size_t i = 0; i < n; ++i) {
      st.x[i] -= shift.x();
      st.y[i] -= shift.y();
      st.z[i] -= shift.z();
    }
  }
}

void StringRig::run_steps(long n_steps, double dt) {
  const int n_str = static_cast<int>(strings_.size());
  const double h = 0.5 * dt;
  // The serial parts of one step (cheap: points, reels, bookkeeping).
  auto begin_step = [&] {
    advance_reels(dt);
    sync_slaved_nodes();
  };
  auto middle_of_step = [&] {
    points_kick(h, pm_prev_.data(), pm_half_.data());
    for (size_t p = 0; p < state_.point_r.size(); ++p) state_.point_r[p] += dt * state_.point_v[p];
    set_wind(wind_->sample(state_.time_s + dt));
    omega_dot_now_ = spinup_omega_dot(state_.time_s + dt);
    update_environment(state_.time_s + dt, dt);
    thrust_prev_ = state_.thrust_N;
    external_prev_ = state_.external_N;
  };
  auto end_step = [&] {
    points_forces();
    points_kick(h, pm_half_.data(), pm_next_.data());
    finish_step(dt);
  };
  auto string_second_half = [&](int s) {
    drift_string(s, dt);
    forces_string(s);
    kick_strings(s, h, len_half_.data(), len_next_.data());
  };
  if (static_cast<long>(state_.x.size()) < params_.omp_min_nodes) {
    // Small rigs: no OpenMP constructs at all (their barriers would cost more than the work).
    for (long step = 0; step < n_steps; ++step) {
      begin_step();
      for (int s = 0; s < n_str; ++s) kick_strings(s, h, len_prev_.data(), len_half_.data());
      middle_of_step();
      for (int s = 0; s < n_str; ++s) string_second_half(s);
      end_step();
    }
  } else {
    // One parallel region for all steps; strings are distributed statically over the threads
    // and every sum over strings is done serially in string order, so results do not depend on
    // the thread count.
#pragma omp parallel
    {
#pragma omp single
      begin_step();
      for (long step = 0; step < n_steps; ++step) {
#pragma omp for schedule(static)
        for (int s = 0; s < n_str; ++s) kick_strings(s, h, len_prev_.data(), len_half_.data());
#pragma omp single
        middle_of_step();
#pragma omp for schedule(static)
        for (int s = 0; s < n_str; ++s) string_second_half(s);
#pragma omp single
        {
          end_step();
          if (step + 1 < n_steps) begin_step();  // three barriers per step
        }
      }
    }
  }
  sync_slaved_nodes();
}

double StringRig::stable_dt_over(double span_s) const {
  double dt = std::numeric_limits<double>::infinity();
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    const Reel& reel = state_.reels[size_t(si.reel)];
    double l = state_.length_m[s];
    if (state_.root_attached[s]) {  // shortest length the reel can reach within the span
      const double v_in =
          std::min({0.0, reel.state().speed_m_per_s, reel.limits().min_speed_m_per_s});
      l = std::max(reel.limits().min_outlet_m, l + v_in * span_s);
    }
    double min_factor = std::numeric_limits<double>::infinity();
    for (int j = 0; j + 1 < si.n_nodes; ++j)
      min_factor = std::min(min_factor, state_.rest_factor[size_t(si.first_node + j)]);
    const double c = std::sqrt(si.EA_N / si.lambda_kg_per_m);  // longitudinal wave speed
    dt = std::min(dt, params_.CFL * l * min_factor / (si.n_nodes - 1) / c);
  }
  return dt;
}

double StringRig::stable_dt() const {
  return stable_dt_over(0.0);
}

long StringRig::advance_to(double t_end_s) {
  if (!std::isfinite(t_end_s)) {
    std::ostringstream os;
    os << "StringRig::advance_to: t_end = " << t_end_s << " is not a finite time";
    throw std::invalid_argument(os.str());
  }
  const double span = t_end_s - state_.time_s;
  if (!(span > 0.0)) return 0;
  const double dt_max = stable_dt_over(span);
  const long n = static_cast<long>(std::ceil(span / dt_max));
  run_steps(n, span / static_cast<double>(n));
  state_.time_s = t_end_s;
  return n;
}

void StringRig::step(double dt_s) {
  if (!(dt_s > 0.0) || !std::isfinite(dt_s)) {
    std::ostringstream os;
    os << "StringRig::step: dt = " << dt_s << " must be a positive finite time step";
    throw std::invalid_argument(os.str());
  }
  run_steps(1, dt_s);
}

// ============================================================================ Table 2 API

int StringRig::reel_index(StringKind kind, int w) const {
  if (w < 0 || w >= params_.Nw) return -1;
  if (kind == StringKind::kMain) return w;
  const int s = kind == StringKind::kAux ? aux_of_tether_[size_t(w)] : extra_of_tether_[size_t(w)];
  return s < 0 ? -1 : strings_[size_t(s)].reel;
}

int StringRig::aux_string(int w) const {
  return (w < 0 || w >= params_.Nw) ? -1 : aux_of_tether_[size_t(w)];
}
int StringRig::extra_string(int w) const {
  return (w < 0 || w >= params_.Nw) ? -1 : extra_of_tether_[size_t(w)];
}

int StringRig::get_tether_tip_direction(int w, Vec3& unit) const {
  unit.setZero();
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  unit = unit_or_zero(state_.point_r[size_t(1 + w)] - state_.point_r[0]);
  return 0;
}

int StringRig::get_tether_root_direction(int w, Vec3& unit) const {
  unit.setZero();
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  if (!state_.root_attached[size_t(w)]) return kReelRejectedDetached;
  const StringInfo& si = strings_[size_t(w)];
  const size_t i = size_t(si.first_node + 1);
  unit = unit_or_zero(Vec3(state_.x[i], state_.y[i], state_.z[i]) - state_.point_r[0]);
  return 0;
}

double StringRig::get_tension(int w) const {
  if (w < 0 || w >= params_.Nw) return kNaN;
  if (!state_.root_attached[size_t(w)]) return 0.0;
  return state_.tension_N[size_t(strings_[size_t(w)].first_node)];
}

double StringRig::get_tip_tension(int w) const {
  if (w < 0 || w >= params_.Nw) return kNaN;
  const StringInfo& si = strings_[size_t(w)];
  return state_.tension_N[size_t(si.first_node + si.n_nodes - 2)];
}

namespace {
double outlet_of(const std::vector<Reel>& reels, int r) {
  if (r < 0) return kNaN;
  const Reel& reel = reels[size_t(r)];
  return reel.state().status == ReelStatus::kDetached ? 0.0 : reel.state().outlet_m;
}
double remaining_of(const std::vector<Reel>& reels, int r) {
  return r < 0 ? kNaN : reels[size_t(r)].remaining_m();
}
}  // namespace

double StringRig::get_tether_outlet_length(int w) const {
  return outlet_of(state_.reels, reel_index(StringKind::kMain, w));
}
double StringRig::get_tether_remaining_length(int w) const {
  return remaining_of(state_.reels, reel_index(StringKind::kMain, w));
}
double StringRig::get_auxtether_outlet_length(int w) const {
  return outlet_of(state_.reels, reel_index(StringKind::kAux, w));
}
double StringRig::get_auxtether_remaining_length(int w) const {
  return remaining_of(state_.reels, reel_index(StringKind::kAux, w));
}
double StringRig::get_extratether_outlet_length(int w) const {
  return outlet_of(state_.reels, reel_index(StringKind::kExtra, w));
}
double StringRig::get_extratether_remaining_length(int w) const {
  return remaining_of(state_.reels, reel_index(StringKind::kExtra, w));
}
double StringRig::get_reel_command_timeremain(int w) const {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? kNaN : state_.reels[size_t(r)].command_time_remaining_s(state_.time_s);
}
int StringRig::get_reel_mode(int w) const {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? kReelRejectedBadIndex : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_auxreel_mode(int w) const {
  const int r = reel_index(StringKind::kAux, w);
  return r < 0 ? kReelRejectedBadIndex : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_extrareel_mode(int w) const {
  const int r = reel_index(StringKind::kExtra, w);
  return r < 0 ? kReelRejectedBadIndex : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_reel_status(int w) const {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? kReelRejectedBadIndex : static_cast<int>(state_.reels[size_t(r)].state().status);
}
bool StringRig::tether_cut(int w) const {
  return w >= 0 && w < params_.Nw && !state_.root_attached[size_t(w)];
}

int StringRig::set_reel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? kReelRejectedBadIndex : state_.reels[size_t(r)].set_speed(state_.time_s, v, t);
}
int StringRig::set_auxreel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kAux, w);
  if (r < 0) return kReelRejectedBadIndex;
  // Table 2: the speed is multiplied by (initial aux length / main length).
  return state_.reels[size_t(r)].set_speed(state_.time_s, v * strings_[size_t(r)].reel_speed_factor,
                                           t);
}
int StringRig::set_extrareel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kExtra, w);
  if (r < 0) return kReelRejectedBadIndex;
  return state_.reels[size_t(r)].set_speed(state_.time_s, v * strings_[size_t(r)].reel_speed_factor,
                                           t);
}
int StringRig::change_tether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? kReelRejectedBadIndex
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}
int StringRig::change_auxtether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kAux, w);
  return r < 0 ? kReelRejectedBadIndex
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}
int StringRig::change_extratether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kExtra, w);
  return r < 0 ? kReelRejectedBadIndex
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}

int StringRig::set_thrust_scalar(int w, double F) {
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  if (!std::isfinite(F)) return kReelRejectedBadValue;
  state_.thrust_scalar_N[size_t(w)] = F;
  state_.thrust_scalar_mode[size_t(w)] = 1;
  return kReelOk;
}

int StringRig::set_thrust_vector(int w, const Vec3& F) {
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  if (!F.allFinite()) return kReelRejectedBadValue;
  state_.thrust_vector_N[size_t(w)] = F;
  state_.thrust_scalar_mode[size_t(w)] = 0;
  return kReelOk;
}

int StringRig::set_additional_force(double dFds) {
  if (!std::isfinite(dFds)) return kReelRejectedBadValue;
  state_.additional_force_N_per_m = dFds;
  return kReelOk;
}

int StringRig::cut_tether(int w) {
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  if (!state_.root_attached[size_t(w)]) return kReelRejectedDetached;
  const StringInfo& si = strings_[size_t(w)];
  state_.root_attached[size_t(w)] = 0;
  // The root node becomes a free end carrying its half cell (it had the spacecraft's velocity).
  const size_t i = size_t(si.first_node);
  state_.mass_kg[i] = si.lambda_kg_per_m * state_.length_m[size_t(w)] * node_weight(0, si.n_nodes);
  state_.reels[size_t(si.reel)].detach();
  state_.electric_dirty = 1;  // the cut tether leaves the circuit
  // The spacecraft no longer feels this root: take its share out of the stored force (the free
  // root node keeps it), so the next half kick does not count it twice.
  state_.point_f[size_t(si.root_point)] -= Vec3(state_.fx[i], state_.fy[i], state_.fz[i]);
  return kReelOk;
}

int StringRig::set_string_temperature(int s, const double* T_K, int n) {
  if (s < 0 || s >= string_count() || T_K == nullptr) return kReelRejectedBadIndex;
  const StringInfo& si = strings_[size_t(s)];
  if (n != si.n_nodes) return kReelRejectedBadIndex;
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(T_K[k]) || !(T_K[k] > 0.0)) return kReelRejectedBadValue;
  for (int k = 0; k < n; ++k) state_.temperature_K[size_t(si.first_node + k)] = T_K[k];
  recompute_rest_factors(s);
  return kReelOk;
}

int StringRig::set_string_potential(int s, const double* V, int n) {
  if (s < 0 || s >= string_count() || V == nullptr) return kReelRejectedBadIndex;
  const StringInfo& si = strings_[size_t(s)];
  if (n != si.n_nodes) return kReelRejectedBadIndex;
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(V[k])) return kReelRejectedBadValue;
  for (int k = 0; k < n; ++k) state_.potential_V[size_t(si.first_node + k)] = V[k];
  return kReelOk;
}

int StringRig::set_gun_CV(double& I_A, double& V_V) {
  if (!std::isfinite(I_A) || !std::isfinite(V_V)) return kReelRejectedBadValue;
  const int code = clamp_gun_command(gun_limits_, &I_A, &V_V);
  state_.gun_current_A = I_A;
  state_.gun_voltage_V = V_V;
  state_.electric_dirty = 1;
  return code;
}

int StringRig::set_resistance(int w, double& R_Ohm) {
  if (w < 0 || w >= params_.Nw) return kReelRejectedBadIndex;
  if (std::isnan(R_Ohm)) return kReelRejectedBadValue;
  const int code = clamp_resistance(params_.max_resistance, &R_Ohm);
  state_.resistance_Ohm[size_t(w)] = R_Ohm;
  state_.electric_dirty = 1;
  return code;
}

double StringRig::get_potdrop(int w) const {
  return (w < 0 || w >= params_.Nw) ? kNaN : state_.potdrop_V[size_t(w)];
}
double StringRig::get_tether_current(int w) const {
  return (w < 0 || w >= params_.Nw) ? kNaN : state_.tether_current_A[size_t(w)];
}
double StringRig::get_resistance(int w) const {
  return (w < 0 || w >= params_.Nw) ? kNaN : state_.resistance_Ohm[size_t(w)];
}

TemperatureStats StringRig::string_temperature_stats(int s) const {
  if (s < 0 || s >= string_count())
    throw std::out_of_range("StringRig::string_temperature_stats: no string " + std::to_string(s));
  const StringInfo& si = strings_[size_t(s)];
  TemperatureStats t;
  t.min_K = std::numeric_limits<double>::infinity();
  t.max_K = -t.min_K;
  for (int k = 0; k < si.n_nodes; ++k) {
    const double T = state_.temperature_K[size_t(si.first_node + k)];
    t.mean_K += T;
    t.min_K = std::min(t.min_K, T);
    t.max_K = std::max(t.max_K, T);
  }
  t.mean_K /= si.n_nodes;
  return t;
}

Vec3 StringRig::coulomb_force_per_length(int s, int k) const {
  const StringInfo& si = strings_.at(size_t(s));
  if (k < 0 || k >= si.n_nodes)
    throw std::out_of_range("StringRig::coulomb_force_per_length: bad node index");
  const size_t i = size_t(si.first_node + k);
  return Vec3(state_.coulomb_fx[i], state_.coulomb_fy[i], state_.coulomb_fz[i]);
}

// ============================================================================ diagnostics

Vec3 StringRig::node_position(int s, int k) const {
  const StringInfo& si = strings_.at(size_t(s));
  if (k < 0 || k >= si.n_nodes) throw std::out_of_range("StringRig::node_position: bad node index");
  const size_t i = size_t(si.first_node + k);
  return Vec3(state_.x[i], state_.y[i], state_.z[i]) + state_.origin_offset_m;
}

Vec3 StringRig::node_velocity(int s, int k) const {
  const StringInfo& si = strings_.at(size_t(s));
  if (k < 0 || k >= si.n_nodes) throw std::out_of_range("StringRig::node_velocity: bad node index");
  const size_t i = size_t(si.first_node + k);
  return Vec3(state_.vx[i], state_.vy[i], state_.vz[i]);
}

namespace {
// Calls fn(mass, r, v) for every mass of the rig: free nodes and points.
template <class Fn>
void for_each_mass(const StringRigState& st, const std::vector<StringInfo>& strings,
                   const std::vector<double>& point_masses, Fn&& fn) {
  for (size_t s = 0; s < strings.size(); ++s) {
    const StringInfo& si = strings[s];
    const int k0 = st.root_attached[s] ? 1 : 0;
    for (int k = k0; k < si.n_nodes - 1; ++k) {
      const size_t i = size_t(si.first_node + k);
      fn(st.mass_kg[i], Vec3(st.x[i], st.y[i], st.z[i]), Vec3(st.vx[i], st.vy[i], st.vz[i]));
    }
  }
  for (size_t p = 0; p < st.point_r.size(); ++p) fn(point_masses[p], st.point_r[p], st.point_v[p]);
}
}  // namespace

double StringRig::total_mass() const {
  std::vector<double> pm(state_.point_r.size());
  compute_point_masses(state_.length_m.data(), pm.data());
  double m = 0.0;
  for_each_mass(state_, strings_, pm, [&](double mi, const Vec3&, const Vec3&) { m += mi; });
  return m;
}

Vec3 StringRig::total_momentum() const {
  std::vector<double> pm(state_.point_r.size());
  compute_point_masses(state_.length_m.data(), pm.data());
  Vec3 p = Vec3::Zero();
  for_each_mass(state_, strings_, pm, [&](double mi, const Vec3&, const Vec3& v) { p += mi * v; });
  return p;
}

Vec3 StringRig::centre_of_mass() const {
  std::vector<double> pm(state_.point_r.size());
  compute_point_masses(state_.length_m.data(), pm.data());
  double m = 0.0;
  Vec3 c = Vec3::Zero();
  for_each_mass(state_, strings_, pm, [&](double mi, const Vec3& r, const Vec3&) {
    m += mi;
    c += mi * r;
  });
  return c / m + state_.origin_offset_m;
}

Vec3 StringRig::angular_momentum_cm() const {
  std::vector<double> pm(state_.point_r.size());
  compute_point_masses(state_.length_m.data(), pm.data());
  double m = 0.0;
  Vec3 c = Vec3::Zero(), p = Vec3::Zero();
  for_each_mass(state_, strings_, pm, [&](double mi, const Vec3& r, const Vec3& v) {
    m += mi;
    c += mi * r;
    p += mi * v;
  });
  c /= m;
  const Vec3 vc = p / m;
  Vec3 L = Vec3::Zero();
  for_each_mass(state_, strings_, pm,
                [&](double mi, const Vec3& r, const Vec3& v) { L += mi * (r - c).cross(v - vc); });
  return L;
}

double StringRig::kinetic_energy() const {
  std::vector<double> pm(state_.point_r.size());
  compute_point_masses(state_.length_m.data(), pm.data());
  double e = 0.0;
  for_each_mass(state_, strings_, pm,
                [&](double mi, const Vec3&, const Vec3& v) { e += 0.5 * mi * v.squaredNorm(); });
  return e;
}

double StringRig::elastic_energy() const {
  double e = 0.0;
  for (size_t s = 0; s < strings_.size(); ++s) {
    const StringInfo& si = strings_[s];
    const double ds = state_.length_m[s] / (si.n_nodes - 1);
    for (int j = 0; j + 1 < si.n_nodes; ++j) {
      const size_t i = size_t(si.first_node + j);
      const double dx = state_.x[i + 1] - state_.x[i], dy = state_.y[i + 1] - state_.y[i],
                   dz = state_.z[i + 1] - state_.z[i];
      const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
      const double rest = ds * state_.rest_factor[i];
      if (len > rest) e += 0.5 * si.EA_N * rest * (len / rest - 1.0) * (len / rest - 1.0);
    }
  }
  return e;
}

RigObservables StringRig::observables() const {
  const StringRigState& st = state_;
  RigObservables o;
  o.time_s = st.time_s;
  o.delta_v_m_per_s = st.impulse_thrust_Ns / total_mass();
  o.thrust_N = st.thrust_N;
  o.spin_period_s = st.spin_period_s;
  const int w0 = st.phase_tether;
  const Vec3 r = st.point_r[size_t(1 + w0)] - st.point_r[0];
  const Vec3 v = st.point_v[size_t(1 + w0)] - st.point_v[0];
  const double rho2 = r.y() * r.y() + r.z() * r.z();
  o.spin_rate_rad_per_s = rho2 > 0.0 ? r.cross(v).x() / rho2 : 0.0;
  for (int w = 0; w < params_.Nw; ++w) {
    o.tip_position_m.push_back(st.point_r[size_t(1 + w)] - st.point_r[0]);
    o.root_tension_N.push_back(get_tension(w));
    o.tip_tension_N.push_back(get_tip_tension(w));
  }
  for (const Reel& reel : st.reels) {
    o.reel_outlet_m.push_back(reel.state().outlet_m);
    o.reel_speed_m_per_s.push_back(reel.state().speed_m_per_s);
    o.reel_remaining_m.push_back(reel.remaining_m());
    o.reel_mode.push_back(static_cast<int>(reel.state().mode));
    o.reel_status.push_back(static_cast<int>(reel.state().status));
  }
  o.sc_attitude = st.sc_attitude;
  const Mat3 R = st.sc_attitude.toRotationMatrix();
  o.sc_omega_rad_per_s = R * (R.transpose() * st.sc_angmom_Nms).cwiseQuotient(sc_inertia_);
  o.sc_potential_V = st.sc_potential_V;
  o.gun_current_A = st.gun_current_A;
  o.gun_voltage_V = st.gun_voltage_V;
  o.plasma_density_m3 = wind_now_.density_m3;
  o.potdrop_V = st.potdrop_V;
  o.tether_current_A = st.tether_current_A;
  for (int w = 0; w < params_.Nw; ++w) {
    const TemperatureStats t = string_temperature_stats(w);
    o.temperature_mean_K.push_back(t.mean_K);
    o.temperature_min_K.push_back(t.min_K);
    o.temperature_max_K.push_back(t.max_K);
  }
  return o;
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
