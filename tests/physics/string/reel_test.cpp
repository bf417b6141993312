// Reel motion and the Table 2 reel command semantics (modes, limits, exact lengths).
#include "physics/string/reel.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace ves {
namespace {

ReelLimits limits() {
  ReelLimits l;
  l.min_speed_m_per_s = -0.1;
  l.max_speed_m_per_s = 0.1;
  l.max_acc_m_per_s2 = 0.01;
  l.capacity_m = 1500.0;
  l.min_outlet_m = 100.0;
  return l;
}

// Advances in steps of dt up to t_end and returns the time reached.
double run(Reel& reel, double t, double t_end, double dt) {
  while (t < t_end - 1e-12) {
    const double h = std::min(dt, t_end - t);
    reel.advance(t, h);
    t += h;
  }
  return t;
}

TEST(Reel, SpeedCommandModesAndRamp) {
  Reel reel(limits(), 1000.0);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  // 0.05 m/s within 10 s: acceleration 0.005 < max; mode 3 during, 2 after.
  EXPECT_EQ(reel.set_speed(0.0, 0.05, 10.0), command_code::kOk);
  EXPECT_EQ(reel.state().mode, ReelMode::kSpeedCommand);
  EXPECT_NEAR(reel.command_time_remaining_s(0.0), 10.0, 1e-12);
  run(reel, 0.0, 5.0, 0.3);
  EXPECT_EQ(reel.state().mode, ReelMode::kSpeedCommand);
  EXPECT_NEAR(reel.state().speed_m_per_s, 0.025, 1e-12);
  EXPECT_NEAR(reel.command_time_remaining_s(5.0), 5.0, 1e-12);
  run(reel, 5.0, 20.0, 0.3);
  EXPECT_EQ(reel.state().mode, ReelMode::kMoving);
  EXPECT_EQ(reel.state().speed_m_per_s, 0.05);
  // Exact length: ramp 0.5 * 0.005 * 10^2 = 0.25 m, then 10 s at 0.05 m/s.
  EXPECT_NEAR(reel.state().outlet_m, 1000.0 + 0.25 + 0.5, 1e-9);
  EXPECT_EQ(reel.command_time_remaining_s(20.0), 0.0);
  // Stop as fast as possible (t = 0): max acceleration, 5 s; mode 1 after.
  EXPECT_EQ(reel.set_speed(20.0, 0.0, 0.0), command_code::kOk);
  EXPECT_NEAR(reel.command_time_remaining_s(20.0), 5.0, 1e-12);
  run(reel, 20.0, 30.0, 0.7);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  EXPECT_EQ(reel.state().speed_m_per_s, 0.0);
}

TEST(Reel, SpeedIsClampedWithTable2Codes) {
  Reel reel(limits(), 1000.0);
  EXPECT_EQ(reel.set_speed(0.0, 5.0, 1.0), command_code::kClamped);
  run(reel, 0.0, 100.0, 1.0);
  EXPECT_EQ(reel.state().speed_m_per_s, 0.1);
  EXPECT_EQ(reel.set_speed(100.0, -5.0, 1.0), command_code::kTooSmall);
  run(reel, 100.0, 200.0, 1.0);
  EXPECT_EQ(reel.state().speed_m_per_s, -0.1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const ReelState before = reel.state();
  EXPECT_EQ(reel.set_speed(200.0, nan, 1.0), command_code::kInvalid);
  EXPECT_EQ(reel.set_speed(200.0, 0.0, nan), command_code::kInvalid);
  EXPECT_EQ(reel.change_length(200.0, std::numeric_limits<double>::infinity(), 1.0),
            command_code::kInvalid);
  EXPECT_EQ(reel.state().speed_m_per_s, before.speed_m_per_s);
  EXPECT_EQ(reel.state().mode, before.mode);
}

TEST(Reel, LengthCommandMovesExactlyDeltaLInRequestedTime) {
  Reel reel(limits(), 1000.0);
  EXPECT_EQ(reel.change_length(0.0, 50.0, 600.0), command_code::kOk);
  EXPECT_EQ(reel.state().mode, ReelMode::kLengthCommand);
  EXPECT_NEAR(reel.command_time_remaining_s(0.0), 600.0, 1e-9);
  run(reel, 0.0, 300.0, 0.37);
  EXPECT_EQ(reel.state().mode, ReelMode::kLengthCommand);
  EXPECT_LE(reel.state().speed_m_per_s, 0.1);
  run(reel, 300.0, 700.0, 0.37);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  EXPECT_NEAR(reel.state().outlet_m, 1050.0, 1e-9);
  // Too short a time: as fast as the hardware allows (speed and acceleration limits).
  EXPECT_EQ(reel.change_length(700.0, -200.0, 1.0), command_code::kOk);
  const double t_min = 200.0 / 0.1 + 0.1 / 0.01;
  EXPECT_NEAR(reel.command_time_remaining_s(700.0), t_min, 1e-9);
  run(reel, 700.0, 700.0 + t_min + 1.0, 0.5);
  EXPECT_NEAR(reel.state().outlet_m, 850.0, 1e-9);
}

// A slow command (dL tiny against a tau^2): the cruise speed keeps its digits, so the profile
// still takes the requested time (the textbook root formula gave 1.34e9 s for 1e9 s).
TEST(Reel, SlowLengthCommandTakesTheRequestedTime) {
  Reel reel(limits(), 1000.0);
  EXPECT_EQ(reel.change_length(0.0, 10.0, 1e9), command_code::kOk);
  EXPECT_NEAR(reel.command_time_remaining_s(0.0), 1e9, 1e-6 * 1e9);
  Reel quick(limits(), 1000.0);
  EXPECT_EQ(quick.change_length(0.0, 1e-3, 1e5), command_code::kOk);
  EXPECT_NEAR(quick.command_time_remaining_s(0.0), 1e5, 1e-6 * 1e5);
}

TEST(Reel, LengthCommandWhileMovingStopsFirst) {
  Reel reel(limits(), 1000.0);
  reel.set_speed(0.0, 0.1, 0.0);
  run(reel, 0.0, 20.0, 1.0);
  ASSERT_EQ(reel.state().mode, ReelMode::kMoving);
  const double l0 = reel.state().outlet_m;
  EXPECT_EQ(reel.change_length(20.0, 30.0, 500.0), command_code::kOk);
  // The implicit stop (10 s) is part of the command; the total change is still dL.
  run(reel, 20.0, 600.0, 1.0);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  EXPECT_NEAR(reel.state().outlet_m, l0 + 30.0, 1e-9);
}

TEST(Reel, EmptyAndFullReelsStopWithStatus) {
  Reel reel(limits(), 1000.0);
  reel.set_speed(0.0, 0.1, 0.0);
  run(reel, 0.0, 6000.0, 1.0);
  EXPECT_EQ(reel.state().status, ReelStatus::kEmpty);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  EXPECT_EQ(reel.state().outlet_m, 1500.0);
  EXPECT_EQ(reel.remaining_m(), 0.0);
  reel.set_speed(6000.0, -0.1, 0.0);
  EXPECT_EQ(reel.state().status, ReelStatus::kOk);
  run(reel, 6000.0, 30000.0, 1.0);
  EXPECT_EQ(reel.state().status, ReelStatus::kFull);
  EXPECT_EQ(reel.state().outlet_m, 100.0);
  EXPECT_EQ(reel.state().speed_m_per_s, 0.0);
}

TEST(Reel, DetachedReelRejectsCommands) {
  Reel reel(limits(), 1000.0);
  reel.detach();
  EXPECT_EQ(reel.set_speed(0.0, 0.1, 1.0), command_code::kUnavailable);
  EXPECT_EQ(reel.change_length(0.0, 1.0, 1.0), command_code::kUnavailable);
  EXPECT_EQ(reel.state().status, ReelStatus::kDetached);
}

TEST(Reel, InconsistentLimitsThrow) {
  ReelLimits l = limits();
  l.max_acc_m_per_s2 = 0.0;
  EXPECT_THROW(Reel(l, 1000.0), std::invalid_argument);
  EXPECT_THROW(Reel(limits(), 2000.0), std::invalid_argument);  // more than the capacity
}

// ---- hardware faults (docs/faults.md) ----------------------------------------------------------

TEST(ReelFaults, JamHoldsTheDrumWhateverIsCommandedAndClears) {
  Reel reel(limits(), 1000.0);
  ASSERT_EQ(reel.set_speed(0.0, 0.05, 0.0), command_code::kOk);
  run(reel, 0.0, 20.0, 0.5);
  ASSERT_EQ(reel.state().speed_m_per_s, 0.05);
  ReelFault jam;
  jam.jammed = true;
  reel.set_fault(20.0, jam);
  const double held_m = reel.state().outlet_m;
  EXPECT_EQ(reel.state().speed_m_per_s, 0.0);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  run(reel, 20.0, 50.0, 0.5);
  // A command is accepted (the controller takes it) but the drum does not turn.
  EXPECT_EQ(reel.set_speed(50.0, 0.08, 1.0), command_code::kOk);
  EXPECT_EQ(reel.change_length(50.0, 10.0, 100.0), command_code::kOk);
  run(reel, 50.0, 200.0, 0.5);
  EXPECT_EQ(reel.state().outlet_m, held_m);
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  // Cleared: the reel is steady and follows commands again.
  reel.set_fault(200.0, ReelFault{});
  EXPECT_EQ(reel.state().mode, ReelMode::kSteady);
  EXPECT_EQ(reel.set_speed(200.0, 0.05, 5.0), command_code::kOk);
  run(reel, 200.0, 215.0, 0.5);
  EXPECT_NEAR(reel.state().outlet_m, held_m + 0.5 * 0.01 * 5 * 5 + 0.05 * 10, 1e-9);
}

TEST(ReelFaults, StuckMotorRunsAtItsSpeedAndKeepsItAfterTheClear) {
  Reel reel(limits(), 1000.0);
  ReelFault stuck;
  stuck.stuck = true;
  stuck.stuck_speed_m_per_s = -0.02;
  reel.set_fault(0.0, stuck);
  EXPECT_EQ(reel.state().mode, ReelMode::kMoving);
  EXPECT_EQ(reel.set_speed(0.0, 0.1, 0.0), command_code::kOk);  // accepted, ignored
  run(reel, 0.0, 100.0, 0.7);
  EXPECT_NEAR(reel.state().outlet_m, 1000.0 - 0.02 * 100.0, 1e-9);
  EXPECT_EQ(reel.state().speed_m_per_s, -0.02);
  reel.set_fault(100.0, ReelFault{});
  run(reel, 100.0, 110.0, 0.7);
  EXPECT_EQ(reel.state().mode, ReelMode::kMoving);
  EXPECT_NEAR(reel.state().outlet_m, 1000.0 - 0.02 * 110.0, 1e-9);
  // A stuck motor still stops at the full reel.
  reel.set_fault(110.0, stuck);
  run(reel, 110.0, 1e5, 10.0);
  EXPECT_EQ(reel.state().outlet_m, 100.0);
  EXPECT_EQ(reel.state().status, ReelStatus::kFull);
}

TEST(ReelFaults, DegradedMotorHasLowerLimitsAndSlowsDownToThem) {
  Reel reel(limits(), 1000.0);
  ASSERT_EQ(reel.set_speed(0.0, 0.1, 0.0), command_code::kOk);
  run(reel, 0.0, 20.0, 0.5);
  ReelFault degraded;
  degraded.speed_factor = 0.5;
  degraded.acc_factor = 0.25;
  reel.set_fault(20.0, degraded);
  EXPECT_EQ(reel.effective_limits().max_speed_m_per_s, 0.05);
  EXPECT_EQ(reel.effective_limits().min_speed_m_per_s, -0.05);
  EXPECT_EQ(reel.effective_limits().max_acc_m_per_s2, 0.0025);
  // From 0.1 to 0.05 m/s at 0.0025 m/s^2: 20 s.
  EXPECT_NEAR(reel.command_time_remaining_s(20.0), 20.0, 1e-12);
  run(reel, 20.0, 50.0, 0.5);
  EXPECT_EQ(reel.state().speed_m_per_s, 0.05);
  EXPECT_EQ(reel.set_speed(50.0, 0.08, 0.0), command_code::kClamped);
  EXPECT_EQ(reel.set_speed(50.0, -0.08, 0.0), command_code::kTooSmall);
  // Reversing from +0.05 to -0.05 takes 0.1 / 0.0025 = 40 s.
  EXPECT_NEAR(reel.command_time_remaining_s(50.0), 40.0, 1e-12);
  // Cleared: the nominal limits again.
  reel.set_fault(60.0, ReelFault{});
  EXPECT_EQ(reel.set_speed(60.0, 0.08, 0.0), command_code::kOk);
  // Restoring a fault sets it without a transient (the state already shows it).
  Reel restored(limits(), 1000.0);
  ASSERT_EQ(restored.set_speed(0.0, 0.1, 0.0), command_code::kOk);
  run(restored, 0.0, 20.0, 0.5);
  restored.set_fault(20.0, degraded, true);
  EXPECT_EQ(restored.state().mode, ReelMode::kMoving);
  EXPECT_EQ(restored.state().speed_m_per_s, 0.1);
}

}  // namespace
}  // namespace ves
