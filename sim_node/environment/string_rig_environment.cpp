#include "environment/string_rig_environment.hpp"

#include "environment/gravity_gradient.hpp"

namespace ves {

OrbitRigEnvironment::OrbitRigEnvironment(const CircularOrbit& orbit, bool gravity_gradient,
                                         bool shadow, ShadowParams shadow_params)
    : orbit_(orbit),
      gravity_gradient_(gravity_gradient),
      shadow_(shadow),
      shadow_params_(shadow_params) {
  shadow_params_.planet_radius_m = orbit_.params().planet_radius_m;
  validate_shadow_params(shadow_params_);
}

Mat3 OrbitRigEnvironment::gravity_gradient_per_s2(double time_s) const {
  if (!gravity_gradient_) return Mat3::Zero();
  return gravity_gradient_tensor(orbit_, time_s);
}

double OrbitRigEnvironment::illuminated_fraction(double time_s,
                                                 const Vec3& offset_from_cm_m) const {
  if (!shadow_) return 1.0;
  return ::ves::illuminated_fraction(orbit_.position_m(time_s) + offset_from_cm_m, shadow_params_);
}

std::shared_ptr<const PlanetEnvironment> make_planet_environment(bool gravitygradient,
                                                                 double gravitygradient_alt_km) {
  if (!gravitygradient) return nullptr;
  return std::make_shared<OrbitRigEnvironment>(
      CircularOrbit::from_altitude_km(gravitygradient_alt_km));
}

}  // namespace ves
