// The solar wind as the string engine sees it: density and velocity vector in the
// Sun-spacecraft frame (docs/architecture.md: +x anti-sunward, +z ecliptic north) as a
// function of simulation time. The environment module plugs its OMNI-driven provider in here.
#pragma once

#include <cmath>

#include "physics/common/vec3.hpp"

namespace ves {

struct WindSample {
  double density_m3 = 0.0;               // proton number density [1/m^3]
  Vec3 velocity_m_per_s = Vec3::Zero();  // flow velocity [m/s]
};

class WindProvider {
 public:
  virtual ~WindProvider() = default;
  // Must not allocate (it is called once per time step).
  virtual WindSample sample(double time_s) const = 0;
};

// The default: constant wind, density nSW / r_AU^2 (radial expansion), speed vSW, flowing along
// +x turned by SWangle [deg] about +z.
class ConstantWind final : public WindProvider {
 public:
  ConstantWind(double nSW_m3, double vSW_m_per_s, double r_AU, double SWangle_deg) {
    const double a = SWangle_deg * 3.14159265358979323846 / 180.0;
    sample_.density_m3 = nSW_m3 / (r_AU * r_AU);
    sample_.velocity_m_per_s = vSW_m_per_s * Vec3(std::cos(a), std::sin(a), 0.0);
  }
  WindSample sample(double /*time_s*/) const override { return sample_; }

 private:
  WindSample sample_;
};

}  // namespace ves
