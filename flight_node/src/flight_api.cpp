// The vesflight.h C API, served from the ApiContext that FlightRunner installs for each call of
// the user's algorithm: get_* read the context's Sensors, set_* append CommandRecords to its
// Actuators in call order. Every argument is validated; nothing here can crash on bad input.
#include <cmath>
#include <cstring>
#include <limits>

#include "flight_runner.hpp"
#include "hardware_clamp.hpp"
#include "physics/common/command_code.hpp"
#include "vesflight.h"

// vesflight.h (plain C99) spells the sim's command codes as macros: they must be the same
// numbers, so the codes the clamps and the sim return pass through the API unchanged.
static_assert(VES_OK == ves::command_code::kOk, "vesflight.h VES_OK != command_code::kOk");
static_assert(VES_CLAMPED == ves::command_code::kClamped,
              "vesflight.h VES_CLAMPED != command_code::kClamped");
static_assert(VES_TOO_SMALL == ves::command_code::kTooSmall,
              "vesflight.h VES_TOO_SMALL != command_code::kTooSmall");
static_assert(VES_EINVAL == ves::command_code::kInvalid,
              "vesflight.h VES_EINVAL != command_code::kInvalid");
static_assert(VES_EINDEX == ves::command_code::kBadIndex,
              "vesflight.h VES_EINDEX != command_code::kBadIndex");
static_assert(VES_EUNAVAIL == ves::command_code::kUnavailable,
              "vesflight.h VES_EUNAVAIL != command_code::kUnavailable");

namespace ves::flight {

namespace {

thread_local ApiContext* t_context = nullptr;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

const SensorsData* sensors() {
  return t_context != nullptr ? t_context->sensors : nullptr;
}

// The sensors of tether w, or nullptr if w is bad or there is no context.
const TetherSensorData* tether(int w) {
  const SensorsData* s = sensors();
  if (s == nullptr || w < 0 || static_cast<std::size_t>(w) >= s->tethers.size()) return nullptr;
  return &s->tethers[static_cast<std::size_t>(w)];
}

// VES_OK if a command for tether w may be issued, else the error code.
int check_tether_command(int w) {
  if (t_context == nullptr) return VES_EUNAVAIL;
  if (w < 0 || w >= t_context->limits->nw) return VES_EINDEX;
  return VES_OK;
}

bool is_finite(double x) {
  return std::isfinite(x);
}

void append(CommandKind kind, int w, double a0, double a1 = 0, double a2 = 0) {
  CommandRecord record;
  record.kind = kind;
  record.tether = w;
  record.arg0 = a0;
  record.arg1 = a1;
  record.arg2 = a2;
  t_context->actuators->commands.push_back(std::move(record));
}

int direction_out(const Vec3d* v, int code, double* ux, double* uy, double* uz) {
  if (ux == nullptr || uy == nullptr || uz == nullptr) return VES_EINVAL;
  *ux = v != nullptr ? (*v)[0] : kNaN;
  *uy = v != nullptr ? (*v)[1] : kNaN;
  *uz = v != nullptr ? (*v)[2] : kNaN;
  return code;
}

// The error of a failed tether lookup: no sensors at all, or a bad index.
int tether_error() {
  return sensors() == nullptr ? VES_EUNAVAIL : VES_EINDEX;
}

// True if this tick's Sensors show main tether w cut at its root (its reel is detached and the
// sim rejects reel commands for it): tether0_cut() for tether 0, and for any tether the root
// direction (0, 0, 0) that the sim sends once it is cut (docs/sensors.md; an attached tether
// has a unit vector). A cut after this tick's Sensors cannot be known here.
bool main_tether_cut(int w) {
  const TetherSensorData* t = tether(w);
  if (t == nullptr) return false;
  if (w == 0 && sensors()->tether0_cut) return true;
  const Vec3d& u = t->root_direction;
  return u[0] == 0.0 && u[1] == 0.0 && u[2] == 0.0;
}

// The checks every reel command shares; VES_OK if it may be sent. Only main tethers are cut
// (aux and extra reels sit on the Remote Units).
int check_reel_command(CommandKind kind, int w, double a0, double t, bool available) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!available) return VES_EUNAVAIL;
  if (!is_finite(a0) || !is_finite(t)) return VES_EINVAL;
  const bool main_reel =
      kind == CommandKind::kReelSpeed || kind == CommandKind::kChangeTetherLength;
  if (main_reel && main_tether_cut(w)) return VES_EUNAVAIL;
  return VES_OK;
}

