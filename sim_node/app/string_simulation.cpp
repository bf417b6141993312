#include "string_simulation.hpp"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>
#include <stdexcept>

#include "checkpoint.hpp"
#include "environment/solar_wind_epoch.hpp"
#include "environment/string_rig_environment.hpp"
#include "flight_commands.hpp"
#include "io/inertia_text.hpp"
#include "physics/common/number_text.hpp"
#include "run_solar_wind.hpp"
#include "string_rig_checkpoint.hpp"
#include "vesflight.h"

namespace ves::app {
namespace {

// The angle between a and b [deg]; NaN if either is zero.
double angle_deg(const Vec3& a, const Vec3& b) {
  const double na = a.norm(), nb = b.norm();
  if (!(na > 0.0) || !(nb > 0.0)) return std::numeric_limits<double>::quiet_NaN();
  return std::atan2(a.cross(b).norm(), a.dot(b)) * (180.0 / 3.14159265358979323846);
}

// The environment's solar wind as the string engine's wind provider.
class SolarWindProvider final : public WindProvider {
 public:
  explicit SolarWindProvider(std::shared_ptr<const SolarWind> wind) : wind_(std::move(wind)) {}
  WindSample sample(double time_s) const override {
    const SolarWindSample s = wind_->sample(time_s);
    WindSample out;
    out.density_m3 = s.density_m3;
    out.velocity_m_per_s = s.velocity_m_s;
    return out;
  }

