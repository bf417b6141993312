// The hardware limits the flight-side tests fly with (the in-process C API tests and the
// fake_sim stand-in of tests/system). HardwareLimitsData has no defaults: sim_node fills it from
// its options registry, which flight-side code cannot link, so these tests state their own
// input. The numbers are those of seed Table 1 (the tests' expected clamps are derived from
// them); tests/app/hardware_clamp_agreement_test.cpp checks the sim's own limits.
#pragma once

#include <cstdint>

#include "messages.hpp"

namespace ves::test {

inline HardwareLimitsData flight_test_limits(std::int32_t nw) {
  HardwareLimitsData l;
  l.gun_maxcurrent_A = 0.05;
  l.gun_maxvoltage_V = 4e4;
  l.gun_perveance_A_V1_5 = 6e-7;
  l.gun_maxpower_W = 400;
  l.max_resistance_Ohm = 1e9;
  l.reel_minspeed_m_s = -0.1;
  l.reel_maxspeed_m_s = 0.1;
  l.reel_maxacc_m_s2 = 0.1;
  l.nw = nw;
  l.dt_flightalgo_s = 5.0;
  l.extratethers = false;
  l.auxtethers = false;
  return l;
}

}  // namespace ves::test
