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
     "reel speed commands beyond the reduced limits are clamped with the codes of a limit "
     "(VES_CLAMPED above, VES_TOO_SMALL below); HardwareLimits still shows the nominal limits"},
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
