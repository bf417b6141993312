// Executes one run of a plan in its folder: sim_node (and, in lock-step, its flight_node), a
// continuation from the run's checkpoint when an earlier attempt was cut short, then the run's
// summary quantities and its status file (run_state.hpp). Used by the local workers and by
// each Slurm task alike, so both give the same files.
#pragma once

#include <string>

#include "campaign_plan.hpp"

namespace ves::campaign {

enum class RunOutcome {
  kDone,
  kFailed,       // sim_node refused or failed: status file written with the error
  kInterrupted,  // stopped by a signal (killed, preempted): the next attempt continues it
};

// Runs `run` unless its folder says it is done or failed. Blocks until its processes end.
RunOutcome execute_run(const Plan& plan, const PlannedRun& run);

// Sends SIGTERM to every process execute_run() has started and not yet seen end (sim_node then
// writes a checkpoint and exits; a run continues from it next time). Thread-safe.
void terminate_running_children();

}  // namespace ves::campaign
