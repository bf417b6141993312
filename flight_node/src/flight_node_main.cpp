// flight_node: runs a plain-C flight algorithm (vesflight.h) against sim_node over DDS.
//
//   lock-step: for each Sensors{k}: flight_step(), publish Actuators{k}  (deterministic)
//   realtime:  every dt_flightalgo / speed wall seconds, flight_step() on the newest Sensors
// A new sim run (a new run_id in HardwareLimits or Sensors) starts the algorithm anew, or, if
// its HardwareLimits carry restore_flight_state, restores that state (a restored checkpoint).
//
// Exit codes: 0 the sim finished the run, 1 error, 2 bad command line, 3 the sim disappeared
// (with --on-sim-lost exit), 4 no sim within --wait-timeout, 130 interrupted.
// Command line: flight_node_options.hpp (DDS options as sim_node spells them, docs/flight_api.md).
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdarg>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <stdexcept>
#include <string>
#include <thread>
#include <vector>

#include "algorithm_registry.hpp"
#include "flight_bridge.hpp"
#include "flight_node_options.hpp"
#include "flight_runner.hpp"

namespace {

using ves::dds::Clock;
using ves::dds::FlightBridge;
using ves::dds::Millis;

constexpr int kExitFinished = 0;
constexpr int kExitError = 1;
constexpr int kExitUsage = 2;
constexpr int kExitSimLost = 3;
constexpr int kExitNoSim = 4;
constexpr int kExitInterrupted = 130;

using Options = ves::flight::FlightNodeOptions;  // the command line (flight_node_options.hpp)

std::atomic<bool>* g_stop = nullptr;
// SIGINT/SIGTERM: end the run cleanly (internal linkage: no symbol can clash with a plugin's).
static void ves_on_stop_signal(int) {
  if (g_stop != nullptr) g_stop->store(true);
}

class FlightNode {
 public:
  FlightNode(const Options& options, ves::flight::Algorithm algorithm)
      : options_(options), bridge_(options.dds), runner_(std::move(algorithm)) {
    runner_.set_parameters(options.parameters);
  }

  std::atomic<bool>& stop_flag() { return bridge_.request_stop_flag(); }

  int run() {
    say_waiting();
    wait_started_ = Clock::now();
    next_status_ = Clock::now();
    next_realtime_tick_ = Clock::now();
    for (;;) {
      ves::HardwareLimitsData limits;
      if (bridge_.take_limits(limits)) apply_limits(limits);
      const Millis slice = options_.realtime ? realtime_slice() : Millis(500);
      const auto result = bridge_.wait_sensors(slice, sensors_);
      if (result == FlightBridge::WaitResult::kStopped) return finish(kExitInterrupted);
      if (result == FlightBridge::WaitResult::kReceived) {
        have_sensors_ = true;
        if (!options_.realtime && !step_once()) return finish(kExitError);
      } else if (result == FlightBridge::WaitResult::kSimLost) {
        if (sim_finished_soon()) {
          inform("flight_node: sim_node finished the run after %llu ticks\n",
                 static_cast<unsigned long long>(ticks_));
          return finish(kExitFinished);
        }
        std::fprintf(stderr, "flight_node: sim_node on domain %d disappeared (after %llu ticks)\n",
                     options_.dds.domain_id, static_cast<unsigned long long>(ticks_));
        if (options_.exit_on_sim_lost) return finish(kExitSimLost);
        // A new sim run starts from scratch: fresh DDS endpoints (no state of the dead sim),
        // its own HardwareLimits (step_once() waits for them) and flight_init() again.
        bridge_.forget_sim();
        runner_.clear_limits();
        runner_.reset();
        have_sensors_ = false;
        run_id_ = 0;
        limits_run_id_ = 0;
        wait_started_ = Clock::now();
        say_waiting();
      } else if (!bridge_.sim_seen() && options_.wait_timeout_s >= 0 &&
                 Clock::now() - wait_started_ >
                     std::chrono::duration<double>(options_.wait_timeout_s)) {
        std::fprintf(stderr, "flight_node: no sim_node on domain %d within %g s\n",
                     options_.dds.domain_id, options_.wait_timeout_s);
        return finish(kExitNoSim);
      }
      if (options_.realtime && have_sensors_ && Clock::now() >= next_realtime_tick_) {
        if (!step_once()) return finish(kExitError);
        schedule_next_realtime_tick();
      }
      maybe_publish_status("running");
    }
  }

