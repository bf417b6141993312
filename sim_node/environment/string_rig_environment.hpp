// The string engine's PlanetEnvironment (physics/string/planet_environment.hpp) for runs in
// Earth orbit (options gravitygradient, gravitygradient_alt): the rig's centre of mass on a
// circular orbit (orbit.hpp), the gravity-gradient tensor rotating with it
// (gravity_gradient.hpp) and the conical shadow of the planet at every tether point (shadow.hpp),
// all from the same orbit. docs/environment_forces.md.
#pragma once

#include <memory>

#include "environment/orbit.hpp"
#include "environment/shadow.hpp"
#include "physics/string/planet_environment.hpp"

namespace ves {

class OrbitRigEnvironment final : public PlanetEnvironment {
 public:
  // gravity_gradient: apply the tidal force; shadow: compute the planet's shadow. The shadow
  // params' planet radius is taken from the orbit.
  OrbitRigEnvironment(const CircularOrbit& orbit, bool gravity_gradient = true, bool shadow = true,
                      ShadowParams shadow_params = ShadowParams{});

  bool has_gravity_gradient() const override { return gravity_gradient_; }
  Mat3 gravity_gradient_per_s2(double time_s) const override;
  double illuminated_fraction(double time_s, const Vec3& offset_from_cm_m) const override;

  const CircularOrbit& orbit() const { return orbit_; }

 private:
  CircularOrbit orbit_;
  bool gravity_gradient_;
  bool shadow_;
  ShadowParams shadow_params_;
};

// From the Table 1 options: nullptr when gravitygradient is false (deep space: no gradient, no
// shadow), else an Earth orbit at gravitygradient_alt [km] in the ecliptic plane starting at
// local noon (orbit.hpp), with gradient and shadow.
std::shared_ptr<const PlanetEnvironment> make_planet_environment(bool gravitygradient,
                                                                 double gravitygradient_alt_km);

}  // namespace ves
