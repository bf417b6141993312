#include "physics/bodies/body_model.hpp"

#include <algorithm>
#include <cmath>

#include "physics/bodies/model_error.hpp"
#include "physics/bodies/rigid_body.hpp"
#include "physics/common/number_text.hpp"

namespace ves {

namespace {

// Below this many bodies + forces the right-hand side runs on one thread (thread start-up
// costs more than the work). The result is the same either way.
constexpr std::size_t kParallelThreshold = 256;

std::string format_value(double v) {
  return significant_digits_text(v, 17);
}

std::string format_value(const Vec3& v) {
  return "{" + format_value(v.x()) + ", " + format_value(v.y()) + ", " + format_value(v.z()) + "}";
}

template <typename T>
[[noreturn]] void fail(const char* call, const char* name, const T& value, const char* why) {
  throw ModelError(std::string(call) + ": " + name + " = " + format_value(value) + " " + why);
}

void require_finite(const char* call, const char* name, double v) {
  if (!std::isfinite(v)) fail(call, name, v, "is not finite");
}
void require_finite(const char* call, const char* name, const Vec3& v) {
  if (!v.allFinite()) fail(call, name, v, "is not finite");
}
void require_positive(const char* call, const char* name, double v) {
  if (!(v > 0.0) || !std::isfinite(v)) fail(call, name, v, "must be positive and finite");
}
void require_non_negative(const char* call, const char* name, double v) {
  if (!(v >= 0.0) || !std::isfinite(v)) fail(call, name, v, "must be non-negative and finite");
}

// Resolves the named properties over `base` and validates the result.
InteractionForceParams resolve_force_params(const InteractionForceParams& base,
                                            const InteractionForceProperties& p, const char* call) {
  InteractionForceParams r = base;
  if (p.springconst) r.springconst_N_m = *p.springconst;
  if (p.r0) r.r0_m = *p.r0;
  if (p.r0dot) r.r0dot_m_s = *p.r0dot;
  if (p.rel_lossmodulus) r.rel_lossmodulus = *p.rel_lossmodulus;
  if (p.dampconst) r.dampconst_Ns_m = *p.dampconst;
  if (p.longest_rateindependent_period)
    r.longest_rateindependent_period_s = *p.longest_rateindependent_period;
  if (p.shortest_rateindependent_period)
    r.shortest_rateindependent_period_s = *p.shortest_rateindependent_period;
  require_non_negative(call, "springconst", r.springconst_N_m);
  require_finite(call, "r0", r.r0_m);
  require_finite(call, "r0dot", r.r0dot_m_s);
  require_non_negative(call, "rel_lossmodulus", r.rel_lossmodulus);
  if (r.rel_lossmodulus > 1.0)
    fail(call, "rel_lossmodulus", r.rel_lossmodulus, "must not exceed 1");
  require_non_negative(call, "dampconst", r.dampconst_Ns_m);
  require_positive(call, "longest_rateindependent_period", r.longest_rateindependent_period_s);
  require_positive(call, "shortest_rateindependent_period", r.shortest_rateindependent_period_s);
  return r;
}

MaxwellSpectrum spectrum_for(const InteractionForceParams& p, const char* call) {
  if (p.rel_lossmodulus == 0.0) return {};
  return fit_constant_loss_spectrum(p.rel_lossmodulus, p.shortest_rateindependent_period_s,
                                    p.longest_rateindependent_period_s, call);
}

Vec3 inertia_for(BodyType type, double mass, const Vec3& boxsize, double radius, double height) {
  switch (type) {
    case BodyType::kBox:
      return box_inertia(mass, boxsize);
    case BodyType::kCylinder:
      return cylinder_inertia(mass, radius, height);
    case BodyType::kPointMass:
      break;
  }
  return Vec3::Zero();
}

}  // namespace

std::string body_type_name(BodyType type) {
  switch (type) {
    case BodyType::kPointMass:
      return "pointmass";
    case BodyType::kBox:
      return "box";
    case BodyType::kCylinder:
      return "cylinder";
  }
  return "?";
}

BodyType parse_body_type(const std::string& name, const std::string& call) {
  if (name == "pointmass") return BodyType::kPointMass;
  if (name == "box") return BodyType::kBox;
  if (name == "cylinder") return BodyType::kCylinder;
  throw ModelError(call + ": unknown body type \"" + name +
                   "\" (supported: \"box\", \"cylinder\", \"pointmass\")");
}

// ------------------------------------------------------------------------------------------
// Lookup

std::size_t BodyModel::body_index(BodyHandle body, const char* call) const {
  const auto it = body_index_.find(body.id);
  if (it == body_index_.end()) {
    const bool destroyed = body.id != 0 && body.id < next_body_id_;
    throw ModelError(std::string(call) + ": body handle " + std::to_string(body.id) +
                     (destroyed ? " refers to a destroyed body" : " is not a known body"));
  }
  return it->second;
}

std::size_t BodyModel::force_index(ForceHandle force, const char* call) const {
  const auto it = force_index_.find(force.id);
  if (it == force_index_.end()) {
    const bool destroyed = force.id != 0 && force.id < next_force_id_;
    throw ModelError(std::string(call) + ": force handle " + std::to_string(force.id) +
                     (destroyed ? " refers to a destroyed interaction force"
                                : " is not a known interaction force"));
  }
  return it->second;
}

std::vector<BodyHandle> BodyModel::body_handles() const {
  std::vector<BodyHandle> out;
  out.reserve(bodies_.size());
  for (const Body& b : bodies_) out.push_back(BodyHandle{b.id});
  return out;
}

std::vector<ForceHandle> BodyModel::force_handles() const {
  std::vector<ForceHandle> out;
  out.reserve(forces_.size());
  for (const Force& f : forces_) out.push_back(ForceHandle{f.id});
  return out;
}

std::size_t BodyModel::bodies_end() const {
  return bodies_.empty() ? 0 : bodies_.back().offset + bodies_.back().dim();
}

// ------------------------------------------------------------------------------------------
// Bodies

BodyHandle BodyModel::create_body(BodyType type, const BodyProperties& p) {
  const char* call = "create_body";
  // Validate everything before anything changes.
  if (!p.mass) throw ModelError(std::string(call) + ": mass is required");
  require_positive(call, "mass", *p.mass);
  Body body;
  body.type = type;
  body.mass_kg = *p.mass;
  if (type == BodyType::kBox) {
    if (!p.boxsize) throw ModelError(std::string(call) + ": boxsize is required for a box");
    const Vec3& s = *p.boxsize;
    if (!s.allFinite() || !(s.minCoeff() > 0.0))
      fail(call, "boxsize", s, "must have three positive, finite edge lengths");
    body.boxsize_m = s;
  } else if (type == BodyType::kCylinder) {
    if (!p.radius) throw ModelError(std::string(call) + ": radius is required for a cylinder");
    if (!p.height) throw ModelError(std::string(call) + ": height is required for a cylinder");
    require_positive(call, "radius", *p.radius);
    require_positive(call, "height", *p.height);
    body.radius_m = *p.radius;
    body.height_m = *p.height;
  }
  const Vec3 r = p.rCM.value_or(Vec3::Zero());
  const Vec3 v = p.v.value_or(Vec3::Zero());
  const Vec3 omega = p.omega.value_or(Vec3::Zero());
  require_finite(call, "rCM", r);
  require_finite(call, "v", v);
  require_finite(call, "omega", omega);
  if (p.colour) {
    const Vec3& c = *p.colour;
    if (!c.allFinite() || c.minCoeff() < 0.0 || c.maxCoeff() > 1.0)
      fail(call, "colour", c, "must have three components in [0, 1]");
    body.colour = c;
  }
  // Initial attitude: first rotateangle about rotateaxis, then rotateangle2 about rotateaxis2,
  // both axes in the world frame: q = q2 (x) q1.
  Quat q = Quat::Identity();
  auto rotation = [&](const std::optional<double>& angle, const std::optional<Vec3>& axis,
                      const char* angle_name, const char* axis_name) {
    if (!angle) return Quat::Identity();
    require_finite(call, angle_name, *angle);
    if (!axis)
      throw ModelError(std::string(call) + ": " + angle_name + " given without " + axis_name);
    require_finite(call, axis_name, *axis);
    if (!(axis->norm() > 0.0)) fail(call, axis_name, *axis, "must be a non-zero vector");
    return axis_angle_quaternion(*angle, *axis);
  };
  const Quat q1 = rotation(p.rotateangle, p.rotateaxis, "rotateangle", "rotateaxis");
  const Quat q2 = rotation(p.rotateangle2, p.rotateaxis2, "rotateangle2", "rotateaxis2");
  q = q2 * q1;
  q.normalize();
  body.inertia_body_kgm2 =
      inertia_for(type, body.mass_kg, body.boxsize_m, body.radius_m, body.height_m);

  std::vector<double> init(body.dim());
  for (int i = 0; i < 3; ++i) {
    init[static_cast<std::size_t>(i)] = r[i];
    init[static_cast<std::size_t>(3 + i)] = v[i];
  }
  if (body.rigid()) {
    // L = R I R^T omega (world frame).
    const Mat3 R = q.toRotationMatrix();
    const Vec3 L = R * body.inertia_body_kgm2.cwiseProduct(R.transpose() * omega);
    init[6] = q.w();
    init[7] = q.x();
    init[8] = q.y();
    init[9] = q.z();
    for (int i = 0; i < 3; ++i) init[static_cast<std::size_t>(10 + i)] = L[i];
  }

  // Commit: insert the body's slice after the last body, shift the force states.
  body.id = next_body_id_++;
  body.offset = bodies_end();
  y_.insert(y_.begin() + static_cast<std::ptrdiff_t>(body.offset), init.begin(), init.end());
  for (Force& f : forces_) f.offset += body.dim();
  body_index_[body.id] = bodies_.size();
  bodies_.push_back(body);
  scratch_valid_ = false;
  ++revision_;
  return BodyHandle{body.id};
}

void BodyModel::destroy_body(BodyHandle handle) {
  const std::size_t victim = body_index(handle, "destroy_body");
  std::vector<Body> bodies;
  std::vector<Force> forces;
  std::vector<std::vector<double>> body_states, force_states;
  for (std::size_t i = 0; i < bodies_.size(); ++i) {
    if (i == victim) continue;
    const Body& b = bodies_[i];
    bodies.push_back(b);
    body_states.emplace_back(y_.begin() + static_cast<std::ptrdiff_t>(b.offset),
                             y_.begin() + static_cast<std::ptrdiff_t>(b.offset + b.dim()));
  }
  for (const Force& f : forces_) {
    if (f.a == victim || f.b == victim) continue;
    Force g = f;
    g.a = f.a > victim ? f.a - 1 : f.a;
    g.b = f.b > victim ? f.b - 1 : f.b;
    forces.push_back(g);
    force_states.emplace_back(
        y_.begin() + static_cast<std::ptrdiff_t>(f.offset),
        y_.begin() + static_cast<std::ptrdiff_t>(f.offset + f.spectrum.size()));
  }
  relayout(std::move(bodies), std::move(forces), body_states, force_states);
}

BodyData BodyModel::body_data(BodyHandle handle) const {
  const Body& b = bodies_[body_index(handle, "body_data")];
  const double* y = y_.data() + b.offset;
  BodyData d;
  d.type = b.type;
  d.mass_kg = b.mass_kg;
  d.r_m = Vec3(y[0], y[1], y[2]);
  d.v_m_s = Vec3(y[3], y[4], y[5]);
  d.colour = b.colour;
  d.inertia_body_kgm2 = b.inertia_body_kgm2;
  d.external_force_N = b.external_force_N;
  if (b.rigid()) {
    Quat q(y[6], y[7], y[8], y[9]);
    q.normalize();
    d.qs = q.w();
    d.qx = q.x();
    d.qy = q.y();
    d.qz = q.z();
    d.L_Nms = Vec3(y[10], y[11], y[12]);
    d.omega_rad_s = kinematics(b, y_.data()).omega;
  }
  return d;
}

void BodyModel::redefine_body_data(BodyHandle handle, const BodyDataUpdate& u) {
  const char* call = "redefine_body_data";
  Body& b = bodies_[body_index(handle, call)];
  double* y = y_.data() + b.offset;
  double next[13];
  std::copy(y, y + b.dim(), next);
  auto take = [&](const std::optional<double>& value, const char* name, std::size_t slot) {
    if (!value) return;
    require_finite(call, name, *value);
    next[slot] = *value;
  };
  take(u.x, "x", 0);
  take(u.y, "y", 1);
  take(u.z, "z", 2);
  take(u.vx, "vx", 3);
  take(u.vy, "vy", 4);
  take(u.vz, "vz", 5);
  if (b.rigid()) {
    take(u.qs, "qs", 6);
    take(u.qx, "qx", 7);
    take(u.qy, "qy", 8);
    take(u.qz, "qz", 9);
    take(u.Lx, "Lx", 10);
    take(u.Ly, "Ly", 11);
    take(u.Lz, "Lz", 12);
    const double norm =
        std::sqrt(next[6] * next[6] + next[7] * next[7] + next[8] * next[8] + next[9] * next[9]);
    if (!(norm > 0.0) || !std::isfinite(norm))
      fail(call, "|q|", norm, "must be non-zero (the attitude quaternion is renormalised)");
    if (u.qs || u.qx || u.qy || u.qz)
      for (int i = 6; i < 10; ++i) next[i] /= norm;
  }
  std::copy(next, next + b.dim(), y);
  ++revision_;  // the state changed outside the integrator: no stale FSAL stage
}

// ------------------------------------------------------------------------------------------
// Interaction forces

ForceHandle BodyModel::define_interaction_force(BodyHandle a, BodyHandle b, const Vec3& rA,
                                                const Vec3& rB,
                                                const InteractionForceProperties& props,
                                                double default_shortest_period_s) {
  const char* call = "define_interaction_force";
  const std::size_t ia = body_index(a, call);
  const std::size_t ib = body_index(b, call);
  if (ia == ib)
    throw ModelError(std::string(call) + ": objA and objB are the same body (handle " +
                     std::to_string(a.id) + ")");
  require_finite(call, "rA", rA);
  require_finite(call, "rB", rB);
  // A point mass has no attitude, so an offset has no rotational meaning: the force attaches
  // at its centre of mass (applying it off the CM line would break angular-momentum
  // conservation). The seed's API allows any rA/rB; BodiesEngine warns about the ignored offset.
  InteractionForceParams base;
  base.shortest_rateindependent_period_s = default_shortest_period_s;
  Force f;
  f.params = resolve_force_params(base, props, call);
  f.spectrum = spectrum_for(f.params, call);
  f.a = ia;
  f.b = ib;
  f.rA_body_m = bodies_[ia].rigid() ? rA : Vec3::Zero();
  f.rB_body_m = bodies_[ib].rigid() ? rB : Vec3::Zero();
  // Commit: the Maxwell states (zero: the element springs start relaxed) go at the end.
  f.id = next_force_id_++;
  f.offset = y_.size();
  y_.resize(y_.size() + f.spectrum.size(), 0.0);
  force_index_[f.id] = forces_.size();
  forces_.push_back(f);
  scratch_valid_ = false;
  ++revision_;
  return ForceHandle{f.id};
}

void BodyModel::redefine_interaction_force(ForceHandle handle,
                                           const InteractionForceProperties& props) {
  const char* call = "redefine_interaction_force";
  const std::size_t index = force_index(handle, call);
  Force& f = forces_[index];
  const InteractionForceParams next = resolve_force_params(f.params, props, call);
  const bool band_changed =
      next.rel_lossmodulus != f.params.rel_lossmodulus ||
      next.longest_rateindependent_period_s != f.params.longest_rateindependent_period_s ||
      next.shortest_rateindependent_period_s != f.params.shortest_rateindependent_period_s;
  if (!band_changed) {
    f.params = next;
    ++revision_;
    return;
  }
  MaxwellSpectrum spectrum = spectrum_for(next, call);
  if (spectrum.size() == f.spectrum.size()) {  // states kept
    f.params = next;
    f.spectrum = std::move(spectrum);
    ++revision_;
    return;
  }
  // A different number of Maxwell states: rebuild the layout, the new states start at zero.
  std::vector<std::vector<double>> body_states, force_states;
  for (const Body& b : bodies_)
    body_states.emplace_back(y_.begin() + static_cast<std::ptrdiff_t>(b.offset),
                             y_.begin() + static_cast<std::ptrdiff_t>(b.offset + b.dim()));
  std::vector<Force> forces = forces_;
  for (std::size_t i = 0; i < forces_.size(); ++i) {
    if (i == index) {
      forces[i].params = next;
      forces[i].spectrum = spectrum;
      force_states.emplace_back(spectrum.size(), 0.0);
    } else {
      const Force& g = forces_[i];
      force_states.emplace_back(
          y_.begin() + static_cast<std::ptrdiff_t>(g.offset),
          y_.begin() + static_cast<std::ptrdiff_t>(g.offset + g.spectrum.size()));
    }
  }
  relayout(bodies_, std::move(forces), body_states, force_states);
}

void BodyModel::destroy_interaction_force(ForceHandle handle) {
  const std::size_t victim = force_index(handle, "destroy_interaction_force");
  std::vector<std::vector<double>> body_states, force_states;
  for (const Body& b : bodies_)
    body_states.emplace_back(y_.begin() + static_cast<std::ptrdiff_t>(b.offset),
                             y_.begin() + static_cast<std::ptrdiff_t>(b.offset + b.dim()));
  std::vector<Force> forces;
  for (std::size_t i = 0; i < forces_.size(); ++i) {
    if (i == victim) continue;
    const Force& g = forces_[i];
    forces.push_back(g);
    force_states.emplace_back(
        y_.begin() + static_cast<std::ptrdiff_t>(g.offset),
        y_.begin() + static_cast<std::ptrdiff_t>(g.offset + g.spectrum.size()));
  }
  relayout(bodies_, std::move(forces), body_states, force_states);
}

InteractionForceParams BodyModel::force_params(ForceHandle handle) const {
  return forces_[force_index(handle, "force_params")].params;
}

double BodyModel::force_value(ForceHandle handle, double t) const {
  const Force& f = forces_[force_index(handle, "force_value")];
  const Kinematics ka = kinematics(bodies_[f.a], y_.data());
  const Kinematics kb = kinematics(bodies_[f.b], y_.data());
  return evaluate_force(f, t, y_.data(), ka, kb, nullptr).tension_N;
}

// ------------------------------------------------------------------------------------------
// External forces, gravity

void BodyModel::set_external_force(BodyHandle handle, const Vec3& force_N, const char* call) {
  const std::size_t i = body_index(handle, call);
  require_finite(call, "F", force_N);
  bodies_[i].external_force_N = force_N;
  ++revision_;
}

void BodyModel::add_external_force(BodyHandle handle, const Vec3& force_N, const char* call) {
  const std::size_t i = body_index(handle, call);
  require_finite(call, "F", force_N);
  const Vec3 sum = bodies_[i].external_force_N + force_N;
  require_finite(call, "F (the sum)", sum);
  bodies_[i].external_force_N = sum;
  ++revision_;
}

Vec3 BodyModel::total_external_force_N() const {
  Vec3 sum = Vec3::Zero();
  for (const Body& b : bodies_) sum += b.external_force_N;
  return sum;
}

double BodyModel::total_mass_kg() const {
  double m = 0.0;
  for (const Body& b : bodies_) m += b.mass_kg;
  return m;
}

void BodyModel::set_gravity(double gm, double gxx, double gyy, double gzz) {
  planet_gm_ = gm;
  gxx_ = gxx;
  gyy_ = gyy;
  gzz_ = gzz;
  ++revision_;
}

Vec3 BodyModel::gravity_acceleration(const Vec3& r) const {
  Vec3 g(gxx_ * r.x(), gyy_ * r.y(), gzz_ * r.z());
  if (planet_gm_ != 0.0) {
    const double r2 = r.squaredNorm();
    g -= (planet_gm_ / (r2 * std::sqrt(r2))) * r;
  }
  return g;
}

Vec3 BodyModel::gravity_torque(const Body& body, const Vec3& r, const Mat3& R) const {
  Vec3 tau = Vec3::Zero();
  if (planet_gm_ == 0.0 && gxx_ == 0.0 && gyy_ == 0.0 && gzz_ == 0.0) return tau;
  const Mat3 I_world = R * body.inertia_body_kgm2.asDiagonal() * R.transpose();
  if (planet_gm_ != 0.0) {
    const double rn = r.norm();
    const Vec3 rhat = r / rn;
    tau += (3.0 * planet_gm_ / (rn * rn * rn)) * rhat.cross(I_world * rhat);
  }
  tau += Vec3(I_world(1, 2) * (gyy_ - gzz_), I_world(0, 2) * (gzz_ - gxx_),
              I_world(0, 1) * (gxx_ - gyy_));
  return tau;
}

// ------------------------------------------------------------------------------------------
// Right-hand side

BodyModel::Kinematics BodyModel::kinematics(const Body& b, const double* y) const {
  Kinematics k;
  if (!b.rigid()) return k;
  const double* s = y + b.offset;
  k.R = rotation_from_state(s + 6);
  const Vec3 L(s[10], s[11], s[12]);
  // omega = R I^-1 R^T L
  k.omega = k.R * (k.R.transpose() * L).cwiseQuotient(b.inertia_body_kgm2);
  return k;
}

BodyModel::ForceResult BodyModel::evaluate_force(const Force& f, double t, const double* y,
                                                 const Kinematics& ka, const Kinematics& kb,
                                                 double* dsdt) const {
  const Body& A = bodies_[f.a];
  const Body& B = bodies_[f.b];
  const double* sa = y + A.offset;
  const double* sb = y + B.offset;
  const Vec3 arm_a = A.rigid() ? Vec3(ka.R * f.rA_body_m) : f.rA_body_m;
  const Vec3 arm_b = B.rigid() ? Vec3(kb.R * f.rB_body_m) : f.rB_body_m;
  const Vec3 pa = Vec3(sa[0], sa[1], sa[2]) + arm_a;
  const Vec3 pb = Vec3(sb[0], sb[1], sb[2]) + arm_b;
  const Vec3 vpa = Vec3(sa[3], sa[4], sa[5]) + ka.omega.cross(arm_a);
  const Vec3 vpb = Vec3(sb[3], sb[4], sb[5]) + kb.omega.cross(arm_b);
  const Vec3 d = pb - pa;
  const double r = d.norm();
  const Vec3 u = r > 0.0 ? Vec3(d / r) : Vec3::Zero();
  const InteractionForceParams& p = f.params;
  const double extension = r - (p.r0_m + p.r0dot_m_s * t);       // e [m]
  const double extension_rate = u.dot(vpb - vpa) - p.r0dot_m_s;  // de/dt [m/s]
  const bool taut = extension > 0.0;

  // Maxwell elements: driven by the extension rate while taut, relaxing while slack.
  double hysteretic = 0.0;
  const double* s = y + f.offset;
  const std::size_t n = f.spectrum.size();
  for (std::size_t i = 0; i < n; ++i) {
    hysteretic += f.spectrum.relative_stiffness[i] * s[i];
    if (dsdt != nullptr)
      dsdt[i] = (taut ? extension_rate : 0.0) - s[i] / f.spectrum.relaxation_time_s[i];
  }
  ForceResult out;
  if (taut) {
    const double tension =
        p.springconst_N_m * (extension + hysteretic) + p.dampconst_Ns_m * extension_rate;
    out.tension_N = std::max(0.0, tension);  // a tether cannot push
  }
  out.force_on_a_N = out.tension_N * u;
  if (A.rigid()) out.torque_on_a_Nm = arm_a.cross(out.force_on_a_N);
  if (B.rigid()) out.torque_on_b_Nm = -arm_b.cross(out.force_on_a_N);
  return out;
}

void BodyModel::prepare_scratch() {
  kin_.assign(bodies_.size(), Kinematics{});
  force_results_.assign(forces_.size(), ForceResult{});
  // CSR incidence, entries in increasing force order for each body.
  incidence_start_.assign(bodies_.size() + 1, 0);
  for (const Force& f : forces_) {
    ++incidence_start_[f.a + 1];
    ++incidence_start_[f.b + 1];
  }
  for (std::size_t i = 0; i < bodies_.size(); ++i) incidence_start_[i + 1] += incidence_start_[i];
  incidence_.assign(incidence_start_.back(), 0);
  std::vector<std::size_t> fill(incidence_start_.begin(), incidence_start_.end() - 1);
  for (std::size_t k = 0; k < forces_.size(); ++k) {
    incidence_[fill[forces_[k].a]++] = 2 * k;
    incidence_[fill[forces_[k].b]++] = 2 * k + 1;
  }
  scratch_valid_ = true;
}

void BodyModel::derivative(double t, const double* y, double* dydt) {
  if (!scratch_valid_) prepare_scratch();
  const std::ptrdiff_t nb = static_cast<std::ptrdiff_t>(bodies_.size());
  const std::ptrdiff_t nf = static_cast<std::ptrdiff_t>(forces_.size());
  const bool parallel = bodies_.size() + forces_.size() >= kParallelThreshold;
#pragma omp parallel if (parallel)
  {
    // 1. attitude and angular velocity of every body
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < nb; ++i)
      kin_[static_cast<std::size_t>(i)] = kinematics(bodies_[static_cast<std::size_t>(i)], y);

      // 2. every force into its own slot (and its Maxwell-state derivatives)
#pragma omp for schedule(static)
    for (std::ptrdiff_t k = 0; k < nf; ++k) {
      const Force& f = forces_[static_cast<std::size_t>(k)];
      force_results_[static_cast<std::size_t>(k)] = evaluate_force(
          f, t, y, kin_[f.a], kin_[f.b], f.spectrum.size() ? dydt + f.offset : nullptr);
    }

    // 3. per body: external + gravity + the forces on it in increasing force order
#pragma omp for schedule(static)
    for (std::ptrdiff_t i = 0; i < nb; ++i) {
      const std::size_t bi = static_cast<std::size_t>(i);
      const Body& b = bodies_[bi];
      const double* s = y + b.offset;
      double* ds = dydt + b.offset;
      const Vec3 r(s[0], s[1], s[2]);
      Vec3 force = b.external_force_N;
      Vec3 torque = Vec3::Zero();
      for (std::size_t j = incidence_start_[bi]; j < incidence_start_[bi + 1]; ++j) {
        const ForceResult& fr = force_results_[incidence_[j] / 2];
        if (incidence_[j] % 2 == 0) {
          force += fr.force_on_a_N;
          torque += fr.torque_on_a_Nm;
        } else {
          force -= fr.force_on_a_N;
          torque += fr.torque_on_b_Nm;
        }
      }
      const Vec3 acc = force / b.mass_kg + gravity_acceleration(r);
      for (int c = 0; c < 3; ++c) {
        ds[c] = s[3 + c];
        ds[3 + c] = acc[c];
      }
      if (b.rigid()) {
        const Kinematics& k = kin_[bi];
        quaternion_derivative(s + 6, k.omega, ds + 6);
        torque += gravity_torque(b, r, k.R);
        for (int c = 0; c < 3; ++c) ds[10 + c] = torque[c];
      }
    }
  }
}

