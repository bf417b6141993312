#include "io/fault_catalogue.hpp"

#include <charconv>
#include <cmath>
#include <stdexcept>
#include <system_error>

#include "io/nearest_name.hpp"
#include "physics/common/number_text.hpp"

namespace ves::io {

namespace {

[[maybe_unused]] constexpr double kInf = std::numeric_limits<double>::infinity();

// Argument specs used by several rows.
constexpr FaultTargetSpec kTetherW{"W", nullptr};
constexpr FaultTargetSpec kNoTarget{"", nullptr};
constexpr FaultMagnitudeSpec kNoMagnitude{"", "", 0, 0, false};
constexpr FaultMagnitudeSpec kFactor(const char* name) {
  return FaultMagnitudeSpec{name, "1", 0, 1, true};  // a fraction of the nominal, in (0, 1]
}
constexpr std::array<FaultMagnitudeSpec, kMaxFaultMagnitudes> kNoMagnitudes{
    kNoMagnitude, kNoMagnitude, kNoMagnitude};
constexpr std::array<FaultTargetSpec, kMaxFaultTargets> kNoTargets{kNoTarget, kNoTarget};
constexpr std::array<FaultTargetSpec, kMaxFaultTargets> kTether{kTetherW, kNoTarget};

// ---- THE CATALOGUE: one row per kind -----------------------------------------------------------
// {kind, name, target count, {targets}, magnitude count, {magnitudes}, meaning, flight sees}
const std::vector<FaultKindSpec> kCatalogue = {
    {FaultKind::kReelJam,
     "reel_jam",
     1,
     {kTetherW, kNoTarget},
     0,
     {kNoMagnitude, kNoMagnitude, kNoMagnitude},
     "the main reel of tether W is mechanically jammed: the drum stops at once and its outlet "
     "length stays constant whatever is commanded",
     "reel commands are accepted (VES_OK: the motor controller takes them) but the reel does not "
     "move; get_reel_mode reads 1 (steady) and the outlet length stays constant"},
    {FaultKind::kReelStuck,
     "reel_stuck",
     1,
     {kTetherW, kNoTarget},
     1,
     {FaultMagnitudeSpec{"SPEED", "m/s", -kInf, kInf, false}, kNoMagnitude, kNoMagnitude},
     "the motor controller of main reel W is stuck: the reel runs at SPEED (within "
     "reel_minspeed..reel_maxspeed) whatever is commanded; after the clear it keeps that speed "
     "until commanded",
     "reel commands are accepted (VES_OK) but ignored; get_reel_mode reads 2 (moving) or 1 for "
     "SPEED 0, and the outlet length changes at SPEED"},
    {FaultKind::kReelSlip,
     "reel_slip",
     1,
     {kTetherW, kNoTarget},
     1,
     {FaultMagnitudeSpec{"RATE", "m/s", -kInf, kInf, false}, kNoMagnitude, kNoMagnitude},
     "the tether slips on the drum of main reel W: the length the reel's encoder reports drifts "
     "from the true outlet length at RATE (positive: reported > true); the error accumulated "
     "stays after the clear (the encoder does not know)",
     "get_tether_outlet_length reads true + offset and get_tether_remaining_length true - offset; "
     "commands and codes are unchanged"},
    {FaultKind::kReelDegraded,
     "reel_degraded",
     1,
     {kTetherW, kNoTarget},
     2,
     {FaultMagnitudeSpec{"SPEED_FACTOR", "1", 0, 1, true},
      FaultMagnitudeSpec{"ACC_FACTOR", "1", 0, 1, true}, kNoMagnitude},
     "the motor of main reel W is degraded: its speed limits reel_minspeed, reel_maxspeed are "
     "scaled by SPEED_FACTOR and reel_maxacc by ACC_FACTOR; a faster reel slows down to the new "
     "limit at the new acceleration",
     "the Table 2 calls return what flight_node predicts from the nominal HardwareLimits "
     "(VES_OK for a command within them); the sim clamps to the reduced limits and records a "
     "clamped event; the reel mode, speed and outlet length show the shortfall"},
    {FaultKind::kGunOff, "gun_off", 0, kNoTargets, 0, kNoMagnitudes,
     "the electron gun fails (cathode or high-voltage supply): no beam, so nothing removes the "
     "electrons the tethers collect and the spacecraft and tether potentials collapse toward "
     "the plasma potential; the E-sail thrust vanishes",
     "set_gun_CV is accepted (VES_OK, the values as commanded: the controller does not know); "
     "get_scpot, the potential drops and the tension changes show the failure"},
    {FaultKind::kGunDegraded,
     "gun_degraded",
     0,
     kNoTargets,
     3,
     {kFactor("CURRENT_FACTOR"), kFactor("VOLTAGE_FACTOR"), kFactor("POWER_FACTOR")},
     "the electron gun is degraded: its limits gun_maxcurrent, gun_maxvoltage and gun_maxpower "
     "are scaled by the factors (the perveance limit stays); a beam beyond them is cut back at "
     "once",
     "set_gun_CV returns what flight_node predicts from the nominal HardwareLimits (VES_OK "
     "within them); the sim clamps to the reduced limits and records a clamped event; get_scpot "
     "and the potential drops show the weaker beam"},
    {FaultKind::kGunStuck, "gun_stuck", 0, kNoTargets, 0, kNoMagnitudes,
     "the gun's controller is stuck: the beam keeps the current and voltage it had when the "
     "fault started, whatever is commanded",
     "set_gun_CV is accepted (VES_OK, the values as commanded) but the beam does not change; "
     "get_scpot shows it"},
    {FaultKind::kPotentiometerOpen, "potentiometer_open", 1, kTether, 0, kNoMagnitudes,
     "the potentiometer of tether W fails open: the tether is disconnected from the spacecraft, "
     "floats near the plasma potential (taken as 0 V) and collects no current; no E-sail force "
     "on it",
     "set_resistance is accepted (VES_OK) but has no effect; get_potdrop of tether W reads the "
     "spacecraft potential (the whole voltage is over the open contact)"},
    {FaultKind::kPotentiometerShort, "potentiometer_short", 1, kTether, 0, kNoMagnitudes,
     "the potentiometer of tether W fails short: R = 0 whatever is set, the tether sits at the "
     "spacecraft potential",
     "set_resistance is accepted (VES_OK) but has no effect; get_potdrop of tether W reads 0"},
    {FaultKind::kPotentiometerStuck,
     "potentiometer_stuck",
     1,
     kTether,
     1,
     {FaultMagnitudeSpec{"R", "Ohm", 0, kInf, false}, kNoMagnitude, kNoMagnitude},
     "the potentiometer of tether W is stuck at R (at most max_resistance) whatever is set",
     "set_resistance is accepted (VES_OK) but has no effect; get_potdrop of tether W reads "
     "I R with the stuck R"},
    {FaultKind::kThrusterOff, "thruster_off", 1, kTether, 0, kNoMagnitudes,
     "the thruster of Remote Unit W fails off: no thrust whatever is commanded",
     "set_thrust_scalar and set_thrust_vector are accepted (VES_OK: a thruster has no "
     "feedback); only the motion of Remote Unit W (tip direction, tensions) shows it"},
    {FaultKind::kThrusterStuckOn,
     "thruster_stuck_on",
     1,
     kTether,
     1,
     {FaultMagnitudeSpec{"THRUST", "N", -kInf, kInf, false}, kNoMagnitude, kNoMagnitude},
     "the thruster valve of Remote Unit W is stuck open: it fires THRUST along the direction "
     "of rotation (negative: against it) whatever is commanded",
     "thrust commands are accepted (VES_OK) but ignored; the spin rate and the tip direction "
     "show it"},
    {FaultKind::kThrusterDegraded,
     "thruster_degraded",
     1,
     kTether,
     1,
     {kFactor("FACTOR"), kNoMagnitude, kNoMagnitude},
     "the thruster of Remote Unit W is degraded (clogged, low pressure): it gives FACTOR times "
     "the commanded thrust",
     "thrust commands are accepted (VES_OK); the motion of Remote Unit W shows the shortfall"},
    {FaultKind::kTetherCut,
     "tether_cut",
     1,
     kTether,
     1,
     {FaultMagnitudeSpec{"S", "m", 0, kInf, false}, kNoMagnitude, kNoMagnitude},
     "main tether W is severed S metres from its root (at the grid node nearest to S; S = 0: "
     "at the root, the event cut_tether W): the outer part flies off with its Remote Unit, the "
     "inner part stays on the reel, which stops",
     "tether0_cut() returns 1 for tether 0; after a root cut the root direction is (0,0,0) and "
     "reel commands return VES_EUNAVAIL; after a cut at S > 0 the sim rejects reel commands "
     "(a rejected event); get_tether_outlet_length reads the remaining length and the root "
     "tension that of the inner part (0 for a root cut)",
     true},
    {FaultKind::kTetherStrandBreak,
     "tether_strand_break",
     1,
     kTether,
     2,
     {kFactor("EA_FACTOR"), FaultMagnitudeSpec{"BREAK_TENSION", "N", 0, kInf, true}, kNoMagnitude},
     "strands of the Hoytether of tether W break: the intact strands carry the load, so EA (and "
     "the material damping) of the whole tether is scaled by EA_FACTOR, and the weakened tether "
     "breaks where its tension first exceeds BREAK_TENSION (checked at every tick)",
     "nothing at once but a longer, softer tether (tensions, tip directions); an overload cut "
     "then shows as tether_cut",
     true},
    {FaultKind::kRemoteUnitLost, "remote_unit_lost", 1, kTether, 0, kNoMagnitudes,
     "Remote Unit W breaks off its tether (the last segment is cut): its mass leaves with it "
     "and the tether end is free",
     "the tip direction of W reads (0,0,0) (get_tether_tip_direction: the camera no longer finds "
     "it); the sim rejects reel commands on tether W (a rejected event); the root tension "
     "drops",
     true},
};

bool read_number(const std::string& text, double& out) {
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  if (begin != end && (*begin == '+' || *begin == '-') && begin != text.data()) return false;
  const auto r = std::from_chars(begin, end, out);
  return begin != end && r.ec == std::errc() && r.ptr == end;
}

std::string join(const std::vector<std::string>& words, const char* sep) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : sep) + w;
  return out;
}

