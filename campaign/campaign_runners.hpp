// Executing a plan's unfinished runs: here with N worker threads (each a sim_node process at a
// time), or as a Slurm job array (each array task executes one chunk of runs with
// `vescampaign task FILE K`). Both print progress lines (done / running / failed, ETA) while
// they wait, and both leave everything in the run folders (run_state.hpp), so an interrupted
// campaign is continued by running the same command again.
#pragma once

#include <atomic>
#include <string>
#include <vector>

#include "campaign_plan.hpp"

namespace ves::campaign {

// Set by SIGINT / SIGTERM: stop starting runs, stop the running ones (they checkpoint).
extern std::atomic<bool> g_stop_requested;
void install_stop_signal_handlers();

// Runs IDS with WORKERS threads. Returns false when interrupted.
bool run_locally(const Plan& plan, const std::vector<int>& ids, int workers);

struct SlurmSubmission {
  std::string campaign_file;  // absolute, as the tasks read it
  std::string vescampaign;    // this program, absolute
};

// Submits the chunks holding IDS as one job array and waits for it. Returns false when
// interrupted (the job keeps running; its id is printed). Throws std::runtime_error when
// sbatch fails.
bool run_on_slurm(const Plan& plan, const std::vector<int>& ids, const SlurmSubmission& how);

// The runs of Slurm array task K (a chunk of slurm_chunk consecutive ids).
std::vector<int> chunk_runs(const Plan& plan, int chunk_index);

// "done 5/16, running 2, failed 1, pending 8"
std::string progress_counts(const Plan& plan, int running);

}  // namespace ves::campaign