// ------------------------------------------------------------------------------------------
// Diagnostics

double BodyModel::kinetic_energy_J() const {
  double e = 0.0;
  for (const Body& b : bodies_) {
    const double* s = y_.data() + b.offset;
    const Vec3 v(s[3], s[4], s[5]);
    e += 0.5 * b.mass_kg * v.squaredNorm();
    if (b.rigid()) {
      const Vec3 L(s[10], s[11], s[12]);
      e += 0.5 * L.dot(kinematics(b, y_.data()).omega);
    }
  }
  return e;
}

double BodyModel::potential_energy_J(double t) const {
  double e = 0.0;
  for (const Force& f : forces_) {
    const InteractionForceParams& p = f.params;
    const Kinematics ka = kinematics(bodies_[f.a], y_.data());
    const Kinematics kb = kinematics(bodies_[f.b], y_.data());
    const Body& A = bodies_[f.a];
    const Body& B = bodies_[f.b];
    const Vec3 pa = Vec3(y_[A.offset], y_[A.offset + 1], y_[A.offset + 2]) +
                    (A.rigid() ? Vec3(ka.R * f.rA_body_m) : f.rA_body_m);
    const Vec3 pb = Vec3(y_[B.offset], y_[B.offset + 1], y_[B.offset + 2]) +
                    (B.rigid() ? Vec3(kb.R * f.rB_body_m) : f.rB_body_m);
    const double ext = std::max(0.0, (pb - pa).norm() - (p.r0_m + p.r0dot_m_s * t));
    e += 0.5 * p.springconst_N_m * ext * ext;
    for (std::size_t i = 0; i < f.spectrum.size(); ++i) {
      const double si = y_[f.offset + i];
      e += 0.5 * p.springconst_N_m * f.spectrum.relative_stiffness[i] * si * si;
    }
  }
  for (const Body& b : bodies_) {
    const Vec3 r(y_[b.offset], y_[b.offset + 1], y_[b.offset + 2]);
    Mat3 I_world = Mat3::Zero();
    if (b.rigid()) {
      const Mat3 R = kinematics(b, y_.data()).R;
      I_world = R * b.inertia_body_kgm2.asDiagonal() * R.transpose();
    }
    const double trace_i = I_world.trace();
    if (planet_gm_ != 0.0) {
      const double rn = r.norm();
      const Vec3 rhat = r / rn;
      e -= planet_gm_ * b.mass_kg / rn;
      e -= planet_gm_ / (2.0 * rn * rn * rn) * (trace_i - 3.0 * rhat.dot(I_world * rhat));
    }
    // Phi = -1/2 x^T G x integrated over the body; J = tr(I)/2 - I (second moments).
    const double g[3] = {gxx_, gyy_, gzz_};
    for (int c = 0; c < 3; ++c)
      e -= 0.5 * g[c] * (b.mass_kg * r[c] * r[c] + 0.5 * trace_i - I_world(c, c));
  }
  return e;
}