std::int32_t parse_index(const std::string& text, const std::string& what) {
  long long w = 0;
  const char* begin = text.data();
  const char* end = begin + text.size();
  if (begin != end && *begin == '+') ++begin;
  const auto r = std::from_chars(begin, end, w);
  if (r.ec != std::errc() || r.ptr != end || begin == end)
    throw std::invalid_argument(what + " '" + text + "' is not a whole number");
  if (w < 0)
    throw std::invalid_argument(what + " " + text + " is negative (tethers are numbered from 0)");
  if (w > std::numeric_limits<std::int32_t>::max())
    throw std::invalid_argument(what + " " + text + " is too large");
  return static_cast<std::int32_t>(w);
}

std::string range_text(const FaultMagnitudeSpec& m) {
  std::string lo = std::isinf(m.min) ? "" : exact_number_text(m.min);
  std::string hi = std::isinf(m.max) ? "" : exact_number_text(m.max);
  if (!lo.empty() && !hi.empty())
    return std::string(m.min_exclusive ? "in (" : "in [") + lo + ", " + hi + "]";
  if (!lo.empty()) return std::string(m.min_exclusive ? "> " : ">= ") + lo;
  if (!hi.empty()) return "<= " + hi;
  return "finite";
}

}  // namespace

const std::vector<FaultKindSpec>& fault_catalogue() {
  return kCatalogue;
}

