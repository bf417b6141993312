// Field-by-field conversion plain struct <-> generated IDL type (dds_convert.hpp).
#include "dds_convert.hpp"

#include <stdexcept>
#include <string>

namespace ves::dds {

namespace {

idl::Vector3 vec(const Vec3d& v) {
  idl::Vector3 out;
  out.x(v[0]);
  out.y(v[1]);
  out.z(v[2]);
  return out;
}
Vec3d vec(const idl::Vector3& v) {
  return {v.x(), v.y(), v.z()};
}

idl::TetherPolyline polyline(const Polyline& p) {
  idl::TetherPolyline out;
  out.points_m().reserve(p.size());
  for (const auto& point : p) out.points_m().push_back(vec(point));
  return out;
}
Polyline polyline(const idl::TetherPolyline& p) {
  Polyline out;
  out.reserve(p.points_m().size());
  for (const auto& point : p.points_m()) out.push_back(vec(point));
  return out;
}

// A flight state blob (field `where`): checked against kMaxFlightStateBytes before it is
// copied, so an oversized (hostile) sample is refused with an error instead of allocated again.
const std::vector<std::uint8_t>& checked_flight_state(const std::vector<std::uint8_t>& blob,
                                                      const char* where) {
  if (blob.size() > kMaxFlightStateBytes)
    throw std::invalid_argument(std::string("ves::dds: ") + where + " holds " +
                                std::to_string(blob.size()) + " bytes, more than the " +
                                std::to_string(kMaxFlightStateBytes) +
                                "-byte (16 MiB) limit of a flight state; refused");
  return blob;
}

}  // namespace

idl::Sensors to_idl(const SensorsData& in) {
  idl::Sensors out;
  out.run_id(in.run_id);
  out.tick(in.tick);
  out.time_s(in.time_s);
  out.tethers().reserve(in.tethers.size());
  for (const auto& t : in.tethers) {
    idl::TetherSensors o;
    o.tip_direction(vec(t.tip_direction));
    o.root_direction(vec(t.root_direction));
    o.root_tension_N(t.root_tension_N);
    o.potdrop_V(t.potdrop_V);
    o.reel_mode(t.reel_mode);
    o.outlet_length_m(t.outlet_length_m);
    o.remaining_length_m(t.remaining_length_m);
    o.reel_command_timeremain_s(t.reel_command_timeremain_s);
    o.extra_outlet_length_m(t.extra_outlet_length_m);
    o.extra_remaining_length_m(t.extra_remaining_length_m);
    out.tethers().push_back(o);
  }
  out.scpot_V(in.scpot_V);
  out.plasma_density_m3(in.plasma_density_m3);
  out.ion_density_m3(in.ion_density_m3);
  out.ion_velocity_m_s(vec(in.ion_velocity_m_s));
  out.damping_mode_requested(in.damping_mode_requested);
  out.turning_mode_requested(in.turning_mode_requested);
  out.inclined_thrust_maximisation_requested(in.inclined_thrust_maximisation_requested);
  out.tether0_cut(in.tether0_cut);
  out.flight_state_requested(in.flight_state_requested);
  return out;
}

SensorsData from_idl(const idl::Sensors& in) {
  SensorsData out;
  out.run_id = in.run_id();
  out.tick = in.tick();
  out.time_s = in.time_s();
  out.tethers.reserve(in.tethers().size());
  for (const auto& t : in.tethers()) {
    TetherSensorData o;
    o.tip_direction = vec(t.tip_direction());
    o.root_direction = vec(t.root_direction());
    o.root_tension_N = t.root_tension_N();
    o.potdrop_V = t.potdrop_V();
    o.reel_mode = t.reel_mode();
    o.outlet_length_m = t.outlet_length_m();
    o.remaining_length_m = t.remaining_length_m();
    o.reel_command_timeremain_s = t.reel_command_timeremain_s();
    o.extra_outlet_length_m = t.extra_outlet_length_m();
    o.extra_remaining_length_m = t.extra_remaining_length_m();
    out.tethers.push_back(o);
  }
  out.scpot_V = in.scpot_V();
  out.plasma_density_m3 = in.plasma_density_m3();
  out.ion_density_m3 = in.ion_density_m3();
  out.ion_velocity_m_s = vec(in.ion_velocity_m_s());
  out.damping_mode_requested = in.damping_mode_requested();
  out.turning_mode_requested = in.turning_mode_requested();
  out.inclined_thrust_maximisation_requested = in.inclined_thrust_maximisation_requested();
  out.tether0_cut = in.tether0_cut();
  out.flight_state_requested = in.flight_state_requested();
  return out;
}

idl::Actuators to_idl(const ActuatorsData& in) {
  idl::Actuators out;
  out.run_id(in.run_id);
  out.tick(in.tick);
  out.time_s(in.time_s);
  out.gun_set(in.gun_set);
  out.gun_current_A(in.gun_current_A);
  out.gun_voltage_V(in.gun_voltage_V);
  out.commands().reserve(in.commands.size());
  for (const auto& c : in.commands) {
    idl::Command o;
    o.kind(static_cast<idl::CommandKind>(static_cast<std::int32_t>(c.kind)));
    o.tether(c.tether);
    o.arg0(c.arg0);
    o.arg1(c.arg1);
    o.arg2(c.arg2);
    o.text(c.text);
    out.commands().push_back(o);
  }
  out.has_state_hook(in.has_state_hook);
  out.flight_state(checked_flight_state(in.flight_state, "Actuators.flight_state"));
  return out;
}

ActuatorsData from_idl(const idl::Actuators& in) {
  ActuatorsData out;
  out.run_id = in.run_id();
  out.tick = in.tick();
  out.time_s = in.time_s();
  out.gun_set = in.gun_set();
  out.gun_current_A = in.gun_current_A();
  out.gun_voltage_V = in.gun_voltage_V();
  out.commands.reserve(in.commands().size());
  for (const auto& c : in.commands()) {
    // An unknown kind (a newer or hostile peer) is dropped, never trusted.
    const auto kind = static_cast<std::int32_t>(c.kind());
    if (kind < 0 || kind >= kCommandKindCount) continue;
    CommandRecord o;
    o.kind = static_cast<CommandKind>(kind);
    o.tether = c.tether();
    o.arg0 = c.arg0();
    o.arg1 = c.arg1();
    o.arg2 = c.arg2();
    o.text = c.text().substr(0, kMaxMessageBytes);
    out.commands.push_back(std::move(o));
  }
  out.has_state_hook = in.has_state_hook();
  out.flight_state = checked_flight_state(in.flight_state(), "Actuators.flight_state");
  return out;
}

idl::HardwareLimits to_idl(const HardwareLimitsData& in) {
  idl::HardwareLimits out;
  out.gun_maxcurrent_A(in.gun_maxcurrent_A);
  out.gun_maxvoltage_V(in.gun_maxvoltage_V);
  out.gun_perveance_A_V1_5(in.gun_perveance_A_V1_5);
  out.gun_maxpower_W(in.gun_maxpower_W);
  out.max_resistance_Ohm(in.max_resistance_Ohm);
  out.reel_minspeed_m_s(in.reel_minspeed_m_s);
  out.reel_maxspeed_m_s(in.reel_maxspeed_m_s);
  out.reel_maxacc_m_s2(in.reel_maxacc_m_s2);
  out.nw(in.nw);
  out.dt_flightalgo_s(in.dt_flightalgo_s);
  out.extratethers(in.extratethers);
  out.auxtethers(in.auxtethers);
  out.run_id(in.run_id);
  out.restore_flight_state(
      checked_flight_state(in.restore_flight_state, "HardwareLimits.restore_flight_state"));
  return out;
}

HardwareLimitsData from_idl(const idl::HardwareLimits& in) {
  HardwareLimitsData out;
  out.gun_maxcurrent_A = in.gun_maxcurrent_A();
  out.gun_maxvoltage_V = in.gun_maxvoltage_V();
  out.gun_perveance_A_V1_5 = in.gun_perveance_A_V1_5();
  out.gun_maxpower_W = in.gun_maxpower_W();
  out.max_resistance_Ohm = in.max_resistance_Ohm();
  out.reel_minspeed_m_s = in.reel_minspeed_m_s();
  out.reel_maxspeed_m_s = in.reel_maxspeed_m_s();
  out.reel_maxacc_m_s2 = in.reel_maxacc_m_s2();
  out.nw = in.nw();
  out.dt_flightalgo_s = in.dt_flightalgo_s();
  out.extratethers = in.extratethers();
  out.auxtethers = in.auxtethers();
  out.run_id = in.run_id();
  out.restore_flight_state =
      checked_flight_state(in.restore_flight_state(), "HardwareLimits.restore_flight_state");
  return out;
}

idl::Scene to_idl(const SceneData& in) {
  idl::Scene out;
  out.tick(in.tick);
  out.time_s(in.time_s);
  out.spin_period_s(in.spin_period_s);
  for (const auto& p : in.tethers) out.tethers().push_back(polyline(p));
  for (const auto& r : in.remote_units_m) out.remote_units_m().push_back(vec(r));
  for (const auto& p : in.auxtethers) out.auxtethers().push_back(polyline(p));
  for (const auto& p : in.extratethers) out.extratethers().push_back(polyline(p));
  out.spacecraft_m(vec(in.spacecraft_m));
  out.wind_direction(vec(in.wind_direction));
  out.delta_v_m_s(vec(in.delta_v_m_s));
  out.gun_voltage_V(in.gun_voltage_V);
  out.potdrops_V(in.potdrops_V);
  out.info(in.info);
  out.message(in.message);
  out.window_title(in.window_title);
  out.rcamera_m(in.rcamera_m);
  out.solar_wind_epoch_s(in.solar_wind_epoch_s);
  out.record_frames(in.record_frames);
  out.fog(in.fog);
  for (const auto& s : in.solar_wind_history) {
    idl::SolarWindSample o;
    o.time_s(s.time_s);
    o.density_m3(s.density_m3);
    o.speed_m_s(s.speed_m_s);
    o.filled(s.filled);
    out.solar_wind_history().push_back(o);
  }
  for (const auto& s : in.thrust_history) {
    idl::ThrustSample o;
    o.time_s(s.time_s);
    o.thrust_N(s.thrust_N);
    o.gun_voltage_V(s.gun_voltage_V);
    out.thrust_history().push_back(o);
  }
  for (const auto& b : in.bodies) {
    idl::SceneBody o;
    o.type(b.type);
    o.position_m(vec(b.position_m));
    o.size_m(vec(b.size_m));
    o.colour_rgb(vec(b.colour_rgb));
    o.attitude_q(b.attitude_q);
    out.bodies().push_back(o);
  }
  return out;
}

SceneData from_idl(const idl::Scene& in) {
  SceneData out;
  out.tick = in.tick();
  out.time_s = in.time_s();
  out.spin_period_s = in.spin_period_s();
  for (const auto& p : in.tethers()) out.tethers.push_back(polyline(p));
  for (const auto& r : in.remote_units_m()) out.remote_units_m.push_back(vec(r));
  for (const auto& p : in.auxtethers()) out.auxtethers.push_back(polyline(p));
  for (const auto& p : in.extratethers()) out.extratethers.push_back(polyline(p));
  out.spacecraft_m = vec(in.spacecraft_m());
  out.wind_direction = vec(in.wind_direction());
  out.delta_v_m_s = vec(in.delta_v_m_s());
  out.gun_voltage_V = in.gun_voltage_V();
  out.potdrops_V = in.potdrops_V();
  out.info = in.info();
  out.message = in.message();
  out.window_title = in.window_title();
  out.rcamera_m = in.rcamera_m();
  out.solar_wind_epoch_s = in.solar_wind_epoch_s();
  out.record_frames = in.record_frames();
  out.fog = in.fog();
  for (const auto& s : in.solar_wind_history())
    out.solar_wind_history.push_back({s.time_s(), s.density_m3(), s.speed_m_s(), s.filled()});
  for (const auto& s : in.thrust_history())
    out.thrust_history.push_back({s.time_s(), s.thrust_N(), s.gun_voltage_V()});
  for (const auto& b : in.bodies()) {
    SceneBodyData o;
    o.type = b.type();
    o.position_m = vec(b.position_m());
    o.size_m = vec(b.size_m());
    o.colour_rgb = vec(b.colour_rgb());
    o.attitude_q = b.attitude_q();
    out.bodies.push_back(o);
  }
  return out;
}

idl::UserRequest to_idl(const UserRequestData& in) {
  idl::UserRequest out;
  out.key(in.key);
  out.time_s(in.time_s);
  out.source(in.source);
  return out;
}
UserRequestData from_idl(const idl::UserRequest& in) {
  return {in.key(), in.time_s(), in.source()};
}

idl::Event to_idl(const EventData& in) {
  idl::Event out;
  out.time_s(in.time_s);
  out.kind(in.kind);
  out.text(in.text);
  return out;
}
EventData from_idl(const idl::Event& in) {
  return {in.time_s(), in.kind(), in.text()};
}

idl::Status to_idl(const StatusData& in) {
  idl::Status out;
  out.node(in.node);
  out.role(in.role);
  out.time_s(in.time_s);
  out.rate(in.rate);
  out.overruns(in.overruns);
  out.state(in.state);
  return out;
}
StatusData from_idl(const idl::Status& in) {
  return {in.node(), in.role(), in.time_s(), in.rate(), in.overruns(), in.state()};
}

}  // namespace ves::dds
