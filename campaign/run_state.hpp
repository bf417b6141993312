// What a run's folder says about it (OUTPUT_DIR/runs/NNNN), the single source of a campaign's
// progress: written by whoever executes the run (a local worker or a Slurm task), read by
// `run`, `status` and the summary table.
//   status        "done" or "failed" then the error text (absent: not finished)
//   summary.csv   the run's summary quantities, `name,value` lines (exact number texts)
//   run.checkpoint.nc   sim_node's newest checkpoint: an unfinished run continues from it
//   command       the command of the run (run_command_text): a folder of other options is
//                 never taken for this run
//   started_unix  wall time the last attempt started (for the Slurm overhead figure)
#pragma once

#include <string>
#include <vector>

namespace ves::campaign {

enum class RunStatus { kPending, kPartial, kDone, kFailed };

const char* run_status_name(RunStatus s);

struct RunState {
  RunStatus status = RunStatus::kPending;
  std::string error;               // kFailed: the message
  std::vector<double> quantities;  // kDone: in the order asked for
};

RunState read_run_state(const std::string& folder, const std::vector<std::string>& quantities);

void write_run_done(const std::string& folder, const std::vector<std::string>& names,
                    const std::vector<double>& values);
void write_run_failed(const std::string& folder, const std::string& error);

// "" when FOLDER is empty or holds the run of COMMAND, else the reason it does not.
std::string folder_mismatch(const std::string& folder, const std::string& command);

// Writes a small text file whole (through FILE.part and a rename).
void write_text_file(const std::string& path, const std::string& text);

}  // namespace ves::campaign