const FaultKindSpec& fault_spec(FaultKind kind) {
  for (const FaultKindSpec& s : kCatalogue)
    if (s.kind == kind) return s;
  throw std::logic_error("fault_catalogue: no row for a FaultKind");  // table incomplete
}

const FaultKindSpec* find_fault_spec(const std::string& name) {
  for (const FaultKindSpec& s : kCatalogue)
    if (name == s.name) return &s;
  return nullptr;
}

std::vector<std::string> fault_kind_names() {
  std::vector<std::string> names;
  for (const FaultKindSpec& s : kCatalogue) names.push_back(s.name);
  return names;
}

std::vector<std::string> fault_target_choices(const FaultTargetSpec& target) {
  std::vector<std::string> out;
  if (target.choices == nullptr) return out;
  const std::string all = target.choices;
  std::size_t start = 0;
  while (true) {
    const std::size_t bar = all.find('|', start);
    out.push_back(all.substr(start, bar == std::string::npos ? std::string::npos : bar - start));
    if (bar == std::string::npos) break;
    start = bar + 1;
  }
  return out;
}

std::string fault_usage(const FaultKindSpec& spec) {
  std::vector<std::string> words;
  for (std::size_t k = 0; k < spec.target_count; ++k) {
    const FaultTargetSpec& t = spec.targets[k];
    words.push_back(t.choices == nullptr ? t.name : t.choices);
  }
  for (std::size_t k = 0; k < spec.magnitude_count; ++k) {
    const FaultMagnitudeSpec& m = spec.magnitudes[k];
    words.push_back(std::string(m.name) + "[" + m.unit + "]");
  }
  return join(words, " ");
}

