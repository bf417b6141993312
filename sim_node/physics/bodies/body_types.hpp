// Plain data of the bodies engine (VESVISION-v3, seed Table 3): body and interaction-force
// properties as the Lua layer passes them (std::optional: only what the script gave), the
// resolved values, handles and the per-body data returned to the user.
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "physics/common/vec3.hpp"

namespace ves {

enum class BodyType { kPointMass, kBox, kCylinder };

// "pointmass", "box", "cylinder" (the seed's names).
std::string body_type_name(BodyType type);
// The inverse; throws ves::ModelError naming `call` for an unknown name.
BodyType parse_body_type(const std::string& name, const std::string& call);

// Opaque handles. Ids are never reused, so a handle to a destroyed body or force is detected.
struct BodyHandle {
  std::uint64_t id = 0;
  bool operator==(const BodyHandle& o) const { return id == o.id; }
};
struct ForceHandle {
  std::uint64_t id = 0;
  bool operator==(const ForceHandle& o) const { return id == o.id; }
};

// vesCreateBody properties. Frames: rCM, v, omega, rotation axes are world-frame vectors.
struct BodyProperties {
  std::optional<double> mass;          // [kg], required, > 0
  std::optional<double> radius;        // [m] cylinder radius, required for "cylinder"
  std::optional<double> height;        // [m] cylinder height along the body z axis
  std::optional<Vec3> boxsize;         // [m] box edge lengths along body x, y, z
  std::optional<Vec3> rCM;             // [m] initial centre of mass position (default 0)
  std::optional<Vec3> v;               // [m/s] initial CM velocity (default 0)
  std::optional<Vec3> omega;           // [rad/s] initial angular velocity, world frame
  std::optional<double> rotateangle;   // [rad] first rotation of the initial attitude
  std::optional<Vec3> rotateaxis;      // axis of the first rotation (world frame, any length)
  std::optional<double> rotateangle2;  // [rad] second rotation, applied after the first
  std::optional<Vec3> rotateaxis2;     // axis of the second rotation (world frame)
  std::optional<Vec3> colour;          // RGB in [0, 1], for viewers only
};

// vesGetBodyData. For point masses q = (1,0,0,0), L = omega = 0.
struct BodyData {
  BodyType type = BodyType::kPointMass;
  double mass_kg = 0.0;
  Vec3 r_m = Vec3::Zero();                        // CM position, world frame [m]
  Vec3 v_m_s = Vec3::Zero();                      // CM velocity [m/s]
  double qs = 1.0, qx = 0.0, qy = 0.0, qz = 0.0;  // attitude, body -> world, unit norm
  Vec3 L_Nms = Vec3::Zero();              // angular momentum about the CM, world frame [N m s]
  Vec3 omega_rad_s = Vec3::Zero();        // angular velocity, world frame [rad/s]
  Vec3 colour = Vec3(1.0, 1.0, 1.0);      // RGB for viewers
  Vec3 inertia_body_kgm2 = Vec3::Zero();  // principal moments (body x, y, z axes) [kg m^2]
  Vec3 external_force_N = Vec3::Zero();   // current external force (world frame) [N]
};

// vesRedefineBodyData: missing entries keep their values. The quaternion is renormalised
// after the partial update; quaternion and L entries are ignored for point masses.
struct BodyDataUpdate {
  std::optional<double> x, y, z;     // [m]
  std::optional<double> vx, vy, vz;  // [m/s]
  std::optional<double> qs, qx, qy, qz;
  std::optional<double> Lx, Ly, Lz;  // [N m s]
};

// vesDefineInteractionForce properties (defaults exactly as seed Table 3).
struct InteractionForceProperties {
  std::optional<double> springconst;                     // k [N/m], default 1e-3
  std::optional<double> r0;                              // rest length offset [m], default 0
  std::optional<double> r0dot;                           // d r0 / dt [m/s], default 0
  std::optional<double> rel_lossmodulus;                 // loss factor eta [-], default 0
  std::optional<double> dampconst;                       // viscous D [N s/m], default 0
  std::optional<double> longest_rateindependent_period;  // [s], default 600
  // Extension (not in the seed): the short end of the hysteresis band [s]; default: the
  // engine's dt when the force is defined.
  std::optional<double> shortest_rateindependent_period;
};

// The resolved parameters of one interaction force.
struct InteractionForceParams {
  double springconst_N_m = 1e-3;
  double r0_m = 0.0;
  double r0dot_m_s = 0.0;
  double rel_lossmodulus = 0.0;
  double dampconst_Ns_m = 0.0;
  double longest_rateindependent_period_s = 600.0;
  double shortest_rateindependent_period_s = 0.5;
};

// vesSetParams values (seed Table 3 defaults).
struct EngineParams {
  double eps_rel = 1e-7;     // DOP853 relative tolerance
  double eps_abs = 1e-10;    // DOP853 absolute tolerance
  double dt_s = 0.5;         // periodic task interval [s]
  double tmax_s = -1.0;      // run() stops here; < 0: never
  double rcamera_m = 100.0;  // viewer camera distance [m] (not used by physics)
  double gxx_s2 = 0.0, gyy_s2 = 0.0, gzz_s2 = 0.0;  // gravity gradient d g_i / d x_i [1/s^2]
  double solarwind_startepoch = 0.0;  // time of t = 0 for the solar wind (not used here)
  double planetGM_m3_s2 = 0.0;        // G M of a planet at the origin [m^3/s^2]
};

// A partial vesSetParams call: only the named parameters change.
struct EngineParamsUpdate {
  std::optional<double> eps_rel, eps_abs, dt, tmax, rcamera, gxx, gyy, gzz, solarwind_startepoch,
      planetGM;
};

}  // namespace ves