Vec3 BodyModel::linear_momentum() const {
  Vec3 p = Vec3::Zero();
  for (const Body& b : bodies_)
    p += b.mass_kg * Vec3(y_[b.offset + 3], y_[b.offset + 4], y_[b.offset + 5]);
  return p;
}

Vec3 BodyModel::centre_of_mass() const {
  Vec3 c = Vec3::Zero();
  for (const Body& b : bodies_)
    c += b.mass_kg * Vec3(y_[b.offset], y_[b.offset + 1], y_[b.offset + 2]);
  return c / total_mass_kg();
}

Vec3 BodyModel::angular_momentum_about(const Vec3& point) const {
  Vec3 h = Vec3::Zero();
  for (const Body& b : bodies_) {
    const double* s = y_.data() + b.offset;
    h += b.mass_kg * (Vec3(s[0], s[1], s[2]) - point).cross(Vec3(s[3], s[4], s[5]));
    if (b.rigid()) h += Vec3(s[10], s[11], s[12]);
  }
  return h;
}

std::optional<std::string> BodyModel::find_nonfinite_body(const double* values) const {
  for (const Body& b : bodies_)
    for (std::size_t i = 0; i < b.dim(); ++i)
      if (!std::isfinite(values[b.offset + i]))
        return "body " + std::to_string(b.id) + " (" + body_type_name(b.type) + ")";
  for (const Force& f : forces_)
    for (std::size_t i = 0; i < f.spectrum.size(); ++i)
      if (!std::isfinite(values[f.offset + i]))
        return "interaction force " + std::to_string(f.id) + " (hysteresis state)";
  return std::nullopt;
}

