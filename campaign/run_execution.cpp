#include "run_execution.hpp"

#include <fcntl.h>
#include <signal.h>
#include <sys/prctl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "io/options.hpp"
#include "run_state.hpp"
#include "summary_quantities.hpp"

namespace ves::campaign {
namespace {

namespace fs = std::filesystem;

std::mutex g_children_mutex;
std::set<pid_t> g_children;

// Starts ARGS in FOLDER with stdout appended to LOG_PATH and stderr to ERR_PATH. The child gets
// SIGTERM when the thread that started it ends (the worker, or vescampaign itself killed), so no
// run outlives its campaign process; sim_node answers it with a checkpoint.
pid_t spawn(const std::vector<std::string>& args, const std::string& folder,
            const std::string& log_path, const std::string& err_path) {
  std::vector<char*> argv;
  for (const std::string& a : args) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const int log = ::open(log_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (log < 0) throw std::runtime_error("cannot open " + log_path + ": " + std::strerror(errno));
  const int err = ::open(err_path.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC, 0644);
  if (err < 0) {
    ::close(log);
    throw std::runtime_error("cannot open " + err_path + ": " + std::strerror(errno));
  }
  std::lock_guard<std::mutex> lock(g_children_mutex);
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    // Only async-signal-safe calls between fork and exec.
    ::prctl(PR_SET_PDEATHSIG, SIGTERM);
    if (::getppid() != parent) ::_exit(127);
    if (::chdir(folder.c_str()) != 0) ::_exit(127);
    ::dup2(log, 1);
    ::dup2(err, 2);
    ::execv(argv[0], argv.data());
    const char msg[] = "vescampaign: cannot execute the program (execv failed)\n";
    [[maybe_unused]] ssize_t n = ::write(2, msg, sizeof msg - 1);
    ::_exit(127);
  }
  ::close(log);
  ::close(err);
  if (pid < 0) throw std::runtime_error(std::string("fork failed: ") + std::strerror(errno));
  g_children.insert(pid);
  return pid;
}

// Waits for PID; returns its wait status.
int wait_for(pid_t pid) {
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  std::lock_guard<std::mutex> lock(g_children_mutex);
  g_children.erase(pid);
  return status;
}

// Waits up to SECONDS for PID, then kills it; returns its wait status.
int wait_or_kill(pid_t pid, double seconds) {
  const auto until = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
  int status = 0;
  while (std::chrono::steady_clock::now() < until) {
    if (::waitpid(pid, &status, WNOHANG) == pid) {
      std::lock_guard<std::mutex> lock(g_children_mutex);
      g_children.erase(pid);
      return status;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(50));
  }
  ::kill(pid, SIGKILL);
  return wait_for(pid);
}

// The error sim_node wrote to stderr (this attempt's; its progress lines left out), in one
// line, else the last line of its log.
std::string error_text(const std::string& err_path, const std::string& log_path) {
  std::ifstream err(err_path);
  std::string line, text;
  while (std::getline(err, line)) {
    if (line.empty() || line.rfind("t = ", 0) == 0 || line.rfind("done: ", 0) == 0) continue;
    text += (text.empty() ? "" : " ") + line;
  }
  if (!text.empty()) return text;
  std::ifstream log(log_path);
  std::string last;
  while (std::getline(log, line))
    if (!line.empty()) last = line;
  return last;
}

void append_line(const std::string& path, const std::string& text) {
  std::ofstream(path, std::ios::app) << text << "\n";
}

// Removes what the campaign does not keep (the summary is computed first).
void drop_unkept_outputs(const std::string& folder, const std::vector<std::string>& keep) {
  const auto kept = [&](const char* what) {
    for (const std::string& k : keep)
      if (k == what) return true;
    return false;
  };
  std::error_code ec;
  if (!kept("csv")) fs::remove(folder + "/run.csv", ec);
  if (!kept("nc")) fs::remove(folder + "/run.nc", ec);
  if (!kept("events")) fs::remove(folder + "/run.events.csv", ec);
  if (!kept("log")) {
    for (const char* f : {"/sim_node.log", "/sim_node.err", "/flight_node.log", "/flight_node.err"})
      fs::remove(folder + f, ec);
  }
  if (!kept("checkpoint")) {
    std::vector<fs::path> checkpoints;  // collected first: no removal while iterating
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().filename().string().rfind("run.checkpoint", 0) == 0)
        checkpoints.push_back(entry.path());
    for (const fs::path& p : checkpoints) fs::remove(p, ec);
  }
}

// The run's spinperiod option (its own value or the registry's default).
double target_spin_period_s(const PlannedRun& run) {
  io::Options o;
  for (const NamedValue& v : run.options) o.set(v.first, v.second, "campaign");
  return o.get<double>("spinperiod");
}

}  // namespace

