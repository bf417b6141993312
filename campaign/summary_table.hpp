// The campaign's results, one row per run: OUTPUT_DIR/summary.csv and summary.nc (id, status,
// the parameters, the summary quantities, the error of a failed run and the command that
// repeats the run), and gnuplot PNG plots in OUTPUT_DIR/plots (a histogram of each quantity,
// a scatter of each quantity against each numeric parameter). Nothing in them depends on where
// or when the runs were executed, so a local and a Slurm campaign give the same bytes.
#pragma once

#include <string>
#include <vector>

#include "campaign_plan.hpp"
#include "run_state.hpp"

namespace ves::campaign {

std::vector<RunState> read_run_states(const Plan& plan);

// Writes summary.csv and summary.nc; returns their paths.
std::vector<std::string> write_summary_table(const Plan& plan, const std::vector<RunState>& states);

// Writes the plots with gnuplot; returns a one-line note of what was written (or why not).
std::string write_summary_plots(const Plan& plan, const std::vector<RunState>& states);

}  // namespace ves::campaign