// ------------------------------------------------------------------------------------------
// Layout, dump and restore

void BodyModel::relayout(std::vector<Body> bodies, std::vector<Force> forces,
                         const std::vector<std::vector<double>>& body_states,
                         const std::vector<std::vector<double>>& force_states) {
  std::size_t offset = 0;
  for (Body& b : bodies) {
    b.offset = offset;
    offset += b.dim();
  }
  for (Force& f : forces) {
    f.offset = offset;
    offset += f.spectrum.size();
  }
  std::vector<double> y(offset);
  for (std::size_t i = 0; i < bodies.size(); ++i)
    std::copy(body_states[i].begin(), body_states[i].end(),
              y.begin() + static_cast<std::ptrdiff_t>(bodies[i].offset));
  for (std::size_t i = 0; i < forces.size(); ++i)
    std::copy(force_states[i].begin(), force_states[i].end(),
              y.begin() + static_cast<std::ptrdiff_t>(forces[i].offset));
  bodies_ = std::move(bodies);
  forces_ = std::move(forces);
  y_ = std::move(y);
  rebuild_indices();
  scratch_valid_ = false;
  ++revision_;
}

void BodyModel::rebuild_indices() {
  body_index_.clear();
  force_index_.clear();
  for (std::size_t i = 0; i < bodies_.size(); ++i) body_index_[bodies_[i].id] = i;
  for (std::size_t i = 0; i < forces_.size(); ++i) force_index_[forces_[i].id] = i;
}

