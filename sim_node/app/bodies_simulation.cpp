#include "bodies_simulation.hpp"

#include <cmath>
#include <iostream>
#include <sstream>

#include "checkpoint.hpp"
#include "engine_state_file.hpp"
#include "exit_codes.hpp"
#include "flight_commands.hpp"
#include "physics/bodies/model_error.hpp"
#include "physics/common/number_text.hpp"
#include "run_solar_wind.hpp"

namespace ves::app {
namespace {

Vec3d to_array(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

std::vector<std::string> split_list(const std::string& s) {
  std::vector<std::string> parts;
  std::stringstream in(s);
  std::string part;
  while (std::getline(in, part, ','))
    if (!part.empty()) parts.push_back(part);
  return parts;
}

std::string stem_of(const std::string& path) {
  std::string base =
      path.substr(path.find_last_of('/') == std::string::npos ? 0 : path.find_last_of('/') + 1);
  const std::size_t dot = base.rfind('.');
  if (dot != std::string::npos && dot > 0) base.resize(dot);
  return base.empty() ? "model" : base;
}

// Event kinds that mean something to a Lua model (the rest act on the string engine's rig).
bool applies_to_bodies(io::EventKind k) {
  switch (k) {
    case io::EventKind::kKey:
    case io::EventKind::kMessage:
    case io::EventKind::kRequestDamping:
    case io::EventKind::kRequestTurning:
    case io::EventKind::kRequestInclinedThrust:
    case io::EventKind::kStop:
      return true;
    default:
      return false;
  }
}

}  // namespace

BodiesSimulation::BodiesSimulation(const io::Options& options, const io::StateFileReader* restore)
    : o_(options.values()), model_path_(o_.model) {
  for (const io::OptionSpec& spec : io::option_registry())
    if (!spec.applies_to_bodies && !options.is_default(spec.name))
      std::cerr << "sim_node: warning: option " << spec.name << " (" << options.origin(spec.name)
                << ") describes the string engine's rig; the Lua model ignores it\n";
  runner_ = std::make_unique<lua::ModelRunner>(std::cerr);
  // vesGetSolarWind samples the sim_node solar wind (realsw defaults to false for Lua models).
  SolarWindOptions sw = run_solar_wind_options(o_);
  sw.realsw = options.is_default("realsw") ? false : o_.realsw;
  sw.duration_s = 0.0;  // the years present from the start (a Lua run's tmax may be unknown)
  runner_->context().solar_wind = make_solar_wind(sw);
  runner_->load_file(model_path_);

  if (restore) {
    lua::ScriptStrings strings;
    const EngineState s = lua::get_engine_state(
        *restore, lua::model_signature(runner_->engine().state().model), &strings);
    runner_->engine().restore_state(s);
    runner_->context().info_string = strings.info_string;
    runner_->context().window_title = strings.window_title;
  } else if (!o_.restore.empty()) {
    // A vesDumpState file (not a run checkpoint): the model continues from that state.
    runner_->restore_state(o_.restore);
    std::cout << "sim_node: restored the model state of " << o_.restore
              << " at t = " << runner_->engine().time() << " s\n";
  }
  // tmax: the script's unless given (the seed's scripts set none: then the run goes on until
  // a signal or a stop event).
  if (!options.is_default("tmax")) {
    EngineParamsUpdate u;
    u.tmax = o_.tmax;
    runner_->engine().set_params(u);
  }

  // The event script and the `key` option; events that act on a Table 2 rig are refused.
  script_ =
      io::with_events(io::load_event_script(
                          o_.eventfile, o_.eventfile != io::find_option("eventfile")->default_text),
                      io::parse_key_option(o_.key));
  for (const io::Event& e : script_.events())
    if (!applies_to_bodies(e.kind))
      throw io::EventScriptError(e.file, e.line,
                                 std::string("'") + io::event_name(e.kind) +
                                     "' acts on the string engine's tether rig; a bodies-engine "
                                     "Lua model takes keys, messages, requests and stop");

  if (!options.is_default("output")) {
    lua::BodyOutputOptions bo;
    bo.model_path = model_path_;
    bo.output_path = o_.output;
    if (!options.is_default("output_format")) bo.output_format = o_.output_format;
    bo.output_bodies = split_list(o_.output_bodies);
    bo.output_forces = split_list(o_.output_forces);
    bo.flush_every = o_.output_flush_every;
    if (!options.is_default("dt_output")) bo.output_interval_s = o_.dt_output;
    if (restore) bo.resume = get_output_position(*restore);
    output_ = lua::make_body_output(runner_->lua(), runner_->engine(), bo);
    std::string base = o_.output;
    for (const char* ext : {".csv", ".nc"}) {
      const std::string e(ext);
      if (base.size() > e.size() && base.compare(base.size() - e.size(), e.size(), e) == 0)
        base.resize(base.size() - e.size());
    }
    events_ = EventLog(base + ".events.csv", restore);
  }
  record_pending_ = output_ != nullptr;
  if (restore) restore_checkpoint(*restore);
}

BodiesSimulation::~BodiesSimulation() = default;

std::string BodiesSimulation::banner() const {
  std::ostringstream s;
  const BodiesEngine& eng = runner_->engine();
  s << "sim_node: bodies engine, Lua model " << model_path_ << ": "
    << eng.model().body_handles().size() << " bodies, dt " << eng.params().dt_s << " s, pacing "
    << o_.pacing << ", tmax ";
  if (eng.params().tmax_s < 0)
    s << "none (until a signal or a stop event)";
  else
    s << eng.params().tmax_s << " s";
  s << "\n";
  return s.str();
}

double BodiesSimulation::time() const {
  return runner_->engine().time();
}
double BodiesSimulation::tick_s() const {
  return runner_->engine().params().dt_s;
}
double BodiesSimulation::end_time_s() const {
  return runner_->engine().params().tmax_s;
}

void BodiesSimulation::note_event(const std::string& kind, const std::string& text,
                                  const std::string& source) {
  events_.record(time(), kind, text, source);
}

bool BodiesSimulation::handle_key(const std::string& key, const std::string& source) {
  if (key.empty()) return false;
  // Unlike the string engine, a key is handled before the record of this tick is written (as
  // the seed's v3 did): vesKeypressHandler may change the model at this instant.
  const bool handled = runner_->handle_key(key);
  events_.record(time(), handled ? "key_handled" : "key_unhandled", key, source);
  return handled;
}

bool BodiesSimulation::handle_due_events(double t_s) {
  // The engine's time may lie a rounding error below the tick's (steps of dt add up).
  const io::EventScript::Range due = script_.pop_due(t_s + 1e-9 * tick_s());
  bool go_on = true;
  for (const io::Event& e : due) {
    if (e.kind != io::EventKind::kKey)
      events_.record(time(), "script", e.command_text(), e.where());
    switch (e.kind) {
      case io::EventKind::kKey:
        handle_key(e.text, e.where());
        break;
      case io::EventKind::kMessage:
        runner_->context().info_string = e.text;
        break;
      case io::EventKind::kStop:
        go_on = false;
        break;
      default:
        io::apply_request_event(e, runner_->mutable_user_requests());
        break;
    }
  }
  return go_on;
}

void BodiesSimulation::blow_up(const std::string& what) {
  BodiesEngine& eng = runner_->engine();
  const std::string path =
      o_.blowup_dump.empty() ? stem_of(model_path_) + "_blowup.nc" : o_.blowup_dump;
  std::cerr << "vesvision: the simulation blew up: " << what << "\n";
  if (what.find(" in body") == std::string::npos) {
    // The engine names a body only when a value became non-finite; for a step size underflow,
    // name the fastest body of the last good state (the likely culprit).
    double fastest = -1.0;
    BodyHandle culprit;
    for (const BodyHandle& h : eng.model().body_handles()) {
      const double speed = eng.body_data(h).v_m_s.norm();
      if (speed > fastest) {
        fastest = speed;
        culprit = h;
      }
    }
    if (fastest >= 0.0)
      std::cerr << "vesvision: fastest body at t = " << exact_number_text(eng.time())
                << " s: body handle " << culprit.id << " ("
                << body_type_name(eng.body_data(culprit).type)
                << "), |v| = " << exact_number_text(fastest) << " m/s\n";
  }
  try {
    runner_->dump_state(path);
    std::cerr << "vesvision: the last good state (t = " << exact_number_text(eng.time())
              << " s) is dumped to " << path << "\n";
  } catch (const std::exception& d) {
    std::cerr << "vesvision: could not dump the last good state: " << d.what() << "\n";
  }
  events_.record(eng.time(), "blow_up", what, "bodies engine");
  failure_status_ = kExitBlowUp;
}

void BodiesSimulation::advance_to(double t_end_s) {
  write_pending_record();
  BodiesEngine& eng = runner_->engine();
  const double slack = 1e-9 * tick_s();
  while (eng.time() < t_end_s - slack && failure_status_ == 0) {
    try {
      eng.step();
    } catch (const ModelError& e) {
      blow_up(e.what());
    } catch (const lua::ScriptError& e) {
      // A signal interrupted the script (ModelRunner::interrupt_async): the pacer ends the run
      // at the next tick; any other script error ends it here.
      if (std::string(e.what()).find("interrupted by a signal") == std::string::npos) throw;
      break;
    }
  }
  if (output_ && eng.time() >= output_->next_time_s - slack) record_pending_ = true;
}

void BodiesSimulation::write_pending_record() {
  if (!record_pending_ || !output_) return;
  record_pending_ = false;
  const BodiesEngine& eng = runner_->engine();
  const double slack = 1e-9 * tick_s();
  const double t = eng.time();
  if (t < output_->next_time_s - slack) return;
  output_->record(eng);
  const double k = std::floor((t + slack - output_->next_time_s) / output_->interval_s) + 1.0;
  output_->next_time_s += k * output_->interval_s;
}

SceneData BodiesSimulation::scene(std::uint64_t tick) {
  BodiesEngine& eng = runner_->engine();
  const lua::ModelContext& ctx = runner_->context();
  SceneData sc;
  sc.tick = tick;
  sc.time_s = eng.time();
  const ModelSnapshot snap = eng.model().snapshot();
  sc.bodies.reserve(snap.bodies.size());
  for (const BodyRecord& rec : snap.bodies) {
    BodyHandle h;
    h.id = rec.id;
    const BodyData d = eng.body_data(h);
    SceneBodyData b;
    b.type = body_type_name(rec.type);
    b.position_m = to_array(d.r_m);
    if (rec.type == BodyType::kBox)
      b.size_m = to_array(rec.boxsize_m);
    else if (rec.type == BodyType::kCylinder)
      b.size_m = {rec.radius_m, rec.height_m, 0.0};
    b.colour_rgb = to_array(rec.colour);
    b.attitude_q = {d.qs, d.qx, d.qy, d.qz};
    sc.bodies.push_back(b);
  }
  sc.delta_v_m_s = to_array(eng.delta_v());
  sc.info = ctx.info_string;
  sc.window_title = ctx.window_title;
  sc.rcamera_m = eng.params().rcamera_m;
  sc.record_frames = o_.record_frames;  // for viewers (docs/viewer.md)
  sc.fog = o_.fog;
  if (ctx.solar_wind) {
    const Vec3 v =
        ctx.solar_wind->sample(eng.params().solarwind_startepoch + eng.time()).velocity_m_s;
    if (v.norm() > 0) sc.wind_direction = to_array(v.normalized());
  }
  return sc;
}

SensorsData BodiesSimulation::sensors(std::uint64_t) {
  throw std::logic_error("BodiesSimulation::sensors: a Lua model has no Table 2 sensors");
}
int BodiesSimulation::apply(const ActuatorsData&) {
  throw std::logic_error("BodiesSimulation::apply: a Lua model has no Table 2 actuators");
}

void BodiesSimulation::save_checkpoint(io::StateFileWriter& w) {
  const lua::ModelContext& ctx = runner_->context();
  lua::put_engine_state(w, runner_->engine().state(), {ctx.info_string, ctx.window_title},
                        ctx.model_source);
  io::TimeSeriesResume out;
  if (output_) out = output_->writer->resume_point();
  put_output_position(w, out);
  w.put_doubles("sim.next_output", {output_ ? output_->next_time_s : 0.0});
  const io::UserRequestState& u = runner_->user_requests();
  w.put_int64s("sim.ints", {record_pending_ ? 1 : 0, u.damping_mode ? 1 : 0, u.turning_mode,
                            u.inclined_thrust_maximisation ? 1 : 0, u.tether0_cut ? 1 : 0,
                            static_cast<std::int64_t>(script_.delivered_count()),
                            static_cast<std::int64_t>(script_.fingerprint())});
  events_.save_checkpoint(w);
}

void BodiesSimulation::restore_checkpoint(const io::StateFileReader& r) {
  const std::vector<std::int64_t> ints = r.get_int64s("sim.ints", {7});
  if (static_cast<std::uint64_t>(ints[6]) != script_.fingerprint())
    throw io::StateFileError(
        io::StateFileError::Kind::kSignatureMismatch,
        "checkpoint '" + r.path() + "' was run with other events (eventfile, key) than now");
  record_pending_ = ints[0] != 0 && output_;
  io::UserRequestState& u = runner_->mutable_user_requests();
  u.damping_mode = ints[1] != 0;
  u.turning_mode = static_cast<std::int32_t>(ints[2]);
  u.inclined_thrust_maximisation = ints[3] != 0;
  u.tether0_cut = ints[4] != 0;
  script_.set_delivered_count(static_cast<std::size_t>(ints[5]));
  if (output_) output_->next_time_s = r.get_doubles("sim.next_output", {1})[0];
}

void BodiesSimulation::finish() {
  if (finished_) return;
  finished_ = true;
  write_pending_record();
  if (output_) output_->writer->close();
  if (!o_.dump.empty() && failure_status_ == 0) {
    runner_->dump_state(o_.dump);
    std::cout << "sim_node: state dumped to " << o_.dump << "\n";
  }
  runner_->close();  // flushes the files the script opened
}

void BodiesSimulation::print_summary(std::ostream& out) const {
  const BodiesEngine& eng = runner_->engine();
  out << "summary at t = " << exact_number_text(eng.time()) << " s after " << eng.steps_done()
      << " steps of the bodies engine\n";
  const Vec3 dv = eng.delta_v();
  out << "  delta-v        " << dv.norm() << " m/s  (" << dv.x() << ", " << dv.y() << ", " << dv.z()
      << ")\n";
  if (output_)
    out << "  records        " << output_->writer->records_written() << " in "
        << output_->writer->csv_path()
        << (output_->writer->netcdf_path().empty() ? "" : " " + output_->writer->netcdf_path())
        << "\n";
}

}  // namespace ves::app
