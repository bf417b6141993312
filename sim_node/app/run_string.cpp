#include "run_string.hpp"

#include <omp.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <functional>
#include <iostream>
#include <memory>
#include <optional>
#include <thread>

#include "algorithm_registry.hpp"
#include "flight_runner.hpp"
#include "io/progress.hpp"
#include "sim_bridge.hpp"
#include "string_simulation.hpp"

namespace ves::app {
namespace {

std::atomic<bool> g_stop{false};
std::atomic<bool>* g_bridge_stop = nullptr;  // makes a blocking DDS wait return at once

void handle_stop_signal(int) {
  g_stop.store(true);
  if (g_bridge_stop != nullptr) g_bridge_stop->store(true);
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

// Statistics of real-time pacing lateness (how late each tick started against the schedule).
struct Lateness {
  std::vector<double> samples_s;
  std::uint64_t overruns = 0;  // ticks that started more than one tick late
};

// How long a lock-step tick still waits once no flight node is alive (liveliness lost).
constexpr dds::Millis kLostGrace(1500);

// Lock-step tick 0: the flight node may still be starting. flight_wait_first < 0: wait until
// one answers (a reminder every 10 s), else at most flight_wait_first seconds. every_second()
// runs once per second of waiting (the Scene and Status for viewers that join meanwhile).
dds::SimBridge::WaitResult wait_first_answer(dds::SimBridge& bridge, const io::SimOptions& o,
                                             ActuatorsData& out,
                                             const std::function<void()>& every_second) {
  const bool forever = o.flight_wait_first < 0;
  const auto limit = dds::Millis(static_cast<long>(o.flight_wait_first * 1000));
  const dds::Millis slice(1000);
  for (dds::Millis waited(0);; waited += slice) {
    const dds::Millis wait = forever ? slice : std::min(slice, limit - waited);
    const auto res = bridge.wait_actuators(0, wait, out, wait);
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

}  // namespace

int run_string(const io::Options& opts) {
  const io::SimOptions o = opts.values();
  if (o.threads > 0) omp_set_num_threads(o.threads);
  std::signal(SIGINT, handle_stop_signal);
  std::signal(SIGTERM, handle_stop_signal);

  StringSimulation sim(o);
  std::cout << "sim_node: string engine, " << o.Nw << " tethers x " << o.Np << " points, L0init "
            << o.L0init << " m, pacing " << o.pacing << ", tmax "
            << (o.tmax < 0 ? std::string("infinite") : std::to_string(o.tmax) + " s") << "\n"
            << "sim_node: solar wind: " << sim.solar_wind().description() << "\n";

  // The flight algorithm: in-process for free runs, flight_node over DDS otherwise.
  // Free runs publish Scene/Events/Status (and take viewer keys) only with publish_scene.
  const bool free_pacing = o.pacing == "free";
  const bool use_dds = !free_pacing || o.publish_scene == "true";
  const bool publish_scene =
      o.publish_scene == "true" || (o.publish_scene == "auto" && !free_pacing);
  std::optional<flight::FlightRunner> local_algorithm;
  std::unique_ptr<dds::SimBridge> bridge;
  if (free_pacing && o.algorithm != "none") {
    local_algorithm.emplace(flight::find_algorithm(o.algorithm));
    local_algorithm->set_limits(sim.limits());
    std::cout << "sim_node: flight algorithm '" << o.algorithm << "' in-process\n";
  }
  if (use_dds) {
    dds::DdsConfig cfg;
    cfg.domain_id = o.domain_id;
    cfg.partition = o.partition;
    cfg.profile = o.dds_profile;
    cfg.qos_file = o.qos_file;
    cfg.node_name = "sim_node";
    bridge = std::make_unique<dds::SimBridge>(cfg);
    g_bridge_stop = &bridge->request_stop_flag();
    bridge->set_poll_before_block(
        std::chrono::microseconds(static_cast<long>(o.lockstep_poll * 1000.0)));
    if (g_stop.load()) bridge->stop();
    bridge->publish_limits(sim.limits());
    StatusData st;
    st.node = "sim_node";
    st.state = free_pacing ? "running" : "waiting";
    bridge->publish_status(st);
    if (free_pacing)
      std::cout << "sim_node: publishing Scene for viewers on domain " << o.domain_id
                << ", partition '" << o.partition << "'" << std::endl;
    else
      std::cout << "sim_node: waiting for flight_node on domain " << o.domain_id << ", partition '"
                << o.partition << "' ..." << std::endl;
  }

  const double dt_tick = o.dt_flightalgo;
  const double tmax = o.tmax;
  io::ProgressReporter progress(o.progress, tmax, std::cerr);
  const auto wall0 = WallClock::now();
  Lateness lateness;
  double last_scene_wall = -1e9;
  const double scene_interval = o.scene_rate > 0 ? 1.0 / o.scene_rate : -1.0;
  int exit_code = kExitOk;
  bool flight_was_lost = false;
  std::uint64_t ticks = 0, ticks_without_answer = 0;
  // Lock-step, ticks k >= 1: publish Sensors{k} -> Actuators{k} taken (round trip), and the
  // part of it the sim spent blocked, after its overlapped work (the real cost of the exchange).
  std::vector<double> round_trip_s, blocked_s;
  double first_answer_s = -1;  // lock-step: wall time to the answer of tick 0
  ActuatorsData actuators;
  // Scene and Status for viewers (state: "running", "waiting").
  const auto publish_scene_and_status = [&](std::uint64_t k, const char* state) {
    if (!bridge || !publish_scene) return;
    // Scene only when a viewer listens (it joins within one scene interval of matching).
    if (bridge->scene_readers_matched() > 0) bridge->publish_scene(sim.scene(k));
    StatusData st;
    st.node = "sim_node";
    st.state = state;
    st.time_s = sim.time();
    st.rate = sim.time() / std::max(1e-9, wall_seconds(wall0));
    st.overruns = lateness.overruns;
    bridge->publish_status(st);
    last_scene_wall = wall_seconds(wall0);
  };

  for (std::uint64_t k = 0;; ++k) {
    const double t_k = static_cast<double>(k) * dt_tick;
    if (tmax >= 0 && t_k > tmax) break;
    if (g_stop.load()) {
      exit_code = kExitInterrupted;
      sim.note_event("interrupted", "run stopped by a signal", "sim_node");
      break;
    }
    if (!sim.handle_due_events(t_k)) break;  // a `stop` event
    if (bridge) {
      for (const UserRequestData& r : bridge->take_user_requests())
        sim.handle_key(r.key, r.source.empty() ? "viewer" : r.source);
    }

    // Real time: start tick k at its scheduled wall time (absolute schedule, no drift).
    if (o.pacing == "realtime") {
      const double due_wall = t_k / o.speed;
      const double now = wall_seconds(wall0);
      if (now < due_wall)
        std::this_thread::sleep_for(std::chrono::duration<double>(due_wall - now));
      const double late = wall_seconds(wall0) - due_wall;
      lateness.samples_s.push_back(late);
      if (late > dt_tick / o.speed) ++lateness.overruns;
    }

    const SensorsData sensors = sim.sensors(k);
    const bool exchange_over_dds = bridge && !free_pacing;
    const auto publish_start = WallClock::now();
    if (exchange_over_dds) bridge->publish_sensors(sensors);

    // While the flight node computes its answer: the work that does not depend on it, in the
    // same order in every pacing mode (so free and lock-step runs stay bitwise identical).
    sim.write_pending_record();
    if (scene_interval > 0 && wall_seconds(wall0) - last_scene_wall >= scene_interval)
      publish_scene_and_status(k, "running");
    progress.update(sim.time());

    if (local_algorithm) {
      sim.apply(local_algorithm->step(sensors));
    } else if (exchange_over_dds) {
      if (o.pacing == "lockstep") {
        const auto wait_start = WallClock::now();
        dds::SimBridge::WaitResult res;
        if (k == 0) {
          res = wait_first_answer(*bridge, o, actuators,
                                  [&] { publish_scene_and_status(0, "waiting"); });
        } else {
          // A live flight node gets flight_timeout per tick; once liveliness says none is
          // alive, only kLostGrace (a killed flight node is noticed in ~1 s + kLostGrace).
          const auto timeout = flight_was_lost
                                   ? dds::Millis(200)
                                   : dds::Millis(static_cast<long>(o.flight_timeout * 1000));
          res = bridge->wait_actuators(k, timeout, actuators, std::min(timeout, kLostGrace));
        }
        const auto waited = dds::Millis(static_cast<long>(1000 * wall_seconds(wait_start)));
        if (res == dds::SimBridge::WaitResult::kReceived) {
          // Round trip of tick k (publish -> flight_node -> answer); tick 0 includes discovery.
          if (k == 0) {
            first_answer_s = wall_seconds(wall0);
          } else {
            round_trip_s.push_back(wall_seconds(publish_start));
            blocked_s.push_back(wall_seconds(wait_start));
          }
          if (flight_was_lost) {
            std::cout << "sim_node: flight node answered again at t = " << t_k << " s\n";
            sim.note_event("flight_back",
                           "a flight node answers again at tick " + std::to_string(k), "sim_node");
          }
          flight_was_lost = false;
          sim.apply(actuators);
        } else if (res == dds::SimBridge::WaitResult::kStopped) {
          exit_code = kExitInterrupted;
          break;
        } else {
          ++ticks_without_answer;
          if (!flight_was_lost) {
            sim.note_event("flight_lost",
                           "no commands for tick " + std::to_string(k) + " within " +
                               std::to_string(waited.count()) + " ms; policy " +
                               o.flight_lost_policy,
                           "sim_node");
            std::cerr << "sim_node: no commands from the flight node for tick " << k
                      << " (t = " << t_k << " s) within " << waited.count() << " ms"
                      << (res == dds::SimBridge::WaitResult::kFlightLost ? " (flight node lost)"
                                                                         : "")
                      << "; policy: " << o.flight_lost_policy << "\n";
          }
          if (o.flight_lost_policy == "stop") {
            exit_code = kExitFlightLost;
            for (const EventData& e : sim.take_events()) bridge->publish_event(e);
            break;
          }
          flight_was_lost = true;  // hold the last commands, keep offering ticks
        }
      } else if (bridge->poll_actuators(actuators)) {
        sim.apply(actuators);  // real time: the newest commands, at this tick boundary
      }
    }
    for (const EventData& e : sim.take_events()) {
      std::cout << "event t=" << e.time_s << " s " << e.kind << ": " << e.text << "\n";
      if (bridge) bridge->publish_event(e);
    }

    const double t_next = tmax >= 0 ? std::min(t_k + dt_tick, tmax) : t_k + dt_tick;
    if (t_next > sim.time()) sim.advance_to(t_next);
    ++ticks;
    if (tmax >= 0 && sim.time() >= tmax) break;
  }

  sim.finish();
  progress.finish(sim.time());
  const double wall = wall_seconds(wall0);  // the run itself, without the goodbye below
  if (bridge) {
    StatusData st;
    st.node = "sim_node";
    st.state = "finished";
    st.time_s = sim.time();
    bridge->publish_status(st);
    // Give the flight node a moment to see "finished" (it then exits with status 0).
    std::this_thread::sleep_for(std::chrono::milliseconds(300));
    g_bridge_stop = nullptr;
  }
  sim.print_summary(std::cout);
  std::printf("  run            %llu ticks of %g s in %.2f s wall (%.0fx real time)\n",
              static_cast<unsigned long long>(ticks), dt_tick, wall,
              sim.time() / std::max(wall, 1e-9));
  if (ticks_without_answer > 0)
    std::printf("  ticks without flight commands: %llu\n",
                static_cast<unsigned long long>(ticks_without_answer));
  if (!round_trip_s.empty()) {
    const Spread rt = spread_of(round_trip_s), blocked = spread_of(blocked_s);
    std::printf(
        "  lock-step      first answer after %.3f s; round trip per tick median %.3f ms, "
        "p99 %.3f ms, total %.3f s over %zu ticks; blocked waiting (after the overlapped "
        "work) median %.3f ms, p99 %.3f ms, total %.3f s\n",
        first_answer_s, 1e3 * rt.median, 1e3 * rt.p99, rt.total, round_trip_s.size(),
        1e3 * blocked.median, 1e3 * blocked.p99, blocked.total);
  }
  if (!lateness.samples_s.empty()) {
    const Spread late = spread_of(lateness.samples_s);
    // Drift: lateness of the last tick against the absolute schedule (no accumulation).
    std::printf(
        "  realtime pacing: lateness median %.3f ms, p99 %.3f ms, last tick (drift) "
        "%.3f ms, overruns %llu\n",
        1e3 * late.median, 1e3 * late.p99, 1e3 * lateness.samples_s.back(),
        static_cast<unsigned long long>(lateness.overruns));
  }
  return exit_code;
}

}  // namespace ves::app