void terminate_running_children() {
  std::lock_guard<std::mutex> lock(g_children_mutex);
  for (pid_t pid : g_children) ::kill(pid, SIGTERM);
}

RunOutcome execute_run(const Plan& plan, const PlannedRun& run) {
  const std::string folder = run_folder(plan, run.id);
  const RunState before = read_run_state(folder, {});
  if (before.status == RunStatus::kDone) return RunOutcome::kDone;
  if (before.status == RunStatus::kFailed) return RunOutcome::kFailed;
  fs::create_directories(folder);
  if (!fs::exists(folder + "/command"))
    write_text_file(folder + "/command", run_command_text(plan, run) + "\n");
  if (!run.invalid_reason.empty()) {
    write_run_failed(folder, run.invalid_reason);
    return RunOutcome::kFailed;
  }
  const bool resume = before.status == RunStatus::kPartial;
  const std::string sim_log = folder + "/sim_node.log";
  const std::string sim_err = folder + "/sim_node.err";
  const std::string flight_log = folder + "/flight_node.log";
  fs::remove(sim_err);  // the error of this attempt only
  write_text_file(folder + "/started_unix",
                  std::to_string(std::chrono::duration<double>(
                                     std::chrono::system_clock::now().time_since_epoch())
                                     .count()) +
                      "\n");
  const std::vector<std::string> sim_args = sim_node_arguments(plan, run, resume);
  std::string header =
      resume ? "=== vescampaign: continuing from run.checkpoint.nc:" : "=== vescampaign: starting:";
  for (const std::string& a : sim_args) header += " " + a;
  append_line(sim_log, header);

  pid_t flight = -1;
  if (plan.campaign.flight == FlightPlacement::kLockstep) {
    append_line(flight_log, "=== vescampaign: starting flight_node");
    flight =
        spawn(flight_node_arguments(plan, run), folder, flight_log, folder + "/flight_node.err");
  }
  const int status = wait_for(spawn(sim_args, folder, sim_log, sim_err));
  // flight_node ends by itself when sim_node says "finished"; a lost one is stopped.
  if (flight > 0) {
    if (!WIFEXITED(status) || WEXITSTATUS(status) != 0) ::kill(flight, SIGTERM);
    wait_or_kill(flight, 10.0);
  }

  if (WIFSIGNALED(status) || (WIFEXITED(status) && WEXITSTATUS(status) >= 128)) {
    append_line(sim_log,
                "=== vescampaign: interrupted (" +
                    (WIFSIGNALED(status) ? std::string("signal ") + std::to_string(WTERMSIG(status))
                                         : "exit code " + std::to_string(WEXITSTATUS(status))) +
                    "); the next `vescampaign run` continues it");
    return RunOutcome::kInterrupted;
  }
  if (WEXITSTATUS(status) != 0) {
    write_run_failed(folder, error_text(sim_err, sim_log) + " (sim_node exit code " +
                                 std::to_string(WEXITSTATUS(status)) + ")");
    return RunOutcome::kFailed;
  }
  try {
    const std::vector<double> q =
        compute_summary_quantities(plan.campaign.summary, folder + "/run.csv",
                                   folder + "/run.events.csv", target_spin_period_s(run));
    drop_unkept_outputs(folder, plan.campaign.keep);
    write_run_done(folder, plan.campaign.summary, q);
    return RunOutcome::kDone;
  } catch (const std::exception& e) {
    write_run_failed(folder, std::string("summary: ") + e.what() +
                                 " (the campaign needs output_format csv or both)");
    return RunOutcome::kFailed;
  }
}

}  // namespace ves::campaign
