// The runs of a campaign: every combination of the [vary] axes (the first axis varies slowest)
// times the [random] draws, each with its sim_node options checked through sim_node's option
// registry and event-script parser, its DDS domain id and partition, and its commands.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "campaign_file.hpp"

namespace ves::campaign {

using NamedValue = std::pair<std::string, std::string>;

struct PlannedRun {
  int id = 0;
  std::vector<NamedValue> parameters;  // the varied and drawn options (and "draw"), table order
  std::vector<NamedValue> options;     // every sim_node option the run sets, [base] first
  int domain_id = 0;
  std::string partition;
  std::string invalid_reason;  // "" : sim_node's checks accept the options
};

// The programs a campaign starts.
struct Programs {
  std::string sim_node;
  std::string flight_node;
};

struct Plan {
  CampaignFile campaign;
  Programs programs;
  std::vector<std::string> parameter_names;
  std::vector<PlannedRun> runs;
};

Plan make_plan(const CampaignFile& campaign, const Programs& programs);

// A run's folder (OUTPUT_DIR/runs/0007) and the argument vectors of its processes.
std::string run_folder(const Plan& plan, int id);
std::vector<std::string> sim_node_arguments(const Plan& plan, const PlannedRun& run,
                                            bool restore_from_checkpoint);
std::vector<std::string> flight_node_arguments(const Plan& plan, const PlannedRun& run);

// The shell command that repeats the run on its own (the summary table's `command`).
std::string run_command_text(const Plan& plan, const PlannedRun& run);

// The plan as `vescampaign plan` prints it.
std::string plan_text(const Plan& plan);

}  // namespace ves::campaign
