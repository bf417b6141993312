#include "environment/orbit.hpp"

#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ves {

CircularOrbit::CircularOrbit(const CircularOrbitParams& params) : params_(params) {
  std::ostringstream msg;
  if (!(params.gm_m3_s2 > 0.0) || !std::isfinite(params.gm_m3_s2)) {
    msg << "CircularOrbit: gm_m3_s2 = " << params.gm_m3_s2 << " (must be finite and > 0)";
    throw std::invalid_argument(msg.str());
  }
  if (!(params.planet_radius_m > 0.0) || !std::isfinite(params.planet_radius_m)) {
    msg << "CircularOrbit: planet_radius_m = " << params.planet_radius_m
        << " (must be finite and > 0)";
    throw std::invalid_argument(msg.str());
  }
  if (!(params.altitude_m >= 0.0) || !std::isfinite(params.altitude_m)) {
    msg << "CircularOrbit: altitude_m = " << params.altitude_m
        << " (must be finite and >= 0: an orbit below the surface is meaningless)";
    throw std::invalid_argument(msg.str());
  }
  const double nn = params.orbit_normal.norm();
  if (!(nn > 0.0) || !params.orbit_normal.allFinite()) {
    msg << "CircularOrbit: orbit_normal = (" << params.orbit_normal.transpose()
        << ") (must be a finite non-zero vector)";
    throw std::invalid_argument(msg.str());
  }
  if (!std::isfinite(params.phase0_rad)) {
    msg << "CircularOrbit: phase0_rad = " << params.phase0_rad << " (must be finite)";
    throw std::invalid_argument(msg.str());
  }
  normal_ = params.orbit_normal / nn;
  const Vec3 sunward(-1.0, 0.0, 0.0);
  Vec3 p = sunward - sunward.dot(normal_) * normal_;
  if (p.norm() < 1e-12) p = Vec3::UnitY() - Vec3::UnitY().dot(normal_) * normal_;
  p_ = p.normalized();
  q_ = normal_.cross(p_);
  radius_m_ = params.planet_radius_m + params.altitude_m;
  mean_motion_ = std::sqrt(params.gm_m3_s2 / (radius_m_ * radius_m_ * radius_m_));
}

CircularOrbit CircularOrbit::from_altitude_km(double altitude_km) {
  CircularOrbitParams p;
  p.altitude_m = altitude_km * 1e3;
  return CircularOrbit(p);
}

double CircularOrbit::period_s() const {
  return 2.0 * 3.14159265358979323846 / mean_motion_;
}

Vec3 CircularOrbit::position_m(double t_s) const {
  const double th = params_.phase0_rad + mean_motion_ * t_s;
  return radius_m_ * (std::cos(th) * p_ + std::sin(th) * q_);
}

Vec3 CircularOrbit::velocity_m_per_s(double t_s) const {
  const double th = params_.phase0_rad + mean_motion_ * t_s;
  return radius_m_ * mean_motion_ * (-std::sin(th) * p_ + std::cos(th) * q_);
}

}  // namespace ves
