#include "engine_state_file.hpp"

#include <cstdint>
#include <cstdio>
#include <cstring>
#include <vector>

#include "io/state_file.hpp"
#include "physics/common/fnv1a.hpp"

namespace ves::lua {

namespace {

constexpr const char* kFormat = "vesvision bodies engine state";
constexpr std::int64_t kFormatVersion = 1;

// The bytes of a Vec3's three components, x, y, z.
void add_vec(Fnv1a64& h, const Vec3& v) {
  for (int i = 0; i < 3; ++i) h.add_value(v[i]);
}

std::int64_t type_code(BodyType t) {
  switch (t) {
    case BodyType::kPointMass:
      return 0;
    case BodyType::kBox:
      return 1;
    case BodyType::kCylinder:
      return 2;
  }
  return -1;
}

BodyType type_from_code(std::int64_t c, const std::string& path) {
  switch (c) {
    case 0:
      return BodyType::kPointMass;
    case 1:
      return BodyType::kBox;
    case 2:
      return BodyType::kCylinder;
    default:
      break;
  }
  throw io::StateFileError(
      io::StateFileError::Kind::kCorrupt,
      "state file '" + path + "': body.type holds an unknown code " + std::to_string(c));
}

void push3(std::vector<double>& out, const Vec3& v) {
  out.push_back(v.x());
  out.push_back(v.y());
  out.push_back(v.z());
}
Vec3 at3(const std::vector<double>& a, std::size_t row) {
  return Vec3(a[3 * row], a[3 * row + 1], a[3 * row + 2]);
}

// Offsets [0, n0, n0+n1, ...] of a ragged array, validated against the flat size.
void check_offsets(const std::vector<std::int64_t>& off, std::size_t flat, const char* name,
                   const std::string& path) {
  bool ok = !off.empty() && off.front() == 0 && off.back() == static_cast<std::int64_t>(flat);
  for (std::size_t i = 1; ok && i < off.size(); ++i) ok = off[i] >= off[i - 1];
  if (!ok)
    throw io::StateFileError(
        io::StateFileError::Kind::kCorrupt,
        "state file '" + path + "': " + name + " offsets are inconsistent with the stored values");
}

}  // namespace

std::string model_signature(const ModelSnapshot& model) {
  Fnv1a64 h;
  std::size_t counts[3] = {0, 0, 0};
  for (const BodyRecord& b : model.bodies) {
    const std::int64_t code = type_code(b.type);
    ++counts[code];
    h.add_value(b.id);
    h.add_value(code);
    h.add_value(b.mass_kg);
    add_vec(h, b.boxsize_m);
    h.add_value(b.radius_m);
    h.add_value(b.height_m);
  }
  for (const ForceRecord& f : model.forces) {
    h.add_value(f.id);
    h.add_value(f.body_a);
    h.add_value(f.body_b);
    add_vec(h, f.rA_body_m);
    add_vec(h, f.rB_body_m);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(h.value()));
  return std::to_string(model.bodies.size()) + " bodies (" + std::to_string(counts[0]) +
         " pointmass, " + std::to_string(counts[1]) + " box, " + std::to_string(counts[2]) +
         " cylinder), " + std::to_string(model.forces.size()) + " forces, structure " + hex;
}

void write_engine_state(const std::string& path, const EngineState& s, const ScriptStrings& strings,
                        const std::string& model_source) {
  io::StateFileWriter w(path);
  put_engine_state(w, s, strings, model_source);
  w.commit();
}

void put_engine_state(io::StateFileWriter& w, const EngineState& s, const ScriptStrings& strings,
                      const std::string& model_source) {
  w.put_attribute("format", kFormat);
  w.put_attribute("format_version", kFormatVersion);
  w.put_attribute("model_signature", model_signature(s.model));
  w.put_attribute("model_source", model_source);

  // Engine scalars and parameters.
  w.put_doubles("time", std::vector<double>{s.time_s});
  w.put_int64s("steps_done", {static_cast<std::int64_t>(s.steps_done)});
  w.put_doubles("delta_v",
                std::vector<double>{s.delta_v_m_s.x(), s.delta_v_m_s.y(), s.delta_v_m_s.z()});
  const EngineParams& p = s.params;
  w.put_doubles("params",
                std::vector<double>{p.eps_rel, p.eps_abs, p.dt_s, p.tmax_s, p.rcamera_m, p.gxx_s2,
                                    p.gyy_s2, p.gzz_s2, p.solarwind_startepoch, p.planetGM_m3_s2});
  w.put_string("params_names",
               "eps_rel eps_abs dt tmax rcamera gxx gyy gzz solarwind_startepoch planetGM");
  w.put_int64s("next_ids", {static_cast<std::int64_t>(s.model.next_body_id),
                            static_cast<std::int64_t>(s.model.next_force_id)});

  // Bodies (creation order); the state vectors as one ragged array.
  const std::size_t nb = s.model.bodies.size();
  std::vector<std::int64_t> ids, types, offsets{0};
  std::vector<double> mass, radius, height, boxsize, colour, fext, state;
  for (const BodyRecord& b : s.model.bodies) {
    ids.push_back(static_cast<std::int64_t>(b.id));
    types.push_back(type_code(b.type));
    mass.push_back(b.mass_kg);
    radius.push_back(b.radius_m);
    height.push_back(b.height_m);
    push3(boxsize, b.boxsize_m);
    push3(colour, b.colour);
    push3(fext, b.external_force_N);
    state.insert(state.end(), b.state.begin(), b.state.end());
    offsets.push_back(static_cast<std::int64_t>(state.size()));
  }
  w.put_int64s("body.id", ids);
  w.put_int64s("body.type", types);
  w.put_doubles("body.mass", mass);
  w.put_doubles("body.radius", radius);
  w.put_doubles("body.height", height);
  w.put_doubles("body.boxsize", boxsize, {nb, 3});
  w.put_doubles("body.colour", colour, {nb, 3});
  w.put_doubles("body.external_force", fext, {nb, 3});
  w.put_int64s("body.state_offset", offsets);
  w.put_doubles("body.state", state);

  // Interaction forces, with their hysteresis spectrum and Maxwell states (ragged).
  const std::size_t nf = s.model.forces.size();
  std::vector<std::int64_t> fids, fa, fb, foff{0};
  std::vector<double> ra, rb, fparams, tau, weight, internal;
  for (const ForceRecord& f : s.model.forces) {
    fids.push_back(static_cast<std::int64_t>(f.id));
    fa.push_back(static_cast<std::int64_t>(f.body_a));
    fb.push_back(static_cast<std::int64_t>(f.body_b));
    push3(ra, f.rA_body_m);
    push3(rb, f.rB_body_m);
    const InteractionForceParams& q = f.params;
    fparams.insert(fparams.end(),
                   {q.springconst_N_m, q.r0_m, q.r0dot_m_s, q.rel_lossmodulus, q.dampconst_Ns_m,
                    q.longest_rateindependent_period_s, q.shortest_rateindependent_period_s});
    tau.insert(tau.end(), f.spectrum.relaxation_time_s.begin(), f.spectrum.relaxation_time_s.end());
    weight.insert(weight.end(), f.spectrum.relative_stiffness.begin(),
                  f.spectrum.relative_stiffness.end());
    internal.insert(internal.end(), f.internal_state.begin(), f.internal_state.end());
    foff.push_back(static_cast<std::int64_t>(tau.size()));
  }
  w.put_int64s("force.id", fids);
  w.put_int64s("force.body_a", fa);
  w.put_int64s("force.body_b", fb);
  w.put_doubles("force.rA", ra, {nf, 3});
  w.put_doubles("force.rB", rb, {nf, 3});
  w.put_doubles("force.params", fparams, {nf, 7});
  w.put_string("force.params_names",
               "springconst r0 r0dot rel_lossmodulus dampconst longest_rateindependent_period "
               "shortest_rateindependent_period");
  w.put_int64s("force.spectrum_offset", foff);
  w.put_doubles("force.relaxation_time", tau);
  w.put_doubles("force.relative_stiffness", weight);
  w.put_doubles("force.internal_state", internal);

  // DOP853 carried state: step size, FSAL stage, controller memory, counters.
  const Dop853::CarriedState& c = s.integrator;
  w.put_doubles("integrator.real", std::vector<double>{c.h, c.facold, c.hlamb, c.t_fsal});
  w.put_int64s("integrator.int",
               {c.fsal_valid ? 1 : 0, c.started ? 1 : 0, c.nonstiff, c.iasti, c.stiffness_warnings,
                c.counters.n_function_evals, c.counters.n_steps, c.counters.n_accepted,
                c.counters.n_rejected});
  w.put_doubles("integrator.k1", c.k1);
  w.put_doubles("integrator.y_fsal", c.y_fsal);

  w.put_string("info_string", strings.info_string);
  w.put_string("window_title", strings.window_title);
}

EngineState read_engine_state(const std::string& path, const std::string& expected_signature,
                              ScriptStrings* strings) {
  io::StateFileReader r(path);
  return get_engine_state(r, expected_signature, strings);
}

EngineState get_engine_state(const io::StateFileReader& r, const std::string& expected_signature,
                             ScriptStrings* strings) {
  const std::string& path = r.path();
  r.require_string_attribute("format", kFormat);
  const std::int64_t version = r.get_int64_attribute("format_version");
  if (version != kFormatVersion)
    throw io::StateFileError(io::StateFileError::Kind::kNotAStateFile,
                             "state file '" + path + "' has format version " +
                                 std::to_string(version) + ", this build reads version " +
                                 std::to_string(kFormatVersion));
  if (!expected_signature.empty())
    r.require_string_attribute("model_signature", expected_signature);

  EngineState s;
  s.time_s = r.get_doubles("time", {1})[0];
  s.steps_done = static_cast<std::uint64_t>(r.get_int64s("steps_done", {1})[0]);
  const std::vector<double> dv = r.get_doubles("delta_v", {3});
  s.delta_v_m_s = Vec3(dv[0], dv[1], dv[2]);
  const std::vector<double> p = r.get_doubles("params", {10});
  s.params.eps_rel = p[0];
  s.params.eps_abs = p[1];
  s.params.dt_s = p[2];
  s.params.tmax_s = p[3];
  s.params.rcamera_m = p[4];
  s.params.gxx_s2 = p[5];
  s.params.gyy_s2 = p[6];
  s.params.gzz_s2 = p[7];
  s.params.solarwind_startepoch = p[8];
  s.params.planetGM_m3_s2 = p[9];
  const std::vector<std::int64_t> next = r.get_int64s("next_ids", {2});
  s.model.next_body_id = static_cast<std::uint64_t>(next[0]);
  s.model.next_force_id = static_cast<std::uint64_t>(next[1]);

  const std::vector<std::int64_t> ids = r.get_int64s("body.id");
  const std::size_t nb = ids.size();
  const std::vector<std::int64_t> types = r.get_int64s("body.type", {nb});
  const std::vector<double> mass = r.get_doubles("body.mass", {nb});
  const std::vector<double> radius = r.get_doubles("body.radius", {nb});
  const std::vector<double> height = r.get_doubles("body.height", {nb});
  const std::vector<double> boxsize = r.get_doubles("body.boxsize", {nb, 3});
  const std::vector<double> colour = r.get_doubles("body.colour", {nb, 3});
  const std::vector<double> fext = r.get_doubles("body.external_force", {nb, 3});
  const std::vector<std::int64_t> offsets = r.get_int64s("body.state_offset", {nb + 1});
  const std::vector<double> state = r.get_doubles("body.state");
  check_offsets(offsets, state.size(), "body.state", path);
  for (std::size_t i = 0; i < nb; ++i) {
    BodyRecord b;
    b.id = static_cast<std::uint64_t>(ids[i]);
    b.type = type_from_code(types[i], path);
    b.mass_kg = mass[i];
    b.radius_m = radius[i];
    b.height_m = height[i];
    b.boxsize_m = at3(boxsize, i);
    b.colour = at3(colour, i);
    b.external_force_N = at3(fext, i);
    b.state.assign(state.begin() + offsets[i], state.begin() + offsets[i + 1]);
    s.model.bodies.push_back(std::move(b));
  }

  const std::vector<std::int64_t> fids = r.get_int64s("force.id");
  const std::size_t nf = fids.size();
  const std::vector<std::int64_t> fa = r.get_int64s("force.body_a", {nf});
  const std::vector<std::int64_t> fb = r.get_int64s("force.body_b", {nf});
  const std::vector<double> ra = r.get_doubles("force.rA", {nf, 3});
  const std::vector<double> rb = r.get_doubles("force.rB", {nf, 3});
  const std::vector<double> fp = r.get_doubles("force.params", {nf, 7});
  const std::vector<std::int64_t> foff = r.get_int64s("force.spectrum_offset", {nf + 1});
  const std::vector<double> tau = r.get_doubles("force.relaxation_time");
  const std::vector<double> weight = r.get_doubles("force.relative_stiffness", {tau.size()});
  const std::vector<double> internal = r.get_doubles("force.internal_state", {tau.size()});
  check_offsets(foff, tau.size(), "force.spectrum", path);
  for (std::size_t i = 0; i < nf; ++i) {
    ForceRecord f;
    f.id = static_cast<std::uint64_t>(fids[i]);
    f.body_a = static_cast<std::uint64_t>(fa[i]);
    f.body_b = static_cast<std::uint64_t>(fb[i]);
    f.rA_body_m = at3(ra, i);
    f.rB_body_m = at3(rb, i);
    const double* q = fp.data() + 7 * i;
    f.params.springconst_N_m = q[0];
    f.params.r0_m = q[1];
    f.params.r0dot_m_s = q[2];
    f.params.rel_lossmodulus = q[3];
    f.params.dampconst_Ns_m = q[4];
    f.params.longest_rateindependent_period_s = q[5];
    f.params.shortest_rateindependent_period_s = q[6];
    f.spectrum.relaxation_time_s.assign(tau.begin() + foff[i], tau.begin() + foff[i + 1]);
    f.spectrum.relative_stiffness.assign(weight.begin() + foff[i], weight.begin() + foff[i + 1]);
    f.internal_state.assign(internal.begin() + foff[i], internal.begin() + foff[i + 1]);
    s.model.forces.push_back(std::move(f));
  }

  const std::vector<double> ir = r.get_doubles("integrator.real", {4});
  const std::vector<std::int64_t> ii = r.get_int64s("integrator.int", {9});
  Dop853::CarriedState& c = s.integrator;
  c.h = ir[0];
  c.facold = ir[1];
  c.hlamb = ir[2];
  c.t_fsal = ir[3];
  c.fsal_valid = ii[0] != 0;
  c.started = ii[1] != 0;
  c.nonstiff = ii[2];
  c.iasti = ii[3];
  c.stiffness_warnings = static_cast<int>(ii[4]);
  c.counters.n_function_evals = ii[5];
  c.counters.n_steps = ii[6];
  c.counters.n_accepted = ii[7];
  c.counters.n_rejected = ii[8];
  c.k1 = r.get_doubles("integrator.k1");
  c.y_fsal = r.get_doubles("integrator.y_fsal");

  if (strings) {
    strings->info_string = r.get_string("info_string");
    strings->window_title = r.get_string("window_title");
  }
  return s;
}

}  // namespace ves::lua
