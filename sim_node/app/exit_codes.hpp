// Exit codes of sim_node (also listed in `sim_node --help`).
#pragma once

namespace ves::app {

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;          // bad options or event script
constexpr int kExitFlightLost = 3;     // lockstep with flight_lost_policy=stop
constexpr int kExitBlowUp = 4;         // the bodies engine blew up (its last good state is dumped)
constexpr int kExitInterrupted = 128;  // + the signal number (SIGINT 130, SIGTERM 143)

}  // namespace ves::app
