#include "physics/electric/coulomb_repulsion.hpp"

#include <cmath>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "physics/electric/esail_force.hpp"

namespace ves {

using namespace constants;

double electron_debye_length_m(double density_m3, double electron_temperature_eV) {
  if (!(density_m3 > 0.0) || !(electron_temperature_eV > 0.0)) {
    std::ostringstream msg;
    msg << "electron_debye_length_m: n = " << density_m3
        << " 1/m^3, T_e = " << electron_temperature_eV << " eV (both must be > 0)";
    throw std::invalid_argument(msg.str());
  }
  // k T_e = T_e[eV] * e, so lambda^2 = eps0 T_e[eV] / (n e)
  return std::sqrt(kEps0_F_per_m * electron_temperature_eV / (density_m3 * kElementaryCharge_C));
}

double coulomb_shielding_radius_m(const CoulombRepulsionParams& p, double density_m3) {
  if (p.shielding_radius_m > 0.0) return p.shielding_radius_m;
  return 2.0 * electron_debye_length_m(density_m3, p.electron_temperature_eV);
}

double tether_line_charge_C_per_m(double potential_V, double effective_radius_m,
                                  double shielding_radius_m) {
  const double ratio = shielding_radius_m / effective_radius_m;
  return 4.0 * kPi * kEps0_F_per_m * potential_V / std::log1p(ratio * ratio);
}

double tether_line_field_V_per_m(double line_charge_C_per_m, double distance_m,
                                 double effective_radius_m, double shielding_radius_m) {
  const double r2 = distance_m * distance_m + effective_radius_m * effective_radius_m;
  const double r02 = shielding_radius_m * shielding_radius_m;
  // (q'/(2 pi eps0)) r0^2 / (r (r^2 + r0^2)) with the softened r in the denominator; the extra
  // factor d / r makes the softened field vanish linearly at d = 0.
  return line_charge_C_per_m / (2.0 * kPi * kEps0_F_per_m) * r02 * distance_m / (r2 * (r2 + r02));
}

void coulomb_force_per_length(int target, const TetherPolyline* tethers, int n_tethers,
                              const CoulombRepulsionParams& params, double density_m3,
                              Vec3* force_per_length_N_per_m) {
  std::ostringstream msg;
  if (tethers == nullptr || force_per_length_N_per_m == nullptr || target < 0 ||
      target >= n_tethers) {
    msg << "coulomb_force_per_length: target = " << target << " of n_tethers = " << n_tethers
        << " or null arrays";
    throw std::invalid_argument(msg.str());
  }
  for (int j = 0; j < n_tethers; ++j) {
    const TetherPolyline& t = tethers[j];
    if (t.n_points < 2 || t.positions_m == nullptr || t.voltage_V == nullptr) {
      msg << "coulomb_force_per_length: tether " << j << " has n_points = " << t.n_points
          << " (needs >= 2) or null arrays";
      throw std::invalid_argument(msg.str());
    }
  }
  if (!(params.effective_radius_m > 0.0)) {
    msg << "coulomb_force_per_length: effective_radius_m = " << params.effective_radius_m
        << " (must be > 0)";
    throw std::invalid_argument(msg.str());
  }
  const double r0 = coulomb_shielding_radius_m(params, density_m3);
  const double a = params.effective_radius_m;
  const TetherPolyline& me = tethers[target];
  for (int k = 0; k < me.n_points; ++k) {
    const Vec3& p = me.positions_m[k];
    const double q_here = tether_line_charge_C_per_m(me.voltage_V[k], a, r0);
    Vec3 f = Vec3::Zero();
    for (int j = 0; j < n_tethers; ++j) {
      if (j == target) continue;
      const TetherPolyline& other = tethers[j];
      // Nearest point of tether j's polyline to p.
      double best_d2 = std::numeric_limits<double>::infinity();
      Vec3 best_point = other.positions_m[0];
      double best_v = other.voltage_V[0];
      for (int s = 0; s + 1 < other.n_points; ++s) {
        const Vec3& a0 = other.positions_m[s];
        const Vec3 seg = other.positions_m[s + 1] - a0;
        const double len2 = seg.squaredNorm();
        double u = len2 > 0.0 ? (p - a0).dot(seg) / len2 : 0.0;
        u = u < 0.0 ? 0.0 : (u > 1.0 ? 1.0 : u);
        const Vec3 q = a0 + u * seg;
        const double d2 = (p - q).squaredNorm();
        if (d2 < best_d2) {
          best_d2 = d2;
          best_point = q;
          best_v = (1.0 - u) * other.voltage_V[s] + u * other.voltage_V[s + 1];
        }
      }
      const double d = std::sqrt(best_d2);
      if (!(d > 0.0)) continue;  // coincident points: direction undefined, softened force 0
      const double q_other = tether_line_charge_C_per_m(best_v, a, r0);
      const double field = tether_line_field_V_per_m(q_other, d, a, r0);
      f += (q_here * field / d) * (p - best_point);
    }
    force_per_length_N_per_m[k] = f;
  }
}

}  // namespace ves
