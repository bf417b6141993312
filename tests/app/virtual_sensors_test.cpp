// The virtual sensors of the string engine, StringSimulation::sensors(k) (docs/sensors.md),
// checked against values computed here from the rig's state and the solar wind model: camera
// directions, root tensions, potentiometer drops, the electron and ion detectors, the reels,
// the tick and time, and the user requests (keys of io/key_bindings, a scripted cut). With
// sensor_noise > 0: reproducible from the seed, a different seed gives different noise, the
// relative noise has the standard deviation sensor_noise, directions stay unit vectors, and
// the noise does not change the physics.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "app_test_util.hpp"
#include "io/key_bindings.hpp"

namespace ves::app {
namespace {

constexpr int kNw = 6;
constexpr double kSwAngle_deg = 30.0;  // turns the wind so that its y component is not 0
constexpr double kPi = 3.14159265358979323846;

// A small rig: 6 tethers of 2 km, 10 points each, started spun (no forced spin-up, so the
// roots are taut from t = 0), constant solar wind turned by 30 degrees.
io::SimOptions rig_options(double sensor_noise, long seed, const std::string& eventfile = "") {
  char noise[64];
  std::snprintf(noise, sizeof noise, "sensor_noise=%.17g", sensor_noise);
  return test::make_options({"Nw=6", "Np=10", "L0init=2000", "reel_stored_init=1000",
                             "reel_capacity=4000", "threads=1", "eventfile=" + eventfile,
                             "SWangle=30", "t_forced_spinup=0", noise,
                             "seed=" + std::to_string(seed)});
}

// Potentiometers of 1, 2, ... 6 MOhm (a non-zero drop I R on every tether) and tether 1
// reeling out at 0.05 m/s reached over 100 s (reel mode 3, a running command).
ActuatorsData initial_commands() {
  ActuatorsData a;
  for (int w = 0; w < kNw; ++w) {
    CommandRecord c;
    c.kind = CommandKind::kResistance;
    c.tether = w;
    c.arg0 = 1e6 * (w + 1);
    a.commands.push_back(c);
  }
  CommandRecord reel;
  reel.kind = CommandKind::kReelSpeed;
  reel.tether = 1;
  reel.arg0 = 0.05;
  reel.arg1 = 100.0;
  a.commands.push_back(reel);
  return a;
}

// Runs the tick loop of the run layer (pacer.cpp) (events, sensors, commands at tick 0, advance) for the
// ticks 0 .. k-1, then handles the events of tick k. `on_tick(s)` sees each tick's sensors.
void run_to_tick(StringSimulation& sim, std::uint64_t k,
                 const std::function<void(const SensorsData&)>& on_tick = nullptr) {
  const double dt = sim.options().dt_flightalgo;
  for (std::uint64_t i = 0; i < k; ++i) {
    ASSERT_TRUE(sim.handle_due_events(static_cast<double>(i) * dt));
    const SensorsData s = sim.sensors(i);
    if (on_tick) on_tick(s);
    if (i == 0) {
      ASSERT_EQ(sim.apply(initial_commands()), 0);
    }
    sim.take_events();
    sim.advance_to(static_cast<double>(i + 1) * dt);
  }
  ASSERT_TRUE(sim.handle_due_events(static_cast<double>(k) * dt));
}

Vec3 to_vec(const Vec3d& a) {
  return Vec3(a[0], a[1], a[2]);
}

bool same_bits(double a, double b) {
  return std::memcmp(&a, &b, sizeof a) == 0;
}

// Every field of two samples, bit for bit.
bool same_sensors(const SensorsData& a, const SensorsData& b) {
  if (a.tick != b.tick || !same_bits(a.time_s, b.time_s) || a.tethers.size() != b.tethers.size())
    return false;
  for (std::size_t w = 0; w < a.tethers.size(); ++w) {
    const TetherSensorData &x = a.tethers[w], &y = b.tethers[w];
    for (int i = 0; i < 3; ++i)
      if (!same_bits(x.tip_direction[i], y.tip_direction[i]) ||
          !same_bits(x.root_direction[i], y.root_direction[i]))
        return false;
    if (!same_bits(x.root_tension_N, y.root_tension_N) || !same_bits(x.potdrop_V, y.potdrop_V) ||
        x.reel_mode != y.reel_mode || !same_bits(x.outlet_length_m, y.outlet_length_m) ||
        !same_bits(x.remaining_length_m, y.remaining_length_m) ||
        !same_bits(x.reel_command_timeremain_s, y.reel_command_timeremain_s))
      return false;
  }
  for (int i = 0; i < 3; ++i)
    if (!same_bits(a.ion_velocity_m_s[i], b.ion_velocity_m_s[i])) return false;
  return same_bits(a.scpot_V, b.scpot_V) && same_bits(a.plasma_density_m3, b.plasma_density_m3) &&
         same_bits(a.ion_density_m3, b.ion_density_m3) &&
         a.damping_mode_requested == b.damping_mode_requested &&
         a.turning_mode_requested == b.turning_mode_requested &&
         a.inclined_thrust_maximisation_requested == b.inclined_thrust_maximisation_requested &&
         a.tether0_cut == b.tether0_cut;
}

void expect_rel(double actual, double expected, double rel, const std::string& what) {
  EXPECT_LE(std::fabs(actual - expected), rel * std::fabs(expected))
      << what << ": " << actual << " vs " << expected;
}

// The key bound to `action` in the one key table (io/key_bindings.cpp).
std::string key_of(io::KeyAction action) {
  for (const io::KeyBinding& b : io::key_bindings())
    if (b.action == action) return std::string(b.key);
  ADD_FAILURE() << "no key for action " << static_cast<int>(action);
  return "";
}

TEST(VirtualSensors, NoiseFreeReadingsAreTheRigState) {
  StringSimulation sim(rig_options(0.0, 0), /*write_outputs=*/false);
  constexpr std::uint64_t k = 5;  // t = 25 s: two electric solves after the commands
  run_to_tick(sim, k);
  const SensorsData s = sim.sensors(k);
  const StringRig& rig = sim.rig();
  const double t = sim.time();

  EXPECT_EQ(s.tick, k);
  EXPECT_EQ(s.time_s, t);
  EXPECT_DOUBLE_EQ(t, 5.0 * sim.options().dt_flightalgo);
  ASSERT_EQ(s.tethers.size(), static_cast<std::size_t>(kNw));

  const Vec3 sc = rig.point_position(0);
  const RigObservables ob = rig.observables();
  for (int w = 0; w < kNw; ++w) {
    const TetherSensorData& ts = s.tethers[static_cast<std::size_t>(w)];
    const std::string tag = "tether " + std::to_string(w);
    // Camera: spacecraft -> Remote Unit w, and spacecraft -> the first free node of tether w.
    const Vec3 tip = (rig.point_position(1 + w) - sc).normalized();
    const Vec3 root = (rig.node_position(rig.main_string(w), 1) - sc).normalized();
    EXPECT_LT((to_vec(ts.tip_direction) - tip).norm(), 1e-12) << tag;
    EXPECT_LT((to_vec(ts.root_direction) - root).norm(), 1e-12) << tag;
    EXPECT_LT((to_vec(ts.tip_direction) - ob.tip_position_m[size_t(w)].normalized()).norm(), 1e-12)
        << tag;
    // The rig starts in the y-z plane: the directions are nearly radial there.
    EXPECT_LT(std::fabs(tip.x()), 0.2) << tag;
    // Root tension (strain gauge at the reel): the root segment's tension, taut in the spin.
    EXPECT_EQ(ts.root_tension_N, rig.get_tension(w)) << tag;
    EXPECT_EQ(ts.root_tension_N, ob.root_tension_N[size_t(w)]) << tag;
    EXPECT_GT(ts.root_tension_N, 0.0) << tag;
    // Potentiometer: I_root R of the last circuit solve, not 0 with R > 0.
    EXPECT_EQ(ts.potdrop_V, rig.get_potdrop(w)) << tag;
    EXPECT_EQ(rig.get_resistance(w), 1e6 * (w + 1)) << tag;
    expect_rel(ts.potdrop_V, rig.get_tether_current(w) * rig.get_resistance(w), 1e-12,
               tag + " potdrop = I R");
    EXPECT_GT(ts.potdrop_V, 0.0) << tag;
    // Reels.
    EXPECT_EQ(ts.outlet_length_m, rig.get_tether_outlet_length(w)) << tag;
    EXPECT_EQ(ts.remaining_length_m, rig.get_tether_remaining_length(w)) << tag;
    EXPECT_EQ(ts.reel_mode, rig.get_reel_mode(w)) << tag;
    EXPECT_EQ(ts.reel_command_timeremain_s, rig.get_reel_command_timeremain(w)) << tag;
    // What the reel system holds: L0init + reel_stored_init (not reel_capacity).
    EXPECT_NEAR(ts.outlet_length_m + ts.remaining_length_m, 2000.0 + 1000.0, 1e-9) << tag;
    EXPECT_EQ(ts.extra_outlet_length_m, 0.0) << tag;  // no extra tethers in this rig
  }
  // Tether 1 is running its speed command (mode 3) since t = 0, 100 s long.
  EXPECT_EQ(s.tethers[1].reel_mode, kReelSpeedChange);
  EXPECT_NEAR(s.tethers[1].reel_command_timeremain_s, 100.0 - t, 1e-9);
  EXPECT_GT(s.tethers[1].outlet_length_m, 2000.0);
  EXPECT_EQ(s.tethers[0].reel_mode, kReelSteady);
  EXPECT_EQ(s.tethers[0].outlet_length_m, 2000.0);

  // Electron detector: the charge-balance spacecraft potential (below the gun voltage) and
  // the wind's density, which the electric model uses too.
  EXPECT_EQ(s.scpot_V, rig.get_scpot());
  EXPECT_EQ(s.scpot_V, ob.sc_potential_V);
  EXPECT_GT(s.scpot_V, 0.0);
  EXPECT_LT(s.scpot_V, rig.get_gun_voltage());
  const SolarWindSample sw = sim.solar_wind().sample(t);
  EXPECT_EQ(s.plasma_density_m3, sw.density_m3);
  EXPECT_EQ(s.plasma_density_m3, rig.get_plasma_density());
  expect_rel(s.plasma_density_m3, sim.options().nSW, 1e-12, "plasma density (r_AU = 1)");

  // Ion detector: nominal wind along +x (anti-sunward), turned by SWangle about +z.
  EXPECT_EQ(s.ion_density_m3, sw.density_m3);
  const double a = kSwAngle_deg * kPi / 180.0, v = sim.options().vSW;
  EXPECT_EQ(to_vec(s.ion_velocity_m_s), sw.velocity_m_s);
  expect_rel(s.ion_velocity_m_s[0], v * std::cos(a), 1e-12, "ion vx");
  expect_rel(s.ion_velocity_m_s[1], v * std::sin(a), 1e-12, "ion vy");
  EXPECT_EQ(s.ion_velocity_m_s[2], 0.0);
  EXPECT_GT(s.ion_velocity_m_s[0], 0.0);

  EXPECT_FALSE(s.damping_mode_requested);
  EXPECT_EQ(s.turning_mode_requested, 0);
  EXPECT_FALSE(s.inclined_thrust_maximisation_requested);
  EXPECT_FALSE(s.tether0_cut);

  std::printf(
      "t = %.0f s: scpot %.1f V (gun %.1f V), potdrop %.4g .. %.4g V, tension %.3g .. %.3g N\n", t,
      s.scpot_V, rig.get_gun_voltage(), s.tethers[0].potdrop_V, s.tethers[kNw - 1].potdrop_V,
      s.tethers[0].root_tension_N, s.tethers[kNw - 1].root_tension_N);
  // A second call at the same tick reads the same (no hidden state without noise).
  EXPECT_TRUE(same_sensors(s, sim.sensors(k)));
}

TEST(VirtualSensors, RequestsFollowTheKeys) {
  StringSimulation sim(rig_options(0.0, 0), /*write_outputs=*/false);
  const std::string damping = key_of(io::KeyAction::kToggleDamping);
  const std::string inclined = key_of(io::KeyAction::kToggleInclinedThrust);
  EXPECT_FALSE(sim.sensors(0).damping_mode_requested);
  sim.handle_key(damping, "test");
  EXPECT_TRUE(sim.sensors(0).damping_mode_requested);
  sim.handle_key(key_of(io::KeyAction::kTurningMinusY), "test");
  EXPECT_EQ(sim.sensors(0).turning_mode_requested, -2);
  sim.handle_key(key_of(io::KeyAction::kTurningPlusX), "test");
  EXPECT_EQ(sim.sensors(0).turning_mode_requested, 1);
  sim.handle_key(inclined, "test");
  EXPECT_TRUE(sim.sensors(0).inclined_thrust_maximisation_requested);
  sim.handle_key(damping, "test");  // a toggle
  const SensorsData s = sim.sensors(0);
  EXPECT_FALSE(s.damping_mode_requested);
  EXPECT_EQ(s.turning_mode_requested, 1);
  EXPECT_TRUE(s.inclined_thrust_maximisation_requested);
  EXPECT_FALSE(s.tether0_cut);
  // A viewer key and an unbound key change nothing.
  sim.handle_key(key_of(io::KeyAction::kToggleFog), "test");
  sim.handle_key("%", "test");
  EXPECT_TRUE(same_sensors(s, sim.sensors(0)));
}

TEST(VirtualSensors, ScriptedCutOfTetherZero) {
  const auto dir = test::temp_dir("virtual_sensors_cut");
  const std::string script = (dir / "cut.ves").string();
  test::write_file(script, "t=10 cut_tether 0\nt=10 request damping on\n");
  StringSimulation sim(rig_options(0.0, 0, script), /*write_outputs=*/false);
  const double dt = sim.options().dt_flightalgo;
  ASSERT_EQ(dt, 5.0);

  run_to_tick(sim, 1);
  const SensorsData before = sim.sensors(1);
  EXPECT_FALSE(before.tether0_cut);
  EXPECT_FALSE(before.damping_mode_requested);
  EXPECT_GT(before.tethers[0].root_tension_N, 0.0);
  sim.advance_to(2 * dt);
  ASSERT_TRUE(sim.handle_due_events(2 * dt));  // tick 2, t = 10 s: the cut
  const SensorsData s = sim.sensors(2);
  EXPECT_TRUE(s.tether0_cut);
  EXPECT_TRUE(s.damping_mode_requested);
  EXPECT_TRUE(sim.rig().tether_cut(0));
  bool cut_event = false;
  for (const EventData& e : sim.take_events()) cut_event |= e.kind == "tether_cut";
  EXPECT_TRUE(cut_event);
  // Tether 0: no root direction, no tension, reel detached; the camera still sees its unit.
  const TetherSensorData& t0 = s.tethers[0];
  EXPECT_EQ(to_vec(t0.root_direction), Vec3(Vec3::Zero()));
  EXPECT_EQ(t0.root_tension_N, 0.0);
  EXPECT_EQ(t0.outlet_length_m, 0.0);
  EXPECT_EQ(t0.reel_mode, kReelSteady);
  EXPECT_NEAR(to_vec(t0.tip_direction).norm(), 1.0, 1e-12);
  // The other tethers still hang on the spacecraft.
  for (int w = 1; w < kNw; ++w) {
    EXPECT_GT(s.tethers[size_t(w)].root_tension_N, 0.0) << w;
    EXPECT_NEAR(to_vec(s.tethers[size_t(w)].root_direction).norm(), 1.0, 1e-12) << w;
  }
  // The next circuit solve takes the cut tether out: no current, no drop.
  sim.advance_to(3 * dt);
  const SensorsData after = sim.sensors(3);
  EXPECT_EQ(after.tethers[0].potdrop_V, 0.0);
  EXPECT_GT(after.tethers[1].potdrop_V, 0.0);
  EXPECT_TRUE(after.tether0_cut);  // stays set
  std::filesystem::remove_all(dir);
}

// Sensors of ticks 0 .. n-1 of a fresh simulation (commands at tick 0, no algorithm).
std::vector<SensorsData> sensor_series(double noise, long seed, std::uint64_t n) {
  StringSimulation sim(rig_options(noise, seed), /*write_outputs=*/false);
  std::vector<SensorsData> out;
  run_to_tick(sim, n, [&](const SensorsData& s) { out.push_back(s); });
  return out;
}

TEST(VirtualSensors, NoiseIsReproducibleFromTheSeed) {
  constexpr std::uint64_t n = 12;
  const std::vector<SensorsData> a = sensor_series(0.01, 7, n), b = sensor_series(0.01, 7, n),
                                 c = sensor_series(0.01, 8, n), exact = sensor_series(0.0, 7, n);
  ASSERT_EQ(a.size(), n);
  int differing_ticks = 0;
  for (std::uint64_t k = 0; k < n; ++k) {
    EXPECT_TRUE(same_sensors(a[k], b[k])) << "tick " << k;
    EXPECT_FALSE(same_sensors(a[k], exact[k])) << "tick " << k;
    differing_ticks += !same_sensors(a[k], c[k]);
    // Another seed: other noise on each noisy reading (draws are independent doubles).
    EXPECT_NE(a[k].plasma_density_m3, c[k].plasma_density_m3) << "tick " << k;
    EXPECT_NE(a[k].tethers[2].root_tension_N, c[k].tethers[2].root_tension_N) << "tick " << k;
    EXPECT_NE(a[k].tethers[2].tip_direction[1], c[k].tethers[2].tip_direction[1]) << "tick " << k;
    // The electron and ion detectors draw their own noise on the same density.
    EXPECT_NE(a[k].plasma_density_m3, a[k].ion_density_m3) << "tick " << k;
    // Lengths, reel states and requests are exact.
    for (int w = 0; w < kNw; ++w) {
      EXPECT_EQ(a[k].tethers[size_t(w)].outlet_length_m,
                exact[k].tethers[size_t(w)].outlet_length_m);
      EXPECT_EQ(a[k].tethers[size_t(w)].reel_mode, exact[k].tethers[size_t(w)].reel_mode);
    }
    EXPECT_EQ(a[k].time_s, exact[k].time_s);
  }
  EXPECT_EQ(differing_ticks, static_cast<int>(n));
}

// Sample mean and standard deviation.
struct Stats {
  double mean = 0, std = 0;
  std::size_t n = 0;
};
Stats stats_of(const std::vector<double>& x) {
  Stats s;
  s.n = x.size();
  for (double v : x) s.mean += v;
  s.mean /= static_cast<double>(s.n);
  double ss = 0;
  for (double v : x) ss += (v - s.mean) * (v - s.mean);
  s.std = std::sqrt(ss / static_cast<double>(s.n - 1));
  return s;
}

TEST(VirtualSensors, NoiseHasTheStandardDeviationOfTheOption) {
  constexpr double kNoise = 0.02;
  constexpr std::uint64_t kTicks = 200;
  StringSimulation noisy_sim(rig_options(kNoise, 3), /*write_outputs=*/false);
  StringSimulation exact_sim(rig_options(0.0, 3), /*write_outputs=*/false);
  std::vector<double> tension, potdrop, detectors, angle_sq;
  double max_norm_error = 0;
  const double dt = noisy_sim.options().dt_flightalgo;
  for (std::uint64_t k = 0; k < kTicks; ++k) {
    ASSERT_TRUE(noisy_sim.handle_due_events(static_cast<double>(k) * dt));
    ASSERT_TRUE(exact_sim.handle_due_events(static_cast<double>(k) * dt));
    const SensorsData s = noisy_sim.sensors(k), e = exact_sim.sensors(k);
    const StringRig& rig = noisy_sim.rig();
    for (int w = 0; w < kNw; ++w) {
      const TetherSensorData &ns = s.tethers[size_t(w)], &es = e.tethers[size_t(w)];
      // The noise does not feed back into the physics: the noisy run's rig is the exact run's.
      ASSERT_TRUE(same_bits(rig.get_tension(w), es.root_tension_N)) << "tick " << k;
      ASSERT_TRUE(same_bits(rig.get_potdrop(w), es.potdrop_V)) << "tick " << k;
      // The E-sail force of this slowly spun rig slackens a root now and then (tension 0).
      if (es.root_tension_N != 0.0)
        tension.push_back(ns.root_tension_N / es.root_tension_N - 1.0);
      else
        EXPECT_EQ(ns.root_tension_N, 0.0) << "tick " << k;  // relative noise: 0 stays 0
      if (es.potdrop_V != 0.0) potdrop.push_back(ns.potdrop_V / es.potdrop_V - 1.0);
      for (const auto& [n_dir, e_dir] : {std::make_pair(ns.tip_direction, es.tip_direction),
                                         std::make_pair(ns.root_direction, es.root_direction)}) {
        const Vec3 nv = to_vec(n_dir), ev = to_vec(e_dir);
        max_norm_error = std::max(max_norm_error, std::fabs(nv.norm() - 1.0));
        const double angle = std::atan2(nv.cross(ev).norm(), nv.dot(ev));
        angle_sq.push_back(angle * angle);
      }
    }
    for (const auto& [noisy, exact] :
         {std::make_pair(s.plasma_density_m3, e.plasma_density_m3),
          std::make_pair(s.scpot_V, e.scpot_V), std::make_pair(s.ion_density_m3, e.ion_density_m3),
          std::make_pair(s.ion_velocity_m_s[0], e.ion_velocity_m_s[0]),
          std::make_pair(s.ion_velocity_m_s[1], e.ion_velocity_m_s[1])})
      detectors.push_back(noisy / exact - 1.0);
    // A zero reading stays zero: the noise is relative.
    EXPECT_EQ(s.ion_velocity_m_s[2], 0.0);
    if (k == 0) {
      noisy_sim.apply(initial_commands());
      exact_sim.apply(initial_commands());
    }
    noisy_sim.advance_to(static_cast<double>(k + 1) * dt);
    exact_sim.advance_to(static_cast<double>(k + 1) * dt);
  }
  EXPECT_LT(max_norm_error, 1e-12);  // directions stay unit vectors

  const Stats st = stats_of(tension), sp = stats_of(potdrop), sd = stats_of(detectors);
  double msq = 0;
  for (double a2 : angle_sq) msq += a2;
  // Isotropic noise of sensor_noise per component: the angle's square has the mean
  // 2 sensor_noise^2 (two perpendicular axes) to first order.
  const double angle_per_axis = std::sqrt(msq / static_cast<double>(angle_sq.size()) / 2.0);
  std::printf(
      "sensor_noise %.3f: relative std tension %.5f (n %zu), potdrop %.5f (n %zu), detectors "
      "%.5f (n %zu); direction angle per axis %.5f rad (n %zu); means %.2e %.2e %.2e\n",
      kNoise, st.std, st.n, sp.std, sp.n, sd.std, sd.n, angle_per_axis, angle_sq.size(), st.mean,
      sp.mean, sd.mean);
  // Potdrops of every tick but t = 0 (no resistance yet) were compared, and most tensions.
  EXPECT_EQ(sp.n, (kTicks - 1) * kNw);
  EXPECT_GT(st.n, kTicks * kNw * 9 / 10);
  for (const Stats& x : {st, sp, sd}) {
    EXPECT_NEAR(x.std, kNoise, 0.2 * kNoise);
    EXPECT_LT(std::fabs(x.mean), 0.2 * kNoise);
  }
  EXPECT_NEAR(angle_per_axis, kNoise, 0.2 * kNoise);
}

}  // namespace
}  // namespace ves::app
