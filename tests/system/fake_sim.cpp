// fake_sim: a stand-in physics server for the multi-process system tests of the DDS layer.
//
// It publishes HardwareLimits and synthetic Sensors{k} in lock-step through ves::dds::SimBridge,
// spawns flight_node (fork/exec) before or after itself, and checks the Actuators it gets back:
// one answer per tick, tick numbers, command contents (tests/system/echo_algorithm.c) and the
// clamping from the limits. Fault modes: kill the flight node mid-run (the bridge must notice
// through liveliness and time out cleanly) or kill the sim (flight_node must exit with code 3).
// Flight state: --state-at K asks for the algorithm's state with Sensors{K}; Actuators{K} must
// carry one (the same bytes as the in-process reference's) if --expect-hook yes, none and
// has_state_hook = false if --expect-hook no (has_state_hook is checked in every answer).
// --restart-after K then stops the sim after tick K and goes on as a new run (a new SimBridge:
// a new run_id) whose HardwareLimits carry that state, as a restored checkpoint does: with
// --check inprocess:<algorithm> the commands must stay those of the uninterrupted run.
// --restore-state-of ALG restores a state of the built-in ALG instead (one step of it here; not
// the --check algorithm), e.g. into a flight algorithm without a state hook.
// --rogues-at K --rogue-info FILE: after tick K, writes "RUN_ID NEXT_TICK WRITER_GUID NEXT_SEQ"
// (the flight node's Actuators writer and its next sequence number, as an eavesdropper on the
// network would know them) to FILE and pauses (--rogue-pause-ms) while rogues try to command
// the sim; --expect-actuator-writers N: Actuators samples must have come from N writers.
// --bench prints the lock-step round-trip latency per tick (--work-us N: N us of busy work
// between ticks, as the physics would do; --poll-us N: poll N us before blocking). Exit code 0:
// every check passed.
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <memory>
#include <string>
#include <thread>
#include <vector>

#include "algorithm_registry.hpp"
#include "flight_node/flight_test_limits.hpp"
#include "flight_runner.hpp"
#include "flight_state_envelope.hpp"
#include "hardware_clamp.hpp"
#include "sim_bridge.hpp"

