#include "pacer.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "algorithm_registry.hpp"
#include "checkpoint.hpp"
#include "flight_runner.hpp"
#include "io/progress.hpp"
#include "sim_bridge.hpp"

namespace ves::app {
namespace {

std::atomic<int> g_signals{0};                  // SIGINT/SIGTERM received so far
std::atomic<bool> g_first_signal_waits{false};  // lock-step: finish the tick for the checkpoint
std::atomic<bool>* g_bridge_stop = nullptr;     // makes a blocking DDS wait return at once
std::atomic<int> g_signal_number{0};            // the first signal's number
void (*g_interrupt_hook)() = nullptr;

void handle_stop_signal(int signo) {
  const int n = g_signals.fetch_add(1) + 1;
  if (n == 1) g_signal_number.store(signo);
  if (g_interrupt_hook != nullptr) g_interrupt_hook();
  // A second signal always stops at once; the first one lets a lock-step tick finish when a
  // checkpoint needs the flight node's state of that tick.
  if (g_bridge_stop != nullptr && (n > 1 || !g_first_signal_waits.load()))
    g_bridge_stop->store(true);
}

using WallClock = std::chrono::steady_clock;
double wall_seconds(WallClock::time_point t0) {
  return std::chrono::duration<double>(WallClock::now() - t0).count();
}

// Median, 99th percentile and sum of a non-empty set of durations [s].
struct Spread {
  double median = 0, p99 = 0, total = 0;
};
Spread spread_of(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  Spread s;
  s.median = v[v.size() / 2];
  s.p99 = v[std::min(v.size() - 1, v.size() * 99 / 100)];
  for (double x : v) s.total += x;
  return s;
}

// How long a lock-step tick still waits once no flight node is alive (liveliness lost).
constexpr dds::Millis kLostGrace(1500);

// Lock-step tick 0: the flight node may still be starting. flight_wait_first < 0: wait until
// one answers (a reminder every 10 s), else at most flight_wait_first seconds. every_second()
// runs once per second of waiting (the Scene and Status for viewers that join meanwhile).
dds::SimBridge::WaitResult wait_first_answer(dds::SimBridge& bridge, const io::SimOptions& o,
                                             std::uint64_t tick, ActuatorsData& out,
                                             const std::function<void()>& every_second) {
  const bool forever = o.flight_wait_first < 0;
  const auto limit = dds::Millis(static_cast<long>(o.flight_wait_first * 1000));
  const dds::Millis slice(1000);
  for (dds::Millis waited(0);; waited += slice) {
    const dds::Millis wait = forever ? slice : std::min(slice, limit - waited);
    const auto res = bridge.wait_actuators(tick, wait, out, wait);
    if (res == dds::SimBridge::WaitResult::kReceived ||
        res == dds::SimBridge::WaitResult::kStopped || (!forever && waited + wait >= limit))
      return res;
    every_second();
    if (forever && (waited + slice).count() % 10000 == 0)
      std::cout << "sim_node: still waiting for flight_node on domain " << o.domain_id
                << ", partition '" << o.partition << "' (" << (waited + slice).count() / 1000
                << " s)" << std::endl;
  }
}

// One run: the loop of run_paced() and the state it keeps between ticks.
class Pacer {
 public:
  Pacer(SimEngine& sim, const io::Options& options, const PacerResume* resume)
      : sim_(sim), opts_(options), o_(options.values()), resume_(resume) {}

  int run();

 private:
  void set_up_flight_and_dds();
  void publish_scene_and_status(std::uint64_t k, const char* state);
  bool checkpointing() const { return o_.checkpoint_every > 0; }
  // The flight state a checkpoint at the top of tick k needs: the state after step k-1.
  bool flight_state_ready(std::uint64_t k) const;
  void write_checkpoint(std::uint64_t k, double t_k);
  // Lock-step / real-time exchange of one tick; false ends the run (exit_code_ set).
  bool exchange_over_dds(std::uint64_t k, double t_k,
                         std::chrono::steady_clock::time_point publish_start);
  void print_run_summary(double wall_s) const;
  void take_viewer_keys();
  void publish_events();  // printed and, with DDS, published

