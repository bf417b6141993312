// The vesflight.h C API served by FlightRunner (in-process backend): sensors read back exactly,
// commands recorded in call order, clamping with the Table 2 return codes, bad input rejected.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <stdexcept>
#include <string>

#include "algorithm_registry.hpp"
#include "flight_node/flight_test_limits.hpp"
#include "flight_runner.hpp"
#include "vesflight.h"

namespace {

std::function<void()> g_body;  // the test's algorithm body
int g_init_calls = 0;
void test_init() {
  ++g_init_calls;
}
void test_step() {
  g_body();
}

ves::HardwareLimitsData limits(int nw) {
  return ves::test::flight_test_limits(nw);
}

ves::SensorsData sensors(int nw, std::uint64_t tick = 3) {
  ves::SensorsData s;
  s.tick = tick;
  s.time_s = 5.0 * static_cast<double>(tick);
  for (int w = 0; w < nw; ++w) {
    ves::TetherSensorData t;
    t.tip_direction = {0.6, 0.8, 0.0 + w};
    t.root_direction = {0.0, 1.0, 0.0};
    t.root_tension_N = 0.1 * (w + 1);
    t.potdrop_V = 100.0 * w;
    t.reel_mode = ves::kReelSpeedChange;
    t.outlet_length_m = 20e3 + w;
    t.remaining_length_m = 500 + w;
    t.reel_command_timeremain_s = 7.5;
    t.extra_outlet_length_m = 10e3;
    t.extra_remaining_length_m = 11;
    s.tethers.push_back(t);
  }
  s.scpot_V = 19e3;
  s.plasma_density_m3 = 7e6;
  s.ion_density_m3 = 6e6;
  s.ion_velocity_m_s = {400e3, 1, 2};
  s.damping_mode_requested = true;
  s.turning_mode_requested = -2;
  s.tether0_cut = true;
  return s;
}

const ves::ActuatorsData& run(ves::flight::FlightRunner& runner, const ves::SensorsData& s,
                              std::function<void()> body) {
  g_body = std::move(body);
  return runner.step(s);
}

ves::flight::FlightRunner make_runner(int nw) {
  ves::flight::FlightRunner r({"test", &test_init, &test_step});
  r.set_limits(limits(nw));
  return r;
}

TEST(FlightApi, GettersReturnTheSensorsOfTheTick) {
  auto runner = make_runner(3);
  run(runner, sensors(3), [] {
    EXPECT_EQ(get_time(), 15.0);
    EXPECT_EQ(get_potdrop(2), 200.0);
    EXPECT_EQ(get_scpot(), 19e3);
    double x, y, z;
    EXPECT_EQ(get_tether_tip_direction(1, &x, &y, &z), VES_OK);
    EXPECT_EQ(x, 0.6);
    EXPECT_EQ(z, 1.0);
    EXPECT_EQ(get_tether_root_direction(0, &x, &y, &z), VES_OK);
    EXPECT_EQ(y, 1.0);
    EXPECT_EQ(get_tension(2), 0.1 * 3);
    EXPECT_EQ(get_plasma_density(), 7e6);
    double n;
    EXPECT_EQ(get_solar_wind(&n, &x, &y, &z), VES_OK);
    EXPECT_EQ(n, 6e6);
    EXPECT_EQ(x, 400e3);
    EXPECT_EQ(z, 2.0);
    EXPECT_EQ(get_tether_outlet_length(1), 20e3 + 1);
    EXPECT_EQ(get_tether_remaining_length(2), 502.0);
    EXPECT_EQ(get_reel_command_timeremain(0), 7.5);
    EXPECT_TRUE(std::isnan(get_extratether_outlet_length(0)));  // no extra tethers
    EXPECT_EQ(damping_mode_requested(), 1);
    EXPECT_EQ(turning_mode_requested(), -2);
    EXPECT_EQ(inclined_thrust_maximisation_mode_requested(), 0);
    EXPECT_EQ(tether0_cut(), 1);
    EXPECT_EQ(ves_get_tether_count(), 3);
    EXPECT_EQ(ves_get_dt_flightalgo(), 5.0);
    EXPECT_EQ(ves_get_reel_mode(1), 3);
  });
}

TEST(FlightApi, BadIndexAndNullGiveDocumentedValues) {
  auto runner = make_runner(2);
  const auto& a = run(runner, sensors(2), [] {
    double x = 1, y = 1, z = 1;
    EXPECT_EQ(get_tether_tip_direction(2, &x, &y, &z), VES_EINDEX);
    EXPECT_TRUE(std::isnan(x) && std::isnan(y) && std::isnan(z));
    EXPECT_EQ(get_tether_root_direction(-1, &x, &y, &z), VES_EINDEX);
    EXPECT_EQ(get_tether_tip_direction(0, nullptr, &y, &z), VES_EINVAL);
    EXPECT_EQ(get_solar_wind(nullptr, &x, &y, &z), VES_EINVAL);
    EXPECT_TRUE(std::isnan(get_potdrop(7)));
    EXPECT_TRUE(std::isnan(get_tension(-3)));
    EXPECT_TRUE(std::isnan(get_reel_command_timeremain(2)));
    EXPECT_EQ(ves_get_reel_mode(9), VES_EINDEX);
    double r = 5;
    EXPECT_EQ(set_resistance(2, &r), VES_EINDEX);
    EXPECT_EQ(set_resistance(0, nullptr), VES_EINVAL);
    r = NAN;
    EXPECT_EQ(set_resistance(0, &r), VES_EINVAL);
    EXPECT_EQ(set_reel_speed(0, INFINITY, 0), VES_EINVAL);
    EXPECT_EQ(set_reel_speed(0, 0.01, NAN), VES_EINVAL);
    EXPECT_EQ(change_tether_length(5, 1, 1), VES_EINDEX);
    EXPECT_EQ(set_thrust_scalar(0, NAN), VES_EINVAL);
    EXPECT_EQ(set_thrust_vector(0, 1, -INFINITY, 0), VES_EINVAL);
    EXPECT_EQ(set_additional_force(NAN), VES_EINVAL);
    EXPECT_EQ(set_auxreel_speed(0, 0.01, 1), VES_EUNAVAIL);
    EXPECT_EQ(set_extrareel_speed(0, 0.01, 1), VES_EUNAVAIL);
    EXPECT_EQ(change_extratether_length(0, 1, 1), VES_EUNAVAIL);
    EXPECT_EQ(write_message(nullptr), VES_EINVAL);
    double i = 0.01, v = NAN;
    EXPECT_EQ(set_gun_CV(&i, &v), VES_EINVAL);
    EXPECT_EQ(i, 0.01);  // unchanged
    EXPECT_EQ(set_gun_CV(nullptr, &v), VES_EINVAL);
  });
  EXPECT_TRUE(a.commands.empty());  // nothing was commanded
  EXPECT_FALSE(a.gun_set);
}

TEST(FlightApi, OutsideAStepEverythingIsUnavailable) {
  EXPECT_TRUE(std::isnan(get_time()));
  EXPECT_TRUE(std::isnan(get_tension(0)));
  double r = 1;
  EXPECT_EQ(set_resistance(0, &r), VES_EUNAVAIL);
  EXPECT_EQ(set_thrust_scalar(0, 1), VES_EUNAVAIL);
  EXPECT_EQ(write_message("x"), VES_EUNAVAIL);
  EXPECT_EQ(ves_get_tether_count(), 0);
}

TEST(FlightApi, GunClampingReturnsTheValuesSetAtOnce) {
  auto runner = make_runner(1);
  const auto& a = run(runner, sensors(1), [] {
    double i = 0.005, v = 20e3;  // 100 W, perveance limit 6e-7*20e3^1.5 = 1.7 A: accepted
    EXPECT_EQ(set_gun_CV(&i, &v), VES_OK);
    EXPECT_EQ(i, 0.005);
    i = 0.05;
    v = 5e4;  // V above 40 kV; then I limited by 400 W / 40 kV = 0.01 A
    EXPECT_EQ(set_gun_CV(&i, &v), VES_CLAMPED);
    EXPECT_EQ(v, 4e4);
    EXPECT_DOUBLE_EQ(i, 0.01);
    double i2 = 1.0, v2 = 100;  // perveance: 6e-7 * 100^1.5 = 6e-4 A
    EXPECT_EQ(set_gun_CV(&i2, &v2), VES_CLAMPED);
    EXPECT_DOUBLE_EQ(i2, 6e-4);
    EXPECT_EQ(v2, 100);
    double i3 = -1, v3 = -5;
    EXPECT_EQ(set_gun_CV(&i3, &v3), VES_CLAMPED);
    EXPECT_EQ(i3, 0);
    EXPECT_EQ(v3, 0);
  });
  EXPECT_TRUE(a.gun_set);  // the last call wins
  EXPECT_EQ(a.gun_current_A, 0);
  EXPECT_EQ(a.gun_voltage_V, 0);
}

TEST(FlightApi, ResistanceCodesAreTable2) {
  auto runner = make_runner(2);
  const auto& a = run(runner, sensors(2), [] {
    double r = 5e6;
    EXPECT_EQ(set_resistance(0, &r), VES_OK);
    r = 2e9;
    EXPECT_EQ(set_resistance(1, &r), 1);  // too large
    EXPECT_EQ(r, 1e9);
    r = -3;
    EXPECT_EQ(set_resistance(1, &r), 2);  // too small
    EXPECT_EQ(r, 0);
  });
  ASSERT_EQ(a.commands.size(), 3u);
  EXPECT_EQ(a.commands[0].arg0, 5e6);
  EXPECT_EQ(a.commands[1].arg0, 1e9);
  EXPECT_EQ(a.commands[2].arg0, 0);
}

TEST(FlightApi, CommandsAreRecordedInCallOrder) {
  auto runner = make_runner(2);
  ves::SensorsData s = sensors(2, 9);
  s.tether0_cut = false;  // reel commands for tether 0 below (a cut tether: see ReelOfACut...)
  const auto& a = run(runner, s, [] {
    EXPECT_EQ(set_reel_speed(1, 0.05, 10), VES_OK);
    EXPECT_EQ(set_reel_speed(0, 0.5, 0), VES_CLAMPED);  // above reel_maxspeed 0.1
    EXPECT_EQ(change_tether_length(0, -100, 60), VES_OK);
    EXPECT_EQ(set_thrust_vector(1, 1e-3, 2e-3, 3e-3), VES_OK);
    EXPECT_EQ(set_thrust_scalar(0, -0.002), VES_OK);
    EXPECT_EQ(set_additional_force(1e-9), VES_OK);
    EXPECT_EQ(write_message("hello"), VES_OK);
    const std::string long_text(400, 'x');
    EXPECT_EQ(write_message(long_text.c_str()), VES_CLAMPED);
  });
  using K = ves::CommandKind;
  ASSERT_EQ(a.commands.size(), 8u);
  EXPECT_EQ(a.tick, 9u);
  EXPECT_EQ(a.time_s, 45.0);
  EXPECT_EQ(a.commands[0].kind, K::kReelSpeed);
  EXPECT_EQ(a.commands[0].tether, 1);
  EXPECT_EQ(a.commands[0].arg1, 10);
  EXPECT_EQ(a.commands[1].arg0, 0.5);  // sent as requested; the sim clamps
  EXPECT_EQ(a.commands[2].kind, K::kChangeTetherLength);
  EXPECT_EQ(a.commands[2].arg0, -100);
  EXPECT_EQ(a.commands[3].kind, K::kThrustVector);
  EXPECT_EQ(a.commands[3].arg2, 3e-3);
  EXPECT_EQ(a.commands[4].kind, K::kThrustScalar);
  EXPECT_EQ(a.commands[5].kind, K::kAdditionalForce);
  EXPECT_EQ(a.commands[5].tether, -1);
  EXPECT_EQ(a.commands[6].text, "hello");
  EXPECT_EQ(a.commands[7].text.size(), ves::kMaxMessageBytes);
}

TEST(FlightApi, ReelOfACutTetherIsUnavailable) {
  // Tether 0 cut (tether0_cut() and no root direction), tether 2 cut (no root direction only):
  // the sim rejects their main reel commands, so the API does not send them.
  auto runner = make_runner(3);
  ves::SensorsData s = sensors(3);
  s.tether0_cut = true;
  s.tethers[2].root_direction = {0.0, 0.0, 0.0};
  auto l = limits(3);
  l.extratethers = true;
  runner.set_limits(l);
  const auto& a = run(runner, s, [] {
    EXPECT_EQ(set_reel_speed(0, 0.05, 10), VES_EUNAVAIL);
    EXPECT_EQ(change_tether_length(0, 10, 60), VES_EUNAVAIL);
    EXPECT_EQ(set_reel_speed(2, -0.05, 10), VES_EUNAVAIL);
    EXPECT_EQ(change_tether_length(2, -10, 60), VES_EUNAVAIL);
    // Bad values and indices keep their own codes.
    EXPECT_EQ(change_tether_length(0, NAN, 60), VES_EINVAL);
    EXPECT_EQ(set_reel_speed(3, 0.05, 10), VES_EINDEX);
    // The Remote Unit's extra reel and the other tethers are not affected.
    EXPECT_EQ(change_extratether_length(0, 10, 60), VES_OK);
    EXPECT_EQ(set_reel_speed(1, 0.05, 10), VES_OK);
    EXPECT_EQ(change_tether_length(1, 10, 60), VES_OK);
    EXPECT_EQ(set_thrust_scalar(0, 1e-3), VES_OK);
  });
  ASSERT_EQ(a.commands.size(), 4u);  // nothing for the cut tethers' reels
  EXPECT_EQ(a.commands[0].kind, ves::CommandKind::kChangeExtratetherLength);
  EXPECT_EQ(a.commands[0].tether, 0);
  EXPECT_EQ(a.commands[1].tether, 1);
  EXPECT_EQ(a.commands[2].tether, 1);
  EXPECT_EQ(a.commands[3].kind, ves::CommandKind::kThrustScalar);
}

TEST(FlightApi, LengthChangeInAnExcludedDirectionIsClamped) {
  // reel_maxspeed 0: the reels can only reel in; reel_minspeed 0: only out.
  auto l = limits(1);
  l.reel_minspeed_m_s = -0.1;
  l.reel_maxspeed_m_s = 0.0;
  ves::SensorsData s = sensors(1);
  s.tether0_cut = false;
  auto runner = make_runner(1);
  runner.set_limits(l);
  const auto& a = run(runner, s, [] {
    EXPECT_EQ(change_tether_length(0, 10, 60), VES_CLAMPED);  // out: the sim only stops the reel
    EXPECT_EQ(change_tether_length(0, -10, 60), VES_OK);
    EXPECT_EQ(change_tether_length(0, 0, 60), VES_OK);
  });
  EXPECT_EQ(a.commands.size(), 3u);  // sent all the same: the reel stops
  l.reel_minspeed_m_s = 0.0;
  l.reel_maxspeed_m_s = 0.1;
  runner.set_limits(l);
  run(runner, s, [] {
    EXPECT_EQ(change_tether_length(0, 10, 60), VES_OK);
    EXPECT_EQ(change_tether_length(0, -10, 60), VES_CLAMPED);
  });
}

TEST(FlightApi, InitRunsOnceUntilReset) {
  g_init_calls = 0;
  auto runner = make_runner(1);
  run(runner, sensors(1, 0), [] {});
  run(runner, sensors(1, 1), [] {});
  EXPECT_EQ(g_init_calls, 1);
  runner.reset();
  run(runner, sensors(1, 0), [] {});
  EXPECT_EQ(g_init_calls, 2);
  // A new tick clears the previous tick's commands.
  run(runner, sensors(1, 1), [] { set_thrust_scalar(0, 1); });
  EXPECT_EQ(run(runner, sensors(1, 2), [] {}).commands.size(), 0u);
}

TEST(FlightApi, RunnerRejectsBadSetup) {
  EXPECT_THROW(ves::flight::FlightRunner({"none", nullptr, nullptr}), std::invalid_argument);
  ves::flight::FlightRunner r({"t", nullptr, &test_step});
  g_body = [] {};
  EXPECT_THROW(r.step(sensors(1)), std::logic_error);  // no limits yet
  auto bad = limits(1);
  bad.gun_maxvoltage_V = NAN;
  EXPECT_THROW(r.set_limits(bad), std::invalid_argument);
  bad = limits(1);
  bad.reel_minspeed_m_s = 1;
  bad.reel_maxspeed_m_s = -1;
  EXPECT_THROW(r.set_limits(bad), std::invalid_argument);
  r.set_limits(limits(2));
  EXPECT_THROW(r.step(sensors(3)), std::invalid_argument);  // 3 tethers, Nw = 2
}

TEST(FlightApi, AlgorithmRegistry) {
  EXPECT_NO_THROW(ves::flight::find_algorithm("spin_control"));
  EXPECT_NO_THROW(ves::flight::find_algorithm("constant_voltage"));
  EXPECT_THROW(ves::flight::find_algorithm("no_such_algorithm"), std::invalid_argument);
  EXPECT_THROW(ves::flight::find_algorithm("/nonexistent/libx.so"), std::invalid_argument);
}

TEST(FlightApi, ConstantVoltageCommandsFullVoltageAndShortedPotentiometers) {
  ves::flight::FlightRunner r(ves::flight::find_algorithm("constant_voltage"));
  r.set_limits(limits(3));
  const auto& a = r.step(sensors(3, 0));
  EXPECT_TRUE(a.gun_set);
  EXPECT_EQ(a.gun_voltage_V, 20e3);
  EXPECT_DOUBLE_EQ(a.gun_current_A, 0.02);  // 400 W / 20 kV
  ASSERT_EQ(a.commands.size(), 5u);         // 3 resistances, the init message, "tether 0 is cut"
  EXPECT_EQ(a.commands[4].text, "constant_voltage: tether 0 is cut");
  for (int w = 0; w < 3; ++w) EXPECT_EQ(a.commands[static_cast<std::size_t>(w)].arg0, 0.0);
}

}  // namespace
