#include "campaign_runners.hpp"

#include <signal.h>
#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "run_execution.hpp"
#include "run_state.hpp"
#include "shell_words.hpp"

namespace ves::campaign {

std::atomic<bool> g_stop_requested{false};

namespace {

namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

void on_stop_signal(int) {
  g_stop_requested.store(true);
}

double seconds_since(Clock::time_point t0) {
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

std::string clock_text(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0) return "?";
  const long s = long(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%ld:%02ld:%02ld", s / 3600, s / 60 % 60, s % 60);
  return text;
}

// ETA from the runs finished since this command started, shared among the workers.
std::string eta_text(int finished_now, int left, double elapsed_s) {
  if (left == 0) return "0:00:00";
  if (finished_now == 0) return "?";
  return clock_text(elapsed_s / finished_now * left);
}

// Runs a shell command, returns its stdout; sets STATUS to its exit status.
std::string command_output(const std::string& command, int& status) {
  std::string out;
  FILE* p = ::popen(command.c_str(), "r");
  if (!p) {
    status = -1;
    return out;
  }
  char buffer[4096];
  std::size_t n = 0;
  while ((n = std::fread(buffer, 1, sizeof buffer, p)) > 0) out.append(buffer, n);
  const int w = ::pclose(p);
  status = WIFEXITED(w) ? WEXITSTATUS(w) : -1;
  return out;
}

}  // namespace

void install_stop_signal_handlers() {
  struct sigaction sa {};
  sa.sa_handler = on_stop_signal;
  sigemptyset(&sa.sa_mask);
  sigaction(SIGINT, &sa, nullptr);
  sigaction(SIGTERM, &sa, nullptr);
}

std::string progress_counts(const Plan& plan, int running) {
  int done = 0, failed = 0, partial = 0;
  for (const PlannedRun& r : plan.runs) {
    const RunStatus s = read_run_state(run_folder(plan, r.id), {}).status;
    done += s == RunStatus::kDone;
    failed += s == RunStatus::kFailed;
    partial += s == RunStatus::kPartial;
  }
  std::ostringstream out;
  out << "done " << done << "/" << plan.runs.size() << ", running " << running << ", failed "
      << failed << ", waiting " << int(plan.runs.size()) - done - failed - running;
  if (partial > 0) out << " (" << partial << " with a checkpoint)";
  return out.str();
}

bool run_locally(const Plan& plan, const std::vector<int>& ids, int workers) {
  std::atomic<std::size_t> next{0};
  std::atomic<int> running{0}, finished{0};
  std::vector<std::thread> threads;
  const auto t0 = Clock::now();
  for (int w = 0; w < std::max(workers, 1); ++w) {
    threads.emplace_back([&]() {
      while (!g_stop_requested.load()) {
        const std::size_t i = next.fetch_add(1);
        if (i >= ids.size()) return;
        ++running;
        RunOutcome outcome = RunOutcome::kFailed;
        try {
          outcome = execute_run(plan, plan.runs[std::size_t(ids[i])]);
        } catch (const std::exception& e) {
          std::cerr << "vescampaign: run " << ids[i] << ": " << e.what() << "\n";
        }
        --running;
        if (outcome != RunOutcome::kInterrupted) ++finished;
      }
    });
  }
  // Progress every 2 s while the workers run (and once at the end).
  std::string last;
  double last_print_s = -10;
  bool stopping = false;
  while (finished.load() < int(ids.size())) {
    if (g_stop_requested.load() && !stopping) {
      stopping = true;
      std::cerr << "vescampaign: stopping: the running runs write a checkpoint; run the same "
                   "command again to continue\n";
      terminate_running_children();
    }
    if (stopping && running.load() == 0) break;
    bool all_taken = next.load() >= ids.size() && running.load() == 0;
    if (all_taken) break;
    std::this_thread::sleep_for(std::chrono::milliseconds(200));
    const double elapsed = seconds_since(t0);
    if (elapsed - last_print_s >= 2.0) {
      const int left = int(ids.size()) - finished.load();
      const std::string line = progress_counts(plan, running.load()) + ", ETA " +
                               eta_text(finished.load(), left, elapsed) + " (" +
                               std::to_string(workers) + " workers)";
      if (line != last) std::cout << "vescampaign: " << line << std::endl;
      last = line;
      last_print_s = elapsed;
    }
  }
  if (g_stop_requested.load() && !stopping) terminate_running_children();
  for (std::thread& t : threads) t.join();
  std::cout << "vescampaign: " << progress_counts(plan, 0) << ", " << finished.load() << " runs in "
            << clock_text(seconds_since(t0)) << std::endl;
  return !g_stop_requested.load();
}

std::vector<int> chunk_runs(const Plan& plan, int chunk_index) {
  std::vector<int> ids;
  const int chunk = plan.campaign.slurm_chunk;
  for (int id = chunk_index * chunk; id < (chunk_index + 1) * chunk && id < int(plan.runs.size());
       ++id)
    ids.push_back(id);
  return ids;
}

bool run_on_slurm(const Plan& plan, const std::vector<int>& ids, const SlurmSubmission& how) {
  std::set<int> chunks;
  for (int id : ids) chunks.insert(id / plan.campaign.slurm_chunk);
  if (chunks.empty()) return true;
  std::string array;
  for (int k : chunks) array += (array.empty() ? "" : ",") + std::to_string(k);
  const std::string slurm_dir = plan.campaign.output_dir + "/slurm";
  fs::create_directories(slurm_dir);
  const std::string job_name = "vescampaign_" + plan.campaign.name;
  // A job of this campaign still queued or running (an earlier `run --slurm` that stopped
  // waiting): follow it instead of submitting its runs twice.
  int status = 0;
  std::string job = command_output(
      "squeue -h --me -n " + shell_word(job_name) + " -o '%F' 2>/dev/null | head -n 1", status);
  while (!job.empty() && (job.back() == '\n' || job.back() == ' ')) job.pop_back();
  double submitted_unix = 0;
  if (!job.empty() && job.find_first_not_of("0123456789") == std::string::npos) {
    std::cout << "vescampaign: following Slurm job " << job
              << " of this campaign, still queued or running" << std::endl;
  } else {
    job.clear();
  }
  if (job.empty()) {
    // Each task: this program's `task` command on one chunk. The job is requeued when a node
    // fails or the task is preempted; the task then continues its runs from their checkpoints.
    const std::string task = shell_word(how.vescampaign) + " task " +
                             shell_word(how.campaign_file) + " $SLURM_ARRAY_TASK_ID";
    const std::string sbatch =
        "sbatch --parsable --requeue --job-name=" + shell_word(job_name) + " --array=" + array +
        " --cpus-per-task=1 --output=" + shell_word(slurm_dir + "/task_%A_%a.out") + " " +
        plan.campaign.slurm_options + " --wrap=" + shell_word(task) + " 2>&1";
    submitted_unix =
        std::chrono::duration<double>(std::chrono::system_clock::now().time_since_epoch()).count();
    job = command_output(sbatch, status);
    while (!job.empty() && (job.back() == '\n' || job.back() == ' ')) job.pop_back();
    if (status != 0 || job.empty() || job.find_first_not_of("0123456789;") != std::string::npos)
      throw std::runtime_error("sbatch failed (exit status " + std::to_string(status) +
                               "): " + job + "\n  command: " + sbatch);
    job = job.substr(0, job.find(';'));
    write_text_file(slurm_dir + "/job_" + job + ".submitted_unix",
                    std::to_string(submitted_unix) + "\n");
    std::cout << "vescampaign: submitted Slurm job " << job << " (array " << array << ", "
              << ids.size() << " runs); task logs in " << slurm_dir << std::endl;
  }
  const auto t0 = Clock::now();
  std::string last;
  int empty_polls = 0;  // squeue answers without a task of the job, in a row
  while (true) {
    if (g_stop_requested.load()) {
      std::cerr << "vescampaign: stopped waiting; Slurm job " << job << " keeps running (scancel "
                << job
                << " to stop it, `vescampaign status` "
                   "to follow it, the same `run --slurm` to wait for it again)\n";
      return false;
    }
    const std::string queued =
        command_output("squeue -h -j " + job + " -o '%t' 2>/dev/null", status);
    int running = 0, queued_tasks = 0;
    std::istringstream lines(queued);
    for (std::string state; lines >> state;) {
      ++queued_tasks;
      running += state == "R" || state == "CG";
    }
    const std::string line = progress_counts(plan, running) + " (Slurm job " + job + ", " +
                             std::to_string(queued_tasks) + " tasks queued or running)";
    if (line != last) std::cout << "vescampaign: " << line << std::endl;
    last = line;
    // Over when squeue (answering) lists no task of the job: every run has its end status, or
    // it says so three times in a row (a job just submitted may not be listed at once; a
    // failed squeue says nothing).
    if (status == 0 && queued_tasks == 0) {
      bool all_ended = true;
      for (int id : ids)
        all_ended = all_ended &&
                    read_run_state(run_folder(plan, id), {}).status != RunStatus::kPending &&
                    read_run_state(run_folder(plan, id), {}).status != RunStatus::kPartial;
      if (all_ended || ++empty_polls >= 3) break;
    } else {
      empty_polls = 0;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
  }
  // Submission to the start of the first task: Slurm's scheduling latency.
  double first_start = 1e300;
  for (int id : ids) {
    std::ifstream in(run_folder(plan, id) + "/started_unix");
    double t = 0;
    if (in >> t) first_start = std::min(first_start, t);
  }
  std::cout << "vescampaign: Slurm job " << job << " ended after " << clock_text(seconds_since(t0));
  if (first_start < 1e300 && submitted_unix > 0)
    std::printf("; first task started %.2f s after submission", first_start - submitted_unix);
  std::cout << std::endl;
  return true;
}

}  // namespace ves::campaign
