// vescampaign: parameter sweeps and Monte Carlo campaigns of sim_node runs, on this machine
// or as a Slurm job array (docs/campaigns.md).
//   vescampaign plan FILE                         the runs, checked, without running them
//   vescampaign run FILE [--workers N] [--slurm]  execute the unfinished runs, then the summary
//   vescampaign rerun FILE ID                     execute run ID again from scratch
//   vescampaign status FILE                       progress, failed runs with their errors
//   vescampaign task FILE K                       one Slurm array task (chunk K); run --slurm
//                                                 submits these
#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <iostream>
#include <string>
#include <thread>
#include <vector>

#include "campaign_file.hpp"
#include "campaign_plan.hpp"
#include "campaign_runners.hpp"
#include "io/nearest_name.hpp"
#include "run_execution.hpp"
#include "run_state.hpp"
#include "summary_table.hpp"

namespace {

namespace fs = std::filesystem;
using namespace ves::campaign;

constexpr int kExitOk = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;       // bad command line or campaign file
constexpr int kExitRunsFailed = 3;  // the campaign finished, some runs failed
constexpr int kExitInterrupted = 130;

const char* kUsage =
    "usage: vescampaign COMMAND FILE [options]\n"
    "Runs campaigns of sim_node runs: parameter sweeps, Monte Carlo draws, fault and solar wind\n"
    "combinations (the campaign file format is in docs/campaigns.md).\n\n"
    "Commands:\n"
    "  plan FILE                  check the campaign file and every run's sim_node options,\n"
    "                             print the runs and the command of the first one\n"
    "  run FILE [--workers N]     execute the runs not yet done here, N at a time (default:\n"
    "                             [campaign] workers, else the number of cores), then write\n"
    "                             OUTPUT_DIR/summary.csv, summary.nc and plots/*.png\n"
    "  run FILE --slurm           the same as a Slurm job array (sbatch), waiting for it\n"
    "  rerun FILE ID              execute run ID again from scratch (a failed one, after the\n"
    "                             cause is fixed), then rewrite the summary\n"
    "  status FILE                runs done / partial / failed / waiting; each failed run with\n"
    "                             its error\n"
    "  task FILE K                execute the runs of Slurm array task K (what run --slurm\n"
    "                             submits; not needed by hand)\n"
    "  --help                     this text\n\n"
    "Resuming: run the same command again. Finished runs are kept, runs cut short continue\n"
    "from their last checkpoint (set checkpoint_every in [base]), failed runs are listed and\n"
    "re-run only by `rerun`.\n"
    "Environment: OMP_NUM_THREADS defaults to 1 for the runs (a campaign is parallel over runs).\n"
    "Exit status: 0 every run done, 1 error, 2 bad command line or campaign file, 3 some runs\n"
    "failed (listed), 130 interrupted (run again to continue).\n";

struct UsageError : std::runtime_error {
  using std::runtime_error::runtime_error;
};

std::string own_executable() {
  std::error_code ec;
  const fs::path p = fs::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("vescampaign") : p.string();
}

// A program: the campaign's setting, an environment variable, next to vescampaign, this build
// tree's, or the PATH.
std::string find_program(const std::string& configured, const char* env, const std::string& name,
                         const std::string& build_path) {
  if (!configured.empty()) return configured;
  if (const char* e = std::getenv(env); e && *e) return e;
  const fs::path sibling = fs::path(own_executable()).parent_path() / name;
  if (fs::exists(sibling)) return sibling.string();
  if (fs::exists(build_path)) return build_path;
  if (const char* path = std::getenv("PATH")) {
    std::string dirs = path;
    for (std::size_t a = 0; a <= dirs.size();) {
      const std::size_t b = std::min(dirs.find(':', a), dirs.size());
      const fs::path candidate = fs::path(dirs.substr(a, b - a)) / name;
      if (::access(candidate.c_str(), X_OK) == 0) return candidate.string();
      a = b + 1;
    }
  }
  return name;
}

Plan load_plan(const std::string& file) {
  const CampaignFile c = read_campaign_file(file);
  Programs programs;
  programs.sim_node = find_program(c.sim_node, "VES_SIM_NODE", "sim_node", VES_BUILD_SIM_NODE);
  programs.flight_node =
      find_program(c.flight_node, "VES_FLIGHT_NODE", "flight_node", VES_BUILD_FLIGHT_NODE);
  if (::access(programs.sim_node.c_str(), X_OK) != 0)
    throw UsageError("sim_node not found (tried " + programs.sim_node +
                     "); set sim_node = PATH in [campaign] or $VES_SIM_NODE");
  if (c.flight == FlightPlacement::kLockstep && ::access(programs.flight_node.c_str(), X_OK) != 0)
    throw UsageError("flight_node not found (tried " + programs.flight_node +
                     "); set flight_node = PATH in [campaign] or $VES_FLIGHT_NODE");
  return make_plan(c, programs);
}

int parse_count(const std::string& text, const std::string& what) {
  char* end = nullptr;
  const long v = std::strtol(text.c_str(), &end, 10);
  if (text.empty() || *end != '\0' || v < 0 || v > 1000000)
    throw UsageError(what + ": '" + text + "' is not a whole number >= 0");
  return int(v);
}

// The failed runs with their errors; returns how many.
int list_failed(const Plan& plan, const std::vector<RunState>& states) {
  int failed = 0;
  for (std::size_t i = 0; i < states.size(); ++i) {
    if (states[i].status != RunStatus::kFailed) continue;
    if (failed++ == 0)
      std::cout << "failed runs (fix the cause, then `vescampaign rerun FILE ID`):\n";
    std::cout << "  " << plan.runs[i].id << ": " << states[i].error << "\n";
  }
  return failed;
}

int finish_campaign(const Plan& plan) {
  const std::vector<RunState> states = read_run_states(plan);
  for (const std::string& f : write_summary_table(plan, states))
    std::cout << "vescampaign: wrote " << f << "\n";
  std::cout << "vescampaign: " << write_summary_plots(plan, states) << "\n";
  return list_failed(plan, states) > 0 ? kExitRunsFailed : kExitOk;
}

// Refuses run folders of other options (an edited campaign file, the same output_dir).
void check_run_folders(const Plan& plan) {
  for (const PlannedRun& r : plan.runs) {
    const std::string why = folder_mismatch(run_folder(plan, r.id), run_command_text(plan, r));
    if (!why.empty()) throw UsageError(why);
  }
}

// Holds OUTPUT_DIR/.vescampaign.lock for the rest of the process: one `run` / `rerun` of a
// campaign at a time (two would execute the same runs twice).
void lock_campaign(const Plan& plan) {
  fs::create_directories(plan.campaign.output_dir);
  const std::string path = plan.campaign.output_dir + "/.vescampaign.lock";
  const int fd = ::open(path.c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
  if (fd < 0 || ::flock(fd, LOCK_EX | LOCK_NB) != 0)
    throw UsageError("another vescampaign is running this campaign (" + path + " is locked)");
}

// The runs not yet done or failed.
std::vector<int> unfinished_runs(const Plan& plan) {
  std::vector<int> ids;
  const std::vector<RunState> states = read_run_states(plan);
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].status == RunStatus::kPending || states[i].status == RunStatus::kPartial)
      ids.push_back(plan.runs[i].id);
  return ids;
}

