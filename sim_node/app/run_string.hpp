// The pacing loop of a string-engine run (docs/cosimulation.md):
//   free      as fast as possible, the flight algorithm (option `algorithm`) linked in-process;
//   lockstep  Sensors{k} over DDS, wait for Actuators{k} from flight_node, then advance
//             (deterministic: bitwise identical to the same algorithm run free);
//   realtime  paced to the wall clock (t_wall = t0 + t_sim / speed) against an absolute
//             schedule; commands apply at the first tick after they arrive.
#pragma once

#include "io/options.hpp"

namespace ves::app {

// Exit codes of sim_node.
constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitFlightLost = 3;  // lockstep with flight_lost_policy=stop
constexpr int kExitInterrupted = 130;

// Runs the string engine with the given options; prints progress and a summary.
int run_string(const io::Options& options);

}  // namespace ves::app
