#include "physics/string/reel.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace ves {

Reel::Reel(const ReelLimits& limits, double initial_outlet_m) : limits_(limits) {
  if (!(limits.max_acc_m_per_s2 > 0.0) || limits.min_speed_m_per_s > 0.0 ||
      limits.max_speed_m_per_s < 0.0 || !(limits.capacity_m >= initial_outlet_m) ||
      !(initial_outlet_m >= limits.min_outlet_m) || !(limits.min_outlet_m > 0.0))
    throw std::invalid_argument(
        "Reel: inconsistent limits (need max_acc > 0, min_speed <= 0 <= max_speed, "
        "0 < min_outlet <= initial outlet <= capacity)");
  state_.outlet_m = initial_outlet_m;
}

void Reel::add_phase(double acc, double end_s, double end_speed) {
  const int i = state_.n_phases++;
  state_.phase_acc_m_per_s2[i] = acc;
  state_.phase_end_s[i] = end_s;
  state_.phase_end_speed[i] = end_speed;
}

int Reel::set_speed(double now_s, double speed_m_per_s, double duration_s) {
  if (!std::isfinite(speed_m_per_s) || std::isnan(duration_s) || std::isinf(duration_s))
    return command_code::kInvalid;
  if (state_.status == ReelStatus::kDetached) return command_code::kUnavailable;
  const ReelLimits limits = effective_limits();
  int result = command_code::kOk;
  double v = speed_m_per_s;
  if (v > limits.max_speed_m_per_s) {
    v = limits.max_speed_m_per_s;
    result = command_code::kClamped;
  } else if (v < limits.min_speed_m_per_s) {
    v = limits.min_speed_m_per_s;
    result = command_code::kTooSmall;
  }
  const double v0 = state_.speed_m_per_s;
  const double dv = v - v0;
  // Constant acceleration reaching v in duration_s, at most the hardware limit.
  double acc = limits.max_acc_m_per_s2;
  if (duration_s > 0.0 && std::fabs(dv) / duration_s < acc) acc = std::fabs(dv) / duration_s;
  state_.n_phases = 0;
  state_.current_phase = 0;
  state_.status = ReelStatus::kOk;
  state_.mode_after = (v == 0.0) ? ReelMode::kSteady : ReelMode::kMoving;
  if (dv == 0.0) {
    state_.mode = state_.mode_after;
    return result;
  }
  add_phase(dv > 0.0 ? acc : -acc, now_s + std::fabs(dv) / acc, v);
  state_.mode = ReelMode::kSpeedCommand;
  return result;
}

int Reel::change_length(double now_s, double delta_length_m, double duration_s) {
  if (!std::isfinite(delta_length_m) || std::isnan(duration_s) || std::isinf(duration_s))
    return command_code::kInvalid;
  if (state_.status == ReelStatus::kDetached) return command_code::kUnavailable;
  const ReelLimits limits = effective_limits();
  const double a = limits.max_acc_m_per_s2;
  state_.n_phases = 0;
  state_.current_phase = 0;
  state_.status = ReelStatus::kOk;
  state_.mode_after = ReelMode::kSteady;
  state_.mode = ReelMode::kLengthCommand;
  // Implicit set_reel_speed(w, 0, 0): stop as fast as the hardware allows.
  const double v0 = state_.speed_m_per_s;
  double start_s = now_s;
  double stop_distance_m = 0.0;
  if (v0 != 0.0) {
    const double t_stop = std::fabs(v0) / a;
    start_s = now_s + t_stop;
    stop_distance_m = 0.5 * v0 * t_stop;
    add_phase(v0 > 0.0 ? -a : a, start_s, 0.0);
  }
  const double D = delta_length_m - stop_distance_m;  // still to go after the stop [m]
  const double dist = std::fabs(D);
  const double vmax = D > 0.0 ? limits.max_speed_m_per_s : -limits.min_speed_m_per_s;
  if (dist == 0.0 || vmax <= 0.0) {
    if (state_.n_phases == 0) state_.mode = ReelMode::kSteady;
    if (dist == 0.0) return command_code::kOk;
    return D > 0.0 ? command_code::kClamped
                   : command_code::kTooSmall;  // this direction is not allowed
  }
  // Trapezoidal speed profile with the maximum acceleration; cruise speed v_c chosen so that the
  // profile takes the requested time: dist = v_c (tau - v_c / a).
  double vc = dist <= vmax * vmax / a ? std::sqrt(dist * a) : vmax;  // fastest profile
  const double t_min = dist / vc + vc / a;
  const double tau = duration_s - (start_s - now_s);
  // The smaller root of a vc^2 - a tau vc + a dist = 0, in the form without cancellation (the
  // textbook 0.5 (a tau - sqrt(...)) loses every digit for a long tau or a small dist).
  if (tau > t_min) vc = 2.0 * a * dist / (a * tau + std::sqrt(a * a * tau * tau - 4.0 * a * dist));
  const double t_acc = vc / a;
  const double t_cruise = std::max(0.0, dist / vc - vc / a);
  const double sgn = D > 0.0 ? 1.0 : -1.0;
  add_phase(sgn * a, start_s + t_acc, sgn * vc);
  add_phase(0.0, start_s + t_acc + t_cruise, sgn * vc);
  add_phase(-sgn * a, start_s + t_acc + t_cruise + t_acc, 0.0);
  return command_code::kOk;
}