ModelSnapshot BodyModel::snapshot() const {
  ModelSnapshot s;
  s.next_body_id = next_body_id_;
  s.next_force_id = next_force_id_;
  for (const Body& b : bodies_) {
    BodyRecord r;
    r.id = b.id;
    r.type = b.type;
    r.mass_kg = b.mass_kg;
    r.boxsize_m = b.boxsize_m;
    r.radius_m = b.radius_m;
    r.height_m = b.height_m;
    r.colour = b.colour;
    r.external_force_N = b.external_force_N;
    r.state.assign(y_.begin() + static_cast<std::ptrdiff_t>(b.offset),
                   y_.begin() + static_cast<std::ptrdiff_t>(b.offset + b.dim()));
    s.bodies.push_back(std::move(r));
  }
  for (const Force& f : forces_) {
    ForceRecord r;
    r.id = f.id;
    r.body_a = bodies_[f.a].id;
    r.body_b = bodies_[f.b].id;
    r.rA_body_m = f.rA_body_m;
    r.rB_body_m = f.rB_body_m;
    r.params = f.params;
    r.spectrum = f.spectrum;
    r.internal_state.assign(y_.begin() + static_cast<std::ptrdiff_t>(f.offset),
                            y_.begin() + static_cast<std::ptrdiff_t>(f.offset + f.spectrum.size()));
    s.forces.push_back(std::move(r));
  }
  return s;
}

