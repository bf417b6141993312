// The fault catalogue (issue 12): every fault an event script can inject, one row per kind in
// one table (fault_catalogue.cpp). A row names the kind, its target arguments (a tether /
// Remote Unit index W, or a word out of a fixed list such as a sensor name or a link direction),
// its magnitude arguments with units and allowed ranges, its physical meaning and what the flight
// algorithm sees. The event-script parser (event_script.cpp) checks `fault` lines against this
// table; docs/faults.md documents the same rows (tests/io/fault_catalogue_test checks that they
// agree). Scripts write
//
//     t=TIME fault KIND TARGETS... MAGNITUDES...            # permanent
//     t=TIME fault KIND TARGETS... MAGNITUDES... for DUR    # clears itself after DUR [s]
//
// To add a kind: add an enumerator to FaultKind, a row to the table, a section to
// docs/faults.md, and its effect where the engine applies faults (sim_node/app/fault_effects).
// Nothing here touches the physics.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <limits>
#include <string>
#include <vector>

namespace ves::io {

enum class FaultKind {
  kReelJam,             // W: main reel W held, speed 0
  kReelStuck,           // W SPEED: main reel W runs at SPEED whatever is commanded
  kReelSlip,            // W RATE: the outlet length reading of reel W drifts from the truth
  kReelDegraded,        // W SPEED_FACTOR ACC_FACTOR: lower max speed and acceleration of reel W
  kGunOff,              // the electron gun emits nothing
  kGunDegraded,         // CURRENT_FACTOR VOLTAGE_FACTOR POWER_FACTOR: lower gun limits
  kGunStuck,            // the gun's beam stays at its setting of the fault's start
  kPotentiometerOpen,   // W: potentiometer of tether W open
  kPotentiometerShort,  // W: potentiometer of tether W shorted
  kPotentiometerStuck,  // W R: potentiometer of tether W stuck at R
  kThrusterOff,         // W: thruster of Remote Unit W failed off
  kThrusterStuckOn,     // W F: thruster of Remote Unit W stuck firing F along the rotation
  kThrusterDegraded,    // W FACTOR: thruster of Remote Unit W gives FACTOR of the command
  kTetherCut,           // W S: tether W severed S metres from its root (the event cut_tether W)
  kTetherStrandBreak,   // W EA_FACTOR BREAK_TENSION: Hoytether strands of tether W broken
  kRemoteUnitLost,      // W: Remote Unit W breaks off its tether
};

inline constexpr std::size_t kMaxFaultTargets = 2;
inline constexpr std::size_t kMaxFaultMagnitudes = 3;

// One target argument. `choices` == nullptr: a whole index >= 0 (a tether / Remote Unit W,
// checked against the rig's Nw); otherwise one word out of "a|b|c", stored as its position.
struct FaultTargetSpec {
  const char* name;     // as in the usage ("W", "SENSOR", "DIRECTION")
  const char* choices;  // nullptr for an index
  bool is_tether_index() const { return choices == nullptr; }
};

// One magnitude argument: a finite number in [min, max] (min excluded when min_exclusive).
struct FaultMagnitudeSpec {
  const char* name;  // as in the usage ("SPEED", "FACTOR")
  const char* unit;  // "m/s", "1" for dimensionless
  double min;
  double max;
  bool min_exclusive;
};

// One row of the catalogue.
struct FaultKindSpec {
  FaultKind kind;
  const char* name;  // as written after `fault`
  std::size_t target_count;
  std::array<FaultTargetSpec, kMaxFaultTargets> targets;
  std::size_t magnitude_count;
  std::array<FaultMagnitudeSpec, kMaxFaultMagnitudes> magnitudes;
  const char* meaning;          // the physical meaning, one line
  const char* flight_sees;      // what the flight algorithm sees (sensors, Table 2 codes)
  bool permanent_only = false;  // cannot clear (a cut): `for DUR` is an error
};

// The whole table, in catalogue order.
const std::vector<FaultKindSpec>& fault_catalogue();
// The row of a kind (std::logic_error if the table misses it).
const FaultKindSpec& fault_spec(FaultKind kind);
// The row named `name`, nullptr when there is none.
const FaultKindSpec* find_fault_spec(const std::string& name);
// Every kind name, in table order (for "did you mean").
std::vector<std::string> fault_kind_names();
// "W SPEED[m/s]": the arguments of a kind as written in scripts.
std::string fault_usage(const FaultKindSpec& spec);
// The words of a target's choices ("sensors|actuators" -> {"sensors", "actuators"}).
std::vector<std::string> fault_target_choices(const FaultTargetSpec& target);

// Duration of a permanent fault [s].
inline constexpr double kPermanentFault = std::numeric_limits<double>::infinity();

// A parsed fault (the arguments of one `fault` line).
struct Fault {
  FaultKind kind = FaultKind::kReelJam;
  // Per target of the spec: the index, or the position of the word in its choices; -1 unused.
  std::array<std::int32_t, kMaxFaultTargets> target{-1, -1};
  std::array<double, kMaxFaultMagnitudes> magnitude{0, 0, 0};
  double duration_s = kPermanentFault;  // kPermanentFault: never clears

  bool permanent() const { return duration_s == kPermanentFault; }
  // The first index target (tether / Remote Unit W), -1 when the kind has none.
  std::int32_t tether() const;
  // Canonical script text after `fault`: "reel_jam 0 for 60"; parsing it gives this fault.
  std::string command_text() const;
  // For the events log: "reel_jam W=0 (permanent)", "reel_stuck W=1 SPEED=0.05 m/s for 60 s".
  std::string describe() const;
};

// Parses the words after `fault` up to (not including) a `for DUR` (words[0] is KIND; the event
// script reads DUR, a time). Throws std::invalid_argument with the reason (the caller adds
// FILE:LINE): an unknown kind with the nearest name, a wrong count, a bad index, word or number,
// a magnitude out of its range.
Fault parse_fault(const std::vector<std::string>& words);

}  // namespace ves::io
