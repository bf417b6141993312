// The summary quantities of one run, computed from the files sim_node writes: the time series
// OUTPUT.csv (docs/output_files.md) and the events file OUTPUT.events.csv. Quantities a run's
// outputs do not have (a bodies-engine model has no root tensions) are NaN.
//
// The time-series quantities are taken at the output records (every dt_output): an extreme
// between two records is not seen, so min/max tensions and slack counts are those of the
// sampled series (docs/campaigns.md says so).
#pragma once

#include <string>
#include <vector>

namespace ves::campaign {

struct QuantitySpec {
  std::string name;  // column name in the summary table
  std::string unit;  // UDUNITS spelling, "1" dimensionless
  std::string meaning;
};

// Every quantity a campaign can ask for, in table order.
const std::vector<QuantitySpec>& summary_quantity_specs();
const QuantitySpec* find_summary_quantity(const std::string& name);

// The values of `names` (each a summary_quantity_specs() name) for the run whose outputs are
// CSV_PATH and EVENTS_PATH; TARGET_SPIN_PERIOD_S is the run's spinperiod option. Throws
// std::runtime_error when the CSV cannot be read or has no time column.
std::vector<double> compute_summary_quantities(const std::vector<std::string>& names,
                                               const std::string& csv_path,
                                               const std::string& events_path,
                                               double target_spin_period_s);

}  // namespace ves::campaign