void Reel::detach() {
  state_.speed_m_per_s = 0.0;
  state_.n_phases = 0;
  state_.current_phase = 0;
  state_.mode = ReelMode::kSteady;
  state_.status = ReelStatus::kDetached;
}

ReelLimits Reel::effective_limits() const {
  ReelLimits l = limits_;
  l.min_speed_m_per_s *= fault_.speed_factor;
  l.max_speed_m_per_s *= fault_.speed_factor;
  l.max_acc_m_per_s2 *= fault_.acc_factor;
  return l;
}

void Reel::set_fault(double now_s, const ReelFault& fault, bool restoring) {
  if (fault == fault_) return;  // unchanged (the schedule sets every reel after each change)
  const bool was_held = fault_.jammed || fault_.stuck;
  fault_ = fault;
  if (restoring || state_.status == ReelStatus::kDetached) return;
  if (fault_.jammed || fault_.stuck) {
    hold(fault_.jammed ? 0.0 : fault_.stuck_speed_m_per_s);
    return;
  }
  // A degraded motor cannot hold a speed beyond its new limits: it slows down to them.
  const ReelLimits l = effective_limits();
  const double v = state_.speed_m_per_s;
  if (v > l.max_speed_m_per_s || v < l.min_speed_m_per_s) {
    set_speed(now_s, std::clamp(v, l.min_speed_m_per_s, l.max_speed_m_per_s), 0.0);
  } else if (was_held && state_.n_phases == 0) {
    state_.mode = v == 0.0 ? ReelMode::kSteady : ReelMode::kMoving;
  }
}

void Reel::hold(double speed_m_per_s) {
  state_.speed_m_per_s = speed_m_per_s;
  state_.n_phases = 0;
  state_.current_phase = 0;
  state_.mode = speed_m_per_s == 0.0 ? ReelMode::kSteady : ReelMode::kMoving;
  state_.mode_after = state_.mode;
}

void Reel::advance(double now_s, double dt_s) {
  double t = now_s;
  const double t_end = now_s + dt_s;
  ReelState& s = state_;
  // Jammed or stuck: the drum ignores the plan (commands were accepted but do nothing).
  if ((fault_.jammed || fault_.stuck) && s.status != ReelStatus::kDetached)
    hold(fault_.jammed ? 0.0 : fault_.stuck_speed_m_per_s);
  while (t < t_end) {
    double seg_end = t_end;
    double acc = 0.0;
    bool phase_done = false;
    if (s.current_phase < s.n_phases) {
      acc = s.phase_acc_m_per_s2[s.current_phase];
      if (s.phase_end_s[s.current_phase] <= t_end) {
        seg_end = std::max(t, s.phase_end_s[s.current_phase]);
        phase_done = true;
      }
    }
    const double tau = seg_end - t;
    // Exact motion under constant acceleration.
    double outlet = s.outlet_m + s.speed_m_per_s * tau + 0.5 * acc * tau * tau;
    double speed = phase_done ? s.phase_end_speed[s.current_phase] : s.speed_m_per_s + acc * tau;
    if (outlet > limits_.capacity_m || outlet < limits_.min_outlet_m) {
      // Empty (everything out) or full (reeled in to the leader): hard stop.
      const bool empty = outlet > limits_.capacity_m;
      s.outlet_m = empty ? limits_.capacity_m : limits_.min_outlet_m;
      s.speed_m_per_s = 0.0;
      s.n_phases = 0;
      s.current_phase = 0;
      s.mode = ReelMode::kSteady;
      s.status = empty ? ReelStatus::kEmpty : ReelStatus::kFull;
      return;
    }
    s.outlet_m = outlet;
    s.speed_m_per_s = speed;
    if (phase_done) {
      ++s.current_phase;
      if (s.current_phase >= s.n_phases) {
        s.n_phases = 0;
        s.current_phase = 0;
        s.mode = s.mode_after;
      }
    }
    t = seg_end;
    if (!phase_done) break;
  }
}

double Reel::command_time_remaining_s(double now_s) const {
  if ((state_.mode != ReelMode::kSpeedCommand && state_.mode != ReelMode::kLengthCommand) ||
      state_.n_phases == 0)
    return 0.0;
  return std::max(0.0, state_.phase_end_s[state_.n_phases - 1] - now_s);
}

}  // namespace ves