int command_run(const std::string& file, const std::vector<std::string>& options) {
  int workers = -1;
  bool slurm = false;
  for (std::size_t i = 0; i < options.size(); ++i) {
    if (options[i] == "--slurm") {
      slurm = true;
    } else if (options[i] == "--workers" || options[i].rfind("--workers=", 0) == 0) {
      std::string v;
      if (options[i] == "--workers") {
        if (i + 1 >= options.size()) throw UsageError("--workers needs a value");
        v = options[++i];
      } else {
        v = options[i].substr(10);
      }
      workers = parse_count(v, "--workers");
      if (workers < 1) throw UsageError("--workers must be at least 1");
    } else {
      const ves::io::NearestName near = ves::io::nearest_name(options[i], {"--workers", "--slurm"});
      throw UsageError("run: unknown option '" + options[i] + "'" +
                       (near.distance <= 3 ? "; did you mean '" + near.name + "'?" : ""));
    }
  }
  const Plan plan = load_plan(file);
  if (workers < 0) workers = plan.campaign.workers;
  if (workers <= 0) workers = int(std::max(1u, std::thread::hardware_concurrency()));
  check_run_folders(plan);
  lock_campaign(plan);
  const std::vector<int> ids = unfinished_runs(plan);
  std::cout << "vescampaign: campaign " << plan.campaign.name << ", " << plan.runs.size()
            << " runs, " << ids.size() << " to execute"
            << (slurm ? " through Slurm" : " with " + std::to_string(workers) + " workers")
            << "; outputs in " << plan.campaign.output_dir << std::endl;
  install_stop_signal_handlers();
  const bool complete =
      slurm ? run_on_slurm(plan, ids, {fs::absolute(file).string(), own_executable()})
            : run_locally(plan, ids, workers);
  if (!complete) return kExitInterrupted;
  return finish_campaign(plan);
}

