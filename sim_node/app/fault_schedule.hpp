// FaultSchedule: the faults of a run that are active now, and the one interface through which
// an engine learns that a scripted fault (io/fault_catalogue) starts or clears (issue 12).
//
// The engine (StringSimulation) hands every `fault` event to start() at the tick boundary where
// the script delivers it, and calls clear_due() at every tick boundary first: a fault with a
// duration clears at the first tick boundary at or after start + duration (so at the resolution
// of dt_flightalgo). Both are logged to the events output (kinds fault_start, fault_clear,
// fault_rejected, with the fault's kind, targets, magnitudes and its script line).
//
// Effects are split in two so that overlapping faults and restores need no special cases:
//   - FaultEngine::fault_started: one-shot actions (a cut) and values captured at the start (the
//     value a stuck part holds) into ActiveFault::memo; may refuse the fault;
//   - FaultEngine::fault_cleared: what a clear leaves behind (e.g. an accumulated slip);
//   - FaultEngine::apply_active_faults: the continuous effects of ALL active faults, recomputed
//     from scratch after every start and clear and after a checkpoint restore.
// The active list (with the memos) is part of the checkpoint (save/restore_checkpoint), so a run
// restored mid-fault continues bitwise like the uninterrupted one.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "event_log.hpp"
#include "io/fault_catalogue.hpp"
#include "io/state_file.hpp"

namespace ves::app {

struct ActiveFault {
  std::uint64_t id = 0;  // 1, 2, ... in start order (stable across a restore)
  io::Fault fault;
  double start_s = 0.0;      // when it started [s]
  double clear_s = 0.0;      // start + duration; +inf for a permanent fault [s]
  std::string source;        // FILE:LINE of the script line
  std::vector<double> memo;  // what the engine captured at the start (checkpointed)
};

class FaultEngine {
 public:
  virtual ~FaultEngine() = default;
  // `fault` starts now (not yet in the active list). Returns "" to accept it, or the reason it
  // cannot happen (e.g. "tether 0 is already cut"): then it is logged as fault_rejected.
  virtual std::string fault_started(ActiveFault& fault) = 0;
  // `fault` clears now (already out of the active list).
  virtual void fault_cleared(const ActiveFault& fault) = 0;
  // Sets the continuous effects of exactly the faults in `active` (none: nominal hardware).
  virtual void apply_active_faults(const std::vector<ActiveFault>& active) = 0;
};

class FaultSchedule {
 public:
  // Starts `fault` at t_s (from the script line `source`); logs fault_start or fault_rejected.
  void start(const io::Fault& fault, double t_s, const std::string& source, FaultEngine& engine,
             EventLog& log);
  // Clears every active fault with clear_s <= t_s (in clear-time order, then start order); logs
  // fault_clear for each.
  void clear_due(double t_s, FaultEngine& engine, EventLog& log);

  const std::vector<ActiveFault>& active() const { return active_; }
  // The earliest clear time of the active faults, +inf when none will clear [s].
  double next_clear_s() const;
  // Whether a fault of `kind` with first index target `tether` is active.
  bool is_active(io::FaultKind kind, std::int32_t tether) const;

  // Variables "faults.*" of a checkpoint. After restore_checkpoint the caller applies the
  // effects (FaultEngine::apply_active_faults(active())). A checkpoint without them (written
  // before faults existed) restores as "no active fault".
  void save_checkpoint(io::StateFileWriter& w) const;
  void restore_checkpoint(const io::StateFileReader& r);

 private:
  std::vector<ActiveFault> active_;  // in start order
  std::uint64_t next_id_ = 1;
};

}  // namespace ves::app
