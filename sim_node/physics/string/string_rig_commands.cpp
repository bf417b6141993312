// StringRig, the Table 2 interface: reads (directions, tensions, reel lengths and modes),
// commands (reels, thrusters, additional force, cut, gun, potentiometers), the thermal and
// electric hooks, and the observables and diagnostics (masses, momenta, energies).
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "physics/string/string_rig.hpp"
#include "physics/string/string_rig_internal.hpp"

namespace ves {

using string_rig_internal::node_weight;
using string_rig_internal::unit_or_zero;

namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The code for a reel that reel_index did not find: main tether w does not exist, or Remote Unit
// w has no aux/extra reel.
int missing_reel_code(int w, int nw) {
  return (w < 0 || w >= nw) ? command_code::kBadIndex : command_code::kUnavailable;
}

}  // namespace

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
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (remote_unit_lost(w)) return command_code::kUnavailable;
  unit = unit_or_zero(state_.point_r[size_t(1 + w)] - state_.point_r[0]);
  return command_code::kOk;
}

int StringRig::get_tether_root_direction(int w, Vec3& unit) const {
  unit.setZero();
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (!state_.root_attached[size_t(w)]) return command_code::kUnavailable;
  const StringInfo& si = strings_[size_t(w)];
  const size_t i = size_t(si.first_node + 1);
  unit = unit_or_zero(Vec3(state_.x[i], state_.y[i], state_.z[i]) - state_.point_r[0]);
  return command_code::kOk;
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
  // Cut beyond the root: what is still out is the inner part.
  if (w >= 0 && w < params_.Nw && state_.root_attached[size_t(w)] && cut_segment(w) >= 0)
    return cut_position_m(w);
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
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_auxreel_mode(int w) const {
  const int r = reel_index(StringKind::kAux, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_extrareel_mode(int w) const {
  const int r = reel_index(StringKind::kExtra, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : static_cast<int>(state_.reels[size_t(r)].state().mode);
}
int StringRig::get_reel_status(int w) const {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : static_cast<int>(state_.reels[size_t(r)].state().status);
}
bool StringRig::tether_cut(int w) const {
  return w >= 0 && w < params_.Nw && (!state_.root_attached[size_t(w)] || cut_segment(w) >= 0);
}

int StringRig::cut_segment(int w) const {
  const StringInfo& si = strings_[size_t(w)];
  for (int j = 0; j + 1 < si.n_nodes; ++j)
    if (state_.segment_ea_factor[size_t(si.first_node + j)] == 0.0) return j;
  return -1;
}

double StringRig::cut_position_m(int w) const {
  if (w < 0 || w >= params_.Nw) return kNaN;
  if (!state_.root_attached[size_t(w)]) return 0.0;
  const int j = cut_segment(w);
  if (j < 0) return kNaN;
  return state_.length_m[size_t(w)] * j / (strings_[size_t(w)].n_nodes - 1);
}

bool StringRig::remote_unit_lost(int w) const {
  return w >= 0 && w < params_.Nw && cut_segment(w) == strings_[size_t(w)].n_nodes - 2;
}

int StringRig::cut_segment_at(int w, int j) {
  if (tether_cut(w)) return command_code::kUnavailable;
  const StringInfo& si = strings_[size_t(w)];
  const size_t i = size_t(si.first_node + j);
  state_.segment_ea_factor[i] = 0.0;
  // The stored forces (used by the next half kick) still hold the segment's tension: take it
  // out of both ends, so that no impulse crosses the cut (as cut_tether does at the root).
  const Vec3 d(state_.x[i + 1] - state_.x[i], state_.y[i + 1] - state_.y[i],
               state_.z[i + 1] - state_.z[i]);
  const Vec3 g = d.norm() > 0.0 ? Vec3(state_.tension_N[i] / d.norm() * d) : Vec3::Zero();
  state_.fx[i] -= g.x(), state_.fy[i] -= g.y(), state_.fz[i] -= g.z();
  state_.fx[i + 1] += g.x(), state_.fy[i + 1] += g.y(), state_.fz[i + 1] += g.z();
  if (j + 2 == si.n_nodes) state_.point_f[size_t(si.tip_point)] += g;  // the tip is the point's
  state_.tension_N[i] = 0.0;
  state_.reels[size_t(strings_[size_t(w)].reel)].detach();
  state_.electric_dirty = 1;  // the outer part leaves the circuit
  return command_code::kOk;
}

int StringRig::cut_tether_at(int w, double s_m) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  const StringInfo& si = strings_[size_t(w)];
  const double l = state_.length_m[size_t(w)];
  if (!std::isfinite(s_m) || s_m >= l) return command_code::kInvalid;
  if (s_m <= 0.0) return cut_tether(w);
  // The segment starting at the node nearest to s (node j lies at j l / (n - 1) from the root).
  const double ds = l / (si.n_nodes - 1);
  const int j = std::clamp(static_cast<int>(std::lround(s_m / ds)), 1, std::max(1, si.n_nodes - 3));
  return cut_segment_at(w, j);
}

int StringRig::lose_remote_unit(int w) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  return cut_segment_at(w, strings_[size_t(w)].n_nodes - 2);
}

int StringRig::scale_tether_ea(int w, double factor) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (!(factor > 0.0 && factor <= 1.0)) return command_code::kInvalid;
  const StringInfo& si = strings_[size_t(w)];
  for (int j = 0; j + 1 < si.n_nodes; ++j)
    state_.segment_ea_factor[size_t(si.first_node + j)] *= factor;
  return command_code::kOk;
}

int StringRig::set_reel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : state_.reels[size_t(r)].set_speed(state_.time_s, v, t);
}
int StringRig::set_auxreel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kAux, w);
  if (r < 0) return missing_reel_code(w, params_.Nw);
  // Table 2: the speed is multiplied by (initial aux length / main length).
  return state_.reels[size_t(r)].set_speed(state_.time_s, v * strings_[size_t(r)].reel_speed_factor,
                                           t);
}
int StringRig::set_extrareel_speed(int w, double v, double t) {
  const int r = reel_index(StringKind::kExtra, w);
  if (r < 0) return missing_reel_code(w, params_.Nw);
  return state_.reels[size_t(r)].set_speed(state_.time_s, v * strings_[size_t(r)].reel_speed_factor,
                                           t);
}
int StringRig::change_tether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kMain, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}
int StringRig::change_auxtether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kAux, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}
int StringRig::change_extratether_length(int w, double dL, double t) {
  const int r = reel_index(StringKind::kExtra, w);
  return r < 0 ? missing_reel_code(w, params_.Nw)
               : state_.reels[size_t(r)].change_length(state_.time_s, dL, t);
}

