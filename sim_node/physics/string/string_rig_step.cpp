// StringRig, time stepping: velocity Verlet in momentum form (kicks, drifts, reels, point
// masses), the string and point forces (with the wind's E-sail coefficients, set_wind), the
// spacecraft attitude, the spin phase and the CFL step. Everything run_steps calls per step or
// per point stays in this one translation unit, so the compiler sees (and may inline) it all.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "physics/electric/esail_force.hpp"
#include "physics/string/string_rig.hpp"
#include "physics/string/string_rig_internal.hpp"

namespace ves {

using string_rig_internal::kPi;
using string_rig_internal::node_weight;
using string_rig_internal::unit_or_zero;

namespace {

constexpr std::int64_t kRecentreEvery = 1024;  // steps between floating-origin moves

// The force kernel of one string of n points (the cost of the explicit scheme): per segment j
// (points j, j+1) the tension (elastic + damping, tethers cannot push) and half the E-sail force
// of Janhunen's formula (esail_force.hpp), dF/ds = K (V - V1)_+ v_perp with v_perp = v - (v.e) e,
// evaluated algebraically without |v_perp|; then per point the tension of the outer segment
// minus that of the inner one plus the E-sail halves of both. Branch-free loops over restrict
// pointers: GCC vectorises both (-fopt-info-vec). Built twice (AVX2 and baseline x86-64, chosen
// at load time): IEEE operations element by element with no contraction, so both give the same
// bits.
__attribute__((target_clones("avx2", "default"))) void segment_and_node_forces(
    int n, const double* __restrict x, const double* __restrict y, const double* __restrict z,
    const double* __restrict vx, const double* __restrict vy, const double* __restrict vz,
    const double* __restrict rest_factor, const double* __restrict ea_factor,
    const double* __restrict pot, double ds, double EA, double cd, double K, double V1, double vwx,
    double vwy, double vwz, double* __restrict tension, double* __restrict gx,
    double* __restrict gy, double* __restrict gz, double* __restrict ex, double* __restrict ey,
    double* __restrict ez, double* __restrict fx, double* __restrict fy, double* __restrict fz) {
  for (int j = 0; j + 1 < n; ++j) {
    const double dx = x[j + 1] - x[j], dy = y[j + 1] - y[j], dz = z[j + 1] - z[j];
    const double len = std::sqrt(dx * dx + dy * dy + dz * dz);
    const double inv_len = 1.0 / std::max(len, 1e-300);
    const double rest = ds * rest_factor[j];
    const double rate =
        (dx * (vx[j + 1] - vx[j]) + dy * (vy[j + 1] - vy[j]) + dz * (vz[j + 1] - vz[j])) * inv_len;
    const double taut = len > rest ? 1.0 : 0.0;
    // A strand break lowers EA and the damping with it; a cut segment carries nothing.
    const double T = ea_factor[j] * taut * std::max(0.0, EA * (len / rest - 1.0) + cd * rate);
    tension[j] = T;
    const double g = T * inv_len;
    gx[j] = g * dx, gy[j] = g * dy, gz[j] = g * dz;
    const double excess = std::max(0.0, 0.5 * (pot[j] + pot[j + 1]) - V1);
    const double c = 0.5 * K * excess * len;
    const double vd = (vwx * dx + vwy * dy + vwz * dz) * inv_len * inv_len;
    ex[j] = c * (vwx - vd * dx), ey[j] = c * (vwy - vd * dy), ez[j] = c * (vwz - vd * dz);
  }
  fx[0] = gx[0] + ex[0], fy[0] = gy[0] + ey[0], fz[0] = gz[0] + ez[0];
  for (int k = 1; k < n - 1; ++k) {
    fx[k] = (gx[k] - gx[k - 1]) + (ex[k] + ex[k - 1]);
    fy[k] = (gy[k] - gy[k - 1]) + (ey[k] + ey[k - 1]);
    fz[k] = (gz[k] - gz[k - 1]) + (ez[k] + ez[k - 1]);
  }
  fx[n - 1] = -gx[n - 2] + ex[n - 2], fy[n - 1] = -gy[n - 2] + ey[n - 2],
         fz[n - 1] = -gz[n - 2] + ez[n - 2];
}

// Half kick of the free points k0 .. k1-1 without reeling: v += (h / m) f (velocity Verlet).
__attribute__((target_clones("avx2", "default"))) void half_kick(
    int k0, int k1, double h, const double* __restrict m, const double* __restrict fx,
    const double* __restrict fy, const double* __restrict fz, double* __restrict vx,
    double* __restrict vy, double* __restrict vz) {
  for (int k = k0; k < k1; ++k) {
    const double hm = h / m[k];
    vx[k] += hm * fx[k];
    vy[k] += hm * fy[k];
    vz[k] += hm * fz[k];
  }
}

// Drift of the free points k0 .. k1-1: r += dt v.
__attribute__((target_clones("avx2", "default"))) void drift(
    int k0, int k1, double dt, const double* __restrict vx, const double* __restrict vy,
    const double* __restrict vz, double* __restrict x, double* __restrict y, double* __restrict z) {
  for (int k = k0; k < k1; ++k) {
    x[k] += dt * vx[k];
    y[k] += dt * vy[k];
    z[k] += dt * vz[k];
  }
}

}  // namespace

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

// Copies the positions and velocities of the points holding string s's ends onto its end nodes.
void StringRig::sync_string_ends(int s) {
  StringRigState& st = state_;
  const StringInfo& si = strings_[size_t(s)];
  auto copy = [&](size_t i, int p) {
    const Vec3& r = st.point_r[size_t(p)];
    const Vec3& v = st.point_v[size_t(p)];
    st.x[i] = r.x(), st.y[i] = r.y(), st.z[i] = r.z();
    st.vx[i] = v.x(), st.vy[i] = v.y(), st.vz[i] = v.z();
  };
  if (st.root_attached[size_t(s)]) copy(size_t(si.first_node), si.root_point);
  copy(size_t(si.first_node + si.n_nodes - 1), si.tip_point);
}

void StringRig::sync_slaved_nodes() {
  for (int s = 0; s < string_count(); ++s) sync_string_ends(s);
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

// Moves string s's reel over the two half steps of [t, t + dt] (exactly) and records its
// deployed lengths at t, t + dt/2 and t + dt. Strings have a reel each: independent per string.
void StringRig::advance_reel(int s, double dt) {
  StringRigState& st = state_;
  const double h = 0.5 * dt;
  len_prev_[size_t(s)] = st.length_m[size_t(s)];
  Reel& reel = st.reels[size_t(strings_[size_t(s)].reel)];
  if (!st.root_attached[size_t(s)] || reel.state().status == ReelStatus::kDetached) {
    len_half_[size_t(s)] = len_next_[size_t(s)] = st.length_m[size_t(s)];
    return;
  }
  reel.advance(st.time_s, h);
  len_half_[size_t(s)] = reel.state().outlet_m;
  reel.advance(st.time_s + h, h);
  len_next_[size_t(s)] = reel.state().outlet_m;
  st.length_m[size_t(s)] = len_next_[size_t(s)];
}

// Point masses at the three lengths of the step (after advance_reel of every string).
void StringRig::step_point_masses() {
  compute_point_masses(len_prev_.data(), pm_prev_.data());
  // Without reeling the three length sets are equal, and so (bitwise) are their point masses.
  if (std::equal(len_prev_.begin(), len_prev_.end(), len_half_.begin()) &&
      std::equal(len_prev_.begin(), len_prev_.end(), len_next_.begin())) {
    pm_half_ = pm_prev_;
    pm_next_ = pm_prev_;
    return;
  }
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
    half_kick(k0, k1, h, m, fx, fy, fz, vx, vy, vz);  // no reeling: plain velocity Verlet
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
  drift(k0, n - 1, dt, vx, vy, vz, x, y, z);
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
  const double* ea_factor = st.segment_ea_factor.data() + off;
  const double ds = st.length_m[size_t(s)] / (n - 1);  // segment length in material [m]
  const double EA = si.EA_N, cd = si.damping_N_s_per_m;
  // Tension and E-sail forces per segment (to scratch) and per node: segment_and_node_forces.
  const double vwx = wind_now_.velocity_m_per_s.x(), vwy = wind_now_.velocity_m_per_s.y(),
               vwz = wind_now_.velocity_m_per_s.z();
  const double* pot = st.potential_V.data() + off;
  double* gx = seg_x_.data() + off;
  double* gy = seg_y_.data() + off;
  double* gz = seg_z_.data() + off;
  double* ex = seg_ex_.data() + off;
  double* ey = seg_ey_.data() + off;
  double* ez = seg_ez_.data() + off;
  const double K = esail_coefficient_;
  segment_and_node_forces(n, x, y, z, vx, vy, vz, rest_factor, ea_factor, pot, ds, EA, cd, K,
                          esail_v1_, vwx, vwy, vwz, tension, gx, gy, gz, ex, ey, ez, fx, fy, fz);
  tension[n - 1] = 0.0;
  // E-sail thrust of the string: the segment sum in segment order, one accumulator per axis.
  double tx = 0.0, ty = 0.0, tz = 0.0;
  if (K > 0.0)
    for (int j = 0; j + 1 < n; ++j) tx += 2.0 * ex[j], ty += 2.0 * ey[j], tz += 2.0 * ez[j];
  Vec3 thrust(tx, ty, tz);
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
    const ThrusterFault* fault = faults_.thruster.empty() ? nullptr : &faults_.thruster[size_t(w)];
    if (st.thrust_scalar_mode[size_t(w)] || (fault && fault->stuck_on)) {
      const Vec3 d = unit_or_zero(st.point_r[size_t(1 + w)] - st.point_r[0]);
      const double F_N =
          fault && fault->stuck_on ? fault->stuck_thrust_N : st.thrust_scalar_N[size_t(w)];
      F = F_N * unit_or_zero(spin_axis_now_.cross(d));
    }
    if (fault && !fault->stuck_on) F = fault->off ? Vec3::Zero() : Vec3(fault->thrust_factor * F);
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
  // tethers attached on the surface; L += tau dt/2, torque-free rotation over dt (exact for an
  // isotropic body, else the principal-axis splitting of spacecraft_inertia.hpp), L += tau dt/2.
  st.sc_angmom_Nms += h * st.sc_torque_Nm;
  st.sc_attitude = sc_inertia_.rotate_free(st.sc_attitude, st.sc_angmom_Nms, dt);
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
  // Per string, first half of the step: its reel, its end nodes onto their points, half kick.
  auto string_first_half = [&](int s) {
    advance_reel(s, dt);
    sync_string_ends(s);
    kick_strings(s, h, len_prev_.data(), len_half_.data());
  };
  // The serial parts of one step (points, bookkeeping, environment updates).
  auto middle_of_step = [&] {
    step_point_masses();
    points_kick(h, pm_prev_.data(), pm_half_.data());
    for (size_t p = 0; p < state_.point_r.size(); ++p) state_.point_r[p] += dt * state_.point_v[p];
    set_wind(wind_->sample(state_.time_s + dt));
    omega_dot_now_ = spinup_omega_dot(state_.time_s + dt);
    update_environment(state_.time_s + dt, dt);
    thrust_prev_ = state_.thrust_N;
    external_prev_ = state_.external_N;
  };
  auto string_second_half = [&](int s) {
    drift_string(s, dt);
    forces_string(s);
    kick_strings(s, h, len_half_.data(), len_next_.data());
  };
  auto end_step = [&] {
    points_forces();
    points_kick(h, pm_half_.data(), pm_next_.data());
    finish_step(dt);
  };
  if (static_cast<long>(state_.x.size()) < params_.omp_min_nodes) {
    // Small rigs: no OpenMP constructs at all (their barriers would cost more than the work).
    for (long step = 0; step < n_steps; ++step) {
      for (int s = 0; s < n_str; ++s) string_first_half(s);
      middle_of_step();
      for (int s = 0; s < n_str; ++s) string_second_half(s);
      end_step();
    }
  } else {
    // One parallel region for all steps; strings are distributed statically over the threads
    // (contiguous blocks of tethers) and every sum over strings is done serially in string
    // order, so results do not depend on the thread count. Four barriers per step: the serial
    // parts need every string's first (second) half done, and the strings need them.
#pragma omp parallel
    for (long step = 0; step < n_steps; ++step) {
#pragma omp for schedule(static)
      for (int s = 0; s < n_str; ++s) string_first_half(s);
#pragma omp single
      middle_of_step();
#pragma omp for schedule(static)
      for (int s = 0; s < n_str; ++s) string_second_half(s);
#pragma omp single
      end_step();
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

}  // namespace ves
