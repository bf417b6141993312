#include "physics/thermal/wire_thermal.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ves {

using namespace constants;

namespace {
constexpr double kPiThermal = 3.14159265358979323846;

void check_positive(const char* name, double v, bool allow_zero) {
  const bool ok = std::isfinite(v) && (allow_zero ? v >= 0.0 : v > 0.0);
  if (!ok) {
    std::ostringstream msg;
    msg << "WireThermalParams: " << name << " = " << v << " (must be finite and "
        << (allow_zero ? ">= 0" : "> 0") << ")";
    throw std::invalid_argument(msg.str());
  }
}

inline double pow4(double x) {
  const double x2 = x * x;
  return x2 * x2;
}
}  // namespace

void validate_wire_thermal_params(const WireThermalParams& p) {
  check_positive("absorptivity", p.absorptivity, true);
  check_positive("emissivity", p.emissivity, false);
  check_positive("wire_radius_m", p.wire_radius_m, false);
  check_positive("density_kg_m3", p.density_kg_m3, false);
  check_positive("specific_heat_J_kgK", p.specific_heat_J_kgK, false);
  check_positive("solar_constant_W_m2", p.solar_constant_W_m2, true);
  check_positive("r_AU", p.r_AU, false);
  check_positive("background_temperature_K", p.background_temperature_K, true);
}

double wire_sun_sine(const Vec3& wire_unit, const Vec3& sun_unit) {
  return std::min(1.0, wire_unit.cross(sun_unit).norm());
}

double wire_absorbed_power_W_per_m(const WireThermalParams& p, double sun_sine,
                                   double illuminated_fraction) {
  const double flux = p.solar_constant_W_m2 / (p.r_AU * p.r_AU);  // [W/m^2]
  return p.absorptivity * flux * std::clamp(illuminated_fraction, 0.0, 1.0) *
         (2.0 * p.wire_radius_m) * std::fabs(sun_sine);
}

double wire_emitted_power_W_per_m(const WireThermalParams& p, double temperature_K) {
  return p.emissivity * kStefanBoltzmann_W_m2K4 *
         (pow4(temperature_K) - pow4(p.background_temperature_K)) *
         (2.0 * kPiThermal * p.wire_radius_m);
}

double wire_heat_capacity_J_per_mK(const WireThermalParams& p) {
  return p.density_kg_m3 * kPiThermal * p.wire_radius_m * p.wire_radius_m * p.specific_heat_J_kgK;
}

double wire_cooling_coefficient(const WireThermalParams& p) {
  return p.emissivity * kStefanBoltzmann_W_m2K4 * 2.0 * kPiThermal * p.wire_radius_m /
         wire_heat_capacity_J_per_mK(p);
}

double wire_equilibrium_temperature_K(const WireThermalParams& p, double sun_sine,
                                      double illuminated_fraction) {
  const double absorbed = wire_absorbed_power_W_per_m(p, sun_sine, illuminated_fraction);
  const double t4 =
      absorbed / (p.emissivity * kStefanBoltzmann_W_m2K4 * 2.0 * kPiThermal * p.wire_radius_m) +
      pow4(p.background_temperature_K);
  return std::sqrt(std::sqrt(t4));
}

double wire_temperature_rate_K_per_s(const WireThermalParams& p, double temperature_K,
                                     double sun_sine, double illuminated_fraction) {
  return (wire_absorbed_power_W_per_m(p, sun_sine, illuminated_fraction) -
          wire_emitted_power_W_per_m(p, temperature_K)) /
         wire_heat_capacity_J_per_mK(p);
}