namespace {

using ves::dds::Clock;
using ves::dds::Millis;
using ves::dds::SimBridge;

struct Options {
  ves::dds::DdsConfig dds;
  int ticks = 300;
  int nw = 4;
  int timeout_ms = 10000;           // per tick
  std::string check = "echo";       // echo | none | inprocess:<algorithm>
  std::vector<std::string> flight;  // flight_node command line (after --)
  int flight_first_ms = -1;         // spawn flight, wait, then start the sim
  int flight_after_ms = -1;         // start the sim, wait, then spawn flight
  int kill_flight_at = -1;          // SIGKILL flight after this tick
  int kill_sim_at = -1;             // SIGKILL the sim (a child) after this tick
  bool bench = false;
  int poll_us = 0;            // SimBridge::set_poll_before_block [us]
  int work_us = 0;            // busy computation after each tick, standing in for the physics [us]
  int state_at = -1;          // request the flight state with Sensors of this tick
  std::string expect_hook;    // "yes" | "no" | "" (not checked)
  int restart_after = -1;     // restore the sim as a new run after this tick (needs state_at)
  int restart_gap_ms = 2500;  // the restored sim starts this long after the old one stopped
  std::string restore_state_of;  // restore a state of this built-in algorithm instead
  // Rogues (secure mode, tests/system/secure_system.sh): after tick rogues_at, write what an
  // eavesdropper would learn to rogue_info and pause rogue_pause_ms for the rogues to act.
  int rogues_at = -1;
  std::string rogue_info;
  int rogue_pause_ms = 4000;
  int expect_actuator_writers = -1;  // distinct writers whose Actuators samples arrived
};

int failures = 0;
#define CHECK(cond, ...)                          \
  do {                                            \
    if (!(cond)) {                                \
      ++failures;                                 \
      if (failures <= 20) {                       \
        std::fprintf(stderr, "fake_sim: FAIL: "); \
        std::fprintf(stderr, __VA_ARGS__);        \
        std::fprintf(stderr, "\n");               \
      }                                           \
    }                                             \
  } while (0)

ves::HardwareLimitsData make_limits(int nw) {
  return ves::test::flight_test_limits(nw);
}

// Synthetic sensors: tips rotating about +x with a 2500 s period, known tensions.
ves::SensorsData make_sensors(std::uint64_t k, int nw, double dt_s) {
  ves::SensorsData s;
  s.tick = k;
  s.time_s = static_cast<double>(k) * dt_s;
  const double omega = 2 * M_PI / 2500.0;
  for (int w = 0; w < nw; ++w) {
    ves::TetherSensorData t;
    const double phi = omega * s.time_s + 2 * M_PI * w / nw;
    // A small out-of-plane wobble so that control algorithms have something to act on.
    const double wobble = 0.01 * std::sin(0.7 * phi + w);
    const double c = std::sqrt(1 - wobble * wobble);
    t.tip_direction = {wobble, c * std::cos(phi), c * std::sin(phi)};
    t.root_direction = t.tip_direction;
    t.root_tension_N = 100.0 + static_cast<double>(k) + 0.5 * w;
    t.potdrop_V = 1000.0 + 10.0 * std::sin(0.1 * static_cast<double>(k) + w);
    t.outlet_length_m = 20e3;
    t.remaining_length_m = 1e3;
    s.tethers.push_back(t);
  }
  s.scpot_V = 20e3;
  s.plasma_density_m3 = 7.3e6;
  s.ion_density_m3 = 7.3e6;
  s.ion_velocity_m_s = {400e3, 0, 0};
  return s;
}

void check_echo(const ves::ActuatorsData& a, const ves::SensorsData& s,
                const ves::HardwareLimitsData& limits) {
  const int nw = limits.nw;
  CHECK(a.tick == s.tick, "tick %llu answered as %llu", (unsigned long long)s.tick,
        (unsigned long long)a.tick);
  const auto gun = ves::clamp_gun(limits, 0.05, 50e3);
  CHECK(a.gun_set && a.gun_current_A == gun.current_A && a.gun_voltage_V == gun.voltage_V &&
            gun.voltage_V == limits.gun_maxvoltage_V,
        "tick %llu: gun %g A %g V, expected the clamped %g A %g V", (unsigned long long)s.tick,
        a.gun_current_A, a.gun_voltage_V, gun.current_A, gun.voltage_V);
  CHECK(static_cast<int>(a.commands.size()) == nw + 2, "tick %llu: %zu commands, expected %d",
        (unsigned long long)s.tick, a.commands.size(), nw + 2);
  if (static_cast<int>(a.commands.size()) != nw + 2) return;
  CHECK(a.commands[0].kind == ves::CommandKind::kResistance && a.commands[0].tether == 0 &&
            a.commands[0].arg0 == limits.max_resistance_Ohm,
        "tick %llu: first command is not set_resistance(0, max)", (unsigned long long)s.tick);
  for (int w = 0; w < nw; ++w) {
    const auto& c = a.commands[static_cast<std::size_t>(w + 1)];
    CHECK(c.kind == ves::CommandKind::kThrustScalar && c.tether == w &&
              c.arg0 == s.tethers[static_cast<std::size_t>(w)].root_tension_N,
          "tick %llu: thrust command %d wrong", (unsigned long long)s.tick, w);
  }
  const auto& m = a.commands.back();
  const std::string expected = "tick " + std::to_string(s.tick);
  CHECK(m.kind == ves::CommandKind::kWriteMessage && m.text == expected,
        "tick %llu: message '%s', expected '%s'", (unsigned long long)s.tick, m.text.c_str(),
        expected.c_str());
}

pid_t spawn(const std::vector<std::string>& command) {
  std::vector<char*> argv;
  for (const auto& a : command) argv.push_back(const_cast<char*>(a.c_str()));
  argv.push_back(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(argv[0], argv.data());
    std::fprintf(stderr, "fake_sim: cannot exec %s: %s\n", argv[0], std::strerror(errno));
    ::_exit(127);
  }
  return pid;
}

// Waits for a child up to timeout; returns its exit code, or -1 (still running: killed).
int wait_child(pid_t pid, Millis timeout) {
  const auto deadline = Clock::now() + timeout;
  int status = 0;
  while (Clock::now() < deadline) {
    const pid_t r = ::waitpid(pid, &status, WNOHANG);
    if (r == pid) return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    std::this_thread::sleep_for(Millis(20));
  }
  ::kill(pid, SIGKILL);
  ::waitpid(pid, &status, 0);
  return -1;
}

std::vector<std::string> flight_command(const Options& o) {
  std::vector<std::string> c = o.flight;
  c.insert(c.end(), {"--domain", std::to_string(o.dds.domain_id), "--partition", o.dds.partition,
                     "--profile", o.dds.profile});
  return c;
}

double percentile(std::vector<double> v, double p) {
  if (v.empty()) return NAN;
  std::sort(v.begin(), v.end());
  const auto i = static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5);
  return v[std::min(i, v.size() - 1)];
}

