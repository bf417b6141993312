// Helpers shared by the string engine's unit and validation tests.
#pragma once

#include <cstdint>
#include <cstring>
#include <vector>

#include "physics/common/fnv1a.hpp"
#include "physics/string/string_rig.hpp"

namespace ves::test {

// A small rig that runs in milliseconds: 3 tethers of 2 km, 10 points, no wind force.
inline StringRigParams small_rig_params() {
  StringRigParams p;
  p.Nw = 3;
  p.Np = 10;
  p.L0init = 2000.0;
  p.spinperiod = 600.0;
  p.t_forced_spinup = 0.0;      // start in steady spin
  p.nSW = 0.0;                  // no E-sail force unless a test asks for it
  p.reel_stored_init = 1000.0;  // 1 km stored, full (leader) at 100 m outlet
  p.reel_capacity = 3000.0;
  p.reel_min_leader = 100.0;
  // Mechanical tests: fixed tether potential, no thermal expansion, unless a test asks.
  p.electric_model = false;
  p.thermal_model = false;
  return p;
}

// FNV-1a hash over the bytes of a vector of doubles, continuing from `h`.
inline std::uint64_t hash_doubles(const std::vector<double>& v,
                                  std::uint64_t h = Fnv1a64::kOffsetBasis) {
  Fnv1a64 hash(h);
  hash.add_bytes(v.data(), v.size() * sizeof(double));
  return hash.value();
}

// A hash of every evolving number of the rig.
inline std::uint64_t state_hash(const StringRig& rig) {
  const StringRigState& s = rig.state();
  std::uint64_t h = Fnv1a64::kOffsetBasis;
  for (const auto* v : {&s.x, &s.y, &s.z, &s.vx, &s.vy, &s.vz, &s.fx, &s.fy, &s.fz, &s.mass_kg,
                        &s.tension_N, &s.length_m})
    h = hash_doubles(*v, h);
  std::vector<double> extra;
  for (size_t p = 0; p < s.point_r.size(); ++p)
    for (int i = 0; i < 3; ++i) extra.push_back(s.point_r[p][i]), extra.push_back(s.point_v[p][i]);
  for (const Reel& r : s.reels)
    extra.push_back(r.state().outlet_m), extra.push_back(r.state().speed_m_per_s);
  for (int i = 0; i < 4; ++i) extra.push_back(s.sc_attitude.coeffs()[i]);
  for (int i = 0; i < 3; ++i)
    extra.push_back(s.sc_angmom_Nms[i]), extra.push_back(s.impulse_total_Ns[i]);
  extra.push_back(s.time_s);
  return hash_doubles(extra, h);
}

}  // namespace ves::test