void BodyModel::restore(const ModelSnapshot& s) {
  const char* call = "restore";
  std::vector<Body> bodies;
  std::vector<Force> forces;
  std::vector<std::vector<double>> body_states, force_states;
  std::unordered_map<std::uint64_t, std::size_t> ids;
  for (const BodyRecord& r : s.bodies) {
    if (r.id == 0 || r.id >= s.next_body_id || ids.count(r.id))
      throw ModelError(std::string(call) + ": body id " + std::to_string(r.id) +
                       " is zero, duplicated or not below next_body_id");
    Body b;
    b.id = r.id;
    b.type = r.type;
    require_positive(call, "mass", r.mass_kg);
    b.mass_kg = r.mass_kg;
    if (r.type == BodyType::kBox && !(r.boxsize_m.allFinite() && r.boxsize_m.minCoeff() > 0.0))
      fail(call, "boxsize", r.boxsize_m, "must have three positive, finite edge lengths");
    if (r.type == BodyType::kCylinder) {
      require_positive(call, "radius", r.radius_m);
      require_positive(call, "height", r.height_m);
    }
    b.boxsize_m = r.boxsize_m;
    b.radius_m = r.radius_m;
    b.height_m = r.height_m;
    b.colour = r.colour;
    require_finite(call, "external force", r.external_force_N);
    b.external_force_N = r.external_force_N;
    b.inertia_body_kgm2 = inertia_for(b.type, b.mass_kg, b.boxsize_m, b.radius_m, b.height_m);
    if (r.state.size() != b.dim())
      throw ModelError(std::string(call) + ": body " + std::to_string(r.id) + " has " +
                       std::to_string(r.state.size()) + " state values, expected " +
                       std::to_string(b.dim()));
    for (double v : r.state) require_finite(call, "body state value", v);
    ids[r.id] = bodies.size();
    bodies.push_back(b);
    body_states.push_back(r.state);
  }
  std::unordered_map<std::uint64_t, bool> force_ids;
  for (const ForceRecord& r : s.forces) {
    if (r.id == 0 || r.id >= s.next_force_id || force_ids.count(r.id))
      throw ModelError(std::string(call) + ": force id " + std::to_string(r.id) +
                       " is zero, duplicated or not below next_force_id");
    force_ids[r.id] = true;
    if (!ids.count(r.body_a) || !ids.count(r.body_b) || r.body_a == r.body_b)
      throw ModelError(std::string(call) + ": force " + std::to_string(r.id) +
                       " joins unknown or identical bodies " + std::to_string(r.body_a) + " and " +
                       std::to_string(r.body_b));
    Force f;
    f.id = r.id;
    f.a = ids[r.body_a];
    f.b = ids[r.body_b];
    require_finite(call, "rA", r.rA_body_m);
    require_finite(call, "rB", r.rB_body_m);
    if ((!bodies[f.a].rigid() && r.rA_body_m != Vec3::Zero()) ||
        (!bodies[f.b].rigid() && r.rB_body_m != Vec3::Zero()))
      throw ModelError(std::string(call) + ": force " + std::to_string(r.id) +
                       " has an offset attachment on a point mass");
    f.rA_body_m = r.rA_body_m;
    f.rB_body_m = r.rB_body_m;
    f.params = resolve_force_params(r.params, {}, call);
    f.spectrum = r.spectrum;
    const std::size_t n = f.spectrum.size();
    if (f.spectrum.relative_stiffness.size() != n || r.internal_state.size() != n ||
        (n == 0) != (f.params.rel_lossmodulus == 0.0))
      throw ModelError(std::string(call) + ": force " + std::to_string(r.id) +
                       " has an inconsistent hysteresis spectrum or internal state");
    for (std::size_t i = 0; i < n; ++i) {
      require_positive(call, "relaxation time", f.spectrum.relaxation_time_s[i]);
      require_positive(call, "Maxwell weight", f.spectrum.relative_stiffness[i]);
      require_finite(call, "hysteresis state", r.internal_state[i]);
    }
    forces.push_back(f);
    force_states.push_back(r.internal_state);
  }
  next_body_id_ = s.next_body_id;
  next_force_id_ = s.next_force_id;
  relayout(std::move(bodies), std::move(forces), body_states, force_states);
}

}  // namespace ves