  SimEngine& sim_;
  const io::Options& opts_;
  const io::SimOptions o_;
  const PacerResume* resume_;
  bool free_pacing_ = true;
  bool publish_scene_ = false;
  std::optional<flight::FlightRunner> local_algorithm_;
  std::unique_ptr<dds::SimBridge> bridge_;
  WallClock::time_point wall0_ = WallClock::now();
  double t_start_s_ = 0.0;  // simulated time of the first tick (0 unless restored) [s]
  double last_scene_wall_ = -1e9;
  int exit_code_ = kExitOk;
  bool flight_was_lost_ = false;
  std::uint64_t ticks_ = 0, ticks_without_answer_ = 0, overruns_ = 0;
  std::uint64_t viewer_keys_ = 0, viewer_keys_handled_ = 0;
  std::vector<double> lateness_s_;  // realtime: how late each tick started [s]
  // Lock-step, ticks k >= 1: publish Sensors{k} -> Actuators{k} taken (round trip), and the
  // part of it the sim spent blocked, after its overlapped work (the real cost of the exchange).
  std::vector<double> round_trip_s_, blocked_s_;
  double first_answer_s_ = -1;  // lock-step: wall time to the first answer
  ActuatorsData actuators_;
  // Checkpoints.
  double next_checkpoint_s_ = 0.0;
  std::vector<std::uint8_t> flight_state_;     // the flight algorithm's latest saved state
  std::int64_t flight_state_after_tick_ = -1;  // the tick whose step it follows (-1: none)
  bool flight_has_hook_ = false;
  std::uint64_t checkpoints_ = 0;
  double checkpoint_wall_s_ = 0.0;
  std::uint64_t checkpoint_bytes_ = 0;
};

void Pacer::set_up_flight_and_dds() {
  free_pacing_ = o_.pacing == "free";
  const bool use_dds = !free_pacing_ || o_.publish_scene == "true";
  publish_scene_ = o_.publish_scene == "true" || (o_.publish_scene == "auto" && !free_pacing_);
  if (!free_pacing_ && o_.pacing == "lockstep" && !sim_.has_flight_interface())
    throw io::OptionError("option 'pacing' = 'lockstep': the " + std::string(sim_.engine_name()) +
                          " engine has no flight interface (Table 2 sensors and actuators) to "
                          "exchange with a flight node; use pacing realtime or free");
  HardwareLimitsData limits = sim_.has_flight_interface() ? sim_.limits() : HardwareLimitsData{};
  if (free_pacing_ && o_.algorithm != "none" && sim_.has_flight_interface()) {
    local_algorithm_.emplace(flight::find_algorithm(o_.algorithm));
    local_algorithm_->set_limits(limits);
    try {
      local_algorithm_->set_parameters(flight::parse_algorithm_parameters({o_.algorithm_param}));
    } catch (const std::invalid_argument& e) {
      throw io::OptionError(std::string("option 'algorithm_param': ") + e.what());
    }
    flight_has_hook_ = local_algorithm_->has_state_hook();
    std::cout << "sim_node: flight algorithm '" << o_.algorithm << "' in-process\n";
    if (resume_ && !resume_->flight_state.empty()) {
      if (flight_has_hook_) {
        local_algorithm_->restore_state(resume_->flight_state);
        std::cout << "sim_node: flight algorithm state restored from " << resume_->from_path
                  << "\n";
      } else {
        sim_.note_event("flight_reinitialised",
                        "the checkpoint holds a flight state but algorithm '" + o_.algorithm +
                            "' has no state hook: it starts anew",
                        "sim_node");
      }
    }
  }
  if (use_dds) {
    dds::DdsConfig cfg;
    cfg.domain_id = o_.domain_id;
    cfg.partition = o_.partition;
    cfg.profile = o_.dds_profile;
    cfg.qos_file = o_.qos_file;
    cfg.security_dir = o_.security;
    cfg.node_name = "sim_node";
    bridge_ = std::make_unique<dds::SimBridge>(cfg);
    g_bridge_stop = &bridge_->request_stop_flag();
    bridge_->set_poll_before_block(
        std::chrono::microseconds(static_cast<long>(o_.lockstep_poll * 1000.0)));
    if (g_signals.load() > 0) bridge_->stop();
    // A restored run is a new run for the flight node (new run id); the checkpoint's flight
    // state goes with the limits, for a flight node whose algorithm has the state hook.
    if (resume_) limits.restore_flight_state = resume_->flight_state;
    if (sim_.has_flight_interface()) bridge_->publish_limits(limits);
    StatusData st;
    st.node = "sim_node";
    st.state = free_pacing_ ? "running" : "waiting";
    bridge_->publish_status(st);
    if (free_pacing_ || o_.pacing == "realtime")
      std::cout << "sim_node: publishing Scene for viewers on domain " << o_.domain_id
                << ", partition '" << o_.partition << "'" << std::endl;
    if (!free_pacing_ && sim_.has_flight_interface())
      std::cout << "sim_node: " << (o_.pacing == "lockstep" ? "waiting for" : "serving")
                << " flight_node on domain " << o_.domain_id << ", partition '" << o_.partition
                << "' ..." << std::endl;
  }
}

void Pacer::publish_scene_and_status(std::uint64_t k, const char* state) {
  if (!bridge_ || !publish_scene_) return;
  // Scene only when a viewer listens (it joins within one scene interval of matching).
  if (bridge_->scene_readers_matched() > 0) bridge_->publish_scene(sim_.scene(k));
  StatusData st;
  st.node = "sim_node";
  st.state = state;
  st.time_s = sim_.time();
  st.rate = (sim_.time() - t_start_s_) / std::max(1e-9, wall_seconds(wall0_));
  st.overruns = overruns_;
  bridge_->publish_status(st);
  last_scene_wall_ = wall_seconds(wall0_);
}

bool Pacer::flight_state_ready(std::uint64_t k) const {
  if (local_algorithm_) return true;  // in-process: saved whenever needed
  if (free_pacing_ || !sim_.has_flight_interface()) return true;  // no flight algorithm
  return flight_state_after_tick_ + 1 == static_cast<std::int64_t>(k) ||
         o_.pacing == "realtime";  // real time: the latest state the flight node sent
}

void Pacer::write_checkpoint(std::uint64_t k, double t_k) {
  const auto start = WallClock::now();
  sim_.write_pending_record();
  CheckpointRunPart run;
  run.engine = sim_.engine_name();
  run.tick = k;
  run.time_s = sim_.time();
  run.tick_origin_s = t_k - static_cast<double>(k) * sim_.tick_s();
  while (next_checkpoint_s_ <= t_k + 1e-9 * sim_.tick_s())
    next_checkpoint_s_ += o_.checkpoint_every;
  run.next_checkpoint_s = next_checkpoint_s_;
  run.options_text = options_text(opts_);
  if (local_algorithm_) {
    run.flight_algorithm = o_.algorithm;
    if (flight_has_hook_) run.flight_state = local_algorithm_->save_state();
  } else if (!free_pacing_ && sim_.has_flight_interface()) {
    run.flight_algorithm = "flight_node";
    run.flight_state = flight_state_;
  }
  const std::string path = checkpoint_path(o_.output, 0);
  {
    io::StateFileWriter w(path);
    put_run_part(w, run);
    sim_.save_checkpoint(w);
    w.commit([this] { rotate_checkpoints(o_.output, o_.checkpoint_keep); });
  }
  ++checkpoints_;
  const double took_s = wall_seconds(start);
  checkpoint_wall_s_ += took_s;
  std::error_code size_error;
  checkpoint_bytes_ = std::filesystem::file_size(path, size_error);
  if (size_error) checkpoint_bytes_ = 0;
  const double bytes = static_cast<double>(checkpoint_bytes_);
  std::printf("sim_node: checkpoint at t = %.6g s (tick %llu) -> %s (%.1f kB, %.1f ms)\n",
              sim_.time(), static_cast<unsigned long long>(k), path.c_str(), bytes / 1024.0,
              1e3 * took_s);
  std::fflush(stdout);
}

bool Pacer::exchange_over_dds(std::uint64_t k, double t_k, WallClock::time_point publish_start) {
  if (o_.pacing == "realtime") {
    if (bridge_->poll_actuators(actuators_)) {
      if (!actuators_.flight_state.empty()) {
        flight_state_ = actuators_.flight_state;
        flight_state_after_tick_ = static_cast<std::int64_t>(actuators_.tick);
      }
      sim_.apply(actuators_);  // real time: the newest commands, at this tick boundary
    }
    return true;
  }
  const auto wait_start = WallClock::now();
  dds::SimBridge::WaitResult res;
  if (ticks_ == 0) {
    res = wait_first_answer(*bridge_, o_, k, actuators_,
                            [&] { publish_scene_and_status(k, "waiting"); });
  } else {
    // A live flight node gets flight_timeout per tick; once liveliness says none is alive,
    // only kLostGrace (a killed flight node is noticed in ~1 s + kLostGrace).
    const auto timeout = flight_was_lost_
                             ? dds::Millis(200)
                             : dds::Millis(static_cast<long>(o_.flight_timeout * 1000));
    res = bridge_->wait_actuators(k, timeout, actuators_, std::min(timeout, kLostGrace));
  }
  const auto waited = dds::Millis(static_cast<long>(1000 * wall_seconds(wait_start)));
  if (res == dds::SimBridge::WaitResult::kReceived) {
    // Round trip of tick k (publish -> flight_node -> answer); the first includes discovery.
    if (ticks_ == 0) {
      first_answer_s_ = wall_seconds(wall0_);
    } else {
      round_trip_s_.push_back(wall_seconds(publish_start));
      blocked_s_.push_back(wall_seconds(wait_start));
    }
    if (flight_was_lost_) {
      std::cout << "sim_node: flight node answered again at t = " << t_k << " s\n";
      sim_.note_event("flight_back", "a flight node answers again at tick " + std::to_string(k),
                      "sim_node");
    }
    flight_was_lost_ = false;
    flight_has_hook_ = actuators_.has_state_hook;
    if (!actuators_.flight_state.empty()) {
      flight_state_ = actuators_.flight_state;
      flight_state_after_tick_ = static_cast<std::int64_t>(k);
    }
    sim_.apply(actuators_);
    return true;
  }
  if (res == dds::SimBridge::WaitResult::kStopped) {
    exit_code_ = kExitInterrupted + g_signal_number.load();
    return false;
  }
  ++ticks_without_answer_;
  if (!flight_was_lost_) {
    sim_.note_event("flight_lost",
                    "no commands for tick " + std::to_string(k) + " within " +
                        std::to_string(waited.count()) + " ms; policy " + o_.flight_lost_policy,
                    "sim_node");
    std::cerr << "sim_node: no commands from the flight node for tick " << k << " (t = " << t_k
              << " s) within " << waited.count() << " ms"
              << (res == dds::SimBridge::WaitResult::kFlightLost ? " (flight node lost)" : "")
              << "; policy: " << o_.flight_lost_policy << "\n";
  }
  if (o_.flight_lost_policy == "stop") {
    exit_code_ = kExitFlightLost;
    for (const EventData& e : sim_.take_events()) bridge_->publish_event(e);
    return false;
  }
  flight_was_lost_ = true;  // hold the last commands, keep offering ticks
  return true;
}

int Pacer::run() {
  if (o_.threads > 0) omp_set_num_threads(o_.threads);
  g_signals.store(0);
  std::signal(SIGINT, handle_stop_signal);
  std::signal(SIGTERM, handle_stop_signal);
  std::cout << sim_.banner();

  const double dt_tick = sim_.tick_s();
  const double tmax = sim_.end_time_s();
  std::uint64_t k = 0;
  double tick_origin_s = sim_.time();
  next_checkpoint_s_ = tick_origin_s + o_.checkpoint_every;
  if (resume_) {
    k = resume_->tick;
    tick_origin_s = resume_->tick_origin_s;
    next_checkpoint_s_ = resume_->next_checkpoint_s;
    std::cout << "sim_node: restored from " << resume_->from_path << " at t = " << sim_.time()
              << " s (tick " << k << ")\n";
    // (Not an event: the events file of a restored run equals an uninterrupted run's.)
    // An end-of-run checkpoint may lie between ticks: continue on the tick grid.
    const double t_first = tick_origin_s + static_cast<double>(k) * dt_tick;
    if (sim_.time() < t_first - 1e-9 * dt_tick) sim_.advance_to(t_first);
  }
  t_start_s_ = sim_.time();
  g_first_signal_waits.store(checkpointing() && o_.pacing == "lockstep");
  set_up_flight_and_dds();

  io::ProgressReporter progress(o_.progress, tmax, std::cerr);
  wall0_ = WallClock::now();
  const double scene_interval = o_.scene_rate > 0 ? 1.0 / o_.scene_rate : -1.0;
  const double eps = 1e-9 * dt_tick;
  bool stop_after_checkpoint = false;

  for (;; ++k) {
    const double t_k = tick_origin_s + static_cast<double>(k) * dt_tick;
    if (tmax >= 0 && t_k > tmax + eps) break;
    const bool signalled = g_signals.load() > 0;
    if (signalled && (!checkpointing() || flight_state_ready(k) || g_signals.load() > 1 ||
                      stop_after_checkpoint)) {
      exit_code_ = kExitInterrupted + g_signal_number.load();
      // The checkpoint first: the restored run's events file must not hold this event.
      if (checkpointing() && flight_state_ready(k)) write_checkpoint(k, t_k);
      sim_.note_event("interrupted", "run stopped by a signal", "sim_node");
      break;
    }
    if (signalled) stop_after_checkpoint = true;  // one more tick brings the flight state
    if (checkpointing() && t_k >= next_checkpoint_s_ - eps && ticks_ > 0) {
      if (!flight_state_ready(k))
        sim_.note_event("checkpoint_flight_state",
                        "the flight node's state in this checkpoint is from tick " +
                            std::to_string(flight_state_after_tick_) +
                            " (it did not answer since): a restore continues from that state",
                        "sim_node");
      write_checkpoint(k, t_k);
    }
    if (!sim_.handle_due_events(t_k)) {  // a `stop` event ends the run here
      if (checkpointing() && flight_state_ready(k)) write_checkpoint(k, t_k);
      break;
    }
    take_viewer_keys();

    // Real time: start tick k at its scheduled wall time (absolute schedule, no drift).
    if (o_.pacing == "realtime") {
      const double due_wall = (t_k - t_start_s_) / o_.speed;
      while (g_signals.load() == 0) {
        const double left_s = due_wall - wall_seconds(wall0_);
        if (left_s <= 0) break;
        // Sleep in slices so viewers' keys are answered during long ticks.
        std::this_thread::sleep_for(std::chrono::duration<double>(std::min(left_s, 0.02)));
        if (!sim_.has_flight_interface()) take_viewer_keys();
      }
      const double late = wall_seconds(wall0_) - due_wall;
      lateness_s_.push_back(late);
      if (late > dt_tick / o_.speed) ++overruns_;
    }

    const double t_next = tmax >= 0 ? std::min(t_k + dt_tick, tmax) : t_k + dt_tick;
    const bool exchange = bridge_ && !free_pacing_ && sim_.has_flight_interface();
    SensorsData sensors;
    if (local_algorithm_ || exchange) {
      sensors = sim_.sensors(k);
      // Ask the flight node for its state when the next tick top is a checkpoint (an
      // in-process algorithm is asked by write_checkpoint itself).
      sensors.flight_state_requested =
          exchange && checkpointing() &&
          (t_next >= next_checkpoint_s_ - eps || (tmax >= 0 && t_next >= tmax - eps) ||
           stop_after_checkpoint);
    }
    const auto publish_start = WallClock::now();
    if (exchange) bridge_->publish_sensors(sensors);

    // While the flight node computes its answer: the work that does not depend on it, in the
    // same order in every pacing mode (so free and lock-step runs stay bitwise identical).
    sim_.write_pending_record();
    if (scene_interval > 0 && wall_seconds(wall0_) - last_scene_wall_ >= scene_interval)
      publish_scene_and_status(k, "running");
    progress.update(sim_.time());

    if (local_algorithm_) {
      sim_.apply(local_algorithm_->step(sensors));
    } else if (exchange && !exchange_over_dds(k, t_k, publish_start)) {
      break;
    }
    publish_events();

    if (t_next > sim_.time()) sim_.advance_to(t_next);
    ++ticks_;
    if (sim_.failure_status() != 0) break;
    if (tmax >= 0 && sim_.time() >= tmax) {
      // The end checkpoint: the next tick index, so that a longer restored run goes on.
      if (checkpointing()) write_checkpoint(k + 1, tick_origin_s + double(k + 1) * dt_tick);
      break;
    }
  }

  sim_.finish();
  progress.finish(sim_.time());
  const double wall = wall_seconds(wall0_);  // the run itself, without the goodbye below
  if (bridge_) {
    for (const EventData& e : sim_.take_events()) bridge_->publish_event(e);
    if (publish_scene_ && bridge_->scene_readers_matched() > 0)
      bridge_->publish_scene(sim_.scene(k));
    StatusData st;
    st.node = "sim_node";
    st.state = "finished";
    st.time_s = sim_.time();
    bridge_->publish_status(st);
    // Give the flight node a moment to see "finished" (it then exits with status 0).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    g_bridge_stop = nullptr;
  }
  sim_.print_summary(std::cout);
  print_run_summary(wall);
  if (sim_.failure_status() != 0) return sim_.failure_status();
  return exit_code_;
}

void Pacer::take_viewer_keys() {
  if (!bridge_) return;
  for (const UserRequestData& r : bridge_->take_user_requests()) {
    if (r.key.empty()) continue;
    ++viewer_keys_;
    if (sim_.handle_key(r.key, r.source.empty() ? "viewer" : r.source)) ++viewer_keys_handled_;
    publish_events();  // the answer a viewer waits for, at once
  }
}

void Pacer::publish_events() {
  for (const EventData& e : sim_.take_events()) {
    std::cout << "event t=" << e.time_s << " s " << e.kind << ": " << e.text << "\n";
    if (bridge_) bridge_->publish_event(e);
  }
}

void Pacer::print_run_summary(double wall) const {
  const double simulated_s = sim_.time() - t_start_s_;
  std::printf("  run            %llu ticks of %g s in %.2f s wall (%.0fx real time)\n",
              static_cast<unsigned long long>(ticks_), sim_.tick_s(), wall,
              simulated_s / std::max(wall, 1e-9));
  if (viewer_keys_ > 0)
    std::printf("  keys from viewers %llu (handled %llu)\n",
                static_cast<unsigned long long>(viewer_keys_),
                static_cast<unsigned long long>(viewer_keys_handled_));
  if (ticks_without_answer_ > 0)
    std::printf("  ticks without flight commands: %llu\n",
                static_cast<unsigned long long>(ticks_without_answer_));
  if (checkpoints_ > 0)
    std::printf("  checkpoints    %llu, last %.1f kB, %.3f s writing in all (%.2f%% of the run)\n",
                static_cast<unsigned long long>(checkpoints_), checkpoint_bytes_ / 1024.0,
                checkpoint_wall_s_, 100.0 * checkpoint_wall_s_ / std::max(wall, 1e-9));
  if (!round_trip_s_.empty()) {
    const Spread rt = spread_of(round_trip_s_), blocked = spread_of(blocked_s_);
    std::printf(
        "  lock-step      first answer after %.3f s; round trip per tick median %.3f ms, "
        "p99 %.3f ms, total %.3f s over %zu ticks; blocked waiting (after the overlapped "
        "work) median %.3f ms, p99 %.3f ms, total %.3f s\n",
        first_answer_s_, 1e3 * rt.median, 1e3 * rt.p99, rt.total, round_trip_s_.size(),
        1e3 * blocked.median, 1e3 * blocked.p99, blocked.total);
  }
  // Who commanded the rig: every writer whose Actuators samples DDS delivered (in secure mode
  // only the authorised flight node may appear; docs/security.md).
  if (bridge_)
    for (const auto& [writer, samples] : bridge_->actuators_by_writer())
      std::printf("  actuators from writer %s: %llu samples%s\n", writer.c_str(),
                  static_cast<unsigned long long>(samples),
                  o_.security.empty() ? "" : " (secure mode)");
  if (!lateness_s_.empty()) {
    const Spread late = spread_of(lateness_s_);
    // Drift: lateness of the last tick against the absolute schedule (no accumulation).
    std::printf(
        "  realtime pacing: lateness median %.3f ms, p99 %.3f ms, last tick (drift) "
        "%.3f ms, overruns %llu\n",
        1e3 * late.median, 1e3 * late.p99, 1e3 * lateness_s_.back(),
        static_cast<unsigned long long>(overruns_));
  }
  std::fflush(stdout);
}

}  // namespace

void set_signal_interrupt_hook(void (*hook)()) {
  g_interrupt_hook = hook;
}

int run_paced(SimEngine& engine, const io::Options& options, const PacerResume* resume) {
  Pacer pacer(engine, options, resume);
  return pacer.run();
}

}  // namespace ves::app
