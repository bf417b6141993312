// Circular planetary orbit of the rig's centre of mass, for runs near a planet (options
// gravitygradient, gravitygradient_alt). The same orbit drives the gravity gradient
// (gravity_gradient.hpp) and the planetary shadow (shadow.hpp).
//
// Frame (docs/environment_forces.md): the Sun-spacecraft axes of docs/architecture.md
// (+x anti-sunward, +z ecliptic north), which do not rotate; the origin is the centre of mass.
// The orbit lies in the plane normal to orbit_normal (default +z: the ecliptic plane, so the
// orbit crosses the planet's shadow every revolution). Its in-plane reference direction p is the
// sunward direction -x projected onto the plane (if the normal is along x, p = +y), q = n x p,
// and the centre of mass is at
//   r(t) = R (cos theta p + sin theta q),  theta = phase0 + n t,  n = sqrt(GM / R^3),
// relative to the planet's centre, R = planet radius + altitude. theta = 0 is local noon,
// theta = pi local midnight (centre of the eclipse). The Sun's apparent motion (about 1 deg/day)
// is neglected: the Sun stays along -x.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

namespace constants {
constexpr double kEarthGM_m3_s2 = 3.986004418e14;  // Earth GM (IERS 2010 / WGS 84) [m^3/s^2]
constexpr double kEarthRadius_m = 6.378137e6;      // Earth equatorial radius (WGS 84) [m]
}  // namespace constants

struct CircularOrbitParams {
  double gm_m3_s2 = constants::kEarthGM_m3_s2;         // planet GM [m^3/s^2]
  double planet_radius_m = constants::kEarthRadius_m;  // [m]
  double altitude_m = 5e6;                             // gravitygradient_alt (5e3 km) [m]
  Vec3 orbit_normal = Vec3::UnitZ();  // normal of the orbit plane (normalised inside)
  double phase0_rad = 0.0;            // orbital angle at t = 0 (0 = local noon) [rad]
};

class CircularOrbit {
 public:
  // Throws std::invalid_argument naming a bad parameter.
  explicit CircularOrbit(const CircularOrbitParams& params);

  // From the seed's option gravitygradient_alt in km, all else default (Earth, ecliptic plane).
  static CircularOrbit from_altitude_km(double altitude_km);

  double radius_m() const { return radius_m_; }
  double mean_motion_rad_per_s() const { return mean_motion_; }
  double period_s() const;
  const Vec3& normal() const { return normal_; }
  const CircularOrbitParams& params() const { return params_; }

  // Centre-of-mass position and velocity relative to the planet's centre at time t_s [s].
  Vec3 position_m(double t_s) const;
  Vec3 velocity_m_per_s(double t_s) const;

 private:
  CircularOrbitParams params_;
  double radius_m_ = 0.0;
  double mean_motion_ = 0.0;  // [rad/s]
  Vec3 p_, q_, normal_;       // in-plane basis and unit normal
};

}  // namespace ves