int command_status(const std::string& file) {
  const Plan plan = load_plan(file);
  check_run_folders(plan);
  const std::vector<RunState> states = read_run_states(plan);
  std::cout << "campaign " << plan.campaign.name << ": " << progress_counts(plan, 0) << "\n";
  for (std::size_t i = 0; i < states.size(); ++i)
    if (states[i].status == RunStatus::kPartial)
      std::cout << "  " << plan.runs[i].id << ": partial, continues from its checkpoint\n";
  return list_failed(plan, states) > 0 ? kExitRunsFailed : kExitOk;
}

int command_rerun(const std::string& file, const std::string& id_text) {
  const Plan plan = load_plan(file);
  const int id = parse_count(id_text, "rerun ID");
  if (id >= int(plan.runs.size()))
    throw UsageError("rerun: no run " + id_text + " (the campaign has runs 0-" +
                     std::to_string(plan.runs.size() - 1) + ")");
  lock_campaign(plan);
  fs::remove_all(run_folder(plan, id));
  install_stop_signal_handlers();
  std::cout << "vescampaign: run " << id << ": " << run_command_text(plan, plan.runs[size_t(id)])
            << std::endl;
  if (!run_locally(plan, {id}, 1)) return kExitInterrupted;
  return finish_campaign(plan);
}

int command_task(const std::string& file, const std::string& chunk_text) {
  const Plan plan = load_plan(file);
  check_run_folders(plan);
  install_stop_signal_handlers();
  for (int id : chunk_runs(plan, parse_count(chunk_text, "task K"))) {
    if (g_stop_requested.load()) return kExitInterrupted;
    const RunOutcome outcome = execute_run(plan, plan.runs[std::size_t(id)]);
    std::cout << "vescampaign task: run " << id << ": "
              << (outcome == RunOutcome::kDone     ? "done"
                  : outcome == RunOutcome::kFailed ? "failed"
                                                   : "interrupted")
              << std::endl;
    if (outcome == RunOutcome::kInterrupted) return kExitInterrupted;
  }
  return kExitOk;
}

}  // namespace

int main(int argc, char** argv) {
  std::vector<std::string> args(argv + 1, argv + argc);
  for (const std::string& a : args)
    if (a == "--help" || a == "-h") {
      std::cout << kUsage;
      return kExitOk;
    }
  setenv("OMP_NUM_THREADS", "1", 0);  // one core per run unless the user says otherwise
  try {
    if (args.empty()) throw UsageError("no command (plan, run, rerun, status)");
    const std::string& command = args[0];
    const std::vector<std::string> commands = {"plan", "run", "rerun", "status", "task"};
    bool known = false;
    for (const std::string& c : commands) known = known || c == command;
    if (!known) {
      const ves::io::NearestName near = ves::io::nearest_name(command, commands);
      throw UsageError("unknown command '" + command + "'" +
                       (near.distance <= 2 ? "; did you mean '" + near.name + "'?" : ""));
    }
    if (args.size() < 2) throw UsageError(command + " needs a campaign FILE");
    const std::string& file = args[1];
    const std::vector<std::string> rest(args.begin() + 2, args.end());
    if (command == "run") return command_run(file, rest);
    const std::size_t wanted = (command == "rerun" || command == "task") ? 1 : 0;
    if (rest.size() != wanted)
      throw UsageError(command + (wanted ? " takes FILE and one number" : " takes only FILE"));
    if (command == "plan") {
      std::cout << plan_text(load_plan(file));
      return kExitOk;
    }
    if (command == "status") return command_status(file);
    if (command == "rerun") return command_rerun(file, rest[0]);
    return command_task(file, rest[0]);
  } catch (const UsageError& e) {
    std::cerr << "vescampaign: " << e.what() << "\n(vescampaign --help for usage)\n";
    return kExitUsage;
  } catch (const CampaignFileError& e) {
    std::cerr << "vescampaign: " << e.what() << "\n";
    return kExitUsage;
  } catch (const std::exception& e) {
    std::cerr << "vescampaign: error: " << e.what() << "\n";
    return kExitError;
  }
}
