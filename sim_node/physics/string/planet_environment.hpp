// A planet near the rig, as the string engine sees it: the tidal (gravity-gradient) field about
// the rig's centre of mass and the planet's shadow. The physics core only knows this interface;
// environment/string_rig_environment.hpp implements it with a circular orbit (environment/orbit),
// the gradient tensor (environment/gravity_gradient) and the conical shadow (environment/shadow).
//
// Frame: the rig's Sun-spacecraft axes (docs/architecture.md), origin at the rig's centre of
// mass, which falls freely on the orbit (the orbit itself is not integrated: only the tidal part of
// gravity acts on the rig). The Sun stays along -x.
#pragma once

#include "physics/common/vec3.hpp"

namespace ves {

class PlanetEnvironment {
 public:
  virtual ~PlanetEnvironment() = default;
  // Whether the gravity gradient acts (the shadow may be wanted without it).
  virtual bool has_gravity_gradient() const = 0;
  // Tidal acceleration tensor G at time t: a(d) = G d for an offset d from the centre of mass
  // [1/s^2]. Called once per step; must not allocate.
  virtual Mat3 gravity_gradient_per_s2(double time_s) const = 0;
  // Fraction of the solar disc visible [0, 1] at offset offset_from_cm_m [m] from the centre of
  // mass at time t. Called per point at the thermal cadence; must not allocate.
  virtual double illuminated_fraction(double time_s, const Vec3& offset_from_cm_m) const = 0;
};

}  // namespace ves
