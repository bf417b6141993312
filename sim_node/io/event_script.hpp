// Event scripts: time-tagged keypresses, faults and commands that drive a run without a person
// (the `eventfile` option of the seed's Table 1, "Name of keypress events def. script file",
// default "SDF.ves"; issue 6). The format is documented in docs/event_scripts.md; in short, one
// event per line:
//
//     # comment
//     t=600      cut_tether 0            # fault: tether 0 severed at its root
//     t=+60      key d                   # 60 s after the previous event: the key "d"
//     t=1:00:00  request turning +1      # H:MM:SS
//     t=3600     reel_speed 3 0.05 10    # tether, speed [m/s], transition time [s]
//     t=5000     fault reel_jam 2 for 600   # a fault of the catalogue (docs/faults.md)
//     t=6000     stop
//
// Parsing checks everything that can be checked without the rig (names, argument counts and
// types, finite numbers, tether indices >= 0, times >= 0); check_tether_indices() adds the
// rig's tether count. Every error is an EventScriptError "FILE:LINE: reason". The script keeps
// the events sorted by time (stable: equal times keep file order) and a cursor, pop_due(t),
// over the events not yet delivered. Nothing here touches the physics: sim_node applies events.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "io/fault_catalogue.hpp"
#include "io/key_bindings.hpp"

namespace ves::io {

// The default value of the `eventfile` option; a missing file of this name means "no events".
inline constexpr const char* kDefaultEventFile = "SDF.ves";
// Longest message text [bytes] (the write_message limit, kMaxMessageBytes in idl/messages.hpp).
inline constexpr std::size_t kMaxEventMessageBytes = 255;

// A bad script; what() is "FILE:LINE: reason" (one line per error when several lines are bad).
class EventScriptError : public std::runtime_error {
 public:
  EventScriptError(const std::string& file, int line, const std::string& message);
  const std::string& file() const { return file_; }
  int line() const { return line_; }  // first bad line, 0 when the file itself is the problem

 private:
  std::string file_;
  int line_;
};

// Every kind of event. The comment gives the arguments after the name and what sim_node does.
enum class EventKind {
  kKey,                    // CHAR: a key press, as from the viewer (vesKeypressHandler first)
  kCutTether,              // W: fault, tether W severed at its root (W = 0: tether0_cut() = 1)
  kRequestDamping,         // on|off: damping_mode_requested()
  kRequestTurning,         // -2..+2: turning_mode_requested()
  kRequestInclinedThrust,  // on|off: inclined_thrust_maximisation_mode_requested()
  kMessage,                // "TEXT": as write_message(TEXT), shown on viewers
  kReelSpeed,              // W v[m/s] t[s]: set_reel_speed(w, v, t)
  kAuxReelSpeed,           // W v[m/s] t[s]: set_auxreel_speed(w, v, t)
  kExtraReelSpeed,         // W v[m/s] t[s]: set_extrareel_speed(w, v, t)
  kChangeLength,           // W dL[m] t[s]: change_tether_length(w, dL, t)
  kChangeExtraLength,      // W dL[m] t[s]: change_extratether_length(w, dL, t)
  kGun,                    // I[A] V[V]: set_gun_CV(&I, &V)
  kResistance,             // W R[Ohm]: set_resistance(w, &R)
  kThrustScalar,           // W F[N]: set_thrust_scalar(w, F)
  kThrustVector,           // W Fx Fy Fz [N]: set_thrust_vector(w, Fx, Fy, Fz)
  kAdditionalForce,        // dF/ds[N/m]: set_additional_force(dFds)
  kFault,                  // KIND ARGS... [for DUR]: a fault of io/fault_catalogue starts
  kStop,                   // (none): end the run at this time
};

// The script name of a kind ("cut_tether", "request turning", ...).
const char* event_name(EventKind kind);

// One event. Which fields are used depends on the kind (see EventKind):
//   tether:  W for the tether events, -1 otherwise;
//   value:   the numbers after W in script order (kGun: I, V; kAdditionalForce: dF/ds;
//            kRequestTurning: the mode; kRequestDamping/-InclinedThrust: 1 on, 0 off);
//   text:    the key (one character) for kKey, the message for kMessage;
//   fault:   the fault for kFault (tether is then its first index target, or -1).
struct Event {
  double time_s = 0;  // when it happens [s since the start of the simulation]
  EventKind kind = EventKind::kStop;
  std::int32_t tether = -1;  // W (0-based), -1 when the event has none
  std::array<double, 3> value{0, 0, 0};
  std::string text;
  Fault fault;       // kFault only
  std::string file;  // where it was written, for the outputs
  int line = 0;