int reel_speed_command(CommandKind kind, int w, double v, double t, bool available) {
  const int check = check_reel_command(kind, w, v, t, available);
  if (check != VES_OK) return check;
  // Sent as requested; the code tells the caller whether the sim will use a limit instead.
  const ClampedValue clamped = clamp_reel_speed(*t_context->limits, v);
  append(kind, w, v, t);
  return clamped.code;  // VES_OK or VES_CLAMPED (v is finite here)
}

int length_command(CommandKind kind, int w, double dL, double t, bool available) {
  const int check = check_reel_command(kind, w, dL, t, available);
  if (check != VES_OK) return check;
  // A direction the speed range excludes (reel_maxspeed <= 0 for dL > 0, reel_minspeed >= 0 for
  // dL < 0) cannot be reeled: the sim only stops the reel (its code 1 or 2). Sent, as a clamped
  // reel speed is, and reported as VES_CLAMPED.
  const HardwareLimitsData& l = *t_context->limits;
  const bool blocked =
      (dL > 0 && !(l.reel_maxspeed_m_s > 0)) || (dL < 0 && !(l.reel_minspeed_m_s < 0));
  append(kind, w, dL, t);
  return blocked ? VES_CLAMPED : VES_OK;
}

}  // namespace

ApiContext* ves_set_api_context(ApiContext* context) {
  ApiContext* previous = t_context;
  t_context = context;
  return previous;
}

}  // namespace ves::flight

using namespace ves;
using namespace ves::flight;

extern "C" {

double get_time(void) {
  return sensors() != nullptr ? sensors()->time_s : kNaN;
}

double get_potdrop(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr ? t->potdrop_V : kNaN;
}

double get_scpot(void) {
  return sensors() != nullptr ? sensors()->scpot_V : kNaN;
}

int get_tether_tip_direction(int w, double* ux, double* uy, double* uz) {
  const TetherSensorData* t = tether(w);
  return direction_out(t != nullptr ? &t->tip_direction : nullptr,
                       t != nullptr ? VES_OK : tether_error(), ux, uy, uz);
}

int get_tether_root_direction(int w, double* ux, double* uy, double* uz) {
  const TetherSensorData* t = tether(w);
  return direction_out(t != nullptr ? &t->root_direction : nullptr,
                       t != nullptr ? VES_OK : tether_error(), ux, uy, uz);
}

double get_tension(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr ? t->root_tension_N : kNaN;
}

double get_plasma_density(void) {
  return sensors() != nullptr ? sensors()->plasma_density_m3 : kNaN;
}

int get_solar_wind(double* n, double* vx, double* vy, double* vz) {
  if (n == nullptr) return VES_EINVAL;
  const SensorsData* s = sensors();
  const int code = direction_out(s != nullptr ? &s->ion_velocity_m_s : nullptr,
                                 s != nullptr ? VES_OK : VES_EUNAVAIL, vx, vy, vz);
  if (code == VES_EINVAL) return code;
  *n = s != nullptr ? s->ion_density_m3 : kNaN;
  return code;
}

double get_tether_remaining_length(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr ? t->remaining_length_m : kNaN;
}

double get_extratether_remaining_length(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr && t_context->limits->extratethers ? t->extra_remaining_length_m : kNaN;
}

double get_tether_outlet_length(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr ? t->outlet_length_m : kNaN;
}

double get_extratether_outlet_length(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr && t_context->limits->extratethers ? t->extra_outlet_length_m : kNaN;
}

double get_reel_command_timeremain(int w) {
  const TetherSensorData* t = tether(w);
  if (t == nullptr) return kNaN;
  const bool executing = t->reel_mode == kReelSpeedChange || t->reel_mode == kReelLengthChange;
  return executing ? t->reel_command_timeremain_s : 0.0;
}

int set_gun_CV(double* I, double* V) {
  if (t_context == nullptr) return VES_EUNAVAIL;
  if (I == nullptr || V == nullptr) return VES_EINVAL;
  const GunSetting set = clamp_gun(*t_context->limits, *I, *V);
  if (set.code == VES_EINVAL) return VES_EINVAL;
  ActuatorsData& a = *t_context->actuators;
  a.gun_set = true;  // the last call of the tick wins
  a.gun_current_A = set.current_A;
  a.gun_voltage_V = set.voltage_V;
  *I = set.current_A;
  *V = set.voltage_V;
  return set.code;  // VES_OK or VES_CLAMPED
}

int set_resistance(int w, double* R) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (R == nullptr) return VES_EINVAL;
  const ClampedValue set = clamp_resistance(*t_context->limits, *R);
  if (set.code == VES_EINVAL) return VES_EINVAL;
  append(CommandKind::kResistance, w, set.value);
  *R = set.value;
  return set.code;  // VES_OK, VES_CLAMPED or VES_TOO_SMALL
}