 private:
  // printf to stdout unless --quiet (argument 1 is `this`).
  __attribute__((format(printf, 2, 3))) void inform(const char* format, ...) {
    if (options_.quiet) return;
    va_list args;
    va_start(args, format);
    std::vfprintf(stdout, format, args);
    va_end(args);
    std::fflush(stdout);
  }
  void say_waiting() {
    inform("flight_node: waiting for sim_node on domain %d (partition '%s', profile '%s') ...\n",
           options_.dds.domain_id, options_.dds.partition.c_str(), options_.dds.profile.c_str());
  }

  // New HardwareLimits: the runner clamps with them; a run_id the node has not flown starts
  // that run (limits without a run_id leave that to the Sensors). Throws std::invalid_argument
  // for bad limits, std::runtime_error if the run's flight state cannot be restored.
  void apply_limits(const ves::HardwareLimitsData& limits) {
    runner_.set_limits(limits);
    limits_run_id_ = limits.run_id;
    if (limits.run_id != 0 && limits.run_id != run_id_)
      start_run(limits.run_id, limits.restore_flight_state);
  }

  // The algorithm's state for a new run: restored from `restore_state` if it is non-empty and
  // the algorithm has the hook, else a fresh start (flight_init() at the next step).
  void start_run(std::uint64_t run_id, const std::vector<std::uint8_t>& restore_state) {
    const auto id = static_cast<unsigned long long>(run_id);
    const char* name = runner_.algorithm().name.c_str();
    run_id_ = run_id;
    run_announced_ = false;
    if (restore_state.empty()) {
      runner_.reset();  // flight_init() again
      return;
    }
    if (!runner_.has_state_hook()) {
      runner_.reset();
      std::fprintf(stderr,
                   "flight_node: sim_node run %016llx is a restored run, but algorithm '%s' has "
                   "no state hook (flight_state_size/_save/_restore): the run continues with a "
                   "freshly initialised algorithm (flight_init() at the next tick)\n",
                   id, name);
      return;
    }
    try {
      runner_.restore_state(restore_state);
    } catch (const std::invalid_argument& e) {
      char run[32];
      std::snprintf(run, sizeof run, "%016llx", id);
      throw std::runtime_error(
          std::string("cannot restore HardwareLimits.restore_flight_state of sim_node run ") + run +
          ": " + e.what());
    }
    inform("flight_node: restored the flight state of '%s' (%zu bytes) for sim_node run %016llx\n",
           name, restore_state.size(), id);
  }

  // Runs the algorithm on sensors_ and publishes the answer. False on a fatal error.
  bool step_once() {
    // The limits must be this run's: a sim that stamps its limits with its run_id may deliver
    // them after its first Sensors, and a restored run's flight state comes with them.
    const bool limits_of_other_run = limits_run_id_ != 0 && limits_run_id_ != sensors_.run_id;
    if ((!runner_.has_limits() || limits_of_other_run) && !wait_for_limits(sensors_.run_id)) {
      std::fprintf(stderr,
                   "flight_node: Sensors of sim_node run %016llx arrived but no HardwareLimits "
                   "of that run within 30 s; is the sim publishing ves/limits?\n",
                   static_cast<unsigned long long>(sensors_.run_id));
      return false;
    }
    if (sensors_.run_id != run_id_) start_run(sensors_.run_id, {});  // limits without run_id
    if (!run_announced_) {
      inform("flight_node: running '%s' for sim_node run %016llx (from tick %llu)\n",
             runner_.algorithm().name.c_str(), static_cast<unsigned long long>(sensors_.run_id),
             static_cast<unsigned long long>(sensors_.tick));
      run_announced_ = true;
    }
    try {
      bridge_.publish_actuators(runner_.step(sensors_));
    } catch (const std::exception& e) {
      std::fprintf(stderr, "flight_node: %s\n", e.what());
      return false;
    }
    ++ticks_;
    return true;
  }

