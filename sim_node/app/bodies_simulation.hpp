// BodiesSimulation: a VESVISION-v3 Lua model on the bodies engine as the run layer drives it
// (sim_engine.hpp). It loads the script (lua::ModelRunner), samples the solar wind of the
// sim_node options for vesGetSolarWind, steps the engine every dt (vesPeriodicTask before each
// integration), writes the built-in body output at dt_output, runs the event script (keys,
// messages, requests, stop) and the `key` option, builds the Scene for viewers, and puts the
// engine state (what vesDumpState holds) and its own in checkpoints.
//
// Differences from the string engine, said in `sim_node --help`: tmax and dt_output default
// to the script's tmax and dt; `output` writes nothing unless given; realsw defaults to false
// (the constant nominal wind); tether commands and faults of event scripts do not apply (a
// Lua model has no Table 2 rig yet) and are refused when the script is loaded.
#pragma once

#include <memory>
#include <string>

#include "environment/solar_wind.hpp"
#include "event_log.hpp"
#include "io/event_script.hpp"
#include "io/options.hpp"
#include "model_runner.hpp"
#include "sim_engine.hpp"

namespace ves::app {

class BodiesSimulation final : public SimEngine {
 public:
  // Throws lua::ScriptError (script errors), std::invalid_argument / io::OptionError (bad
  // options), io::StateFileError (restore), io::EventScriptError.
  BodiesSimulation(const io::Options& options, const io::StateFileReader* restore);
  ~BodiesSimulation() override;

  const char* engine_name() const override { return "bodies"; }
  std::string banner() const override;
  double time() const override;
  double tick_s() const override;
  double end_time_s() const override;
  bool handle_due_events(double t_s) override;
  bool handle_key(const std::string& key, const std::string& source) override;
  std::vector<EventData> take_events() override { return events_.take(); }
  void note_event(const std::string& kind, const std::string& text,
                  const std::string& source) override;
  void advance_to(double t_end_s) override;
  void write_pending_record() override;
  SceneData scene(std::uint64_t tick) override;
  bool has_flight_interface() const override { return false; }
  SensorsData sensors(std::uint64_t tick) override;
  int apply(const ActuatorsData& actuators) override;
  const HardwareLimitsData& limits() const override { return no_limits_; }
  void save_checkpoint(io::StateFileWriter& w) override;
  void finish() override;
  void print_summary(std::ostream& out) const override;
  int failure_status() const override { return failure_status_; }

  lua::ModelRunner& runner() { return *runner_; }

 private:
  void blow_up(const std::string& what);
  void restore_checkpoint(const io::StateFileReader& r);

  io::SimOptions o_;
  std::unique_ptr<lua::ModelRunner> runner_;
  std::unique_ptr<lua::BodyOutput> output_;
  io::EventScript script_;
  EventLog events_;
  HardwareLimitsData no_limits_;
  std::string model_path_;
  bool record_pending_ = false;  // the record of the current time is not written yet
  bool finished_ = false;
  int failure_status_ = 0;
};

}  // namespace ves::app