  std::size_t value_count() const;           // how many entries of `value` this kind uses
  bool on() const { return value[0] != 0; }  // kRequestDamping, kRequestInclinedThrust
  std::int32_t turning_mode() const { return static_cast<std::int32_t>(value[0]); }

  // The event as a script line without its time, canonical ("reel_speed 3 0.05 10",
  // "message \"hello\""): parsing it back gives the same event.
  std::string command_text() const;
  // "FILE:LINE".
  std::string where() const;
  // For logs and the outputs: "t=600 s cut_tether 0 (SDF.ves:3)".
  std::string describe() const;
};

struct EventParseOptions {
  // When false, an absolute time earlier than the previous event's is an error ("times out of
  // order"); when true such events are allowed and simply sorted.
  bool allow_unordered_times = true;
};

// A parsed script: the events sorted by time (stable) and a cursor over them.
class EventScript {
 public:
  EventScript() = default;  // no events
  // Sorts `events` by time, stably. `source_name` is the file name ("" for none).
  EventScript(std::string source_name, std::vector<Event> events);

  const std::string& source_name() const { return source_name_; }
  const std::vector<Event>& events() const { return events_; }
  std::size_t size() const { return events_.size(); }
  bool empty() const { return events_.empty(); }

  // A view of consecutive events, valid while the script lives and is not reassigned.
  struct Range {
    const Event* first = nullptr;
    const Event* last = nullptr;
    const Event* begin() const { return first; }
    const Event* end() const { return last; }
    std::size_t size() const { return static_cast<std::size_t>(last - first); }
    bool empty() const { return first == last; }
  };

  // The events with time_s <= t_s not yet delivered, in order; they count as delivered. No
  // allocation. Throws std::invalid_argument for a NaN t_s.
  Range pop_due(double t_s);
  bool has_pending() const { return next_ < events_.size(); }
  // Time of the next undelivered event, +infinity when there is none [s].
  double next_time_s() const;

  // The cursor position, for dump/restore: events_[0, delivered_count()) were delivered.
  std::size_t delivered_count() const { return next_; }
  // Throws std::invalid_argument when n > size().
  void set_delivered_count(std::size_t n);
  void rewind() { next_ = 0; }

  // A hash of the events (times, kinds, arguments; not the file name or lines), so a state
  // dump can check that it is restored with the same script. FNV-1a 64-bit.
  std::uint64_t fingerprint() const;

  // Throws EventScriptError at the first event whose tether index is >= tether_count (the
  // rig's Nw). Throws std::invalid_argument for a negative tether_count.
  void check_tether_indices(int tether_count) const;

 private:
  std::string source_name_;
  std::vector<Event> events_;
  std::size_t next_ = 0;
};

// Parses script text; `source_name` is used in errors and Event::file. Throws EventScriptError
// listing every bad line (up to 20).
EventScript parse_event_script_string(const std::string& text,
                                      const std::string& source_name = "<string>",
                                      const EventParseOptions& options = {});

// Reads and parses a script file; a missing or unreadable file is an EventScriptError.
EventScript parse_event_script(const std::string& path, const EventParseOptions& options = {});

// What sim_node does with the `eventfile` option: an empty path means no events; a missing
// file means no events unless `required` (pass `!options.is_default("eventfile")`, so a file
// the user named must exist while the default "SDF.ves" may be absent).
EventScript load_event_script(const std::string& path, bool required,
                              const EventParseOptions& options = {});

// The `key` option of sim_node: "T:K[,T:K...]" (T in seconds, K one character or a key name of
// key_bindings.hpp such as Esc or Left) as key events from "option key". Throws
// EventScriptError naming the bad item.
std::vector<Event> parse_key_option(const std::string& text);
// `script` with `more` events added (all sorted stably by time; the cursor at the start).
EventScript with_events(const EventScript& script, const std::vector<Event>& more);

// Applies a request event to `state`: kRequestDamping, kRequestTurning, kRequestInclinedThrust,
// and kCutTether (which sets tether0_cut when it cuts tether 0; the caller also cuts the tether
// in the physics). Returns whether the kind is one of these; other kinds leave `state` alone.
// Key events are not applied here: the sim first offers them to vesKeypressHandler, then calls
// apply_key() (key_bindings.hpp).
bool apply_request_event(const Event& event, UserRequestState& state);

}  // namespace ves::io
