// Flight commands as the sim answers them (flight_commands.hpp).
#include "flight_commands.hpp"

#include <cmath>

#include "physics/common/number_text.hpp"
#include "vesflight.h"

namespace ves::app {

bool known_kind(CommandKind kind) {
  const auto k = static_cast<std::int32_t>(kind);
  return k >= 0 && k < kCommandKindCount;
}

// The C API call of a command kind: events name flight commands by it.
static const char* command_name(CommandKind kind) {
  switch (kind) {
    case CommandKind::kReelSpeed:
      return "set_reel_speed";
    case CommandKind::kAuxReelSpeed:
      return "set_auxreel_speed";
    case CommandKind::kExtraReelSpeed:
      return "set_extrareel_speed";
    case CommandKind::kChangeTetherLength:
      return "change_tether_length";
    case CommandKind::kChangeExtratetherLength:
      return "change_extratether_length";
    case CommandKind::kResistance:
      return "set_resistance";
    case CommandKind::kThrustScalar:
      return "set_thrust_scalar";
    case CommandKind::kThrustVector:
      return "set_thrust_vector";
    case CommandKind::kAdditionalForce:
      return "set_additional_force";
    case CommandKind::kWriteMessage:
      return "write_message";
  }
  return "unknown command";
}

// Commands that address no tether (their tether field is ignored), and unknown ones.
bool is_global(CommandKind kind) {
  return kind == CommandKind::kAdditionalForce || kind == CommandKind::kWriteMessage ||
         !known_kind(kind);
}

// The rig's code, combined with a clamp the sim made first (sim_code 1 or 2, or 0 for none).
static RigAnswer combine(int rig_code, int sim_code, std::string note) {
  RigAnswer out;
  out.code = rig_code;
  if (rig_code < 0 || sim_code == command_code::kOk) return out;  // a rejection: nothing was set
  out.rig_clamped = rig_code != command_code::kOk;
  if (rig_code == command_code::kOk) out.code = sim_code;
  out.sim_note = std::move(note);
  return out;
}

// Reel command durations beyond kMaxReelCommandDuration_s are clamped to it (code 1). NaN, inf
// and non-positive values go to the rig unchanged (it rejects / reels as fast as it can).
static double bounded_duration(double t_s, int& sim_code, std::string& note) {
  if (!(std::isfinite(t_s) && t_s > kMaxReelCommandDuration_s)) return t_s;
  sim_code = command_code::kClamped;
  note = "duration t clamped to " + significant_digits_text(kMaxReelCommandDuration_s, 9) + " s";
  return kMaxReelCommandDuration_s;
}

// A length change within what the reel can do: the outlet stays between the reel's minimum
// outlet (full reel) and its capacity (empty reel). nullptr reel: the rig rejects the command.
static double bounded_length(const Reel* reel, double dL_m, int& sim_code, std::string& note) {
  if (reel == nullptr || !std::isfinite(dL_m)) return dL_m;
  const double outlet_m = reel->state().outlet_m;
  const double most_m = reel->limits().capacity_m - outlet_m;     // until empty
  const double least_m = reel->limits().min_outlet_m - outlet_m;  // until full (<= 0)
  if (dL_m <= most_m && dL_m >= least_m) return dL_m;
  const bool out = dL_m > most_m;
  sim_code = out ? command_code::kClamped : command_code::kTooSmall;
  const double bounded_m = out ? most_m : least_m;
  note = std::string(out ? "more than the reel holds" : "more than the reel takes in") +
         ", dL=" + significant_digits_text(bounded_m, 9) + " m was used";
  return bounded_m;
}

// The reel of a length command's tether (main or extra), or nullptr if there is none.
static const Reel* length_reel(const StringRig& rig, const CommandRecord& c, int nw) {
  if (c.tether < 0 || c.tether >= nw) return nullptr;
  const int s = c.kind == CommandKind::kChangeTetherLength ? c.tether : rig.extra_string(c.tether);
  if (s < 0 || s >= rig.string_count()) return nullptr;
  const int r = rig.string_info(s).reel;
  const std::vector<Reel>& reels = rig.state().reels;
  return r >= 0 && static_cast<std::size_t>(r) < reels.size() ? &reels[static_cast<std::size_t>(r)]
                                                              : nullptr;
}

// A force beyond its sanity bound is refused (command_code::kInvalid), nothing is set.
static RigAnswer refused_force(const char* what, double bound, const char* unit) {
  RigAnswer out;
  out.code = command_code::kInvalid;
  out.sim_note = std::string(what) + " above " + significant_digits_text(bound, 9) + " " + unit +
                 " (a sim sanity bound, no hardware value), nothing was set";
  return out;
}

// Applies one command record to the rig. Any kind number, tether index or value is answered
// with a code; nothing here throws.
RigAnswer apply_to_rig(StringRig& rig, int nw, std::string& message, const CommandRecord& c) {
  int sim_code = command_code::kOk;
  std::string note;
  switch (c.kind) {
    case CommandKind::kReelSpeed:
    case CommandKind::kAuxReelSpeed:
    case CommandKind::kExtraReelSpeed: {
      const double t_s = bounded_duration(c.arg1, sim_code, note);
      const int code = c.kind == CommandKind::kReelSpeed ? rig.set_reel_speed(c.tether, c.arg0, t_s)
                       : c.kind == CommandKind::kAuxReelSpeed
                           ? rig.set_auxreel_speed(c.tether, c.arg0, t_s)
                           : rig.set_extrareel_speed(c.tether, c.arg0, t_s);
      return combine(code, sim_code, std::move(note));
    }
    case CommandKind::kChangeTetherLength:
    case CommandKind::kChangeExtratetherLength: {
      const double t_s = bounded_duration(c.arg1, sim_code, note);
      int length_code = command_code::kOk;
      std::string length_note;
      const double dL_m = bounded_length(length_reel(rig, c, nw), c.arg0, length_code, length_note);
      if (length_code != command_code::kOk) {  // the length clamp names its direction (code 1 or 2)
        sim_code = length_code;
        note = note.empty() ? length_note : length_note + "; " + note;
      }
      const int code = c.kind == CommandKind::kChangeTetherLength
                           ? rig.change_tether_length(c.tether, dL_m, t_s)
                           : rig.change_extratether_length(c.tether, dL_m, t_s);
      return combine(code, sim_code, std::move(note));
    }
    case CommandKind::kResistance: {
      double resistance_Ohm = c.arg0;  // the rig checks the index, then clamps (Table 2)
      return combine(rig.set_resistance(c.tether, resistance_Ohm), command_code::kOk, "");
    }
    case CommandKind::kThrustScalar:
      if (std::isfinite(c.arg0) && std::fabs(c.arg0) > kMaxThrust_N && c.tether >= 0 &&
          c.tether < nw)
        return refused_force("|F|", kMaxThrust_N, "N");
      return combine(rig.set_thrust_scalar(c.tether, c.arg0), command_code::kOk, "");
    case CommandKind::kThrustVector: {
      const Vec3 F_N(c.arg0, c.arg1, c.arg2);
      if (F_N.allFinite() && !(F_N.norm() <= kMaxThrust_N) && c.tether >= 0 && c.tether < nw)
        return refused_force("|F|", kMaxThrust_N, "N");
      return combine(rig.set_thrust_vector(c.tether, F_N), command_code::kOk, "");
    }
    case CommandKind::kAdditionalForce:
      if (std::isfinite(c.arg0) && std::fabs(c.arg0) > kMaxAdditionalForce_N_per_m)
        return refused_force("|dFds|", kMaxAdditionalForce_N_per_m, "N/m");
      return combine(rig.set_additional_force(c.arg0), command_code::kOk, "");
    case CommandKind::kWriteMessage:
      // A longer text (only a peer that bypasses the C API sends one) is cut, as the API does.
      message = c.text.substr(0, kMaxMessageBytes);
      return combine(c.text.size() > kMaxMessageBytes ? command_code::kClamped : command_code::kOk,
                     command_code::kOk, "");
  }
  return combine(command_code::kInvalid, command_code::kOk, "");  // unknown kind: nothing is done
}

// "set_reel_speed(w=2, v=5 m/s, t=10 s)": the command as the flight algorithm called it.
std::string command_text(const CommandRecord& c) {
  const std::string w = "w=" + std::to_string(c.tether) + ", ";
  const auto n = [](double x) { return significant_digits_text(x, 9); };
  std::string args;
  switch (c.kind) {
    case CommandKind::kReelSpeed:
    case CommandKind::kAuxReelSpeed:
    case CommandKind::kExtraReelSpeed:
      args = w + "v=" + n(c.arg0) + " m/s, t=" + n(c.arg1) + " s";
      break;
    case CommandKind::kChangeTetherLength:
    case CommandKind::kChangeExtratetherLength:
      args = w + "dL=" + n(c.arg0) + " m, t=" + n(c.arg1) + " s";
      break;
    case CommandKind::kResistance:
      args = w + "R=" + n(c.arg0) + " Ohm";
      break;
    case CommandKind::kThrustScalar:
      args = w + "F=" + n(c.arg0) + " N";
      break;
    case CommandKind::kThrustVector:
      args = w + "F=(" + n(c.arg0) + ", " + n(c.arg1) + ", " + n(c.arg2) + ") N";
      break;
    case CommandKind::kAdditionalForce:
      args = "dFds=" + n(c.arg0) + " N/m";
      break;
    case CommandKind::kWriteMessage:
      args = std::to_string(c.text.size()) + " bytes";
      break;
    default:
      return "unknown command kind " + std::to_string(static_cast<std::int32_t>(c.kind)) +
             "(w=" + std::to_string(c.tether) + ", " + n(c.arg0) + ", " + n(c.arg1) + ", " +
             n(c.arg2) + ")";
  }
  return std::string(command_name(c.kind)) + "(" + args + ")";
}

// What the rig's non-zero answer means for this command, as a C API code (the event text).
std::string code_meaning(const CommandRecord& c, int code, int nw) {
  switch (code) {
    case VES_CLAMPED:
      if (c.kind == CommandKind::kWriteMessage)
        return "clamped: cut to " + std::to_string(kMaxMessageBytes) + " bytes";
      if (c.kind == CommandKind::kChangeTetherLength ||
          c.kind == CommandKind::kChangeExtratetherLength)
        return "clamped: reeling out is not allowed (reel_maxspeed), the reel only stops";
      return "clamped: too large, the limit was used";
    case VES_TOO_SMALL:
      if (c.kind == CommandKind::kChangeTetherLength ||
          c.kind == CommandKind::kChangeExtratetherLength)
        return "clamped: reeling in is not allowed (reel_minspeed), the reel only stops";
      return "clamped: too small, the limit was used";
    case VES_EINVAL:
      if (!known_kind(c.kind)) return "rejected: unknown command kind, nothing was done";
      return "rejected: NaN or infinite value, nothing was set";
    case VES_EINDEX:
      return "rejected: no tether " + std::to_string(c.tether) + " (0.." + std::to_string(nw - 1) +
             ")";
    case VES_EUNAVAIL:
      if (c.kind == CommandKind::kAuxReelSpeed) return "rejected: no aux tether reel here";
      if (c.kind == CommandKind::kExtraReelSpeed || c.kind == CommandKind::kChangeExtratetherLength)
        return "rejected: no extra tether reel here";
      return "rejected: tether " + std::to_string(c.tether) + " has been cut";
    default:
      return "";
  }
}

}  // namespace ves::app