// Computes (touching 4 MiB, like the physics does its state) for `span` of wall time: the
// flight node then waits as long as behind a real sim, and the caches are as cold.
void busy_work(std::chrono::microseconds span) {
  static std::vector<double> state(1 << 19, 1.0);
  const auto end = Clock::now() + span;
  double acc = 0;
  while (Clock::now() < end)
    for (std::size_t i = 0; i < state.size(); i += 8) acc += (state[i] *= 1.0000001);
  if (acc == 42.0) std::printf(" ");  // keeps the loop from being optimised away
}

// The lock-step sim loop. progress_fd >= 0: write each finished tick there (kill-sim mode).
// --state-at: the answer to the state request against the expectation (and the in-process
// reference's state, which must hold the same algorithm bytes).
void check_state_answer(const Options& o, const ves::ActuatorsData& actuators,
                        const ves::ActuatorsData* expected) {
  const bool want = o.expect_hook == "yes";
  CHECK(actuators.flight_state.empty() != want, "tick %d: flight state of %zu bytes, expected %s",
        o.state_at, actuators.flight_state.size(), want ? "one" : "none");
  if (!want || expected == nullptr || actuators.flight_state.empty()) return;
  const auto got = ves::flight::decode_flight_state(actuators.flight_state);
  const auto ref = ves::flight::decode_flight_state(expected->flight_state);
  CHECK(got.algorithm_state == ref.algorithm_state && got.flight_init_done == ref.flight_init_done,
        "tick %d: the flight node's state differs from the in-process one", o.state_at);
  std::printf("fake_sim: flight state of tick %d: %zu bytes ('%s')\n", o.state_at,
              actuators.flight_state.size(), got.algorithm.c_str());
}

// --restore-state-of: the state of `algorithm` after one step of this rig.
std::vector<std::uint8_t> state_of(const std::string& algorithm,
                                   const ves::HardwareLimitsData& limits) {
  ves::flight::FlightRunner runner(ves::flight::find_algorithm(algorithm));
  runner.set_limits(limits);
  runner.step(make_sensors(0, limits.nw, limits.dt_flightalgo_s));
  return runner.save_state();
}

// --rogues-at: tells the rogues what they need (run_id, writer GUID, next sequence number) and
// waits while they act.
void pause_for_rogues(const Options& o, const SimBridge& bridge, std::uint64_t tick) {
  const auto writers = bridge.actuators_by_writer();
  CHECK(writers.size() == 1, "%zu Actuators writers before the rogues, expected 1", writers.size());
  if (writers.empty()) return;
  const std::string tmp = o.rogue_info + ".tmp";
  FILE* f = std::fopen(tmp.c_str(), "w");
  CHECK(f != nullptr, "cannot write %s", tmp.c_str());
  if (f == nullptr) return;
  // Sequence numbers of a writer start at 1: one sample per answered tick so far.
  std::fprintf(f, "%llu %llu %s %llu\n", static_cast<unsigned long long>(bridge.run_id()),
               static_cast<unsigned long long>(tick + 1), writers.begin()->first.c_str(),
               static_cast<unsigned long long>(writers.begin()->second + 1));
  std::fclose(f);
  std::rename(tmp.c_str(), o.rogue_info.c_str());
  std::printf("fake_sim: rogues may act now (%d ms)\n", o.rogue_pause_ms);
  std::fflush(stdout);
  std::this_thread::sleep_for(Millis(o.rogue_pause_ms));
}

