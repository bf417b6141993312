#include "string_rig_checkpoint.hpp"

#include <cstdint>
#include <string>
#include <vector>

namespace ves::app {
namespace {

std::vector<double> flat(const std::vector<Vec3>& v) {
  std::vector<double> out;
  out.reserve(3 * v.size());
  for (const Vec3& x : v) out.insert(out.end(), {x.x(), x.y(), x.z()});
  return out;
}

void unflat(const std::vector<double>& a, std::vector<Vec3>& out) {
  for (std::size_t i = 0; i < out.size(); ++i) out[i] = Vec3(a[3 * i], a[3 * i + 1], a[3 * i + 2]);
}

// Scalars of the state, in one array each of doubles and of integers (the order is the format).
std::vector<double> scalar_doubles(const StringRigState& s) {
  return {s.time_s,
          s.additional_force_N_per_m,
          s.spin_phase_rad,
          s.revolution_mark_rad,
          s.last_revolution_s,
          s.spin_period_s,
          s.gun_current_A,
          s.gun_voltage_V,
          s.sc_potential_V,
          s.gun_escaping_A,
          s.collected_A,
          s.next_electric_s,
          s.last_thermal_s,
          s.next_thermal_s,
          s.next_coulomb_s};
}

void set_scalar_doubles(const std::vector<double>& d, StringRigState& s) {
  std::size_t i = 0;
  for (double* p :
       {&s.time_s, &s.additional_force_N_per_m, &s.spin_phase_rad, &s.revolution_mark_rad,
        &s.last_revolution_s, &s.spin_period_s, &s.gun_current_A, &s.gun_voltage_V,
        &s.sc_potential_V, &s.gun_escaping_A, &s.collected_A, &s.next_electric_s, &s.last_thermal_s,
        &s.next_thermal_s, &s.next_coulomb_s})
    *p = d[i++];
}

std::vector<double> vectors3(const StringRigState& s) {
  const Quat& q = s.sc_attitude;
  return {s.origin_offset_m.x(),
          s.origin_offset_m.y(),
          s.origin_offset_m.z(),
          s.impulse_thrust_Ns.x(),
          s.impulse_thrust_Ns.y(),
          s.impulse_thrust_Ns.z(),
          s.impulse_total_Ns.x(),
          s.impulse_total_Ns.y(),
          s.impulse_total_Ns.z(),
          s.thrust_N.x(),
          s.thrust_N.y(),
          s.thrust_N.z(),
          s.external_N.x(),
          s.external_N.y(),
          s.external_N.z(),
          s.sc_angmom_Nms.x(),
          s.sc_angmom_Nms.y(),
          s.sc_angmom_Nms.z(),
          s.sc_torque_Nm.x(),
          s.sc_torque_Nm.y(),
          s.sc_torque_Nm.z(),
          q.w(),
          q.x(),
          q.y(),
          q.z()};
}

void set_vectors3(const std::vector<double>& d, StringRigState& s) {
  std::size_t i = 0;
  for (Vec3* v : {&s.origin_offset_m, &s.impulse_thrust_Ns, &s.impulse_total_Ns, &s.thrust_N,
                  &s.external_N, &s.sc_angmom_Nms, &s.sc_torque_Nm}) {
    *v = Vec3(d[i], d[i + 1], d[i + 2]);
    i += 3;
  }
  s.sc_attitude = Quat(d[i], d[i + 1], d[i + 2], d[i + 3]);  // w, x, y, z
}

// Per reel: limits, then the state (the ReelState layout), as doubles; modes as integers.
constexpr std::size_t kReelDoubles = 5 + 2 + 12;
constexpr std::size_t kReelInts = 5;

}  // namespace

// The per-node, per-string, per-tether and per-point double arrays of the state, in the order
// of the format. They go into one variable (with their sizes in another): every variable of an
// HDF5 file costs about a millisecond to write, so few large ones keep a checkpoint cheap.
template <typename State, typename Vector>
std::vector<Vector*> double_arrays(State& s) {
  return {&s.x,
          &s.y,
          &s.z,
          &s.vx,
          &s.vy,
          &s.vz,
          &s.fx,
          &s.fy,
          &s.fz,
          &s.mass_kg,
          &s.tension_N,
          &s.rest_factor,
          &s.temperature_K,
          &s.potential_V,
          &s.length_m,
          &s.point_base_mass_kg,
          &s.thrust_scalar_N,
          &s.resistance_Ohm,
          &s.tether_current_A,
          &s.potdrop_V,
          &s.coulomb_fx,
          &s.coulomb_fy,
          &s.coulomb_fz};
}
template <typename State, typename Vector>
std::vector<Vector*> point_arrays(State& s) {
  return {&s.point_r, &s.point_v, &s.point_f, &s.thrust_vector_N};
}

void put_rig_state(io::StateFileWriter& w, const StringRigState& s) {
  w.put_doubles("rig.scalars", scalar_doubles(s));
  w.put_doubles("rig.vectors", vectors3(s));
  std::vector<double> flat_values;
  std::vector<std::int64_t> sizes;
  for (const std::vector<double>* a :
       double_arrays<const StringRigState, const std::vector<double>>(s)) {
    flat_values.insert(flat_values.end(), a->begin(), a->end());
    sizes.push_back(static_cast<std::int64_t>(a->size()));
  }
  for (const std::vector<Vec3>* a :
       point_arrays<const StringRigState, const std::vector<Vec3>>(s)) {
    const std::vector<double> f = flat(*a);
    flat_values.insert(flat_values.end(), f.begin(), f.end());
    sizes.push_back(static_cast<std::int64_t>(f.size()));
  }
  w.put_doubles("rig.arrays", flat_values);
  // Integers: step count, phase tether, electric_dirty, then the char arrays, then the sizes.
  std::vector<std::int64_t> ints = {s.step_count, s.phase_tether, s.electric_dirty};
  for (const std::vector<char>* a : {&s.root_attached, &s.thrust_scalar_mode}) {
    ints.insert(ints.end(), a->begin(), a->end());
    sizes.push_back(static_cast<std::int64_t>(a->size()));
  }
  w.put_int64s("rig.ints", ints);
  w.put_int64s("rig.array_sizes", sizes);

  std::vector<double> reel_d;
  std::vector<std::int64_t> reel_i;
  for (const Reel& reel : s.reels) {
    const ReelLimits& l = reel.limits();
    const ReelState& r = reel.state();
    reel_d.insert(reel_d.end(), {l.min_speed_m_per_s, l.max_speed_m_per_s, l.max_acc_m_per_s2,
                                 l.capacity_m, l.min_outlet_m, r.outlet_m, r.speed_m_per_s});
    for (int k = 0; k < 4; ++k)
      reel_d.insert(reel_d.end(),
                    {r.phase_acc_m_per_s2[k], r.phase_end_s[k], r.phase_end_speed[k]});
    reel_i.insert(reel_i.end(),
                  {static_cast<std::int64_t>(r.mode), static_cast<std::int64_t>(r.status),
                   r.n_phases, r.current_phase, static_cast<std::int64_t>(r.mode_after)});
  }
  w.put_doubles("rig.segment_ea_factor", s.segment_ea_factor);
  w.put_doubles("rig.reel_real", reel_d, {s.reels.size(), kReelDoubles});
  w.put_int64s("rig.reel_int", reel_i, {s.reels.size(), kReelInts});
}

void get_rig_state(const io::StateFileReader& r, StringRigState& s) {
  set_scalar_doubles(r.get_doubles("rig.scalars", {scalar_doubles(s).size()}), s);
  set_vectors3(r.get_doubles("rig.vectors", {vectors3(s).size()}), s);
  // The sizes the file holds must be this rig's (same Nw, Np, Npaux, aux and extra tethers).
  const std::vector<std::vector<double>*> doubles =
      double_arrays<StringRigState, std::vector<double>>(s);
  const std::vector<std::vector<Vec3>*> points = point_arrays<StringRigState, std::vector<Vec3>>(s);
  std::vector<std::int64_t> expected;
  std::size_t n_doubles = 0, n_chars = 0;
  for (const auto* a : doubles) {
    expected.push_back(static_cast<std::int64_t>(a->size()));
    n_doubles += a->size();
  }
  for (const auto* a : points) {
    expected.push_back(static_cast<std::int64_t>(3 * a->size()));
    n_doubles += 3 * a->size();
  }
  for (const std::vector<char>* a : {&s.root_attached, &s.thrust_scalar_mode}) {
    expected.push_back(static_cast<std::int64_t>(a->size()));
    n_chars += a->size();
  }
  if (r.get_int64s("rig.array_sizes") != expected)
    throw io::StateFileError(io::StateFileError::Kind::kShapeMismatch,
                             "checkpoint '" + r.path() +
                                 "' holds a rig of another topology (Nw, Np, Npaux, auxtethers "
                                 "or extratethers differ from this run's)");
  const std::vector<double> values = r.get_doubles("rig.arrays", {n_doubles});
  std::size_t at = 0;
  for (std::vector<double>* a : doubles) {
    std::copy(values.begin() + long(at), values.begin() + long(at + a->size()), a->begin());
    at += a->size();
  }
  for (std::vector<Vec3>* a : points) {
    unflat(
        std::vector<double>(values.begin() + long(at), values.begin() + long(at + 3 * a->size())),
        *a);
    at += 3 * a->size();
  }
  const std::vector<std::int64_t> ints = r.get_int64s("rig.ints", {3 + n_chars});
  s.step_count = ints[0];
  s.phase_tether = static_cast<int>(ints[1]);
  s.electric_dirty = static_cast<char>(ints[2]);
  std::size_t next_int = 3;
  for (std::vector<char>* a : {&s.root_attached, &s.thrust_scalar_mode})
    for (char& c : *a) c = static_cast<char>(ints[next_int++]);

  // Absent in checkpoints from before faults: every segment intact.
  if (r.has_variable("rig.segment_ea_factor"))
    s.segment_ea_factor = r.get_doubles("rig.segment_ea_factor", {s.segment_ea_factor.size()});
  else
    std::fill(s.segment_ea_factor.begin(), s.segment_ea_factor.end(), 1.0);
  const std::vector<double> reel_d = r.get_doubles("rig.reel_real", {s.reels.size(), kReelDoubles});
  const std::vector<std::int64_t> reel_i =
      r.get_int64s("rig.reel_int", {s.reels.size(), kReelInts});
  for (std::size_t k = 0; k < s.reels.size(); ++k) {
    const double* d = &reel_d[k * kReelDoubles];
    const std::int64_t* n = &reel_i[k * kReelInts];
    ReelLimits l;
    l.min_speed_m_per_s = d[0];
    l.max_speed_m_per_s = d[1];
    l.max_acc_m_per_s2 = d[2];
    l.capacity_m = d[3];
    l.min_outlet_m = d[4];
    Reel reel(l, d[5]);
    ReelState& st = reel.mutable_state();
    st.outlet_m = d[5];
    st.speed_m_per_s = d[6];
    for (int p = 0; p < 4; ++p) {
      st.phase_acc_m_per_s2[p] = d[7 + 3 * p];
      st.phase_end_s[p] = d[8 + 3 * p];
      st.phase_end_speed[p] = d[9 + 3 * p];
    }
    st.mode = static_cast<ReelMode>(n[0]);
    st.status = static_cast<ReelStatus>(n[1]);
    st.n_phases = static_cast<int>(n[2]);
    st.current_phase = static_cast<int>(n[3]);
    st.mode_after = static_cast<ReelMode>(n[4]);
    if (st.n_phases < 0 || st.n_phases > 4 || st.current_phase < 0 || st.current_phase > 4)
      throw io::StateFileError(io::StateFileError::Kind::kCorrupt,
                               "state file '" + r.path() + "': rig.reel_int holds a reel with " +
                                   std::to_string(st.n_phases) + " motion phases (0..4)");
    s.reels[k] = reel;
  }
}

}  // namespace ves::app
