// spin_control.c damps the rig's collective coning mode (all Remote Units moving along the wind
// relative to the hub) and keeps the tethers taut: in-process free runs of a small rig (6
// tethers of 2 km, 8 points, spun up from rest over the default t_forced_spinup = 480 s).
//
// The coning mode of a spinning tether rig oscillates at about the spin rate (out-of-plane
// restoring force T/r = m Omega^2), and nothing in the rig damps it (material damping only acts
// along the tethers). A step-loaded sail therefore cones between 0 and twice its equilibrium
// angle forever, and the tethers go slack near the turning points. spin_control raises the gun
// voltage along a smoothstep once the rig spins (no step) and damps the mode by modulating all
// tethers' voltages against their common out-of-plane velocity (the wind does negative work).
//
// Disturbance: gun events switch the gun off after the ramp for half a coning period and on
// again (a step reload from the far side of the cone), in the uncontrolled run as well.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <vector>

#include "app_test_util.hpp"

namespace ves::app {
namespace {

constexpr double kSpinPeriod_s = 2500.0;  // forced spin-up target = coning period
constexpr double kGunOff_s = 5000.0;      // after spin_control's voltage ramp (~800..3300 s)
constexpr double kGunOn_s = kGunOff_s + 0.5 * kSpinPeriod_s;
constexpr double kRunEnd_s = kGunOn_s + 5 * kSpinPeriod_s;
constexpr double kSettled_s = 4000.0;  // spin_control's ramp is over [s]

io::SimOptions small_rig(const std::string& eventfile) {
  return test::make_options({"Nw=6", "Np=8", "L0init=2000", "reel_stored_init=1000",
                             "reel_capacity=3000", "threads=1", "eventfile=" + eventfile});
}

// Coning amplitude (max - min of the mean Remote Unit x, along the wind) per spin period, and
// root tension statistics after kSettled_s.
struct ConeResult {
  std::vector<double> amplitude_m;  // window k: [k P, (k + 1) P)
  double min_tension_N = std::numeric_limits<double>::infinity();
  double mean_tension_N = 0;
  int zero_tensions = 0;  // root tension readings <= 0 after kSettled_s
  double spin_period_s = 0;
  // Amplitude of the window starting at t_s [m].
  double amplitude_from(double t_s) const {
    return amplitude_m.at(static_cast<std::size_t>(t_s / kSpinPeriod_s));
  }
};

ConeResult run(const std::string& algorithm, const std::string& eventfile) {
  StringSimulation sim(small_rig(eventfile), /*write_outputs=*/false);
  ConeResult r;
  std::vector<double> lo, hi;
  double tension_sum = 0;
  long tension_n = 0;
  test::run_free(sim, algorithm, kRunEnd_s, [&](const SensorsData& s) {
    const RigObservables ob = sim.rig().observables();
    double mean_x = 0;
    for (const Vec3& p : ob.tip_position_m) mean_x += p.x() / ob.tip_position_m.size();
    const auto k = static_cast<std::size_t>(s.time_s / kSpinPeriod_s);
    if (lo.size() <= k) {
      lo.resize(k + 1, std::numeric_limits<double>::infinity());
      hi.resize(k + 1, -std::numeric_limits<double>::infinity());
    }
    lo[k] = std::min(lo[k], mean_x);
    hi[k] = std::max(hi[k], mean_x);
    if (s.time_s < kSettled_s) return;
    for (double T : ob.root_tension_N) {
      r.min_tension_N = std::min(r.min_tension_N, T);
      r.zero_tensions += T <= 0.0;
      tension_sum += T;
      ++tension_n;
    }
  });
  for (std::size_t k = 0; k < lo.size(); ++k) r.amplitude_m.push_back(hi[k] - lo[k]);
  r.mean_tension_N = tension_n > 0 ? tension_sum / tension_n : 0.0;
  r.spin_period_s = sim.rig().observables().spin_period_s;
  return r;
}

TEST(ConeDamping, SpinControlDampsTheCollectiveConingMode) {
  const auto dir = test::temp_dir("cone_damping");
  const std::string script = (dir / "gun_step.ves").string();
  test::write_file(script, "t=" + std::to_string(kGunOff_s) +
                               " gun 0.02 0\nt=" + std::to_string(kGunOn_s) + " gun 0.02 20000\n");

  const ConeResult free_run = run("", script);
  const ConeResult held = run("spin_control", script);
  const ConeResult held_still = run("spin_control", "");
  const double last_window_s = kRunEnd_s - kSpinPeriod_s;

  std::printf("coning amplitude [m] per %.0f s:\n  none        ", kSpinPeriod_s);
  for (double a : free_run.amplitude_m) std::printf(" %7.1f", a);
  std::printf("\n  spin_control");
  for (double a : held.amplitude_m) std::printf(" %7.1f", a);
  std::printf("\n  undisturbed ");
  for (double a : held_still.amplitude_m) std::printf(" %7.1f", a);
  std::printf(
      "\nroot tension after %.0f s: none min %.2e (%d zero readings), spin_control "
      "(undisturbed) min %.2e mean %.2e (%d zero readings); spin period %.0f s\n",
      kSettled_s, free_run.min_tension_N, free_run.zero_tensions, held_still.min_tension_N,
      held_still.mean_tension_N, held_still.zero_tensions, held_still.spin_period_s);

  // Uncontrolled: the step-loaded sail cones by hundreds of metres (the equilibrium is ~170 m
  // along the wind), the tethers go slack, and the reload's oscillation does not decay.
  EXPECT_GT(free_run.amplitude_from(0.0), 200.0);
  EXPECT_GT(free_run.zero_tensions, 0);
  const double free_first = free_run.amplitude_from(kGunOn_s);
  EXPECT_GT(free_run.amplitude_from(last_window_s), 0.8 * free_first);

  // spin_control: the same reload excites the mode as strongly (the gun events bypass the
  // algorithm), and the oscillation decays to a few per cent within five periods.
  const double held_first = held.amplitude_from(kGunOn_s);
  EXPECT_GT(held_first, 0.5 * free_first);
  EXPECT_LT(held.amplitude_from(last_window_s), 0.05 * held_first);
  EXPECT_LT(held.amplitude_from(last_window_s), 0.05 * free_run.amplitude_from(last_window_s));

  // Undisturbed spin_control: the smooth voltage ramp hardly excites the mode (second period
  // after the ramp vs the uncontrolled rig's before its gun events), what it leaves is damped,
  // the tethers stay taut after the ramp, and the spin period is held.
  EXPECT_LT(held_still.amplitude_from(2 * kSpinPeriod_s),
            0.05 * free_run.amplitude_from(kSpinPeriod_s));
  EXPECT_LT(held_still.amplitude_from(last_window_s), 1.0);
  EXPECT_EQ(held_still.zero_tensions, 0);
  EXPECT_GT(held_still.min_tension_N, 0.5 * held_still.mean_tension_N);
  EXPECT_NEAR(held_still.spin_period_s, kSpinPeriod_s, 0.04 * kSpinPeriod_s);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace ves::app
