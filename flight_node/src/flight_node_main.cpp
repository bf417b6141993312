// flight_node: runs a plain-C flight algorithm (vesflight.h) against sim_node over DDS.
//
//   lock-step: for each Sensors{k}: flight_step(), publish Actuators{k}  (deterministic)
//   realtime:  every dt_flightalgo / speed wall seconds, flight_step() on the newest Sensors
// A new sim run (a new run_id in HardwareLimits or Sensors) starts the algorithm anew, or, if
// its HardwareLimits carry restore_flight_state, restores that state (a restored checkpoint).
//
// Exit codes: 0 the sim finished the run, 1 error, 2 bad command line, 3 the sim disappeared
// (with --on-sim-lost exit), 4 no sim within --wait-timeout, 130 interrupted.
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

struct Options {
  ves::dds::DdsConfig dds;
  std::string algorithm = "spin_control";
  bool realtime = false;
  double speed = 1.0;            // realtime: sim seconds per wall second
  bool exit_on_sim_lost = true;  // else wait for a new sim
  double wait_timeout_s = -1;    // < 0: wait for a sim forever
  bool quiet = false;
};

void print_help() {
  std::printf(
      "usage: flight_node [options]\n"
      "Runs a plain-C flight algorithm (flight_node/include/vesflight.h) against sim_node.\n\n"
      "  --algorithm NAME|PATH  built-in algorithm name, or a shared library exporting\n"
      "                         flight_step() (optionally flight_init() and the state hook\n"
      "                         flight_state_size/_save/_restore) [spin_control]\n"
      "  --list-algorithms      print the built-in algorithms and exit\n"
      "  --pacing lockstep|realtime  answer every Sensors tick (deterministic) or run on the\n"
      "                         node's own clock from the newest sensors [lockstep]\n"
      "  --speed X              realtime: simulated seconds per wall second [1]\n"
      "  --domain N             DDS domain id 0..232 [0]\n"
      "  --partition NAME       DDS partition shared with sim_node [vesvision]\n"
      "  --profile NAME         participant profile: ves_local (shared memory + loopback),\n"
      "                         ves_shm, ves_udp (other hosts) [ves_local]\n"
      "  --qos-file FILE        QoS XML file (default: the built-in idl/vesvision_qos.xml)\n"
      "  --on-sim-lost exit|wait  when sim_node disappears: exit (code 3) or wait for a new\n"
      "                         one [exit]\n"
      "  --wait-timeout S       give up (code 4) if no sim_node appears within S seconds [-1:\n"
      "                         wait forever]\n"
      "  --quiet                only errors\n"
      "  --help                 this text\n"
      "Exit codes: 0 sim finished, 1 error, 2 usage, 3 sim lost, 4 no sim, 130 interrupted.\n");
}

// Parses the command line; throws std::invalid_argument with the offending option.
Options parse(int argc, char** argv, bool& done) {
  Options o;
  o.dds.node_name = "flight_node";
  done = false;
  auto value = [&](int& i) -> std::string {
    if (i + 1 >= argc)
      throw std::invalid_argument(std::string("option ") + argv[i] + " needs a value");
    return argv[++i];
  };
  auto number = [](const std::string& option, const std::string& text) {
    char* end = nullptr;
    const double v = std::strtod(text.c_str(), &end);
    if (end == text.c_str() || *end != '\0' || !std::isfinite(v))
      throw std::invalid_argument("option " + option + ": '" + text + "' is not a number");
    return v;
  };
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    if (a == "--help" || a == "-h") {
      print_help();
      done = true;
    } else if (a == "--list-algorithms") {
      for (const auto& n : ves::flight::builtin_algorithm_names()) std::printf("%s\n", n.c_str());
      done = true;
    } else if (a == "--algorithm") {
      o.algorithm = value(i);
    } else if (a == "--pacing") {
      const std::string p = value(i);
      if (p != "lockstep" && p != "realtime")
        throw std::invalid_argument("option --pacing: '" + p + "' is not lockstep or realtime");
      o.realtime = p == "realtime";
    } else if (a == "--speed") {
      o.speed = number(a, value(i));
      if (!(o.speed > 0)) throw std::invalid_argument("option --speed: must be positive");
    } else if (a == "--domain") {
      const double d = number(a, value(i));
      if (d != static_cast<int>(d) || d < 0 || d > ves::dds::kMaxDomainId)
        throw std::invalid_argument("option --domain: " + std::string(argv[i]) +
                                    " is not an integer in 0..232");
      o.dds.domain_id = static_cast<int>(d);
    } else if (a == "--partition") {
      o.dds.partition = value(i);
    } else if (a == "--profile") {
      o.dds.profile = value(i);
    } else if (a == "--qos-file") {
      o.dds.qos_file = value(i);
    } else if (a == "--on-sim-lost") {
      const std::string p = value(i);
      if (p != "exit" && p != "wait")
        throw std::invalid_argument("option --on-sim-lost: '" + p + "' is not exit or wait");
      o.exit_on_sim_lost = p == "exit";
    } else if (a == "--wait-timeout") {
      o.wait_timeout_s = number(a, value(i));
    } else if (a == "--quiet") {
      o.quiet = true;
    } else {
      throw std::invalid_argument("unknown option '" + a + "' (see --help)");
    }
  }
  return o;
}

std::atomic<bool>* g_stop = nullptr;
// SIGINT/SIGTERM: end the run cleanly (internal linkage: no symbol can clash with a plugin's).
static void ves_on_stop_signal(int) {
  if (g_stop != nullptr) g_stop->store(true);
}

class FlightNode {
 public:
  FlightNode(const Options& options, ves::flight::Algorithm algorithm)
      : options_(options), bridge_(options.dds), runner_(std::move(algorithm)) {}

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
    bool done = false;
    options = parse(argc, argv, done);
    if (done) return 0;
  } catch (const std::invalid_argument& e) {
    std::fprintf(stderr, "flight_node: %s\n", e.what());
    return kExitUsage;
  }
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