 private:
  std::shared_ptr<const SolarWind> wind_;
};

Vec3d to_array(const Vec3& v) {
  return {v.x(), v.y(), v.z()};
}

constexpr std::size_t kThrustHistoryMax = 2048;  // samples kept for the viewer's upper panel

}  // namespace

StringRigParams string_rig_params(const io::SimOptions& o) {
  StringRigParams p = o;
  if (const std::string why = io::parse_inertia_tensor_text(o.sc_inertia_text, p.sc_inertia);
      !why.empty())
    throw std::invalid_argument("option sc_inertia = '" + o.sc_inertia_text +
                                "' is invalid: " + why);
  return p;
}

HardwareLimitsData hardware_limits(const io::SimOptions& o) {
  HardwareLimitsData l;  // every field set here, from the run's options
  l.gun_maxcurrent_A = o.gun_maxcurrent;
  l.gun_maxvoltage_V = o.gun_maxvoltage;
  l.gun_perveance_A_V1_5 = o.gun_perveance;
  l.gun_maxpower_W = o.gun_maxpower;
  l.max_resistance_Ohm = o.max_resistance;
  l.reel_minspeed_m_s = o.reel_minspeed;
  l.reel_maxspeed_m_s = o.reel_maxspeed;
  l.reel_maxacc_m_s2 = o.reel_maxacc;
  l.nw = o.Nw;
  l.dt_flightalgo_s = o.dt_flightalgo;
  l.extratethers = o.extratethers;
  l.auxtethers = o.auxtethers;
  return l;
}

StringSimulation::StringSimulation(const io::SimOptions& options, bool write_outputs,
                                   const io::StateFileReader* restore)
    : options_(options),
      limits_(hardware_limits(options)),
      noise_rng_(static_cast<std::uint64_t>(options.seed) ^ 0x5eed5e45021ull),
      flight_codes_(options.Nw) {
  wind_ = make_solar_wind(run_solar_wind_options(options));

  // Deep space unless gravitygradient puts the rig on a circular orbit (gradient and shadow).
  rig_ = std::make_unique<StringRig>(
      string_rig_params(options), std::make_shared<SolarWindProvider>(wind_),
      make_planet_environment(options.gravitygradient, options.gravitygradient_alt));

  // A missing default event file is fine; a named one must exist (io/event_script).
  script_ = io::with_events(
      io::load_event_script(options.eventfile,
                            options.eventfile != io::find_option("eventfile")->default_text),
      io::parse_key_option(options.key));
  script_.check_tether_indices(options.Nw);
  fault_effects_ = std::make_unique<StringFaultEffects>(
      *rig_, [this](const std::string& kind, const std::string& text, const std::string& source) {
        record_event(kind, text, source);
      });
  for (const io::Event& e : script_.events()) {
    if (e.kind != io::EventKind::kFault) continue;
    const std::string why = fault_effects_->check(e.fault);
    if (!why.empty())
      throw io::EventScriptError(e.file, e.line, "fault " + e.fault.command_text() + ": " + why);
  }

  if (write_outputs) {
    const int nw = options.Nw;
    const auto per = [nw](std::string name, std::string units, std::string long_name) {
      return io::TimeSeriesColumn{std::move(name), std::move(units), std::move(long_name),
                                  static_cast<std::size_t>(nw), "tether"};
    };
    const auto scalar = [](std::string name, std::string units, std::string long_name) {
      return io::TimeSeriesColumn{std::move(name), std::move(units), std::move(long_name), 0,
                                  "tether"};
    };
    std::vector<io::TimeSeriesColumn> cols = {
        scalar("delta_v_x", "m/s", "accumulated delta-v x in the Sun-spacecraft frame"),
        scalar("delta_v_y", "m/s", "accumulated delta-v y"),
        scalar("delta_v_z", "m/s", "accumulated delta-v z"),
        scalar("thrust_x", "N", "thrust of E-sail + thrusters + additional force x"),
        scalar("thrust_y", "N", "thrust y"),
        scalar("thrust_z", "N", "thrust z"),
        scalar("spin_period", "s", "duration of the last completed rig revolution"),
        scalar("spin_rate", "rad/s", "instantaneous spin rate of the rig"),
        scalar("spin_axis_x", "1", "spin axis: unit angular momentum about the centre of mass x"),
        scalar("spin_axis_y", "1", "spin axis y"),
        scalar("spin_axis_z", "1", "spin axis z"),
        scalar("sail_angle", "deg", "angle between the spin axis and the solar wind velocity"),
        scalar("thrust_angle", "deg", "angle between the thrust and the solar wind velocity"),
        scalar("sw_density", "m-3", "solar wind proton density at the spacecraft"),
        scalar("sw_vx", "m/s", "solar wind velocity x"),
        scalar("sw_vy", "m/s", "solar wind velocity y"),
        scalar("sw_vz", "m/s", "solar wind velocity z"),
        scalar("sw_filled", "1", "1 where the solar wind value is gap-filled or synthetic"),
        scalar("gun_current", "A", "electron gun beam current (as set; faults included)"),
        scalar("gun_voltage", "V", "electron gun beam voltage (as set; faults included)"),
        scalar("sc_potential", "V", "spacecraft potential from the charge balance"),
        scalar("plasma_density", "m-3", "plasma density used by the electric model"),
        scalar("sc_q_s", "1", "spacecraft attitude quaternion  scalar part from body to frame"),
        scalar("sc_q_x", "1", "spacecraft attitude quaternion x"),
        scalar("sc_q_y", "1", "spacecraft attitude quaternion y"),
        scalar("sc_q_z", "1", "spacecraft attitude quaternion z"),
        scalar("sc_omega_x", "rad/s", "spacecraft angular velocity x"),
        scalar("sc_omega_y", "rad/s", "spacecraft angular velocity y"),
        scalar("sc_omega_z", "rad/s", "spacecraft angular velocity z"),
        per("root_tension", "N", "tension at the tether root"),
        per("tip_tension", "N", "tension at the tether tip"),
        per("tip_x", "m", "Remote Unit position relative to the spacecraft x"),
        per("tip_y", "m", "Remote Unit position relative to the spacecraft y"),
        per("tip_z", "m", "Remote Unit position relative to the spacecraft z"),
        per("reel_outlet", "m", "deployed tether length"),
        per("reel_speed", "m/s", "reel outlet speed"),
        per("reel_mode", "1",
            "reel mode of Table 2: 1 steady 2 moving 3 speed command 4 length command"),
        per("potentiometer", "Ohm", "potentiometer resistance in effect (inf: open fault)"),
        per("potdrop", "V", "potential drop over the potentiometer"),
        per("tether_current", "A", "electron current collected by the tether at its root"),
        per("temperature_mean", "K", "mean wire temperature of the tether"),
        per("temperature_min", "K", "lowest wire temperature of the tether"),
        per("temperature_max", "K", "highest wire temperature of the tether"),
    };
    io::TimeSeriesOptions to;
    to.base_path = options.output;
    to.format = io::parse_output_format(options.output_format);
    to.flush_every = options.output_flush_every;
    to.title = "vesvision string engine run";
    to.attributes = {{"engine", "string"},
                     {"frame", "Sun-spacecraft: +x anti-sunward, +z ecliptic north"},
                     {"solar_wind", wind_->description()}};
    if (restore) to.resume = get_output_position(*restore);
    writer_ = std::make_unique<io::TimeSeriesWriter>(to, cols);
    events_ = EventLog(options.output + ".events.csv", restore);
  }
  if (restore) restore_checkpoint(*restore);
}

std::string StringSimulation::banner() const {
  const io::SimOptions& o = options_;
  return "sim_node: string engine, " + std::to_string(o.Nw) + " tethers x " + std::to_string(o.Np) +
         " points, L0init " + exact_number_text(o.L0init) + " m, pacing " + o.pacing + ", tmax " +
         (o.tmax < 0 ? std::string("infinite") : exact_number_text(o.tmax) + " s") +
         "\nsim_node: solar wind: " + wind_->description() + "\n";
}

void StringSimulation::save_checkpoint(io::StateFileWriter& w) {
  io::TimeSeriesResume out;
  if (writer_) out = writer_->resume_point();
  put_output_position(w, out);
  w.put_doubles("sim.output_times", {next_output_s_, last_record_s_});
  events_.save_checkpoint(w);
  w.put_int64s("sim.ints",
               {static_cast<std::int64_t>(records_), record_pending_ ? 1 : 0, clamped_commands_,
                requests_.damping_mode ? 1 : 0, requests_.turning_mode,
                requests_.inclined_thrust_maximisation ? 1 : 0, requests_.tether0_cut ? 1 : 0,
                static_cast<std::int64_t>(script_.delivered_count()),
                static_cast<std::int64_t>(script_.fingerprint())});
  w.put_string("sim.message", message_);
  std::ostringstream rng;
  rng << noise_rng_ << "\n" << normal_;
  w.put_string("sim.noise_rng", rng.str());
  w.put_int64s("sim.flight_codes", std::vector<std::int64_t>(flight_codes_.last_code.begin(),
                                                             flight_codes_.last_code.end()));
  std::vector<double> history;
  for (const ThrustSampleData& t : thrust_history_)
    history.insert(history.end(), {t.time_s, t.thrust_N, t.gun_voltage_V});
  w.put_doubles("sim.thrust_history", history, {thrust_history_.size(), 3});
  w.put_string("sim.solar_wind", wind_->description());
  put_rig_state(w, rig_->state());
  faults_.save_checkpoint(w);
  fault_effects_->save_checkpoint(w);
}

void StringSimulation::restore_checkpoint(const io::StateFileReader& r) {
  using Kind = io::StateFileError::Kind;
  const std::string wind = r.get_string("sim.solar_wind");
  if (wind != wind_->description())
    throw io::StateFileError(Kind::kSignatureMismatch,
                             "checkpoint '" + r.path() + "' was run with the solar wind \"" + wind +
                                 "\", this run has \"" + wind_->description() + "\"");
  const std::vector<std::int64_t> ints = r.get_int64s("sim.ints", {9});
  if (static_cast<std::uint64_t>(ints[8]) != script_.fingerprint())
    throw io::StateFileError(Kind::kSignatureMismatch, "checkpoint '" + r.path() +
                                                           "' was run with another event script "
                                                           "than '" +
                                                           options_.eventfile + "' holds now");
  StringRigState state = rig_->state();
  get_rig_state(r, state);
  rig_->restore_state(state);
  faults_.restore_checkpoint(r);
  fault_effects_->restore_checkpoint(r);
  fault_effects_->restore_active_faults(faults_.active());
  const std::vector<double> times = r.get_doubles("sim.output_times", {2});
  next_output_s_ = times[0];
  last_record_s_ = times[1];
  records_ = static_cast<std::size_t>(ints[0]);
  record_pending_ = ints[1] != 0;
  clamped_commands_ = static_cast<int>(ints[2]);
  requests_.damping_mode = ints[3] != 0;
  requests_.turning_mode = static_cast<std::int32_t>(ints[4]);
  requests_.inclined_thrust_maximisation = ints[5] != 0;
  requests_.tether0_cut = ints[6] != 0;
  script_.set_delivered_count(static_cast<std::size_t>(ints[7]));
  message_ = r.get_string("sim.message");
  std::istringstream rng(r.get_string("sim.noise_rng"));
  rng >> noise_rng_ >> normal_;
  if (!rng)
    throw io::StateFileError(Kind::kCorrupt,
                             "checkpoint '" + r.path() + "': sim.noise_rng is not a random state");
  const std::vector<std::int64_t> codes =
      r.get_int64s("sim.flight_codes", {flight_codes_.last_code.size()});
  flight_codes_.last_code.assign(codes.begin(), codes.end());
  const std::vector<double> history = r.get_doubles("sim.thrust_history");
  thrust_history_.clear();
  for (std::size_t i = 0; i + 2 < history.size(); i += 3)
    thrust_history_.push_back({history[i], history[i + 1], history[i + 2]});
}

double StringSimulation::noisy(double value, double rel) {
  if (options_.sensor_noise <= 0.0 || !std::isfinite(value)) return value;
  return value * (1.0 + rel * normal_(noise_rng_));
}

Vec3d StringSimulation::noisy_direction(const Vec3& unit) {
  if (options_.sensor_noise <= 0.0) return to_array(unit);
  // Drawn x, y, z in this order (the order of function arguments is unspecified in C++).
  const double nx = normal_(noise_rng_);
  const double ny = normal_(noise_rng_);
  const double nz = normal_(noise_rng_);
  const Vec3 n = unit + options_.sensor_noise * Vec3(nx, ny, nz);
  return to_array(n.normalized());
}

SensorsData StringSimulation::sensors(std::uint64_t tick) {
  SensorsData s;
  s.tick = tick;
  s.time_s = rig_->get_time();
  const int nw = options_.Nw;
  s.tethers.resize(static_cast<std::size_t>(nw));
  for (int w = 0; w < nw; ++w) {
    TetherSensorData& t = s.tethers[static_cast<std::size_t>(w)];
    Vec3 u;
    // Camera system: unit vectors to the Remote Unit and along the root.
    if (rig_->get_tether_tip_direction(w, u) == 0) t.tip_direction = noisy_direction(u);
    if (rig_->get_tether_root_direction(w, u) == 0) t.root_direction = noisy_direction(u);
    t.root_tension_N = noisy(rig_->get_tension(w), options_.sensor_noise);
    t.potdrop_V = noisy(rig_->get_potdrop(w), options_.sensor_noise);
    t.reel_mode = rig_->get_reel_mode(w);
    // The reel encoder's reading: the truth plus the slip of reel_slip faults.
    const double slip_m = fault_effects_->reel_slip_m(w, s.time_s, faults_.active());
    t.outlet_length_m = rig_->get_tether_outlet_length(w) + slip_m;
    t.remaining_length_m = rig_->get_tether_remaining_length(w) - slip_m;
    t.reel_command_timeremain_s = rig_->get_reel_command_timeremain(w);
    if (options_.extratethers) {
      t.extra_outlet_length_m = rig_->get_extratether_outlet_length(w);
      t.extra_remaining_length_m = rig_->get_extratether_remaining_length(w);
    }
  }
  const SolarWindSample sw = wind_->sample(s.time_s);
  // Electron detector: plasma density and the spacecraft potential (the charge balance of the
  // circuits, StringRig::get_scpot).
  s.plasma_density_m3 = noisy(sw.density_m3, options_.sensor_noise);
  s.scpot_V = noisy(rig_->get_scpot(), options_.sensor_noise);
  // Ion detector: density and velocity in the Sun-spacecraft frame.
  s.ion_density_m3 = noisy(sw.density_m3, options_.sensor_noise);
  s.ion_velocity_m_s = {noisy(sw.velocity_m_s.x(), options_.sensor_noise),
                        noisy(sw.velocity_m_s.y(), options_.sensor_noise),
                        noisy(sw.velocity_m_s.z(), options_.sensor_noise)};
  s.damping_mode_requested = requests_.damping_mode;
  s.turning_mode_requested = requests_.turning_mode;
  s.inclined_thrust_maximisation_requested = requests_.inclined_thrust_maximisation;
  s.tether0_cut = requests_.tether0_cut || rig_->tether_cut(0);  // a key, an event or a fault
  return s;
}

int StringSimulation::apply(const ActuatorsData& a) {
  write_pending_record();
  const int nw = options_.Nw;
  // A clamp or rejection is an event (kind "clamped" / "rejected") when its code changes.
  const auto report = [this](int code, const std::string& what, const std::string& meaning) {
    record_event(code > 0 ? "clamped" : "rejected",
                 what + ": code " + std::to_string(code) + " " + meaning, "flight");
  };
  int clamped = 0;
  if (a.gun_set) {
    // The rig clamps to the gun limits with the same rules as the C API (Table 2 codes).
    double current_A = a.gun_current_A, voltage_V = a.gun_voltage_V;
    const int code = rig_->set_gun_CV(current_A, voltage_V);
    clamped += code != VES_OK;
    if (flight_codes_.changed_to(flight_codes_.slot(FlightCodeMemory::kGunSlot, -1, true), code)) {
      const std::string what = "set_gun_CV(I=" + significant_digits_text(a.gun_current_A, 9) +
                               " A, V=" + significant_digits_text(a.gun_voltage_V, 9) + " V)";
      report(code, what,
             code > 0 ? "clamped to the gun limits: I=" + significant_digits_text(current_A, 9) +
                            " A, V=" + significant_digits_text(voltage_V, 9) + " V were set"
                      : "rejected: NaN or infinite value, nothing was set");
    }
  }
  for (const CommandRecord& c : a.commands) {
    const std::string previous_message = message_;
    const RigAnswer answer = apply_to_rig(*rig_, nw, message_, c);
    // The algorithm's messages go to the events output too (each new text once).
    if (c.kind == CommandKind::kWriteMessage && message_ != previous_message)
      note_event("flight_message", message_, "flight algorithm");
    const int code = answer.code;
    clamped += code != VES_OK;
    const int kind_slot =
        known_kind(c.kind) ? static_cast<int>(c.kind) : FlightCodeMemory::kUnknownKindSlot;
    if (!flight_codes_.changed_to(flight_codes_.slot(kind_slot, c.tether, is_global(c.kind)), code))
      continue;
    std::string meaning;
    if (answer.sim_note.empty())
      meaning = code_meaning(c, code, nw);
    else if (answer.rig_clamped)
      meaning = code_meaning(c, code, nw) + "; " + answer.sim_note;
    else
      meaning = (code > 0 ? "clamped: " : "rejected: ") + answer.sim_note;
    report(code, command_text(c), meaning);
  }
  clamped_commands_ += clamped;
  return clamped;
}

void StringSimulation::record_event(const std::string& kind, const std::string& text,
                                    const std::string& source) {
  events_.record(rig_->get_time(), kind, text, source);
}

void StringSimulation::note_event(const std::string& kind, const std::string& text,
                                  const std::string& source) {
  record_event(kind, text, source);
}

std::vector<EventData> StringSimulation::take_events() {
  return events_.take();
}

bool StringSimulation::handle_key(const std::string& key, const std::string& source) {
  write_pending_record();
  const io::UserRequestState before = requests_;
  const io::KeyBinding* b = io::apply_key(key, requests_);
  // The answer viewers wait for: kind key_handled / key_unhandled, text exactly the key.
  if (b == nullptr) {
    record_event("key_unhandled", key, source);
    return false;
  }
  record_event("key_handled", key, source);
  record_event("request", std::string(b->description), source);
  if (requests_.tether0_cut && !before.tether0_cut && rig_->cut_tether(0) == 0)
    record_event("tether_cut", "tether 0 cut at its root", source);
  return true;
}

void StringSimulation::apply_command_event(const io::Event& e) {
  // Scripted commands go through the same clamping path as a flight algorithm's.
  bool gun = false;  // set_gun_CV(value[0] A, value[1] V) instead of a command record
  CommandRecord c;
  c.tether = e.tether;
  c.arg0 = e.value[0];
  c.arg1 = e.value[1];
  c.arg2 = e.value[2];
  switch (e.kind) {
    case io::EventKind::kReelSpeed:
      c.kind = CommandKind::kReelSpeed;
      break;
    case io::EventKind::kAuxReelSpeed:
      c.kind = CommandKind::kAuxReelSpeed;
      break;
    case io::EventKind::kExtraReelSpeed:
      c.kind = CommandKind::kExtraReelSpeed;
      break;
    case io::EventKind::kChangeLength:
      c.kind = CommandKind::kChangeTetherLength;
      break;
    case io::EventKind::kChangeExtraLength:
      c.kind = CommandKind::kChangeExtratetherLength;
      break;
    case io::EventKind::kResistance:
      c.kind = CommandKind::kResistance;
      break;
    case io::EventKind::kThrustScalar:
      c.kind = CommandKind::kThrustScalar;
      break;
    case io::EventKind::kThrustVector:
      c.kind = CommandKind::kThrustVector;
      break;
    case io::EventKind::kAdditionalForce:
      c.kind = CommandKind::kAdditionalForce;
      break;
    case io::EventKind::kMessage:
      c.kind = CommandKind::kWriteMessage;
      c.text = e.text;
      break;
    case io::EventKind::kGun:
      gun = true;
      break;
    default:
      return;
  }
  // The same clamping path as a flight algorithm's commands (apply()), but a scripted command
  // always gets its own event below instead of the once-per-change flight events.
  int code = command_code::kOk;
  if (gun) {
    double current_A = e.value[0], voltage_V = e.value[1];
    code = rig_->set_gun_CV(current_A, voltage_V);
  } else {
    code = apply_to_rig(*rig_, options_.Nw, message_, c).code;
  }
  clamped_commands_ += code != command_code::kOk;
  if (code != command_code::kOk)
    record_event("clamped", e.command_text() + ": clamped or rejected by the hardware limits",
                 e.where());
}

bool StringSimulation::handle_due_events(double t_s) {
  bool go_on = true;
  // Faults whose duration is over clear first, then the script's events of this tick.
  if (faults_.next_clear_s() <= t_s) {
    write_pending_record();
    faults_.clear_due(rig_->get_time(), *fault_effects_, events_);
  }
  if (std::any_of(faults_.active().begin(), faults_.active().end(), [](const ActiveFault& a) {
        return a.fault.kind == io::FaultKind::kTetherStrandBreak;
      })) {
    write_pending_record();  // an overload may cut a tether now
    fault_effects_->check_overloads(faults_.active());
  }
  const io::EventScript::Range due = script_.pop_due(t_s);
  if (!due.empty()) write_pending_record();
  for (const io::Event& e : due) {
    record_event("script", e.command_text(), e.where());
    switch (e.kind) {
      case io::EventKind::kKey:
        handle_key(e.text, e.where());
        break;
      case io::EventKind::kCutTether: {
        // The root cut of the fault catalogue: `cut_tether W` is `fault tether_cut W 0`.
        io::Fault cut;
        cut.kind = io::FaultKind::kTetherCut;
        cut.target[0] = e.tether;
        faults_.start(cut, rig_->get_time(), e.where(), *fault_effects_, events_);
        break;
      }
      case io::EventKind::kFault:
        faults_.start(e.fault, rig_->get_time(), e.where(), *fault_effects_, events_);
        break;
      case io::EventKind::kStop:
        go_on = false;
        break;
      default:
        if (!io::apply_request_event(e, requests_)) apply_command_event(e);
        break;
    }
  }
  return go_on;
}

void StringSimulation::write_record() {
  if (!writer_) return;
  const double t = rig_->get_time();
  if (t <= last_record_s_) return;
  const RigObservables ob = rig_->observables();
  io::TimeSeriesWriter& w = *writer_;
  const auto set3 = [&w](const char* base, const Vec3& v) {
    const std::string b(base);
    w.set(w.column(b + "_x"), v.x());
    w.set(w.column(b + "_y"), v.y());
    w.set(w.column(b + "_z"), v.z());
  };
  set3("delta_v", ob.delta_v_m_per_s);
  set3("thrust", ob.thrust_N);
  w.set(w.column("spin_period"), ob.spin_period_s);
  w.set(w.column("spin_rate"), ob.spin_rate_rad_per_s);
  const SolarWindSample sw = wind_->sample(t);
  const Vec3 spin_axis = rig_->angular_momentum_cm().normalized();
  set3("spin_axis", spin_axis);
  w.set(w.column("sail_angle"), angle_deg(spin_axis, sw.velocity_m_s));
  // No direction for a thrust below 1 nN (the gun off: round-off only).
  w.set(w.column("thrust_angle"), ob.thrust_N.norm() >= 1e-9
                                      ? angle_deg(ob.thrust_N, sw.velocity_m_s)
                                      : std::numeric_limits<double>::quiet_NaN());
  w.set(w.column("sw_density"), sw.density_m3);
  w.set(w.column("sw_vx"), sw.velocity_m_s.x());
  w.set(w.column("sw_vy"), sw.velocity_m_s.y());
  w.set(w.column("sw_vz"), sw.velocity_m_s.z());
  w.set(w.column("sw_filled"), sw.filled ? 1.0 : 0.0);
  w.set(w.column("gun_current"), ob.gun_current_A);
  w.set(w.column("gun_voltage"), ob.gun_voltage_V);
  w.set(w.column("sc_potential"), ob.sc_potential_V);
  w.set(w.column("plasma_density"), ob.plasma_density_m3);
  w.set(w.column("sc_q_s"), ob.sc_attitude.w());
  w.set(w.column("sc_q_x"), ob.sc_attitude.x());
  w.set(w.column("sc_q_y"), ob.sc_attitude.y());
  w.set(w.column("sc_q_z"), ob.sc_attitude.z());
  w.set(w.column("sc_omega_x"), ob.sc_omega_rad_per_s.x());
  w.set(w.column("sc_omega_y"), ob.sc_omega_rad_per_s.y());
  w.set(w.column("sc_omega_z"), ob.sc_omega_rad_per_s.z());
  const std::size_t nw = static_cast<std::size_t>(options_.Nw);
  std::vector<double> buf(nw);
  w.set(w.column("root_tension"), ob.root_tension_N);
  w.set(w.column("tip_tension"), ob.tip_tension_N);
  for (int axis = 0; axis < 3; ++axis) {
    for (std::size_t i = 0; i < nw; ++i) buf[i] = ob.tip_position_m[i][axis];
    w.set(w.column(std::string("tip_") + "xyz"[axis]), buf);
  }
  w.set(w.column("reel_outlet"),
        std::vector<double>(ob.reel_outlet_m.begin(), ob.reel_outlet_m.begin() + long(nw)));
  w.set(w.column("reel_speed"), std::vector<double>(ob.reel_speed_m_per_s.begin(),
                                                    ob.reel_speed_m_per_s.begin() + long(nw)));
  for (std::size_t i = 0; i < nw; ++i) buf[i] = ob.reel_mode[i];
  w.set(w.column("reel_mode"), buf);
  for (std::size_t i = 0; i < nw; ++i) buf[i] = rig_->effective_resistance(static_cast<int>(i));
  w.set(w.column("potentiometer"), buf);
  w.set(w.column("potdrop"), ob.potdrop_V);
  w.set(w.column("tether_current"), ob.tether_current_A);
  w.set(w.column("temperature_mean"), ob.temperature_mean_K);
  w.set(w.column("temperature_min"), ob.temperature_min_K);
  w.set(w.column("temperature_max"), ob.temperature_max_K);
  w.write_record(t);
  last_record_s_ = t;
  ++records_;

  ThrustSampleData ts;
  ts.time_s = t;
  ts.thrust_N = ob.thrust_N.norm();
  ts.gun_voltage_V = ob.gun_voltage_V;
  thrust_history_.push_back(ts);
  if (thrust_history_.size() > kThrustHistoryMax) thrust_history_.pop_front();
}

void StringSimulation::advance_to(double t_end_s) {
  write_pending_record();
  // Output records fall exactly on multiples of dt_output: the rig is advanced to each one.
  if (records_ == 0) write_record();
  while (true) {
    const double t = rig_->get_time();
    if (next_output_s_ <= t) {
      next_output_s_ = (std::floor(t / options_.dt_output + 1e-9) + 1.0) * options_.dt_output;
    }
    const double target = std::min(t_end_s, next_output_s_);
    if (target > t) rig_->advance_to(target);
    const bool at_end = rig_->get_time() >= t_end_s;
    if (rig_->get_time() >= next_output_s_ * (1.0 - 1e-12)) {
      if (at_end)
        record_pending_ = true;  // nothing changes the state before the caller writes it
      else
        write_record();
    }
    if (at_end) break;
  }
}

void StringSimulation::write_pending_record() {
  if (!record_pending_) return;
  record_pending_ = false;
  write_record();
}

SceneData StringSimulation::scene(std::uint64_t tick) {
  SceneData sc;
  sc.tick = tick;
  sc.time_s = rig_->get_time();
  const RigObservables ob = rig_->observables();
  sc.spin_period_s = ob.spin_period_s;
  const Vec3 origin = rig_->point_position(0);
  sc.spacecraft_m = {0, 0, 0};
  for (int s = 0; s < rig_->string_count(); ++s) {
    const StringInfo& info = rig_->string_info(s);
    Polyline line;
    line.reserve(static_cast<std::size_t>(info.n_nodes));
    for (int k = 0; k < info.n_nodes; ++k)  // node 0 is the root (xi = 1), the last the tip
      line.push_back(to_array(rig_->node_position(s, k) - origin));
    if (info.kind == StringKind::kMain)
      sc.tethers.push_back(std::move(line));
    else if (info.kind == StringKind::kAux)
      sc.auxtethers.push_back(std::move(line));
    else
      sc.extratethers.push_back(std::move(line));
  }
  for (int w = 0; w < options_.Nw; ++w)
    sc.remote_units_m.push_back(to_array(rig_->point_position(1 + w) - origin));
  const SolarWindSample sw = wind_->sample(sc.time_s);
  sc.wind_direction =
      to_array(sw.velocity_m_s.norm() > 0 ? sw.velocity_m_s.normalized() : Vec3::UnitX());
  sc.delta_v_m_s = to_array(ob.delta_v_m_per_s);
  sc.gun_voltage_V = ob.gun_voltage_V;
  sc.potdrops_V = ob.potdrop_V;
  sc.info = wind_->description();
  sc.window_title = "Virtual Electric Sail";
  // The date of the wind only when it is real (OMNI) data; 0 tells viewers it has none.
  sc.solar_wind_epoch_s =
      options_.realsw
          ? 60.0 * static_cast<double>(solar_wind_start_minute(options_.yyyymmdd, options_.hhmm))
          : 0.0;
  sc.message = message_;
  sc.record_frames = options_.record_frames;  // for viewers (docs/viewer.md)
  sc.fog = options_.fog;
  // Solar wind history: +-3 h around now at 1-min resolution (the viewer's bottom panel).
  const double span_s = 3 * 3600.0;
  for (double t = std::max(0.0, sc.time_s - span_s); t <= sc.time_s + span_s; t += 60.0) {
    const SolarWindSample s = wind_->sample(t);
    sc.solar_wind_history.push_back({t, s.density_m3, s.velocity_m_s.norm(), s.filled});
  }
  sc.thrust_history.assign(thrust_history_.begin(), thrust_history_.end());
  return sc;
}

void StringSimulation::finish() {
  write_pending_record();
  write_record();
  if (writer_) writer_->close();
}

std::string StringSimulation::output_files() const {
  if (!writer_) return "";
  std::string s = writer_->csv_path();
  const std::string nc = writer_->netcdf_path();
  if (!nc.empty()) s += (s.empty() ? "" : ", ") + nc;
  return s;
}

void StringSimulation::print_summary(std::ostream& out) const {
  const RigObservables ob = rig_->observables();
  double tmin = 1e300, tmax = 0, tsum = 0;
  int n = 0;
  for (double T : ob.root_tension_N) {
    if (!std::isfinite(T)) continue;
    tmin = std::min(tmin, T);
    tmax = std::max(tmax, T);
    tsum += T;
    ++n;
  }
  std::ostringstream s;
  s << std::setprecision(5);
  s << "summary at t = " << ob.time_s << " s (" << ob.time_s / 3600.0 << " h)\n";
  s << "  delta-v        " << ob.delta_v_m_per_s.norm() << " m/s  (" << ob.delta_v_m_per_s.x()
    << ", " << ob.delta_v_m_per_s.y() << ", " << ob.delta_v_m_per_s.z() << ")\n";
  s << "  thrust         " << ob.thrust_N.norm() * 1e3 << " mN  (" << ob.thrust_N.x() * 1e3 << ", "
    << ob.thrust_N.y() * 1e3 << ", " << ob.thrust_N.z() * 1e3 << ")\n";
  s << "  spin period    " << ob.spin_period_s << " s (target " << options_.spinperiod << " s)\n";
  if (n > 0)
    s << "  root tension   mean " << tsum / n * 1e3 << " mN, min " << tmin * 1e3 << " mN, max "
      << tmax * 1e3 << " mN over " << n << " tethers\n";
  s << "  solar wind     " << wind_->description() << "\n";
  s << "  records        " << records_;
  const std::string files = output_files();
  if (!files.empty()) s << " in " << files;
  s << "\n";
  if (clamped_commands_ > 0)
    s << "  commands clamped or rejected by the hardware limits: " << clamped_commands_ << "\n";
  out << s.str();
}

}  // namespace ves::app
