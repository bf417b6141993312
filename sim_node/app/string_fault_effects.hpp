// StringFaultEffects: what the faults of the catalogue (io/fault_catalogue, docs/faults.md) do to
// the string engine's hardware, as the FaultEngine of StringSimulation's FaultSchedule. Faults of
// the rig's hardware are set on the StringRig (reels, ...); faults of what the hardware reports
// (the reel encoder's slip) are applied to the virtual sensors here.
#pragma once

#include <functional>
#include <string>
#include <vector>

#include "fault_schedule.hpp"
#include "io/state_file.hpp"
#include "physics/string/string_rig.hpp"

namespace ves::app {

class StringFaultEffects final : public FaultEngine {
 public:
  // `note(kind, text, source)` records an effect in the events output (a tether_cut).
  using Note = std::function<void(const std::string&, const std::string&, const std::string&)>;
  StringFaultEffects(StringRig& rig, Note note);

  // At every tick: cuts a tether weakened by tether_strand_break where its tension exceeds the
  // fault's BREAK_TENSION (at the most loaded segment).
  void check_overloads(const std::vector<ActiveFault>& active);

  // Checks a scripted fault against the rig before the run (magnitudes that depend on the
  // hardware limits, targets that must exist): "" when fine, else the reason.
  std::string check(const io::Fault& fault) const;

  std::string fault_started(ActiveFault& fault) override;
  void fault_cleared(const ActiveFault& fault) override;
  void apply_active_faults(const std::vector<ActiveFault>& active) override;

  // After a checkpoint restore: the effects of `active` without the transients of their start
  // (the restored state already shows them).
  void restore_active_faults(const std::vector<ActiveFault>& active);

  // The error of the outlet length reported for main reel w at t_s [m]: the slip accumulated
  // by cleared reel_slip faults plus that of the active ones.
  double reel_slip_m(int w, double t_s, const std::vector<ActiveFault>& active) const;

  void save_checkpoint(io::StateFileWriter& w) const;  // "faults.reel_slip_m"
  void restore_checkpoint(const io::StateFileReader& r);

 private:
  void apply(const std::vector<ActiveFault>& active, bool restoring);
  std::string cut(int w, double s_m, const std::string& source);
  StringRig& rig_;
  Note note_;
  std::vector<double> slip_cleared_m_;  // per main reel: slip of cleared faults [m]
};

}  // namespace ves::app
