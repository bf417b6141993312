#include "string_fault_effects.hpp"

#include <algorithm>

#include "physics/common/number_text.hpp"

namespace ves::app {

using io::FaultKind;

StringFaultEffects::StringFaultEffects(StringRig& rig, Note note)
    : rig_(rig),
      note_(std::move(note)),
      slip_cleared_m_(static_cast<std::size_t>(rig.params().Nw), 0.0) {}

std::string StringFaultEffects::cut(int w, double s_m, const std::string& source) {
  const int code = s_m > 0.0 ? rig_.cut_tether_at(w, s_m) : rig_.cut_tether(w);
  if (code == command_code::kUnavailable) return "tether " + std::to_string(w) + " is already cut";
  if (code != command_code::kOk)
    return "S = " + exact_number_text(s_m) + " m is not on tether " + std::to_string(w) +
           " (deployed length " + exact_number_text(rig_.state().length_m[std::size_t(w)]) + " m)";
  const double at_m = rig_.cut_position_m(w);
  note_("tether_cut",
        at_m == 0.0 ? "tether " + std::to_string(w) + " cut at its root"
                    : "tether " + std::to_string(w) + " cut " + exact_number_text(at_m) +
                          " m from its root (the grid node nearest to S = " +
                          exact_number_text(s_m) + " m)",
        source);
  return "";
}

void StringFaultEffects::check_overloads(const std::vector<ActiveFault>& active) {
  for (const ActiveFault& a : active) {
    if (a.fault.kind != FaultKind::kTetherStrandBreak) continue;
    const int w = a.fault.tether();
    if (rig_.tether_cut(w)) continue;
    const StringInfo& si = rig_.string_info(w);
    const std::vector<double>& T = rig_.state().tension_N;
    int worst = 0;
    for (int j = 1; j + 1 < si.n_nodes; ++j)
      if (T[std::size_t(si.first_node + j)] > T[std::size_t(si.first_node + worst)]) worst = j;
    const double T_max = T[std::size_t(si.first_node + worst)];
    if (!(T_max > a.fault.magnitude[1])) continue;
    const double s_m = rig_.state().length_m[std::size_t(w)] * worst / (si.n_nodes - 1);
    note_("overload",
          "tether " + std::to_string(w) + ": tension " + exact_number_text(T_max) +
              " N exceeds BREAK_TENSION " + exact_number_text(a.fault.magnitude[1]) +
              " N of the strand break",
          a.source);
    cut(w, s_m, a.source);
  }
}

std::string StringFaultEffects::check(const io::Fault& fault) const {
  const StringRigParams& p = rig_.params();
  switch (fault.kind) {
    case FaultKind::kReelStuck: {
      const double v = fault.magnitude[0];
      if (v < p.reel_minspeed || v > p.reel_maxspeed)
        return "SPEED " + exact_number_text(v) + " m/s is outside what the motor can run, " +
               "reel_minspeed..reel_maxspeed = " + exact_number_text(p.reel_minspeed) + ".." +
               exact_number_text(p.reel_maxspeed) + " m/s";
      return "";
    }
    case FaultKind::kPotentiometerStuck:
      if (fault.magnitude[0] > p.max_resistance)
        return "R " + exact_number_text(fault.magnitude[0]) + " Ohm is beyond the potentiometer, " +
               "max_resistance = " + exact_number_text(p.max_resistance) + " Ohm";
      return "";
    default:
      return "";
  }
}

std::string StringFaultEffects::fault_started(ActiveFault& fault) {
  const int w = fault.fault.tether();
  if (w >= 0 && rig_.tether_cut(w)) return "tether " + std::to_string(w) + " is already cut";
  switch (fault.fault.kind) {
    case FaultKind::kTetherCut:
      return cut(w, fault.fault.magnitude[0], fault.source);
    case FaultKind::kRemoteUnitLost: {
      if (rig_.lose_remote_unit(w) != command_code::kOk) return "cannot lose the Remote Unit";
      note_("tether_cut", "tether " + std::to_string(w) + " lost its Remote Unit", fault.source);
      return "";
    }
    case FaultKind::kTetherStrandBreak:
      rig_.scale_tether_ea(w, fault.fault.magnitude[0]);
      return "";
    case FaultKind::kGunStuck: {
      // The beam it is stuck at: the one of this moment.
      double I_A = 0, V_V = 0;
      rig_.effective_gun(I_A, V_V);
      fault.memo = {I_A, V_V};
      return "";
    }
    default:
      return "";
  }
}

void StringFaultEffects::fault_cleared(const ActiveFault& fault) {
  if (fault.fault.kind == FaultKind::kReelSlip) {
    const std::size_t w = static_cast<std::size_t>(fault.fault.tether());
    slip_cleared_m_[w] += fault.fault.magnitude[0] * (rig_.get_time() - fault.start_s);
  }
}

void StringFaultEffects::apply_active_faults(const std::vector<ActiveFault>& active) {
  apply(active, false);
}

void StringFaultEffects::restore_active_faults(const std::vector<ActiveFault>& active) {
  apply(active, true);
}

void StringFaultEffects::apply(const std::vector<ActiveFault>& active, bool restoring) {
  const int nw = rig_.params().Nw;
  // Reels: the combination of the active faults (several on one reel: a jam wins over a stuck
  // motor, degradations multiply, the last-started stuck speed holds).
  std::vector<ReelFault> reel(static_cast<std::size_t>(nw));
  for (const ActiveFault& a : active) {
    const int w = a.fault.tether();
    if (w < 0 || w >= nw) continue;
    ReelFault& r = reel[static_cast<std::size_t>(w)];
    switch (a.fault.kind) {
      case FaultKind::kReelJam:
        r.jammed = true;
        break;
      case FaultKind::kReelStuck:
        r.stuck = true;
        r.stuck_speed_m_per_s = a.fault.magnitude[0];
        break;
      case FaultKind::kReelDegraded:
        r.speed_factor *= a.fault.magnitude[0];
        r.acc_factor *= a.fault.magnitude[1];
        break;
      default:
        break;
    }
  }
  for (int w = 0; w < nw; ++w) {
    ReelFault& r = reel[static_cast<std::size_t>(w)];
    if (r.jammed) r.stuck = false;
    rig_.set_reel_fault(w, r, restoring);
  }
  // Gun, potentiometers, thrusters (an off part wins over a stuck one; the last-started stuck
  // setting holds; degradations multiply).
  HardwareFaults hw;
  hw.potentiometer.resize(static_cast<std::size_t>(nw));
  hw.thruster.resize(static_cast<std::size_t>(nw));
  for (const ActiveFault& a : active) {
    const auto& m = a.fault.magnitude;
    const std::size_t w = static_cast<std::size_t>(std::max(0, a.fault.tether()));
    switch (a.fault.kind) {
      case FaultKind::kGunOff:
        hw.gun.off = true;
        break;
      case FaultKind::kGunDegraded:
        hw.gun.current_factor *= m[0];
        hw.gun.voltage_factor *= m[1];
        hw.gun.power_factor *= m[2];
        break;
      case FaultKind::kGunStuck:
        hw.gun.stuck = true;
        hw.gun.stuck_current_A = a.memo.at(0);
        hw.gun.stuck_voltage_V = a.memo.at(1);
        break;
      case FaultKind::kPotentiometerOpen:
        hw.potentiometer[w].mode = PotentiometerFaultMode::kOpen;
        break;
      case FaultKind::kPotentiometerShort:
        if (hw.potentiometer[w].mode != PotentiometerFaultMode::kOpen)
          hw.potentiometer[w].mode = PotentiometerFaultMode::kShort;
        break;
      case FaultKind::kPotentiometerStuck:
        if (hw.potentiometer[w].mode == PotentiometerFaultMode::kNone ||
            hw.potentiometer[w].mode == PotentiometerFaultMode::kStuck) {
          hw.potentiometer[w].mode = PotentiometerFaultMode::kStuck;
          hw.potentiometer[w].stuck_Ohm = m[0];
        }
        break;
      case FaultKind::kThrusterOff:
        hw.thruster[w].off = true;
        break;
      case FaultKind::kThrusterStuckOn:
        hw.thruster[w].stuck_on = true;
        hw.thruster[w].stuck_thrust_N = m[0];
        break;
      case FaultKind::kThrusterDegraded:
        hw.thruster[w].thrust_factor *= m[0];
        break;
      default:
        break;
    }
  }
  for (ThrusterFault& t : hw.thruster)
    if (t.off) t.stuck_on = false;
  rig_.set_hardware_faults(hw, restoring);
}

double StringFaultEffects::reel_slip_m(int w, double t_s,
                                       const std::vector<ActiveFault>& active) const {
  if (w < 0 || static_cast<std::size_t>(w) >= slip_cleared_m_.size()) return 0.0;
  double slip = slip_cleared_m_[static_cast<std::size_t>(w)];
  for (const ActiveFault& a : active)
    if (a.fault.kind == FaultKind::kReelSlip && a.fault.tether() == w)
      slip += a.fault.magnitude[0] * (t_s - a.start_s);
  return slip;
}

void StringFaultEffects::save_checkpoint(io::StateFileWriter& w) const {
  w.put_doubles("faults.reel_slip_m", slip_cleared_m_);
}

void StringFaultEffects::restore_checkpoint(const io::StateFileReader& r) {
  std::fill(slip_cleared_m_.begin(), slip_cleared_m_.end(), 0.0);
  if (r.has_variable("faults.reel_slip_m"))
    slip_cleared_m_ = r.get_doubles("faults.reel_slip_m", {slip_cleared_m_.size()});
}

}  // namespace ves::app
