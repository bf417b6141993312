// StringSimulation: one string-engine run as sim_node drives it — the rig, its solar wind, the
// virtual sensors of seed Table 2, the application of flight commands (clamped: the sim is the
// authority on hardware limits), the user requests from viewers and event scripts, the scene
// for viewers and the time-series output, and its part of a checkpoint. No DDS here: the run
// layer (pacer.hpp) moves Sensors and Actuators between this class and a flight algorithm,
// in-process or over DDS.
#pragma once

#include <cstdint>
#include <cstdio>
#include <deque>
#include <memory>
#include <ostream>
#include <random>
#include <string>
#include <vector>

#include "environment/solar_wind.hpp"
#include "event_log.hpp"
#include "fault_schedule.hpp"
#include "flight_commands.hpp"
#include "io/event_script.hpp"
#include "io/key_bindings.hpp"
#include "io/options.hpp"
#include "io/timeseries_writer.hpp"
#include "messages.hpp"
#include "physics/string/string_rig.hpp"
#include "sim_engine.hpp"
#include "string_fault_effects.hpp"

namespace ves::app {

// The hardware limits a flight node is told (and the sim clamps to), from the run's options
// (the engine takes the same values: io::SimOptions is a StringRigParams).
HardwareLimitsData hardware_limits(const io::SimOptions& o);
// The string engine's parameters: the options themselves (io::SimOptions is a StringRigParams)
// with the sc_inertia text made a tensor. Throws std::invalid_argument naming the option.
StringRigParams string_rig_params(const io::SimOptions& o);

class StringSimulation final : public SimEngine {
 public:
  // Builds the rig, the solar wind, the event script and the output files. Throws
  // std::invalid_argument / io::OptionError / SolarWindDataMissing / io::EventScriptError with
  // a message for the user. With `restore`, the state of the checkpoint is taken over and the
  // output files continue from where the checkpoint left them (io::StateFileError, or
  // std::runtime_error naming the file, when they do not fit).
  explicit StringSimulation(const io::SimOptions& options, bool write_outputs = true,
                            const io::StateFileReader* restore = nullptr);

  const char* engine_name() const override { return "string"; }
  std::string banner() const override;
  double time() const override { return rig_->get_time(); }
  double tick_s() const override { return options_.dt_flightalgo; }
  double end_time_s() const override { return options_.tmax; }
  bool has_flight_interface() const override { return true; }
  void save_checkpoint(io::StateFileWriter& w) override;
  const io::SimOptions& options() const { return options_; }
  const StringRig& rig() const { return *rig_; }
  const HardwareLimitsData& limits() const override { return limits_; }
  const SolarWind& solar_wind() const { return *wind_; }

  // Virtual sensors at the current time, for tick k (docs/sensors.md).
  SensorsData sensors(std::uint64_t tick) override;
  // Applies the commands of one tick in call order, clamped to the hardware limits. Returns the
  // number of commands that were clamped or rejected.
  int apply(const ActuatorsData& actuators) override;

  // Events of the script due at or before t [s] (cut tether, requests, keys, commands); returns
  // false when a `stop` event was reached.
  bool handle_due_events(double t_s) override;
  // A key from a viewer or an event script (its default meaning; Lua models are elsewhere).
  bool handle_key(const std::string& key, const std::string& source) override;
  const io::UserRequestState& requests() const { return requests_; }
  // Events that happened since the last call (for the Events topic and the log).
  std::vector<EventData> take_events() override;
  // Records an event of the pacing loop (flight node lost / back, interrupted, ...): it goes to
  // the Events topic and to the events file like the simulation's own.
  void note_event(const std::string& kind, const std::string& text,
                  const std::string& source) override;
  // OUTPUT.events.csv ("" without outputs): one line per event, flushed as it happens.
  const std::string& events_path() const { return events_.path(); }
  // The faults active now (docs/faults.md).
  const FaultSchedule& faults() const { return faults_; }

  // Advances the rig to t_end [s], writing output records at every multiple of dt_output. A
  // record due exactly at t_end is left pending: write_pending_record() writes it (the pacing
  // loop does so while the flight node computes its answer), and so does every call below that
  // can change the state, first, so a record always shows the state at its time.
  void advance_to(double t_end_s) override;
  void write_pending_record() override;

  // Scene for viewers (positions relative to the spacecraft).
  SceneData scene(std::uint64_t tick) override;

  // Writes the final record (if not on the grid) and closes the outputs.
  void finish() override;
  // A short summary of what was computed.
  void print_summary(std::ostream& out) const override;
  std::string output_files() const;

 private:
  void write_record();
  void restore_checkpoint(const io::StateFileReader& r);
  void record_event(const std::string& kind, const std::string& text, const std::string& source);
  void apply_command_event(const io::Event& e);
  double noisy(double value, double rel);
  Vec3d noisy_direction(const Vec3& unit);

  io::SimOptions options_;
  HardwareLimitsData limits_;
  std::shared_ptr<SolarWind> wind_;
  std::unique_ptr<StringRig> rig_;
  io::EventScript script_;
  io::UserRequestState requests_;
  std::unique_ptr<io::TimeSeriesWriter> writer_;
  EventLog events_;  // OUTPUT.events.csv
  FaultSchedule faults_;
  std::unique_ptr<StringFaultEffects> fault_effects_;  // on rig_
  double next_output_s_ = 0.0;
  double last_record_s_ = -1.0;
  // Gun and potentiometer settings (applied to the electric model).
  std::string message_;
  std::deque<ThrustSampleData> thrust_history_;
  std::mt19937_64 noise_rng_;
  std::normal_distribution<double> normal_{0.0, 1.0};
  std::size_t records_ = 0;
  bool record_pending_ = false;  // a record is due at the current time (advance_to)
  int clamped_commands_ = 0;
  // Last answer per (command kind, tether): a clamp repeated every tick is one event.
  FlightCodeMemory flight_codes_;
};

}  // namespace ves::app
