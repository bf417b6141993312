// SimEngine: one simulation as the run layer (pacer.hpp) drives it, whichever engine computes
// it: StringSimulation (the string engine, VESVISION-v2) or BodiesSimulation (a Lua model on
// the bodies engine, VESVISION-v3). The pacer owns time, pacing, DDS, signals, progress,
// checkpoints and the summary; an engine owns its physics, its event script, its outputs and
// what it puts in a checkpoint. No DDS here: Sensors/Actuators/Scene are plain data
// (messages.hpp).
#pragma once

#include <cstdint>
#include <ostream>
#include <string>
#include <vector>

#include "io/state_file.hpp"
#include "messages.hpp"

namespace ves::app {

class SimEngine {
 public:
  virtual ~SimEngine() = default;

  // "string" or "bodies" (also stored in checkpoints).
  virtual const char* engine_name() const = 0;
  // Lines for the start of the run (what runs, its solar wind).
  virtual std::string banner() const = 0;
  virtual double time() const = 0;  // [s]
  // The pacer's tick [s]: dt_flightalgo for the string engine, the model's dt for the bodies
  // engine. Ticks fall at t = k * tick_s() (string) or start + k * tick_s() (bodies).
  virtual double tick_s() const = 0;
  // End of the run [s]; < 0: none.
  virtual double end_time_s() const = 0;

  // Events of the script due at or before t (keys, requests, commands, faults); false when a
  // `stop` event was reached.
  virtual bool handle_due_events(double t_s) = 0;
  // A key from a viewer (or scripted): the model's handler first where there is one, then the
  // key table's default. Answers with a key_handled / key_unhandled event; returns whether
  // anything used the key.
  virtual bool handle_key(const std::string& key, const std::string& source) = 0;
  // Events since the last call (for the Events topic and the log).
  virtual std::vector<EventData> take_events() = 0;
  // An event of the run layer (flight node lost, interrupted, restored, ...).
  virtual void note_event(const std::string& kind, const std::string& text,
                          const std::string& source) = 0;

  // Advances to t_end [s]; an output record due exactly at t_end may be left pending.
  virtual void advance_to(double t_end_s) = 0;
  // Writes a record left pending by advance_to (the pacer calls it while a flight node
  // computes, and before a checkpoint).
  virtual void write_pending_record() = 0;
  virtual SceneData scene(std::uint64_t tick) = 0;

  // The flight interface of seed Table 2 (virtual sensors and actuators); an engine without it
  // cannot fly a flight algorithm (lock-step is refused).
  virtual bool has_flight_interface() const = 0;
  virtual SensorsData sensors(std::uint64_t tick) = 0;
  // Applies the commands of one tick; returns how many were clamped or rejected.
  virtual int apply(const ActuatorsData& actuators) = 0;
  virtual const HardwareLimitsData& limits() const = 0;

  // Checkpoints: everything the continuation depends on (the pacer adds its own part). save
  // flushes the outputs first so the files hold exactly what the checkpoint says.
  virtual void save_checkpoint(io::StateFileWriter& w) = 0;

  // Writes the last record and closes the outputs.
  virtual void finish() = 0;
  virtual void print_summary(std::ostream& out) const = 0;
  // Whether the run ended because the model asked for it (bodies: a blow-up), with its status.
  virtual int failure_status() const { return 0; }
};

}  // namespace ves::app
