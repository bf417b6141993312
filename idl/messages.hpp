// Plain C++ mirrors of the DDS topic types in idl/vesvision.idl.
//
// These structs carry no DDS types, so the physics server (sim_node/app), the flight C API and
// its in-process backend can exchange data without Fast DDS; idl/dds_convert.hpp converts them
// to and from the generated types. Units and frames are those of vesvision.idl (Sun-spacecraft
// frame, SI units).
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace ves {

using Vec3d = std::array<double, 3>;  // x, y, z in the Sun-spacecraft frame

// Reel modes of Table 2 (set_reel_speed / change_tether_length).
enum ReelModeCode : std::int32_t {
  kReelSteady = 1,        // steady, waiting for command
  kReelMoving = 2,        // moving at constant speed, waiting for command
  kReelSpeedChange = 3,   // executing a speed change command
  kReelLengthChange = 4,  // executing a length change command
};

// The virtual sensors of one main tether.
struct TetherSensorData {
  Vec3d tip_direction{0, 0, 0};          // unit vector spacecraft -> Remote Unit [-]
  Vec3d root_direction{0, 0, 0};         // unit vector along the tether root [-]
  double root_tension_N = 0;             // [N]
  double potdrop_V = 0;                  // potential drop over the control resistor [V]
  std::int32_t reel_mode = kReelSteady;  // ReelModeCode
  double outlet_length_m = 0;            // deployed length [m]
  double remaining_length_m = 0;         // left on the reel [m]
  double reel_command_timeremain_s = 0;  // time to finish a mode 3/4 command [s]
  double extra_outlet_length_m = 0;      // deployed extra tether [m]
  double extra_remaining_length_m = 0;   // extra tether on its reel [m]
};

// One Sensors sample, the input of flight_step() at tick k.
struct SensorsData {
  std::uint64_t run_id = 0;               // set by the DDS bridge; 0 in-process
  std::uint64_t tick = 0;                 // k, t_k = k * dt_flightalgo
  double time_s = 0;                      // [s]
  std::vector<TetherSensorData> tethers;  // Nw entries
  double scpot_V = 0;                     // electron detector: spacecraft potential [V]
  double plasma_density_m3 = 0;           // electron detector: plasma density [1/m^3]
  double ion_density_m3 = 0;              // ion detector: density [1/m^3]
  Vec3d ion_velocity_m_s{0, 0, 0};        // ion detector: velocity [m/s]
  bool damping_mode_requested = false;
  std::int32_t turning_mode_requested = 0;  // -2..+2
  bool inclined_thrust_maximisation_requested = false;
  bool tether0_cut = false;
  // The sim asks for the algorithm's state after this tick's step (ActuatorsData::flight_state).
  bool flight_state_requested = false;
};

// The kind of one command record (the C API call that made it).
enum class CommandKind : std::int32_t {
  kReelSpeed = 0,
  kAuxReelSpeed,
  kExtraReelSpeed,
  kChangeTetherLength,
  kChangeExtratetherLength,
  kResistance,
  kThrustScalar,
  kThrustVector,
  kAdditionalForce,
  kWriteMessage,
};
constexpr std::int32_t kCommandKindCount = 10;

// One C API call. Argument meaning per kind: see vesvision.idl (Command).
struct CommandRecord {
  CommandKind kind = CommandKind::kReelSpeed;
  std::int32_t tether = -1;  // w, or -1 for global commands
  double arg0 = 0;
  double arg1 = 0;
  double arg2 = 0;
  std::string text;  // kWriteMessage only (at most kMaxMessageBytes)
  bool operator==(const CommandRecord& o) const {
    return kind == o.kind && tether == o.tether && arg0 == o.arg0 && arg1 == o.arg1 &&
           arg2 == o.arg2 && text == o.text;
  }
};
constexpr std::size_t kMaxMessageBytes = 255;

// Largest flight state blob (FlightRunner::save_state) a program accepts or sends [bytes]:
// 16 MiB; a larger one is refused with an error rather than allocated.
constexpr std::size_t kMaxFlightStateBytes = std::size_t{16} << 20;

// The answer of the flight algorithm to Sensors{k}.
struct ActuatorsData {
  std::uint64_t run_id = 0;             // run_id of the Sensors answered (DDS bridge)
  std::uint64_t tick = 0;               // k answered
  double time_s = 0;                    // t_k [s]
  bool gun_set = false;                 // set_gun_CV was called (last call wins)
  double gun_current_A = 0;             // [A]
  double gun_voltage_V = 0;             // [V]
  std::vector<CommandRecord> commands;  // in call order
  // The algorithm has the state hook (vesflight.h flight_state_*); always filled by the runner.
  bool has_state_hook = false;
  // FlightRunner::save_state() after this tick's step if SensorsData::flight_state_requested
  // and the algorithm has the hook, else empty.
  std::vector<std::uint8_t> flight_state;
  // Same commands for the same tick (run_id, a transport detail, is not compared, nor the
  // state fields, which are not commands).
  bool operator==(const ActuatorsData& o) const {
    return tick == o.tick && time_s == o.time_s && gun_set == o.gun_set &&
           gun_current_A == o.gun_current_A && gun_voltage_V == o.gun_voltage_V &&
           commands == o.commands;
  }
  void clear() {
    run_id = 0;
    tick = 0;
    time_s = 0;
    gun_set = false;
    gun_current_A = 0;
    gun_voltage_V = 0;
    commands.clear();
    has_state_hook = false;
    flight_state.clear();
  }
};

// Hardware limits of a run, as the sim announces them (HardwareLimits topic). No defaults here:
// sim_node sets every field from the run's options (app::hardware_limits, the options of the
// same names in seed Table 1), and a flight node waits for that sample; a default-constructed
// value is all zero ("nothing allowed").
struct HardwareLimitsData {
  double gun_maxcurrent_A = 0;      // [A] gun_maxcurrent
  double gun_maxvoltage_V = 0;      // [V] gun_maxvoltage
  double gun_perveance_A_V1_5 = 0;  // [A/V^1.5] gun_perveance
  double gun_maxpower_W = 0;        // [W] gun_maxpower
  double max_resistance_Ohm = 0;    // [Ohm] max_resistance
  double reel_minspeed_m_s = 0;     // [m/s] reel_minspeed
  double reel_maxspeed_m_s = 0;     // [m/s] reel_maxspeed
  double reel_maxacc_m_s2 = 0;      // [m/s^2] reel_maxacc
  std::int32_t nw = 0;              // Nw
  double dt_flightalgo_s = 0;       // [s] dt_flightalgo
  bool extratethers = false;
  bool auxtethers = false;
  // The sim run these limits belong to (SimBridge stamps its run_id); 0: not given (the flight
  // node then goes by Sensors.run_id). A flight node seeing a new run_id starts the algorithm
  // anew, or restores restore_flight_state into it.
  std::uint64_t run_id = 0;
  // A FlightRunner::save_state() blob for the flight node to restore at the start of this run
  // (a restored checkpoint); empty: the run starts with flight_init().
  std::vector<std::uint8_t> restore_flight_state;
  bool operator==(const HardwareLimitsData& o) const {
    return gun_maxcurrent_A == o.gun_maxcurrent_A && gun_maxvoltage_V == o.gun_maxvoltage_V &&
           gun_perveance_A_V1_5 == o.gun_perveance_A_V1_5 && gun_maxpower_W == o.gun_maxpower_W &&
           max_resistance_Ohm == o.max_resistance_Ohm && reel_minspeed_m_s == o.reel_minspeed_m_s &&
           reel_maxspeed_m_s == o.reel_maxspeed_m_s && reel_maxacc_m_s2 == o.reel_maxacc_m_s2 &&
           nw == o.nw && dt_flightalgo_s == o.dt_flightalgo_s && extratethers == o.extratethers &&
           auxtethers == o.auxtethers && run_id == o.run_id &&
           restore_flight_state == o.restore_flight_state;
  }
};

// ---- viewer data ----------------------------------------------------------------------------
struct SolarWindSampleData {
  double time_s = 0;      // [s]
  double density_m3 = 0;  // [1/m^3]
  double speed_m_s = 0;   // [m/s]
  bool filled = false;    // gap-filled sample
};

struct ThrustSampleData {
  double time_s = 0;         // [s]
  double thrust_N = 0;       // [N]
  double gun_voltage_V = 0;  // [V]
};

struct SceneBodyData {
  std::string type;                              // "box", "cylinder", "pointmass"
  Vec3d position_m{0, 0, 0};                     // [m]
  Vec3d size_m{0, 0, 0};                         // box: d, w, h; cylinder: radius, height, 0 [m]
  Vec3d colour_rgb{1, 1, 1};                     // 0..1
  std::array<double, 4> attitude_q{1, 0, 0, 0};  // unit quaternion (s, x, y, z)
};

using Polyline = std::vector<Vec3d>;  // points root -> tip [m]

struct SceneData {
  std::uint64_t tick = 0;
  double time_s = 0;         // [s]
  double spin_period_s = 0;  // [s]
  std::vector<Polyline> tethers;
  std::vector<Vec3d> remote_units_m;
  std::vector<Polyline> auxtethers;
  std::vector<Polyline> extratethers;
  Vec3d spacecraft_m{0, 0, 0};
  Vec3d wind_direction{1, 0, 0};
  Vec3d delta_v_m_s{0, 0, 0};
  double gun_voltage_V = 0;
  std::vector<double> potdrops_V;
  std::string info;
  std::string message;
  std::string window_title;       // vesSetWindowTitle; empty: "Virtual Electric Sail"
  double rcamera_m = 0;           // initial camera distance [m]; 0: fitted to the scene
  double solar_wind_epoch_s = 0;  // Unix time (UTC) of the solar wind at sim time 0 [s]
  // What the sim's options (seed Table 1) ask of viewers; a viewer's own flag wins
  // (docs/viewer.md). Defaults: the option registry's (tests/viewer_node checks).
  bool record_frames = false;  // record every drawn frame as an image file
  bool fog = true;             // depth fog in the 3-D view
  std::vector<SolarWindSampleData> solar_wind_history;
  std::vector<ThrustSampleData> thrust_history;
  std::vector<SceneBodyData> bodies;
};

struct UserRequestData {
  std::string key;     // one key, e.g. "d"
  double time_s = 0;   // [s]
  std::string source;  // sender
};

struct EventData {
  double time_s = 0;  // [s]
  std::string kind;
  std::string text;
};

struct StatusData {
  std::string node;
  std::string role;   // "sim", "flight", "viewer"
  double time_s = 0;  // [s]
  double rate = 0;    // sim s per wall s
  std::uint64_t overruns = 0;
  std::string state;  // "waiting", "running", "stopped"
};

}  // namespace ves