int StringRig::set_thrust_scalar(int w, double F) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (!std::isfinite(F)) return command_code::kInvalid;
  state_.thrust_scalar_N[size_t(w)] = F;
  state_.thrust_scalar_mode[size_t(w)] = 1;
  return command_code::kOk;
}

int StringRig::set_thrust_vector(int w, const Vec3& F) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (!F.allFinite()) return command_code::kInvalid;
  state_.thrust_vector_N[size_t(w)] = F;
  state_.thrust_scalar_mode[size_t(w)] = 0;
  return command_code::kOk;
}

int StringRig::set_additional_force(double dFds) {
  if (!std::isfinite(dFds)) return command_code::kInvalid;
  state_.additional_force_N_per_m = dFds;
  return command_code::kOk;
}

int StringRig::cut_tether(int w) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (!state_.root_attached[size_t(w)]) return command_code::kUnavailable;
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
  return command_code::kOk;
}

int StringRig::set_reel_fault(int w, const ReelFault& fault, bool restoring) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  state_.reels[size_t(strings_[size_t(w)].reel)].set_fault(state_.time_s, fault, restoring);
  return command_code::kOk;
}

int StringRig::set_string_temperature(int s, const double* T_K, int n) {
  if (s < 0 || s >= string_count()) return command_code::kBadIndex;
  if (T_K == nullptr) return command_code::kInvalid;
  const StringInfo& si = strings_[size_t(s)];
  if (n != si.n_nodes) return command_code::kInvalid;
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(T_K[k]) || !(T_K[k] > 0.0)) return command_code::kInvalid;
  for (int k = 0; k < n; ++k) state_.temperature_K[size_t(si.first_node + k)] = T_K[k];
  recompute_rest_factors(s);
  return command_code::kOk;
}

