#include "physics/electric/electron_gun.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace ves {

namespace {
void check_limit(const char* name, double value) {
  if (!(value >= 0.0) || !std::isfinite(value)) {
    std::ostringstream msg;
    msg << "ElectronGunLimits: " << name << " = " << value << " (must be finite and >= 0)";
    throw std::invalid_argument(msg.str());
  }
}
}  // namespace

void validate_gun_limits(const ElectronGunLimits& l) {
  check_limit("max_current_A", l.max_current_A);
  check_limit("max_voltage_V", l.max_voltage_V);
  check_limit("perveance_A_per_V1p5", l.perveance_A_per_V1p5);
  check_limit("max_power_W", l.max_power_W);
  check_limit("rel_energy_width", l.rel_energy_width);
  check_limit("min_energy_width_eV", l.min_energy_width_eV);
}

double gun_max_current_A(const ElectronGunLimits& l, double voltage_V) {
  const double v = std::clamp(voltage_V, 0.0, l.max_voltage_V);
  double i_max = std::min(l.max_current_A, l.perveance_A_per_V1p5 * v * std::sqrt(v));
  if (v > 0.0) i_max = std::min(i_max, l.max_power_W / v);
  return i_max;
}

int clamp_gun_command(const ElectronGunLimits& l, double* current_A, double* voltage_V) {
  if (current_A == nullptr || voltage_V == nullptr)
    throw std::invalid_argument("clamp_gun_command: null current or voltage pointer");
  if (!std::isfinite(*current_A) || !std::isfinite(*voltage_V)) {
    std::ostringstream msg;
    msg << "clamp_gun_command: I = " << *current_A << " A, V = " << *voltage_V
        << " V (both must be finite numbers)";
    throw std::invalid_argument(msg.str());
  }
  validate_gun_limits(l);
  const double v = std::clamp(*voltage_V, 0.0, l.max_voltage_V);
  const double i = std::clamp(*current_A, 0.0, gun_max_current_A(l, v));
  const int code =
      (v != *voltage_V || i != *current_A) ? command_code::kClamped : command_code::kOk;
  *voltage_V = v;
  *current_A = i;
  return code;
}

double gun_energy_width_eV(const ElectronGunLimits& l, double voltage_V) {
  return std::max(l.rel_energy_width * std::max(voltage_V, 0.0), l.min_energy_width_eV);
}

double gun_escape_fraction(const ElectronGunLimits& l, double gun_voltage_V,
                           double spacecraft_potential_V) {
  const double width_V = gun_energy_width_eV(l, gun_voltage_V);  // eV -> V for electrons
  if (!(width_V > 0.0)) return spacecraft_potential_V < gun_voltage_V ? 1.0 : 0.0;
  return std::clamp((gun_voltage_V - spacecraft_potential_V) / width_V, 0.0, 1.0);
}

int clamp_resistance(double max_resistance_Ohm, double* resistance_Ohm) {
  if (resistance_Ohm == nullptr)
    throw std::invalid_argument("clamp_resistance: null resistance pointer");
  if (std::isnan(*resistance_Ohm) || !(max_resistance_Ohm >= 0.0)) {
    std::ostringstream msg;
    msg << "clamp_resistance: R = " << *resistance_Ohm << " Ohm, max = " << max_resistance_Ohm
        << " Ohm (R must be a number, max >= 0)";
    throw std::invalid_argument(msg.str());
  }
  if (*resistance_Ohm > max_resistance_Ohm) {
    *resistance_Ohm = max_resistance_Ohm;
    return command_code::kClamped;
  }
  if (*resistance_Ohm < 0.0) {
    *resistance_Ohm = 0.0;
    return command_code::kTooSmall;
  }
  return command_code::kOk;
}

}  // namespace ves