int run_sim(const Options& o, pid_t& flight_pid, int progress_fd) {
  auto bridge = std::make_unique<SimBridge>(o.dds);
  bridge->set_poll_before_block(std::chrono::microseconds(o.poll_us));
  const auto limits = make_limits(o.nw);
  bridge->publish_limits(limits);
  int restarted_tick = -1;  // the first tick of the restored run
  std::printf("fake_sim: waiting for flight_node on domain %d (partition '%s') ...\n",
              o.dds.domain_id, o.dds.partition.c_str());
  std::fflush(stdout);
  if (o.flight_after_ms >= 0 && !o.flight.empty()) {
    std::this_thread::sleep_for(Millis(o.flight_after_ms));
    flight_pid = spawn(flight_command(o));
  }
  std::vector<double> latency_ms;
  // --check inprocess:<algorithm>: the same algorithm run here must give identical commands.
  std::unique_ptr<ves::flight::FlightRunner> reference;
  if (o.check.rfind("inprocess:", 0) == 0) {
    reference = std::make_unique<ves::flight::FlightRunner>(
        ves::flight::find_algorithm(o.check.substr(10)));
    reference->set_limits(limits);
  }
  int ticks_with_commands = 0;  // --check inprocess: the comparison must not be vacuous
  const auto start = Clock::now();
  for (int k = 0; k < o.ticks; ++k) {
    auto sensors = make_sensors(static_cast<std::uint64_t>(k), o.nw, limits.dt_flightalgo_s);
    sensors.flight_state_requested = k == o.state_at;
    const auto t0 = Clock::now();
    bridge->publish_sensors(sensors);
    ves::ActuatorsData actuators;
    // Before the first answer (of a run) the flight node may still be starting: a long grace.
    const Millis grace = k == 0 || k == restarted_tick ? Millis(o.timeout_ms) : Millis(0);
    const auto result = bridge->wait_actuators(static_cast<std::uint64_t>(k), Millis(o.timeout_ms),
                                               actuators, grace);
    const auto t1 = Clock::now();
    if (k == o.kill_flight_at + 1 && o.kill_flight_at >= 0) {
      // The flight node was killed after tick k-1: expect a clean loss within the lease.
      const double waited_s = std::chrono::duration<double>(t1 - t0).count();
      std::printf(
          "fake_sim: flight node killed; wait for tick %d returned %s after %.2f s, "
          "alive=%d losses=%d\n",
          k, result == SimBridge::WaitResult::kFlightLost ? "FlightLost" : "other", waited_s,
          bridge->flight_node_alive() ? 1 : 0, bridge->flight_node_losses());
      CHECK(result == SimBridge::WaitResult::kFlightLost, "killed flight node not noticed");
      CHECK(waited_s < 0.5 * o.timeout_ms * 1e-3 && waited_s < 4.0,
            "loss noticed only after %.2f s", waited_s);
      CHECK(!bridge->flight_node_alive(), "flight node still reported alive");
      // A second wait times out cleanly too (no crash, no hang).
      const auto again =
          bridge->wait_actuators(static_cast<std::uint64_t>(k), Millis(200), actuators);
      CHECK(again != SimBridge::WaitResult::kReceived, "answer from a dead flight node");
      return failures == 0 ? 0 : 1;
    }
    if (result != SimBridge::WaitResult::kReceived) {
      CHECK(false,
            "tick %d: no Actuators (%s); actuators writers matched %d, alive %d, sensors "
            "readers matched %d, discarded %llu",
            k, result == SimBridge::WaitResult::kTimeout ? "timeout" : "flight lost",
            bridge->flight_nodes_matched(), bridge->flight_node_alive() ? 1 : 0,
            bridge->sensors_readers_matched(),
            static_cast<unsigned long long>(bridge->discarded_actuators()));
      return 1;
    }
    if (k > 0) latency_ms.push_back(std::chrono::duration<double, std::milli>(t1 - t0).count());
    if (o.check == "echo") check_echo(actuators, sensors, limits);
    const ves::ActuatorsData* expected = nullptr;
    if (reference) {
      // Bitwise: operator== compares every double with ==.
      expected = &reference->step(sensors);
      CHECK(*expected == actuators, "tick %d: DDS commands differ from the in-process run", k);
      if (!actuators.commands.empty() || actuators.gun_set) ++ticks_with_commands;
    }
    if (!o.expect_hook.empty())
      CHECK(actuators.has_state_hook == (o.expect_hook == "yes"), "tick %d: has_state_hook %d", k,
            actuators.has_state_hook ? 1 : 0);
    if (k == o.state_at) {
      check_state_answer(o, actuators, expected);
    } else {
      CHECK(actuators.flight_state.empty(), "tick %d: a flight state nobody asked for", k);
    }
    if (k == o.restart_after) {
      // The sim stops (a checkpoint was taken after tick k) and comes back as a new run.
      bridge.reset();
      std::printf("fake_sim: sim stopped after tick %d; restored as a new run in %d ms\n", k,
                  o.restart_gap_ms);
      std::fflush(stdout);
      std::this_thread::sleep_for(Millis(o.restart_gap_ms));
      bridge = std::make_unique<SimBridge>(o.dds);
      bridge->set_poll_before_block(std::chrono::microseconds(o.poll_us));
      auto restored_limits = limits;
      restored_limits.restore_flight_state = o.restore_state_of.empty()
                                                 ? actuators.flight_state
                                                 : state_of(o.restore_state_of, limits);
      bridge->publish_limits(restored_limits);
      restarted_tick = k + 1;
    }
    if (k == o.rogues_at) pause_for_rogues(o, *bridge, static_cast<std::uint64_t>(k));
    if (k == o.kill_flight_at && flight_pid > 0) {
      ::kill(flight_pid, SIGKILL);
      ::waitpid(flight_pid, nullptr, 0);
      flight_pid = -1;
    }
    if (o.work_us > 0) busy_work(std::chrono::microseconds(o.work_us));
    if (progress_fd >= 0) {
      const int tick = k;
      if (::write(progress_fd, &tick, sizeof tick) != static_cast<ssize_t>(sizeof tick)) return 1;
    }
  }
  const double total_s = std::chrono::duration<double>(Clock::now() - start).count();
  // The algorithm may wait for its sensors to settle (spin_control: ~100 ticks), then commands.
  if (reference)
    CHECK(ticks_with_commands >= o.ticks / 2, "commands in only %d of %d ticks",
          ticks_with_commands, o.ticks);
  ves::StatusData status;
  status.node = "fake_sim";
  status.state = "finished";
  status.time_s = o.ticks * limits.dt_flightalgo_s;
  bridge->publish_status(status);
  std::this_thread::sleep_for(Millis(200));  // let the final status reach the flight node
  std::printf("fake_sim: %d ticks in %.3f s, %llu stale answers discarded\n", o.ticks, total_s,
              static_cast<unsigned long long>(bridge->discarded_actuators()));
  const auto writers = bridge->actuators_by_writer();
  for (const auto& [guid, count] : writers)
    std::printf("fake_sim: Actuators writer %s: %llu samples\n", guid.c_str(),
                static_cast<unsigned long long>(count));
  if (o.expect_actuator_writers >= 0)
    CHECK(static_cast<int>(writers.size()) == o.expect_actuator_writers,
          "Actuators from %zu writers, expected %d", writers.size(), o.expect_actuator_writers);
  if (o.bench || o.ticks >= 100)
    std::printf(
        "fake_sim: lock-step round trip per tick: median %.3f ms, p99 %.3f ms, max %.3f "
        "ms (%zu ticks, %d tethers)\n",
        percentile(latency_ms, 0.5), percentile(latency_ms, 0.99), percentile(latency_ms, 1.0),
        latency_ms.size(), o.nw);
  return failures == 0 ? 0 : 1;
}