int set_reel_speed(int w, double v, double t) {
  return reel_speed_command(CommandKind::kReelSpeed, w, v, t, true);
}

int set_auxreel_speed(int w, double v, double t) {
  const bool available = t_context != nullptr && t_context->limits->auxtethers;
  return reel_speed_command(CommandKind::kAuxReelSpeed, w, v, t, available);
}

int set_extrareel_speed(int w, double v, double t) {
  const bool available = t_context != nullptr && t_context->limits->extratethers;
  return reel_speed_command(CommandKind::kExtraReelSpeed, w, v, t, available);
}

int change_tether_length(int w, double dL, double t) {
  return length_command(CommandKind::kChangeTetherLength, w, dL, t, true);
}

int change_extratether_length(int w, double dL, double t) {
  const bool available = t_context != nullptr && t_context->limits->extratethers;
  return length_command(CommandKind::kChangeExtratetherLength, w, dL, t, available);
}

int set_thrust_scalar(int w, double F) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!is_finite(F)) return VES_EINVAL;
  append(CommandKind::kThrustScalar, w, F);
  return VES_OK;
}

int set_thrust_vector(int w, double Fx, double Fy, double Fz) {
  const int check = check_tether_command(w);
  if (check != VES_OK) return check;
  if (!is_finite(Fx) || !is_finite(Fy) || !is_finite(Fz)) return VES_EINVAL;
  append(CommandKind::kThrustVector, w, Fx, Fy, Fz);
  return VES_OK;
}

int set_additional_force(double dFds) {
  if (t_context == nullptr) return VES_EUNAVAIL;
  if (!is_finite(dFds)) return VES_EINVAL;
  append(CommandKind::kAdditionalForce, -1, dFds);
  return VES_OK;
}

int write_message(const char* msg) {
  if (t_context == nullptr) return VES_EUNAVAIL;
  if (msg == nullptr) return VES_EINVAL;
  // Bounded scan: a string without a terminator within the limit is cut, never over-read
  // further than kMaxMessageBytes + 1 bytes.
  std::size_t length = 0;
  while (length <= kMaxMessageBytes && msg[length] != '\0') ++length;
  const bool truncated = length > kMaxMessageBytes;
  append(CommandKind::kWriteMessage, -1, 0);
  t_context->actuators->commands.back().text.assign(msg, truncated ? kMaxMessageBytes : length);
  return truncated ? VES_CLAMPED : VES_OK;
}

int damping_mode_requested(void) {
  return sensors() != nullptr && sensors()->damping_mode_requested ? 1 : 0;
}

int turning_mode_requested(void) {
  if (sensors() == nullptr) return 0;
  const int mode = sensors()->turning_mode_requested;
  return mode >= -2 && mode <= 2 ? mode : 0;  // a corrupt value is "no request"
}

int inclined_thrust_maximisation_mode_requested(void) {
  return sensors() != nullptr && sensors()->inclined_thrust_maximisation_requested ? 1 : 0;
}

int tether0_cut(void) {
  return sensors() != nullptr && sensors()->tether0_cut ? 1 : 0;
}

int ves_get_tether_count(void) {
  return t_context != nullptr ? static_cast<int>(t_context->limits->nw) : 0;
}

double ves_get_dt_flightalgo(void) {
  return t_context != nullptr ? t_context->limits->dt_flightalgo_s : kNaN;
}

int ves_get_reel_mode(int w) {
  const TetherSensorData* t = tether(w);
  return t != nullptr ? static_cast<int>(t->reel_mode) : tether_error();
}

int ves_have_auxtethers(void) {
  return t_context != nullptr && t_context->limits->auxtethers ? 1 : 0;
}

int ves_have_extratethers(void) {
  return t_context != nullptr && t_context->limits->extratethers ? 1 : 0;
}

int ves_get_parameter(const char* name, double* value) {
  if (name == nullptr || value == nullptr) return VES_EINVAL;
  if (t_context == nullptr || t_context->parameters == nullptr) return VES_EUNAVAIL;
  const auto it = t_context->parameters->find(name);
  if (it == t_context->parameters->end()) return VES_EUNAVAIL;
  *value = it->second;
  return VES_OK;
}

}  // extern "C"