  // Waits up to 30 s for HardwareLimits of run `run_id` (or without a run_id).
  bool wait_for_limits(std::uint64_t run_id) {
    const auto start = Clock::now();
    const auto deadline = start + Millis(30000);
    bool said = false;
    ves::HardwareLimitsData limits;
    while (Clock::now() < deadline && !bridge_.request_stop_flag().load()) {
      if (bridge_.take_limits(limits)) {
        apply_limits(limits);
        if (limits_run_id_ == 0 || limits_run_id_ == run_id) return true;
      }
      if (!said && Clock::now() - start > Millis(2000)) {
        std::fprintf(stderr, "flight_node: Sensors arrive but no HardwareLimits yet; waiting\n");
        said = true;
      }
      std::this_thread::sleep_for(Millis(10));
    }
    return false;
  }

  // A clean sim exit may reach us (unmatch) slightly before its final Status sample.
  bool sim_finished_soon() {
    const auto deadline = Clock::now() + Millis(300);
    while (Clock::now() < deadline) {
      if (bridge_.sim_finished()) return true;
      std::this_thread::sleep_for(Millis(20));
    }
    return bridge_.sim_finished();
  }

  Millis realtime_slice() const {
    const auto now = Clock::now();
    if (next_realtime_tick_ <= now) return Millis(0);
    return std::min(Millis(100), std::chrono::duration_cast<Millis>(next_realtime_tick_ - now));
  }

  // Absolute schedule t_wall = t0 + n * dt / speed; late ticks are counted, not caught up.
  void schedule_next_realtime_tick() {
    const double dt_s = runner_.limits().dt_flightalgo_s / options_.speed;
    const auto period = std::chrono::duration_cast<Clock::duration>(
        std::chrono::duration<double>(dt_s > 0 ? dt_s : 1.0));
    next_realtime_tick_ += period;
    const auto now = Clock::now();
    if (next_realtime_tick_ < now) {
      while (next_realtime_tick_ < now) next_realtime_tick_ += period;
      ++overruns_;
    }
  }

  void maybe_publish_status(const char* state) {
    const auto now = Clock::now();
    if (now < next_status_) return;
    next_status_ = now + Millis(1000);
    ves::StatusData status;
    status.node = options_.dds.node_name;
    status.role = "flight";
    status.time_s = have_sensors_ ? sensors_.time_s : 0.0;
    status.overruns = overruns_;
    status.state = have_sensors_ ? state : "waiting";
    bridge_.publish_status(status);
  }

  int finish(int code) {
    bridge_.flush(Millis(1000));
    return code;
  }

  Options options_;
  FlightBridge bridge_;
  ves::flight::FlightRunner runner_;
  ves::SensorsData sensors_;
  bool have_sensors_ = false;
  std::uint64_t run_id_ = 0;         // the run the algorithm's state belongs to
  std::uint64_t limits_run_id_ = 0;  // the run of the runner's limits (0: not given)
  bool run_announced_ = false;       // "running ... for sim_node run" printed for run_id_
  std::uint64_t ticks_ = 0;
  std::uint64_t overruns_ = 0;
  Clock::time_point wait_started_;
  Clock::time_point next_status_;
  Clock::time_point next_realtime_tick_;
};

}  // namespace

int main(int argc, char** argv) {
  Options options;
  try {
    options =
        ves::flight::parse_flight_node_options(std::vector<std::string>(argv + 1, argv + argc));
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "flight_node: %s\n", e.what());
    return kExitUsage;
  }
  if (options.help) std::fputs(ves::flight::flight_node_usage().c_str(), stdout);
  if (options.list_algorithms) {
    for (const auto& n : ves::flight::builtin_algorithm_names()) std::printf("%s\n", n.c_str());
  }
  if (options.help || options.list_algorithms) return 0;
  try {
    auto algorithm = ves::flight::find_algorithm(options.algorithm);
    FlightNode node(options, std::move(algorithm));
    g_stop = &node.stop_flag();
    std::signal(SIGINT, ves_on_stop_signal);
    std::signal(SIGTERM, ves_on_stop_signal);
    const int code = node.run();
    g_stop = nullptr;
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "flight_node: %s\n", e.what());
    return kExitError;
  }
}
