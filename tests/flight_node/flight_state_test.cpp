// The flight state hook (vesflight.h flight_state_*, FlightRunner::save_state/restore_state):
// a run saved after tick k and restored into a NEW runner -- in a process whose algorithm has
// meanwhile flown other runs, so every static variable holds something else -- issues bitwise
// the same Actuators as the uninterrupted run; bad blobs are refused with a clear message.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <functional>
#include <stdexcept>
#include <string>
#include <vector>

#include "algorithm_registry.hpp"
#include "flight_runner.hpp"
#include "flight_state_envelope.hpp"
#include "vesflight.h"

namespace {

using ves::ActuatorsData;
using ves::HardwareLimitsData;
using ves::SensorsData;
using ves::flight::FlightRunner;

std::uint64_t bits(double x) {
  std::uint64_t b;
  std::memcpy(&b, &x, sizeof b);
  return b;
}

// Every field of two Actuators, doubles compared bit for bit.
void expect_bitwise_equal(const ActuatorsData& expected, const ActuatorsData& actual) {
  const std::string at = "tick " + std::to_string(expected.tick);
  EXPECT_EQ(expected.run_id, actual.run_id) << at;
  EXPECT_EQ(expected.tick, actual.tick) << at;
  EXPECT_EQ(bits(expected.time_s), bits(actual.time_s)) << at;
  EXPECT_EQ(expected.gun_set, actual.gun_set) << at;
  EXPECT_EQ(bits(expected.gun_current_A), bits(actual.gun_current_A)) << at;
  EXPECT_EQ(bits(expected.gun_voltage_V), bits(actual.gun_voltage_V)) << at;
  EXPECT_EQ(expected.has_state_hook, actual.has_state_hook) << at;
  EXPECT_EQ(expected.flight_state, actual.flight_state) << at;
  ASSERT_EQ(expected.commands.size(), actual.commands.size()) << at;
  for (std::size_t i = 0; i < expected.commands.size(); ++i) {
    const auto& e = expected.commands[i];
    const auto& a = actual.commands[i];
    const std::string c = at + ", command " + std::to_string(i);
    EXPECT_EQ(static_cast<int>(e.kind), static_cast<int>(a.kind)) << c;
    EXPECT_EQ(e.tether, a.tether) << c;
    EXPECT_EQ(bits(e.arg0), bits(a.arg0)) << c;
    EXPECT_EQ(bits(e.arg1), bits(a.arg1)) << c;
    EXPECT_EQ(bits(e.arg2), bits(a.arg2)) << c;
    EXPECT_EQ(e.text, a.text) << c;
  }
}

HardwareLimitsData limits(int nw, double dt_s) {
  HardwareLimitsData l;
  l.nw = nw;
  l.dt_flightalgo_s = dt_s;
  return l;
}

// A run of an algorithm: its limits and the Sensors of every tick.
struct Scenario {
  HardwareLimitsData limits;
  std::function<SensorsData(std::uint64_t)> sensors;
};

// Synthetic rig for spin_control: nw tips turning about `axis_z ? +z : +x` with the given
// period, a small out-of-plane wobble, varying potentiometer drops; the root of tether
// `cut_tether` disappears (0, 0, 0) from tick `cut_tick` (the camera loses it: detached), the
// roots of all tethers from `roots_lost_tick` except the last one.
struct SpinRig {
  int nw = 8;
  double dt_s = 5.0;
  double period_s = 2500.0;
  bool axis_z = false;
  int cut_tether = -1;
  std::uint64_t cut_tick = 0;
  std::uint64_t roots_lost_tick = UINT64_MAX;

