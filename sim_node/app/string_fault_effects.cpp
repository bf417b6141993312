#include "string_fault_effects.hpp"

#include <algorithm>

#include "physics/common/number_text.hpp"

namespace ves::app {

using io::FaultKind;

StringFaultEffects::StringFaultEffects(StringRig& rig)
    : rig_(rig), slip_cleared_m_(static_cast<std::size_t>(rig.params().Nw), 0.0) {}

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
    default:
      return "";
  }
}

std::string StringFaultEffects::fault_started(ActiveFault& fault) {
  const int w = fault.fault.tether();
  if (w >= 0 && rig_.tether_cut(w)) return "tether " + std::to_string(w) + " is already cut";
  return "";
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
