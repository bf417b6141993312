// Clamping of flight commands to the hardware limits (seed Table 2 return codes).
//
// Used by the flight C API, so that set_gun_CV, set_resistance and set_reel_speed return the
// values actually set at once. The sim is the authority and clamps every received command
// again with its own models: the gun and the potentiometer with the physics core's
// clamp_gun_command and clamp_resistance (physics/electric/electron_gun.hpp), the reel speeds in
// each reel (physics/string/reel.cpp; auxiliary and extra reels after Table 2's length
// scaling). tests/app/hardware_clamp_agreement_test.cpp checks that the gun and potentiometer
// clamps here and in the physics core agree bitwise.
#pragma once

#include <algorithm>
#include <cmath>

#include "messages.hpp"
#include "physics/common/command_code.hpp"

namespace ves {

// Return codes: command_code (the C API's numbers): kOk accepted unchanged; kClamped too large
// (set_resistance) or out of range (the others); kTooSmall too small (set_resistance only);
// kInvalid NaN or infinite input, nothing is set.

struct GunSetting {
  int code = command_code::kOk;  // kOk, kClamped (any value changed) or kInvalid
  double current_A = 0;          // [A] the current actually set
  double voltage_V = 0;          // [V] the voltage actually set
};

// Electron gun (seed Table 1 limits): 0 <= V <= gun_maxvoltage, then
// 0 <= I <= min(gun_maxcurrent, gun_perveance V^(3/2), gun_maxpower / V).
// The voltage has priority (it sets the tether potential, hence the thrust); the current is
// reduced to the closest value allowed at that voltage. Inputs NaN/inf: command_code::kInvalid.
inline GunSetting clamp_gun(const HardwareLimitsData& limits, double current_A, double voltage_V) {
  GunSetting out;
  if (!std::isfinite(current_A) || !std::isfinite(voltage_V)) {
    out.code = command_code::kInvalid;
    return out;
  }
  out.voltage_V = std::clamp(voltage_V, 0.0, limits.gun_maxvoltage_V);
  double max_current_A = limits.gun_maxcurrent_A;
  // Child-Langmuir perveance limit I <= P V^1.5.
  max_current_A = std::min(max_current_A,
                           limits.gun_perveance_A_V1_5 * out.voltage_V * std::sqrt(out.voltage_V));
  if (out.voltage_V > 0)
    max_current_A = std::min(max_current_A, limits.gun_maxpower_W / out.voltage_V);
  out.current_A = std::clamp(current_A, 0.0, std::max(0.0, max_current_A));
  out.code = (out.current_A != current_A || out.voltage_V != voltage_V) ? command_code::kClamped
                                                                        : command_code::kOk;
  return out;
}

struct ClampedValue {
  int code = command_code::kOk;
  double value = 0;
};

// Potentiometer: 0 <= R <= max_resistance [Ohm]. 1 if too large, 2 if too small (Table 2).
inline ClampedValue clamp_resistance(const HardwareLimitsData& limits, double resistance_Ohm) {
  if (!std::isfinite(resistance_Ohm)) return {command_code::kInvalid, 0};
  if (resistance_Ohm > limits.max_resistance_Ohm)
    return {command_code::kClamped, limits.max_resistance_Ohm};
  if (resistance_Ohm < 0) return {command_code::kTooSmall, 0};
  return {command_code::kOk, resistance_Ohm};
}

// Reel outlet speed: reel_minspeed <= v <= reel_maxspeed [m/s]; 1 if clamped.
inline ClampedValue clamp_reel_speed(const HardwareLimitsData& limits, double speed_m_s) {
  if (!std::isfinite(speed_m_s)) return {command_code::kInvalid, 0};
  const double v = std::clamp(speed_m_s, limits.reel_minspeed_m_s, limits.reel_maxspeed_m_s);
  return {v != speed_m_s ? command_code::kClamped : command_code::kOk, v};
}

}  // namespace ves