std::int32_t Fault::tether() const {
  const FaultKindSpec& s = fault_spec(kind);
  for (std::size_t k = 0; k < s.target_count; ++k)
    if (s.targets[k].is_tether_index()) return target[k];
  return -1;
}

std::string Fault::command_text() const {
  const FaultKindSpec& s = fault_spec(kind);
  std::string out = s.name;
  for (std::size_t k = 0; k < s.target_count; ++k) {
    const FaultTargetSpec& t = s.targets[k];
    out += " " + (t.is_tether_index()
                      ? std::to_string(target[k])
                      : fault_target_choices(t).at(static_cast<std::size_t>(target[k])));
  }
  for (std::size_t k = 0; k < s.magnitude_count; ++k) out += " " + exact_number_text(magnitude[k]);
  if (!permanent()) out += " for " + exact_number_text(duration_s);
  return out;
}

std::string Fault::describe() const {
  const FaultKindSpec& s = fault_spec(kind);
  std::string out = s.name;
  for (std::size_t k = 0; k < s.target_count; ++k) {
    const FaultTargetSpec& t = s.targets[k];
    out += std::string(" ") + t.name + "=" +
           (t.is_tether_index() ? std::to_string(target[k])
                                : fault_target_choices(t).at(static_cast<std::size_t>(target[k])));
  }
  for (std::size_t k = 0; k < s.magnitude_count; ++k) {
    const FaultMagnitudeSpec& m = s.magnitudes[k];
    out += std::string(" ") + m.name + "=" + exact_number_text(magnitude[k]);
    if (std::string(m.unit) != "1") out += std::string(" ") + m.unit;
  }
  out += permanent() ? " (permanent)" : " for " + exact_number_text(duration_s) + " s";
  return out;
}

Fault parse_fault(const std::vector<std::string>& words) {
  if (words.empty())
    throw std::invalid_argument("fault needs a kind: " + join(fault_kind_names(), ", "));
  const FaultKindSpec* spec = find_fault_spec(words[0]);
  if (spec == nullptr)
    throw std::invalid_argument("unknown fault kind '" + words[0] + "'; did you mean '" +
                                nearest_name(words[0], fault_kind_names()).name +
                                "'? (fault kinds: " + join(fault_kind_names(), ", ") + ")");
  const std::string name = std::string("fault ") + spec->name;
  const std::size_t expected = spec->target_count + spec->magnitude_count;
  const std::size_t given = words.size() - 1;
  if (given != expected) {
    std::string usage = fault_usage(*spec);
    throw std::invalid_argument(name + " takes " + std::to_string(expected) +
                                (expected == 1 ? " argument" : " arguments") +
                                (usage.empty() ? "" : " (" + usage + ")") +
                                " and optionally 'for DURATION', got " + std::to_string(given));
  }
  Fault f;
  f.kind = spec->kind;
  std::size_t next = 1;
  for (std::size_t k = 0; k < spec->target_count; ++k, ++next) {
    const FaultTargetSpec& t = spec->targets[k];
    const std::string& word = words[next];
    if (t.is_tether_index()) {
      f.target[k] = parse_index(word, name + " " + t.name);
      continue;
    }
    const std::vector<std::string> choices = fault_target_choices(t);
    bool found = false;
    for (std::size_t c = 0; c < choices.size() && !found; ++c) {
      if (word == choices[c]) {
        f.target[k] = static_cast<std::int32_t>(c);
        found = true;
      }
    }
    if (!found)
      throw std::invalid_argument(name + " " + t.name + ": unknown '" + word + "'; did you mean '" +
                                  nearest_name(word, choices).name + "'? (" + join(choices, ", ") +
                                  ")");
  }
  for (std::size_t k = 0; k < spec->magnitude_count; ++k, ++next) {
    const FaultMagnitudeSpec& m = spec->magnitudes[k];
    const std::string what = name + " " + m.name + "[" + m.unit + "]";
    double x = 0;
    if (!read_number(words[next], x))
      throw std::invalid_argument(what + ": '" + words[next] + "' is not a number");
    if (!std::isfinite(x))
      throw std::invalid_argument(what + ": '" + words[next] + "' is not finite");
    if (x < m.min || x > m.max || (m.min_exclusive && x == m.min))
      throw std::invalid_argument(what + " = " + words[next] + " is out of range: must be " +
                                  range_text(m));
    f.magnitude[k] = x;
  }
  return f;
}

}  // namespace ves::io
