// A tether reel: outlet length and speed as a piecewise constant-acceleration motion, with the
// modes and commands of the seed's Table 2 (set_reel_speed, change_tether_length) and the
// hardware limits reel_minspeed, reel_maxspeed, reel_maxacc. The reel holds a finite length
// (capacity); reeling out stops when it is empty, reeling in stops when it is full (the outlet
// length reaches the minimum leader length). Integration is exact (no time-step error).
#pragma once

#include "physics/common/command_code.hpp"

namespace ves {

// Reel modes of Table 2.
enum class ReelMode : int {
  kSteady = 1,        // (1) steady, waiting for command
  kMoving = 2,        // (2) moving at constant speed, waiting for command
  kSpeedCommand = 3,  // (3) executing a speed change command
  kLengthCommand = 4  // (4) executing a length change command
};

// Why a reel last stopped by itself (reported alongside the mode).
enum class ReelStatus : int { kOk = 0, kEmpty = 1, kFull = 2, kDetached = 3 };

struct ReelLimits {
  double min_speed_m_per_s = -0.1;  // <= 0
  double max_speed_m_per_s = 0.1;   // >= 0
  double max_acc_m_per_s2 = 0.1;    // > 0
  double capacity_m = 30e3;         // total tether length the reel holds (outlet + stored)
  double min_outlet_m = 1e3;        // outlet length at which the reel is full
};

// The complete, plain-data state of one reel (copyable for dump/restore).
struct ReelState {
  double outlet_m = 0.0;       // deployed length [m]
  double speed_m_per_s = 0.0;  // outlet speed (positive: reeling out)
  ReelMode mode = ReelMode::kSteady;
  ReelStatus status = ReelStatus::kOk;
  // Planned motion: up to 4 constant-acceleration phases ending at absolute times.
  int n_phases = 0;
  int current_phase = 0;
  double phase_acc_m_per_s2[4] = {0, 0, 0, 0};
  double phase_end_s[4] = {0, 0, 0, 0};
  double phase_end_speed[4] = {0, 0, 0, 0};
  ReelMode mode_after = ReelMode::kSteady;
};

// Hardware faults of a reel (docs/faults.md). Not part of ReelState: sim_node's fault schedule
// sets them at fault start and clear and again after a checkpoint restore.
struct ReelFault {
  bool jammed = false;  // drum held: speed 0 and the outlet length constant
  bool stuck = false;   // motor runs at stuck_speed whatever is commanded
  double stuck_speed_m_per_s = 0.0;
  double speed_factor = 1.0;  // motor degraded: reel_minspeed / reel_maxspeed scaled, in (0, 1]
  double acc_factor = 1.0;    // motor degraded: reel_maxacc scaled, in (0, 1]
  bool operator==(const ReelFault& o) const {
    return jammed == o.jammed && stuck == o.stuck && stuck_speed_m_per_s == o.stuck_speed_m_per_s &&
           speed_factor == o.speed_factor && acc_factor == o.acc_factor;
  }
};

class Reel {
 public:
  Reel() = default;
  Reel(const ReelLimits& limits, double initial_outlet_m);

  // Commands return a command_code (command_code.hpp): kOk; kClamped / kTooSmall when the speed
  // limit above / below was used instead; kInvalid for a NaN or infinite argument and
  // kUnavailable on a detached reel (both: nothing changed).
  // Table 2 set_reel_speed(v, t): reach speed v within duration t (as fast as the hardware
  // allows if t is too short or not positive). The speed is clamped to the limits.
  int set_speed(double now_s, double speed_m_per_s, double duration_s);
  // Table 2 change_tether_length(dL, t): reel out dL metres (negative: in) in about t seconds;
  // if not steady, a set_speed(0, 0) is executed first. kClamped / kTooSmall: reeling out / in
  // is not allowed by the limits (the reel only stops).
  int change_length(double now_s, double delta_length_m, double duration_s);
  // Stops the reel at once and marks it detached (its tether was cut).
  void detach();
  // Sets the reel's hardware faults from now_s on. A jam stops the drum at once; a stuck motor
  // runs at its speed at once; a degraded motor faster than its new limit slows down to it at
  // its new acceleration. Commands are still accepted (with the codes of the degraded limits)
  // while jammed or stuck, but have no effect: the plan is dropped at the next advance.
  // With `restoring` only the fault is set (the state restored from a checkpoint already shows
  // its start).
  void set_fault(double now_s, const ReelFault& fault, bool restoring = false);
  const ReelFault& fault() const { return fault_; }
  // The limits in effect: the hardware limits, scaled by a degraded motor.
  ReelLimits effective_limits() const;

  // Advances the reel motion exactly from now_s to now_s + dt_s.
  void advance(double now_s, double dt_s);

  double command_time_remaining_s(double now_s) const;
  double remaining_m() const { return limits_.capacity_m - state_.outlet_m; }
  const ReelState& state() const { return state_; }
  ReelState& mutable_state() { return state_; }
  const ReelLimits& limits() const { return limits_; }

 private:
  void add_phase(double acc, double end_s, double end_speed);
  void hold(double speed_m_per_s);  // constant speed, no plan (a jammed or stuck drum)
  ReelLimits limits_;
  ReelState state_;
  ReelFault fault_;
};

}  // namespace ves
