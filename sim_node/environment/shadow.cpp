#include "environment/shadow.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ves {

namespace {
constexpr double kPiShadow = 3.14159265358979323846;
}

void validate_shadow_params(const ShadowParams& p) {
  auto check = [](const char* name, double v) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream msg;
      msg << "ShadowParams: " << name << " = " << v << " (must be finite and > 0)";
      throw std::invalid_argument(msg.str());
    }
  };
  check("sun_radius_m", p.sun_radius_m);
  check("planet_radius_m", p.planet_radius_m);
  check("sun_distance_m", p.sun_distance_m);
  if (p.sun_distance_m <= p.sun_radius_m + p.planet_radius_m) {
    std::ostringstream msg;
    msg << "ShadowParams: sun_distance_m = " << p.sun_distance_m
        << " (must exceed sun_radius_m + planet_radius_m)";
    throw std::invalid_argument(msg.str());
  }
}

double disc_overlap_area(double r1, double r2, double d) {
  if (d >= r1 + r2) return 0.0;
  const double rmin = std::min(r1, r2);
  if (d <= std::fabs(r1 - r2)) return kPiShadow * rmin * rmin;
  // Two circular segments (lens); see e.g. Weisstein, "Circle-Circle Intersection", MathWorld.
  const double c1 = std::clamp((d * d + r1 * r1 - r2 * r2) / (2.0 * d * r1), -1.0, 1.0);
  const double c2 = std::clamp((d * d + r2 * r2 - r1 * r1) / (2.0 * d * r2), -1.0, 1.0);
  const double k = (-d + r1 + r2) * (d + r1 - r2) * (d - r1 + r2) * (d + r1 + r2);
  return r1 * r1 * std::acos(c1) + r2 * r2 * std::acos(c2) - 0.5 * std::sqrt(std::max(k, 0.0));
}

double illuminated_fraction(const Vec3& point_from_planet_m, const ShadowParams& p) {
  validate_shadow_params(p);
  if (!point_from_planet_m.allFinite()) {
    std::ostringstream msg;
    msg << "illuminated_fraction: point (" << point_from_planet_m.transpose()
        << ") m is not finite";
    throw std::invalid_argument(msg.str());
  }
  const Vec3 sun(-p.sun_distance_m, 0.0, 0.0);  // Sun centre relative to the planet
  const Vec3 to_sun = sun - point_from_planet_m;
  const Vec3 to_planet = -point_from_planet_m;
  const double dist_planet = to_planet.norm();
  if (dist_planet <= p.planet_radius_m) return 0.0;  // inside the planet: dark
  const double dist_sun = to_sun.norm();
  const double rho_s = std::asin(p.sun_radius_m / dist_sun);
  const double rho_p = std::asin(p.planet_radius_m / dist_planet);
  // Angle between the two directions, accurate for small angles.
  const double theta = std::atan2(to_sun.cross(to_planet).norm(), to_sun.dot(to_planet));
  if (theta >= rho_s + rho_p) return 1.0;
  const double covered = disc_overlap_area(rho_s, rho_p, theta) / (kPiShadow * rho_s * rho_s);
  return std::clamp(1.0 - covered, 0.0, 1.0);
}

double umbra_half_angle_rad(const ShadowParams& p) {
  validate_shadow_params(p);
  return std::asin((p.sun_radius_m - p.planet_radius_m) / p.sun_distance_m);
}

double penumbra_half_angle_rad(const ShadowParams& p) {
  validate_shadow_params(p);
  return std::asin((p.sun_radius_m + p.planet_radius_m) / p.sun_distance_m);
}

}  // namespace ves