  Scenario scenario() const {
    const SpinRig rig = *this;
    return {limits(nw, dt_s), [rig](std::uint64_t k) { return rig.sensors(k); }};
  }
  SensorsData sensors(std::uint64_t k) const {
    SensorsData s;
    s.tick = k;
    s.time_s = static_cast<double>(k) * dt_s;
    const double omega = 2 * M_PI / period_s;
    for (int w = 0; w < nw; ++w) {
      ves::TetherSensorData t;
      const double phi = omega * s.time_s + 2 * M_PI * w / nw;
      const double wobble = 0.01 * std::sin(0.7 * phi + w) + 0.004 * std::sin(omega * s.time_s);
      const double c = std::sqrt(1 - wobble * wobble);
      t.tip_direction = axis_z ? ves::Vec3d{c * std::cos(phi), c * std::sin(phi), wobble}
                               : ves::Vec3d{wobble, c * std::cos(phi), c * std::sin(phi)};
      t.root_direction = t.tip_direction;
      const bool cut = (w == cut_tether && k >= cut_tick) || (w + 1 < nw && k >= roots_lost_tick);
      if (cut) t.root_direction = {0, 0, 0};
      t.root_tension_N = 100.0 + 0.5 * w;
      t.potdrop_V = 1000.0 + 10.0 * std::sin(0.1 * static_cast<double>(k) + w);
      t.outlet_length_m = 20e3 + 100.0 * w;
      t.remaining_length_m = 1e3;
      s.tethers.push_back(t);
    }
    s.ion_density_m3 = 7e6;
    s.ion_velocity_m_s = {400e3, 0, 0};
    return s;
  }
};

// Constant-voltage rig: tether 0 cut from tick `cut_tick`.
Scenario cut_scenario(std::uint64_t cut_tick) {
  return {limits(4, 5.0), [cut_tick](std::uint64_t k) {
            SensorsData s;
            s.tick = k;
            s.time_s = 5.0 * static_cast<double>(k);
            s.tethers.resize(4);
            s.tether0_cut = k >= cut_tick;
            return s;
          }};
}

// Ticks [from, to) of a scenario on a runner.
std::vector<ActuatorsData> fly(FlightRunner& runner, const Scenario& sc, std::uint64_t from,
                               std::uint64_t to) {
  runner.set_limits(sc.limits);
  std::vector<ActuatorsData> out;
  for (std::uint64_t k = from; k < to; ++k) out.push_back(runner.step(sc.sensors(k)));
  return out;
}

// Leaves the algorithm's static variables as another run left them: `pollution` flown to its
// end on a fresh runner, then (if fresh_init) one more runner whose flight_init() ran but whose
// step did nothing (dt_flightalgo 0 makes spin_control return at once).
void pollute(const std::string& algorithm, const Scenario& pollution, std::uint64_t ticks,
             bool fresh_init) {
  FlightRunner other(ves::flight::find_algorithm(algorithm));
  fly(other, pollution, 0, ticks);
  if (!fresh_init) return;
  FlightRunner init_only(ves::flight::find_algorithm(algorithm));
  auto sc = pollution;
  sc.limits.dt_flightalgo_s = 0.0;
  fly(init_only, sc, 0, 1);
}

// For each restart tick k and each pollution: fly ticks [0, k) on a runner, save, pollute the
// process, restore into a new runner, fly [k, n): every Actuators bitwise as the uninterrupted
// run's. Returns the uninterrupted run.
std::vector<ActuatorsData> check_restores(const std::string& algorithm, const Scenario& run,
                                          std::uint64_t n, const std::vector<std::uint64_t>& ks,
                                          const Scenario& pollution,
                                          std::uint64_t pollution_ticks) {
  FlightRunner reference_runner(ves::flight::find_algorithm(algorithm));
  const auto reference = fly(reference_runner, run, 0, n);
  for (const std::uint64_t k : ks) {
    for (const bool fresh_init : {false, true}) {
      SCOPED_TRACE(algorithm + " restored at tick " + std::to_string(k) +
                   (fresh_init ? " after a fresh flight_init()" : " after another run"));
      std::vector<std::uint8_t> state;
      {
        FlightRunner first(ves::flight::find_algorithm(algorithm));
        const auto head = fly(first, run, 0, k);
        for (std::uint64_t i = 0; i < k; ++i) expect_bitwise_equal(reference[i], head[i]);
        state = first.save_state();
      }
      pollute(algorithm, pollution, pollution_ticks, fresh_init);
      FlightRunner second(ves::flight::find_algorithm(algorithm));
      second.set_limits(run.limits);
      second.restore_state(state);
      const auto tail = fly(second, run, k, n);
      for (std::uint64_t i = k; i < n; ++i) expect_bitwise_equal(reference[i], tail[i - k]);
      if (::testing::Test::HasFailure()) return reference;
    }
  }
  return reference;
}

bool has_message(const ActuatorsData& a, const std::string& text) {
  for (const auto& c : a.commands)
    if (c.kind == ves::CommandKind::kWriteMessage && c.text == text) return true;
  return false;
}

std::string refusal(FlightRunner& runner, const std::vector<std::uint8_t>& state) {
  try {
    runner.restore_state(state);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

TEST(FlightState, SpinControlRestoredRunIsBitwiseTheUninterruptedOne) {
  SpinRig rig;
  rig.cut_tether = 1;
  rig.cut_tick = 650;
  const std::uint64_t n = 760;
  // First the uninterrupted run alone, to place restarts around its phases.
  FlightRunner probe(ves::flight::find_algorithm("spin_control"));
  const auto run = fly(probe, rig.scenario(), 0, n);
  std::uint64_t first_thrust = 0, first_resistance = 0, full_voltage = 0;
  for (std::uint64_t k = 1; k < n; ++k) {
    for (const auto& c : run[k].commands) {
      if (c.kind == ves::CommandKind::kThrustScalar && first_thrust == 0) first_thrust = k;
      if (c.kind == ves::CommandKind::kResistance && first_resistance == 0) first_resistance = k;
    }
    if (has_message(run[k], "spin_control: gun at full voltage")) full_voltage = k;
  }
  // The scenario is not vacuous: the axis is found, the target captured, the ramp completed
  // before the cut.
  ASSERT_GT(first_resistance, 1u);
  ASSERT_GT(first_thrust, first_resistance);
  ASSERT_GT(full_voltage, first_thrust);
  ASSERT_LT(full_voltage, rig.cut_tick);
  // Restarts: before any step, after the first, while the axis accumulates, around the tick the
  // rates start, while settling (the second of the 200 s = 40-tick blocks), capturing, ramping,
  // after the ramp and after the cut.
  const std::vector<std::uint64_t> ks = {0,
                                         1,
                                         2,
                                         first_resistance / 2,
                                         first_resistance - 1,
                                         first_resistance,
                                         first_resistance + 1,
                                         first_resistance + 60,  // between two settling blocks
                                         (first_resistance + first_thrust) / 2,
                                         first_thrust,
                                         (first_thrust + full_voltage) / 2,
                                         full_voltage,
                                         full_voltage + 1,
                                         rig.cut_tick + 20};
  // The other run: another Nw (but the same array extent), axis and spin rate, and all but one
  // root lost half-way (so the per-tether flags differ too).
  SpinRig other;
  other.nw = 8;
  other.dt_s = 2.0;
  other.period_s = 1500.0;
  other.axis_z = true;
  other.roots_lost_tick = 500;
  check_restores("spin_control", rig.scenario(), n, ks, other.scenario(), 1000);
}

TEST(FlightState, SpinControlStateFollowsTheRigSize) {
  // Nw = 3 saved, restored into a process whose last run had Nw = 12.
  SpinRig small;
  small.nw = 3;
  SpinRig large;
  large.nw = 12;
  large.axis_z = true;
  check_restores("spin_control", small.scenario(), 300, {150}, large.scenario(), 300);
  // The state holds Nw tethers (the algorithm's statics are shared: save after each run).
  FlightRunner a(ves::flight::find_algorithm("spin_control"));
  fly(a, small.scenario(), 0, 1);
  const std::size_t small_bytes = a.save_state().size();
  FlightRunner b(ves::flight::find_algorithm("spin_control"));
  fly(b, large.scenario(), 0, 1);
  EXPECT_LT(small_bytes, b.save_state().size());
}

TEST(FlightState, ConstantVoltageRestoredRunIsBitwiseTheUninterruptedOne) {
  const auto run = cut_scenario(10);
  const auto reference =
      check_restores("constant_voltage", run, 30, {0, 1, 5, 10, 11, 20}, cut_scenario(0), 5);
  // Its one state variable matters: the cut is reported once, at tick 10.
  int reports = 0;
  for (const auto& a : reference) reports += has_message(a, "constant_voltage: tether 0 is cut");
  EXPECT_EQ(reports, 1);
  EXPECT_TRUE(has_message(reference[10], "constant_voltage: tether 0 is cut"));
}

TEST(FlightState, RequestedStateComesWithTheStepsActuators) {
  FlightRunner runner(ves::flight::find_algorithm("spin_control"));
  const auto sc = SpinRig().scenario();
  runner.set_limits(sc.limits);
  auto sensors = sc.sensors(0);
  const auto& plain = runner.step(sensors);
  EXPECT_TRUE(plain.has_state_hook);
  EXPECT_TRUE(plain.flight_state.empty());
  sensors = sc.sensors(1);
  sensors.flight_state_requested = true;
  const std::vector<std::uint8_t> requested = runner.step(sensors).flight_state;
  EXPECT_FALSE(requested.empty());
  EXPECT_EQ(requested, runner.save_state());  // the state after that step
  sensors = sc.sensors(2);
  EXPECT_TRUE(runner.step(sensors).flight_state.empty());
  EXPECT_NE(requested, runner.save_state());  // tick 2 changed it
}

TEST(FlightState, AStateOfAnotherAlgorithmIsRefusedByName) {
  FlightRunner spin(ves::flight::find_algorithm("spin_control"));
  FlightRunner cv(ves::flight::find_algorithm("constant_voltage"));
  fly(spin, SpinRig().scenario(), 0, 3);
  fly(cv, cut_scenario(1), 0, 3);
  const std::string into_cv = refusal(cv, spin.save_state());
  EXPECT_NE(into_cv.find("'spin_control'"), std::string::npos) << into_cv;
  EXPECT_NE(into_cv.find("'constant_voltage'"), std::string::npos) << into_cv;
  const std::string into_spin = refusal(spin, cv.save_state());
  EXPECT_NE(into_spin.find("'spin_control'"), std::string::npos) << into_spin;
  EXPECT_NE(into_spin.find("'constant_voltage'"), std::string::npos) << into_spin;
}

TEST(FlightState, TruncatedOrGarbageStatesAreRefusedAndChangeNothing) {
  SpinRig rig;
  const auto sc = rig.scenario();
  FlightRunner reference_runner(ves::flight::find_algorithm("spin_control"));
  const auto reference = fly(reference_runner, sc, 0, 200);

  FlightRunner runner(ves::flight::find_algorithm("spin_control"));
  fly(runner, sc, 0, 100);
  const std::vector<std::uint8_t> good = runner.save_state();
  // Every truncation, and one trailing byte.
  for (std::size_t n = 0; n < good.size(); ++n) {
    const std::vector<std::uint8_t> cut(good.begin(), good.begin() + static_cast<long>(n));
    EXPECT_NE(refusal(runner, cut), "") << n << " bytes";
  }
  auto longer = good;
  longer.push_back(0);
  EXPECT_NE(refusal(runner, longer).find("trailing"), std::string::npos);
  // Not a flight state at all, another envelope version, a corrupt flag.
  std::vector<std::uint8_t> garbage(good.size());
  for (std::size_t i = 0; i < garbage.size(); ++i) garbage[i] = static_cast<std::uint8_t>(i * 37);
  EXPECT_NE(refusal(runner, garbage).find("not a vesvision flight state"), std::string::npos);
  auto version = good;
  version[4] = 2;
  EXPECT_NE(refusal(runner, version).find("envelope version 2"), std::string::npos);
  // A well-formed envelope whose algorithm bytes are wrong: the algorithm refuses them.
  auto contents = ves::flight::decode_flight_state(good);
  auto short_state = contents;
  short_state.algorithm_state.pop_back();
  const std::string refused = refusal(runner, ves::flight::encode_flight_state(short_state));
  EXPECT_NE(refused.find("refused its flight state"), std::string::npos) << refused;
  auto bad_magic = contents;
  bad_magic.algorithm_state[0] ^= 0xff;
  EXPECT_NE(refusal(runner, ves::flight::encode_flight_state(bad_magic)), "");
  auto huge_nw = contents;
  huge_nw.algorithm_state[8] = 0xff;  // Nw in spin_control's header
  huge_nw.algorithm_state[9] = 0xff;
  EXPECT_NE(refusal(runner, ves::flight::encode_flight_state(huge_nw)), "");
  // None of the refusals changed the runner or the algorithm: it goes on as uninterrupted.
  const auto tail = fly(runner, sc, 100, 200);
  for (std::uint64_t k = 100; k < 200; ++k) expect_bitwise_equal(reference[k], tail[k - 100]);
}

// A test algorithm with a hook: a counter that flight_init() sets to 100 and every step
// increments and reports as a thrust command.
int g_counter = 0;
int g_init_calls = 0;
void counter_init() {
  ++g_init_calls;
  g_counter = 100;
}
void counter_step() {
  ++g_counter;
  set_thrust_scalar(0, g_counter);
}
std::size_t counter_size() {
  return sizeof g_counter;
}
int counter_save(void* buf, std::size_t size) {
  if (size != sizeof g_counter) return -1;
  std::memcpy(buf, &g_counter, sizeof g_counter);
  return 0;
}
int counter_restore(const void* buf, std::size_t size) {
  if (size != sizeof g_counter) return -1;
  std::memcpy(&g_counter, buf, sizeof g_counter);
  return 0;
}
ves::flight::Algorithm counter_algorithm(const std::string& name) {
  return {name, &counter_init, &counter_step, &counter_size, &counter_save, &counter_restore};
}

TEST(FlightState, TheStateKnowsWhetherFlightInitRan) {
  const auto sc = cut_scenario(1000);
  FlightRunner before_init(counter_algorithm("counter"));
  const auto fresh = before_init.save_state();  // nothing flown yet
  FlightRunner flown(counter_algorithm("counter"));
  fly(flown, sc, 0, 3);  // counter 103
  const auto after_three = flown.save_state();

  g_init_calls = 0;
  FlightRunner a(counter_algorithm("counter"));
  a.restore_state(after_three);
  const auto a_out = fly(a, sc, 3, 4);
  EXPECT_EQ(g_init_calls, 0);  // the saved run had initialised: no flight_init() again
  EXPECT_EQ(a_out[0].commands.at(0).arg0, 104.0);

  FlightRunner b(counter_algorithm("counter"));
  b.restore_state(fresh);
  const auto b_out = fly(b, sc, 0, 1);
  EXPECT_EQ(g_init_calls, 1);  // the saved runner had not: its first step initialises
  EXPECT_EQ(b_out[0].commands.at(0).arg0, 101.0);
}

TEST(FlightState, ALibraryIsKnownByItsFileName) {
  FlightRunner saved(counter_algorithm("/opt/flight/libcounter.so"));
  EXPECT_EQ(saved.state_name(), "libcounter.so");
  const auto state = saved.save_state();
  FlightRunner elsewhere(counter_algorithm("./build/libcounter.so"));
  EXPECT_EQ(refusal(elsewhere, state), "");
  FlightRunner other(counter_algorithm("/opt/flight/libother.so"));
  const std::string why = refusal(other, state);
  EXPECT_NE(why.find("'libcounter.so'"), std::string::npos) << why;
  EXPECT_NE(why.find("'libother.so'"), std::string::npos) << why;
}

void no_hook_step() {}

TEST(FlightState, AnAlgorithmWithoutHookSaysSo) {
  FlightRunner runner({"no_hook", nullptr, &no_hook_step});
  EXPECT_FALSE(runner.has_state_hook());
  EXPECT_THROW(runner.save_state(), std::logic_error);
  FlightRunner spin(ves::flight::find_algorithm("spin_control"));
  const std::string why = refusal(runner, spin.save_state());
  EXPECT_NE(why.find("'no_hook' has no state hook"), std::string::npos) << why;
  auto sensors = cut_scenario(0).sensors(0);
  sensors.flight_state_requested = true;
  runner.set_limits(cut_scenario(0).limits);
  const auto& a = runner.step(sensors);
  EXPECT_FALSE(a.has_state_hook);
  EXPECT_TRUE(a.flight_state.empty());
  EXPECT_TRUE(FlightRunner(ves::flight::find_algorithm("spin_control")).has_state_hook());
  EXPECT_TRUE(FlightRunner(ves::flight::find_algorithm("constant_voltage")).has_state_hook());
}

TEST(FlightState, AnIncompleteHookIsRefusedNamingWhatIsMissing) {
  ves::flight::Algorithm partial{"partial",     nullptr, &no_hook_step,
                                 &counter_size, nullptr, nullptr};
  try {
    FlightRunner runner(partial);
    FAIL() << "an incomplete hook was accepted";
  } catch (const std::invalid_argument& e) {
    const std::string why = e.what();
    EXPECT_NE(why.find("'partial'"), std::string::npos) << why;
    EXPECT_NE(why.find("flight_state_save() and flight_state_restore() missing"), std::string::npos)
        << why;
  }
  EXPECT_EQ(ves::flight::missing_state_hook_functions({"none", nullptr, &no_hook_step}), "");
}

// A hook whose save fails, or that wants more than the 16 MiB limit: a clear error.
std::size_t huge_size() {
  return ves::kMaxFlightStateBytes + 1;
}
int failing_save(void*, std::size_t) {
  return -7;
}
TEST(FlightState, AFailingSaveIsAnError) {
  FlightRunner failing(
      {"failing", nullptr, &no_hook_step, &counter_size, &failing_save, &counter_restore});
  try {
    failing.save_state();
    FAIL() << "a failed save gave a state";
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("returned -7"), std::string::npos) << e.what();
  }
  FlightRunner huge({"huge", nullptr, &no_hook_step, &huge_size, &counter_save, &counter_restore});
  EXPECT_THROW(huge.save_state(), std::runtime_error);
}

}  // namespace

// The reference algorithm (one struct of state) restores bitwise too: around the spin-sense
// lock, the settling blocks (300 s = 60 ticks), the ramp and the attitude loops.
TEST(FlightState, ReferenceRestoredRunIsBitwiseTheUninterruptedOne) {
  SpinRig rig;
  rig.cut_tether = 1;
  rig.cut_tick = 650;
  SpinRig other;
  other.nw = 8;
  other.dt_s = 2.0;
  other.period_s = 1500.0;
  other.axis_z = true;
  const auto run =
      check_restores("reference", rig.scenario(), 760, {0, 1, 2, 30, 61, 125, 200, 400, 640, 700},
                     other.scenario(), 500);
  // Not vacuous: the spin settled (tick 159) and the attitude loop set the potentiometers.
  bool settled = false, attitude = false;
  for (const auto& a : run)
    for (const auto& c : a.commands) {
      settled = settled || (c.kind == ves::CommandKind::kWriteMessage &&
                            c.text.rfind("reference: spin settled", 0) == 0);
      attitude = attitude || (settled && c.kind == ves::CommandKind::kResistance);
    }
  EXPECT_TRUE(settled);
  EXPECT_TRUE(attitude);
}