namespace {

void check_temperature_and_step(double temperature_K, double dt_s) {
  if (!(dt_s >= 0.0) || !std::isfinite(dt_s) || !(temperature_K >= 0.0) ||
      !std::isfinite(temperature_K)) {
    std::ostringstream msg;
    msg << "advance_wire_temperature_K: T = " << temperature_K << " K, dt = " << dt_s
        << " s (both must be finite and >= 0)";
    throw std::invalid_argument(msg.str());
  }
}

// advance_wire_temperature_K once p, T and dt have been checked (advance_tether_temperatures
// checks p once per tether, not per point).
double advance_checked(const WireThermalParams& p, double temperature_K, double sun_sine,
                       double illuminated_fraction, double dt_s) {
  const double k = wire_cooling_coefficient(p);
  const double t_eq = wire_equilibrium_temperature_K(p, sun_sine, illuminated_fraction);
  const double t0 = temperature_K;
  if (dt_s == 0.0 || t0 == t_eq) return t0;
  if (!(t_eq > 0.0)) {
    // Full shadow, no background: dT/dt = -k T^4 -> T = (T0^-3 + 3 k t)^(-1/3).
    if (t0 == 0.0) return 0.0;
    return 1.0 / std::cbrt(1.0 / (t0 * t0 * t0) + 3.0 * k * dt_s);
  }
  // dT/dt = k (Te^4 - T^4). With u = T / Te and tau = k Te^3 t it separates into
  // Psi(u1) = Psi(u0) + tau, Psi(u) = (ln|(1+u)/(1-u)| + 2 atan u) / 4, dPsi/du = 1/(1-u^4).
  // Psi is monotone on each side of u = 1, so Newton's method kept inside a shrinking bracket
  // (bisection fallback) finds u1 between u0 and 1 to machine precision.
  auto psi = [](double u) {
    return 0.25 * (std::log(std::fabs((1.0 + u) / (1.0 - u))) + 2.0 * std::atan(u));
  };
  const double u0 = t0 / t_eq;
  const double tau = k * t_eq * t_eq * t_eq * dt_s;
  const double target = psi(u0) + tau;
  const bool heating = u0 < 1.0;
  // Bracket [lo, hi] around the solution; psi(u) - target has opposite signs at its ends.
  double lo = heating ? u0 : 1.0, hi = heating ? 1.0 : u0;
  double u = u0;
  for (int it = 0; it < 200; ++it) {
    const double g = psi(u) - target;
    // Heating (psi increasing on u < 1): g < 0 means u is too small. Cooling (psi decreasing
    // on u > 1, growing without bound as u -> 1+): g < 0 means u is too large.
    if ((g < 0.0) == heating) {
      lo = u;
    } else {
      hi = u;
    }
    double next = u - g * (1.0 - pow4(u));
    if (!(next > lo && next < hi)) next = 0.5 * (lo + hi);
    const double step = std::fabs(next - u);
    u = next;
    if (step <= 4e-16 * u || hi - lo <= 4e-16 * hi) break;
  }
  return u * t_eq;
}

}  // namespace

double advance_wire_temperature_K(const WireThermalParams& p, double temperature_K, double sun_sine,
                                  double illuminated_fraction, double dt_s) {
  check_temperature_and_step(temperature_K, dt_s);
  validate_wire_thermal_params(p);
  return advance_checked(p, temperature_K, sun_sine, illuminated_fraction, dt_s);
}

void advance_tether_temperatures(const WireThermalParams& p, int n_points, const Vec3* positions_m,
                                 const Vec3& sun_unit, const double* illuminated_fraction,
                                 double dt_s, double* temperature_K) {
  if (n_points < 2 || positions_m == nullptr || temperature_K == nullptr) {
    std::ostringstream msg;
    msg << "advance_tether_temperatures: n_points = " << n_points
        << " (needs >= 2) or null positions/temperature array";
    throw std::invalid_argument(msg.str());
  }
  validate_wire_thermal_params(p);
  for (int k = 0; k < n_points; ++k) {
    const int a = k > 0 ? k - 1 : 0;
    const int b = k < n_points - 1 ? k + 1 : n_points - 1;
    const Vec3 d = positions_m[b] - positions_m[a];
    const double len = d.norm();
    // A degenerate (zero-length) neighbourhood has no direction: treat it as broadside.
    const double sine = len > 0.0 ? wire_sun_sine(d / len, sun_unit) : 1.0;
    const double lit = illuminated_fraction != nullptr ? illuminated_fraction[k] : 1.0;
    check_temperature_and_step(temperature_K[k], dt_s);
    temperature_K[k] = advance_checked(p, temperature_K[k], sine, lit, dt_s);
  }
}

double thermal_rest_length_m(double reference_length_m, double temperature_K,
                             double reference_temperature_K, double expansion_per_K) {
  return reference_length_m * (1.0 + expansion_per_K * (temperature_K - reference_temperature_K));
}

}  // namespace ves
