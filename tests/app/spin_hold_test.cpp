// The example algorithm flight_node/algorithms/spin_control.c really controls the string
// engine's rig (issue 6): in-process free runs of a small rig (6 tethers of 2 km, 8 points).
//
// Disturbance: after the forced spin-up and the target capture every tether is reeled out by
// 10 % (change_length events). Without control the rig's angular momentum is conserved, so the spin
// period grows by the ratio of the moments of inertia, ((M + lambda L1 / 3) L1^2) / ((M + lambda L0
// / 3) L0^2) = 1.212 for M = 0.3 kg, lambda L = 5.5 g (the spacecraft body is not coupled to the
// spin). With spin_control the Remote Unit thrusters bring the period back to the rate captured
// after the spin-up (2500 s), with a loop time constant of about tau M / m_eff = 1700 s.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "app_test_util.hpp"

namespace ves::app {
namespace {

constexpr double kSpinPeriod_s = 2500.0;
constexpr double kL0_m = 2000.0, kL1_m = 2200.0;
constexpr double kReelStart_s = 3000.0;  // after the spin-up and the target capture
constexpr double kRunEnd_s = 5 * 3600.0;

// The thruster loop in isolation: with the electric model on, the algorithm's voltage damping
// changes the potentials, hence the cone of this small, E-sail-dominated rig (2 km tethers at
// a 2500 s spin carry ~1e-5 N centrifugal tension against ~1 mN of sail force), and the rate
// it captures after the spin-up differs from the forced 2500 s by several per cent.
io::SimOptions small_rig(const std::string& eventfile) {
  return test::make_options({"Nw=6", "Np=8", "L0init=2000", "reel_stored_init=1000",
                             "reel_capacity=3000", "threads=1", "eventfile=" + eventfile,
                             "spinperiod=2500", "electric_model=false"});
}

// The change_length events of every tether: +200 m at 0.1 m/s from kReelStart_s.
std::string reel_out_script() {
  std::string s;
  for (int w = 0; w < 6; ++w)
    s += "t=" + std::to_string(kReelStart_s) + " change_length " + std::to_string(w) + " " +
         std::to_string(kL1_m - kL0_m) + " 2000\n";
  return s;
}

struct SpinResult {
  double period_s = 0;   // rig's last completed revolution at the end
  double mean_rate = 0;  // mean instantaneous rate over the last 2500 s [rad/s]
  double outlet_m = 0;   // tether 0 deployed length at the end
};

SpinResult run(const std::string& algorithm, const std::string& eventfile) {
  StringSimulation sim(small_rig(eventfile), /*write_outputs=*/false);
  double rate_sum = 0;
  int rate_n = 0;
  test::run_free(sim, algorithm, kRunEnd_s, [&](const SensorsData& s) {
    if (s.time_s >= kRunEnd_s - kSpinPeriod_s) {
      rate_sum += sim.rig().observables().spin_rate_rad_per_s;
      ++rate_n;
    }
  });
  SpinResult r;
  r.period_s = sim.rig().observables().spin_period_s;
  r.mean_rate = rate_n > 0 ? rate_sum / rate_n : 0.0;
  r.outlet_m = sim.rig().get_tether_outlet_length(0);
  return r;
}

TEST(SpinControl, HoldsSpinRateAgainstReelingDisturbance) {
  const auto dir = test::temp_dir("spin_control");
  const std::string script = (dir / "reel_out.ves").string();
  test::write_file(script, reel_out_script());

  const SpinResult free_still = run("", "");
  const SpinResult free_reeled = run("", script);
  const SpinResult held_still = run("spin_control", "");
  const SpinResult held_reeled = run("spin_control", script);

  std::printf("spin period [s]: free %.1f, free reeled %.1f, held %.1f, held reeled %.1f\n",
              free_still.period_s, free_reeled.period_s, held_still.period_s, held_reeled.period_s);
  // The reeled runs reeled the tethers out as scripted.
  EXPECT_NEAR(free_reeled.outlet_m, kL1_m, 1.0);
  EXPECT_NEAR(held_reeled.outlet_m, kL1_m, 1.0);
  EXPECT_NEAR(free_still.outlet_m, kL0_m, 1e-9);

  // Uncontrolled: the reeling slows the spin by about the ratio of the moments of inertia
  // (angular momentum conservation; 5 %: the rig also drifts by itself, see below) and it
  // stays slow.
  const double lambda_kg_m = M_PI * 1.8e-5 * 1.8e-5 * 2700.0;
  const double inertia_ratio = (0.3 + lambda_kg_m * kL1_m / 3) * kL1_m * kL1_m /
                               ((0.3 + lambda_kg_m * kL0_m / 3) * kL0_m * kL0_m);
  EXPECT_NEAR(free_reeled.period_s / free_still.period_s, inertia_ratio, 0.05 * inertia_ratio);
  // Even undisturbed, the free rig drifts from the spin-up rate (E-sail torque on the coned,
  // swinging tethers: several % in 5 h); the controlled one holds its captured target.
  EXPECT_GT(std::abs(free_still.period_s - held_still.period_s), 0.03 * kSpinPeriod_s);
  EXPECT_NEAR(held_still.period_s, kSpinPeriod_s, 0.04 * kSpinPeriod_s);

  // Controlled: the disturbed run comes back to the undisturbed controlled one (1.5 %), the
  // uncontrolled disturbed run does not (> 15 %).
  EXPECT_NEAR(held_reeled.period_s, held_still.period_s, 0.015 * held_still.period_s);
  EXPECT_NEAR(held_reeled.mean_rate, held_still.mean_rate, 0.015 * held_still.mean_rate);
  EXPECT_GT(free_reeled.period_s, 1.15 * held_still.period_s);
  std::filesystem::remove_all(dir);
}

// Regression of the lock-step main job (spin period ~7100 s): the rig starts at rest and is spun
// up over t_forced_spinup; the algorithm must not capture the rate of the first ticks as target.
TEST(SpinControl, CapturesTargetAfterForcedSpinUp) {
  StringSimulation sim(test::make_options({"Nw=6", "Np=8", "L0init=2000", "threads=1", "eventfile=",
                                           "t_forced_spinup=480", "electric_model=false"}),
                       false);
  test::run_free(sim, "spin_control", 2 * 3600.0);
  EXPECT_NEAR(sim.rig().observables().spin_period_s, kSpinPeriod_s, 0.04 * kSpinPeriod_s);
}

}  // namespace
}  // namespace ves::app
