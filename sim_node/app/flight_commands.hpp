// Flight commands as the sim answers them (StringSimulation::apply): every command record is
// applied to the rig whatever it contains (any kind number, tether index or value; nothing
// throws), answered with the C API's code (vesflight.h, seed Table 2), and described for the
// events file. The sim is the authority on hardware limits; beyond Table 2 it refuses values no
// hardware takes (sanity bounds below), which a double run would overflow on.
#pragma once

#include <string>
#include <vector>

#include "messages.hpp"
#include "physics/common/command_code.hpp"
#include "physics/string/string_rig.hpp"
#include "vesflight.h"

namespace ves::app {

// Sanity bounds of the sim for values Table 2 sets no hardware limit on. Beyond them a double
// run overflows (1e308 N of thrust makes every position NaN within one tick, a reel duration of
// 1e308 s overflows the reel's speed profile) or the value is no command any hardware takes.
inline constexpr double kMaxReelCommandDuration_s = 1e9;  // ~30 years; longer: clamped to it
inline constexpr double kMaxThrust_N = 1e3;               // per Remote Unit; larger: rejected
inline constexpr double kMaxAdditionalForce_N_per_m =
    1.0;  // set_additional_force; larger: rejected

// The answer to one command: its command_code (the C API's VES_* number: 0 ok, 1/2 clamped
// high/low, -1 bad value, -2 no such tether, -3 no such reel or tether cut) and, where the sim
// itself clamped or refused a value before the rig saw it, what it did.
struct RigAnswer {
  int code = command_code::kOk;
  std::string sim_note;      // "" when only the rig answered
  bool rig_clamped = false;  // the rig clamped too (its meaning comes first in the event)
};

// Applies one command record to the rig (`message`: the write_message text it sets).
RigAnswer apply_to_rig(StringRig& rig, int nw, std::string& message, const CommandRecord& c);
// "set_reel_speed(w=2, v=5 m/s, t=10 s)": the command as the flight algorithm called it.
std::string command_text(const CommandRecord& c);
// What a non-zero C API code means for this command (the event text).
std::string code_meaning(const CommandRecord& c, int code, int nw);
// A command kind of this build / one that addresses no tether (and unknown ones).
bool known_kind(CommandKind kind);
bool is_global(CommandKind kind);

// The last C API code of each (command kind, tether) of one simulation's flight commands, so
// that a command clamped at every tick is reported once, when its code changes. Slots: kinds
// 0..kCommandKindCount-1, one for unknown kinds and one for the gun; per kind the tethers
// 0..Nw-1, one for every bad index and one for global commands. Bounded whatever a peer sends.
struct FlightCodeMemory {
  static constexpr int kUnknownKindSlot = kCommandKindCount;
  static constexpr int kGunSlot = kCommandKindCount + 1;
  int nw = 0;
  std::vector<int> last_code;  // (kCommandKindCount + 2) x (nw + 2), 0 (VES_OK) at the start

  explicit FlightCodeMemory(int n_tethers)
      : nw(n_tethers < 0 ? 0 : n_tethers),
        last_code(static_cast<std::size_t>((kCommandKindCount + 2) * (nw + 2)), 0) {}

  int slot(int kind_slot, int tether, bool global) const {
    const int t = global ? nw + 1 : (tether >= 0 && tether < nw ? tether : nw);
    return kind_slot * (nw + 2) + t;
  }
  // Stores the code; true when it is a clamp or rejection that differs from the last code.
  bool changed_to(int slot_index, int code) {
    int& last = last_code[static_cast<std::size_t>(slot_index)];
    const bool report = code != VES_OK && code != last;
    last = code;
    return report;
  }
};

}  // namespace ves::app
