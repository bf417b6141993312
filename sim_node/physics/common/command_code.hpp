// Return codes of every command (the seed's Table 2 convention): the string rig, its reels, the
// electron gun and potentiometer clamps, the sim's answers to flight commands and the flight C
// API all use these numbers. flight_node/include/vesflight.h (plain C99, self-contained) defines
// the same values as its VES_* macros; flight_node/src/flight_api.cpp checks them equal.
// Dependency-free on purpose: idl/hardware_clamp.hpp (built into flight_node) includes it too.
#pragma once

namespace ves::command_code {

inline constexpr int kOk = 0;            // VES_OK: accepted unchanged
inline constexpr int kClamped = 1;       // VES_CLAMPED: too large or out of range, the limit used
inline constexpr int kTooSmall = 2;      // VES_TOO_SMALL: too small, the limit used
inline constexpr int kInvalid = -1;      // VES_EINVAL: NaN/infinite value or NULL; nothing set
inline constexpr int kBadIndex = -2;     // VES_EINDEX: no tether (or string) of that index
inline constexpr int kUnavailable = -3;  // VES_EUNAVAIL: no such reel here, or the tether is cut

}  // namespace ves::command_code