int run_kill_sim(const Options& o) {
  int fds[2];
  if (::pipe(fds) != 0) return 1;
  const pid_t sim = ::fork();
  if (sim == 0) {  // the sim (creates its own participant after the fork)
    ::close(fds[0]);
    Options so = o;
    so.ticks = 1000000;
    so.check = "none";
    pid_t none = -1;
    so.flight_after_ms = -1;
    ::_exit(run_sim(so, none, fds[1]));
  }
  ::close(fds[1]);
  const pid_t flight = spawn(flight_command(o));
  int tick = -1;
  while (tick < o.kill_sim_at) {
    if (::read(fds[0], &tick, sizeof tick) != static_cast<ssize_t>(sizeof tick)) break;
  }
  CHECK(tick == o.kill_sim_at, "the sim did not reach tick %d", o.kill_sim_at);
  ::kill(sim, SIGKILL);
  ::waitpid(sim, nullptr, 0);
  const auto t0 = Clock::now();
  const int code = wait_child(flight, Millis(15000));
  const double s = std::chrono::duration<double>(Clock::now() - t0).count();
  std::printf("fake_sim: sim killed at tick %d; flight_node exited with code %d after %.2f s\n",
              tick, code, s);
  CHECK(code == 3, "flight_node exit code %d, expected 3 (sim lost)", code);
  return failures == 0 ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  Options o;
  o.dds.node_name = "fake_sim";
  o.dds.partition = "ves_test_" + std::to_string(::getpid());
  for (int i = 1; i < argc; ++i) {
    const std::string a = argv[i];
    auto next = [&]() -> std::string {
      if (i + 1 >= argc) {
        std::fprintf(stderr, "fake_sim: %s needs a value\n", a.c_str());
        std::exit(2);
      }
      return argv[++i];
    };
    if (a == "--domain")
      o.dds.domain_id = std::atoi(next().c_str());
    else if (a == "--partition")
      o.dds.partition = next();
    else if (a == "--profile")
      o.dds.profile = next();
    else if (a == "--security")
      o.dds.security_dir = next();
    else if (a == "--ticks")
      o.ticks = std::atoi(next().c_str());
    else if (a == "--nw")
      o.nw = std::atoi(next().c_str());
    else if (a == "--timeout-ms")
      o.timeout_ms = std::atoi(next().c_str());
    else if (a == "--check")
      o.check = next();
    else if (a == "--flight-first-ms")
      o.flight_first_ms = std::atoi(next().c_str());
    else if (a == "--flight-after-ms")
      o.flight_after_ms = std::atoi(next().c_str());
    else if (a == "--kill-flight-at")
      o.kill_flight_at = std::atoi(next().c_str());
    else if (a == "--kill-sim-at")
      o.kill_sim_at = std::atoi(next().c_str());
    else if (a == "--bench")
      o.bench = true;
    else if (a == "--poll-us")
      o.poll_us = std::atoi(next().c_str());
    else if (a == "--work-us")
      o.work_us = std::atoi(next().c_str());
    else if (a == "--state-at")
      o.state_at = std::atoi(next().c_str());
    else if (a == "--expect-hook")
      o.expect_hook = next();
    else if (a == "--restart-after")
      o.restart_after = std::atoi(next().c_str());
    else if (a == "--restart-gap-ms")
      o.restart_gap_ms = std::atoi(next().c_str());
    else if (a == "--restore-state-of")
      o.restore_state_of = next();
    else if (a == "--rogues-at")
      o.rogues_at = std::atoi(next().c_str());
    else if (a == "--rogue-info")
      o.rogue_info = next();
    else if (a == "--rogue-pause-ms")
      o.rogue_pause_ms = std::atoi(next().c_str());
    else if (a == "--expect-actuator-writers")
      o.expect_actuator_writers = std::atoi(next().c_str());
    else if (a == "--") {
      for (++i; i < argc; ++i) o.flight.emplace_back(argv[i]);
    } else {
      std::fprintf(stderr, "fake_sim: unknown option %s\n", a.c_str());
      return 2;
    }
  }
  if (o.expect_hook != "" && o.expect_hook != "yes" && o.expect_hook != "no") {
    std::fprintf(stderr, "fake_sim: --expect-hook %s is not yes or no\n", o.expect_hook.c_str());
    return 2;
  }
  if (o.rogues_at >= 0 && o.rogue_info.empty()) {
    std::fprintf(stderr, "fake_sim: --rogues-at needs --rogue-info FILE\n");
    return 2;
  }
  if (o.restart_after >= 0 && o.state_at != o.restart_after) {
    std::fprintf(stderr, "fake_sim: --restart-after %d needs --state-at %d\n", o.restart_after,
                 o.restart_after);
    return 2;
  }
  try {
    if (o.kill_sim_at >= 0) return run_kill_sim(o);
    pid_t flight = -1;
    if (!o.flight.empty() && o.flight_after_ms < 0) {
      flight = spawn(flight_command(o));
      if (o.flight_first_ms > 0) std::this_thread::sleep_for(Millis(o.flight_first_ms));
    }
    int code = run_sim(o, flight, -1);
    if (flight > 0) {
      const int flight_code = wait_child(flight, Millis(10000));
      std::printf("fake_sim: flight_node exited with code %d\n", flight_code);
      CHECK(flight_code == 0, "flight_node exit code %d, expected 0 (sim finished)", flight_code);
      if (failures != 0) code = 1;
    }
    return code;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "fake_sim: %s\n", e.what());
    return 1;
  }
}
