// Planetary shadow: the fraction of the solar disc visible from a point near a planet.
//
// Geometry (docs/environment_forces.md): the Sun is along -x of the Sun-spacecraft frame, at
// distance D from the planet's centre. From a point P (relative to the planet centre) the Sun and
// the planet are discs of angular radii rho_s = asin(R_sun / |S - P|), rho_p = asin(R_p / |P|)
// whose centres are theta apart. The illuminated fraction is 1 - A(rho_s, rho_p, theta) /
// (pi rho_s^2), with A the overlap area of the two discs (uniform solar disc, no limb
// darkening, no atmosphere; the overlap is computed with the flat two-circle formula in angle
// units, which is exact at the contacts and accurate to O(rho_s) inside the penumbra).
// The contacts reproduce the conical model exactly: the umbra (fraction 0) is the cone tangent
// to both spheres with half-angle asin((R_sun - R_p) / D) and the penumbra ends on the cone with
// half-angle asin((R_sun + R_p) / D).
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

struct ShadowParams {
  double sun_radius_m = 6.96e8;            // R_sun (696000 km)
  double planet_radius_m = 6.378137e6;     // Earth equatorial radius (WGS 84)
  double sun_distance_m = 1.495978707e11;  // Sun - planet distance (1 au, IAU 2012) [m]
};

// Throws std::invalid_argument naming the bad field.
void validate_shadow_params(const ShadowParams& params);

// Illuminated fraction in [0, 1] of the Sun seen from point_from_planet_m (position relative to
// the planet's centre in Sun-spacecraft axes) [m]. 0 inside the umbra (or inside the planet),
// 1 in full sunlight, continuous in between.
double illuminated_fraction(const Vec3& point_from_planet_m, const ShadowParams& params);

// Half-angles of the umbra and penumbra cones [rad].
double umbra_half_angle_rad(const ShadowParams& params);
double penumbra_half_angle_rad(const ShadowParams& params);

// Overlap area of two discs of radii r1, r2 whose centres are d apart (any consistent unit).
double disc_overlap_area(double r1, double r2, double d);

}  // namespace ves