int StringRig::set_string_potential(int s, const double* V, int n) {
  if (s < 0 || s >= string_count()) return command_code::kBadIndex;
  if (V == nullptr) return command_code::kInvalid;
  const StringInfo& si = strings_[size_t(s)];
  if (n != si.n_nodes) return command_code::kInvalid;
  for (int k = 0; k < n; ++k)
    if (!std::isfinite(V[k])) return command_code::kInvalid;
  for (int k = 0; k < n; ++k) state_.potential_V[size_t(si.first_node + k)] = V[k];
  return command_code::kOk;
}

void StringRig::set_hardware_faults(const HardwareFaults& faults, bool restoring) {
  const size_t nw = size_t(params_.Nw);
  if ((!faults.potentiometer.empty() && faults.potentiometer.size() != nw) ||
      (!faults.thruster.empty() && faults.thruster.size() != nw))
    throw std::invalid_argument("StringRig::set_hardware_faults: need one entry per tether");
  faults_ = faults;
  if (!restoring) state_.electric_dirty = 1;
}

namespace {
// The limits of a degraded gun.
ElectronGunLimits degraded_gun(ElectronGunLimits l, const GunFault& f) {
  l.max_current_A *= f.current_factor;
  l.max_voltage_V *= f.voltage_factor;
  l.max_power_W *= f.power_factor;
  return l;
}
}  // namespace

void StringRig::effective_gun(double& I_A, double& V_V) const {
  const GunFault& f = faults_.gun;
  if (f.off) {
    I_A = V_V = 0.0;
  } else if (f.stuck) {
    I_A = f.stuck_current_A, V_V = f.stuck_voltage_V;
  } else {
    I_A = state_.gun_current_A, V_V = state_.gun_voltage_V;
    if (f.current_factor != 1.0 || f.voltage_factor != 1.0 || f.power_factor != 1.0)
      clamp_gun_command(degraded_gun(gun_limits_, f), &I_A, &V_V);
  }
}

double StringRig::effective_resistance(int w) const {
  if (w < 0 || w >= params_.Nw) return kNaN;
  if (faults_.potentiometer.empty()) return state_.resistance_Ohm[size_t(w)];
  const PotentiometerFault& f = faults_.potentiometer[size_t(w)];
  switch (f.mode) {
    case PotentiometerFaultMode::kOpen:
      return std::numeric_limits<double>::infinity();
    case PotentiometerFaultMode::kShort:
      return 0.0;
    case PotentiometerFaultMode::kStuck:
      return f.stuck_Ohm;
    default:
      return state_.resistance_Ohm[size_t(w)];
  }
}

int StringRig::set_gun_CV(double& I_A, double& V_V) {
  if (!std::isfinite(I_A) || !std::isfinite(V_V)) return command_code::kInvalid;
  // An off or stuck gun takes the command (its controller does not know); a degraded one
  // clamps to its lower limits.
  const int code = clamp_gun_command(degraded_gun(gun_limits_, faults_.gun), &I_A, &V_V);
  state_.gun_current_A = I_A;
  state_.gun_voltage_V = V_V;
  state_.electric_dirty = 1;
  return code;
}

int StringRig::set_resistance(int w, double& R_Ohm) {
  if (w < 0 || w >= params_.Nw) return command_code::kBadIndex;
  if (std::isnan(R_Ohm)) return command_code::kInvalid;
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

double StringRig::point_mass(int p) const {
  std::vector<double> m(state_.point_base_mass_kg.size());
  compute_point_masses(state_.length_m.data(), m.data());
  return m.at(size_t(p));
}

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
  o.sc_omega_rad_per_s = sc_inertia_.omega_world(st.sc_attitude, st.sc_angmom_Nms);
  o.sc_potential_V = st.sc_potential_V;
  effective_gun(o.gun_current_A, o.gun_voltage_V);  // the beam as it is (faults included)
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

}  // namespace ves
