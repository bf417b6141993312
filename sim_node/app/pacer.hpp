// The run layer's pacer: one loop for every engine (sim_engine.hpp) and every pacing
// (ARCHITECTURE.md section 2):
//   free      as fast as possible; the flight algorithm (option `algorithm`) linked in-process;
//   lockstep  Sensors{k} over DDS, wait for Actuators{k} from flight_node, then advance
//             (deterministic: bitwise identical to the same algorithm run free);
//   realtime  paced to the wall clock (t_wall = t0 + (t_sim - t_start) / speed) against an
//             absolute schedule; commands apply at the first tick after they arrive.
// It also owns signals (SIGINT/SIGTERM end the run cleanly), Status and Scene publication,
// viewer keys, lateness statistics, the progress line, checkpoints (checkpoint.hpp) and the
// end-of-run summary.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "exit_codes.hpp"
#include "io/options.hpp"
#include "sim_engine.hpp"

namespace ves::app {

// Where a restored run continues (from the checkpoint's run part); absent for a fresh run.
struct PacerResume {
  std::uint64_t tick = 0;                  // the first tick to run
  double tick_origin_s = 0.0;              // t_k = tick_origin_s + k * tick [s]
  double next_checkpoint_s = 0.0;          // [s]
  std::vector<std::uint8_t> flight_state;  // the flight algorithm's state (empty: none)
  std::string flight_algorithm;            // who wrote it
  std::string from_path;                   // the checkpoint file
};

// Called from the SIGINT/SIGTERM handler (must be async-signal-safe), e.g. to interrupt a Lua
// script busy in a loop; nullptr: none.
void set_signal_interrupt_hook(void (*hook)());

// Runs the engine to its end (or a stop event, a signal, a lost flight node); prints progress
// and the summary. `options` are the run's (checkpoints store them). Returns an exit code.
int run_paced(SimEngine& engine, const io::Options& options, const PacerResume* resume);

}  // namespace ves::app
