#include "io/event_script.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>
#include <system_error>

#include "io/nearest_name.hpp"
#include "physics/common/fnv1a.hpp"
#include "physics/common/number_text.hpp"

namespace ves::io {

namespace {

// ---- the table of event names -------------------------------------------------------------

// How the arguments after the name are read.
enum class ArgShape {
  kNone,              // stop
  kKeyChar,           // key CHAR
  kMessageText,       // message "TEXT"
  kOnOff,             // request damping on|off
  kTurningMode,       // request turning -2..+2
  kNumbers,           // N finite numbers
  kTetherAndNumbers,  // tether index W, then N finite numbers
  kFault,             // KIND ARGS... [for DUR], checked against io/fault_catalogue
};

struct EventSpec {
  EventKind kind;
  const char* name;  // as written in scripts ("request turning" for the requests)
  ArgShape shape;
  int numbers;           // count of numbers (kNumbers, kTetherAndNumbers)
  const char* usage;     // the arguments, for error messages
  const char* api_name;  // the seed Table 2 function this mirrors, "" if none
};

const EventSpec kSpecs[] = {
    {EventKind::kKey, "key", ArgShape::kKeyChar, 0, "CHAR", ""},
    {EventKind::kCutTether, "cut_tether", ArgShape::kTetherAndNumbers, 0, "W", "tether0_cut"},
    {EventKind::kRequestDamping, "request damping", ArgShape::kOnOff, 0, "on|off",
     "damping_mode_requested"},
    {EventKind::kRequestTurning, "request turning", ArgShape::kTurningMode, 0, "-2|-1|0|+1|+2",
     "turning_mode_requested"},
    {EventKind::kRequestInclinedThrust, "request inclined_thrust", ArgShape::kOnOff, 0, "on|off",
     "inclined_thrust_maximisation_mode_requested"},
    {EventKind::kMessage, "message", ArgShape::kMessageText, 0, "\"TEXT\"", "write_message"},
    {EventKind::kReelSpeed, "reel_speed", ArgShape::kTetherAndNumbers, 2,
     "W SPEED[m/s] TRANSITION_TIME[s]", "set_reel_speed"},
    {EventKind::kAuxReelSpeed, "aux_reel_speed", ArgShape::kTetherAndNumbers, 2,
     "W SPEED[m/s] TRANSITION_TIME[s]", "set_auxreel_speed"},
    {EventKind::kExtraReelSpeed, "extra_reel_speed", ArgShape::kTetherAndNumbers, 2,
     "W SPEED[m/s] TRANSITION_TIME[s]", "set_extrareel_speed"},
    {EventKind::kChangeLength, "change_length", ArgShape::kTetherAndNumbers, 2,
     "W DL[m] DURATION[s]", "change_tether_length"},
    {EventKind::kChangeExtraLength, "change_extra_length", ArgShape::kTetherAndNumbers, 2,
     "W DL[m] DURATION[s]", "change_extratether_length"},
    {EventKind::kGun, "gun", ArgShape::kNumbers, 2, "CURRENT[A] VOLTAGE[V]", "set_gun_CV"},
    {EventKind::kResistance, "resistance", ArgShape::kTetherAndNumbers, 1, "W R[Ohm]",
     "set_resistance"},
    {EventKind::kThrustScalar, "thrust_scalar", ArgShape::kTetherAndNumbers, 1, "W F[N]",
     "set_thrust_scalar"},
    {EventKind::kThrustVector, "thrust_vector", ArgShape::kTetherAndNumbers, 3,
     "W FX[N] FY[N] FZ[N]", "set_thrust_vector"},
    {EventKind::kAdditionalForce, "additional_force", ArgShape::kNumbers, 1, "DFDS[N/m]",
     "set_additional_force"},
    {EventKind::kFault, "fault", ArgShape::kFault, 0, "KIND ARGS... [for DURATION]", ""},
    {EventKind::kStop, "stop", ArgShape::kNone, 0, "", ""},
};

const EventSpec& spec_of(EventKind kind) {
  for (const EventSpec& s : kSpecs) {
    if (s.kind == kind) return s;
  }
  throw std::logic_error("event_script: no spec for an EventKind");  // table incomplete
}

constexpr const char* kRequestWord = "request";

// The words that may follow the time ("request" stands for all the requests), and the words
// that may follow "request".
std::vector<std::string> top_level_names() {
  std::vector<std::string> names;
  for (const EventSpec& s : kSpecs) {
    const std::string name = s.name;
    const std::string first = name.substr(0, name.find(' '));
    if (std::find(names.begin(), names.end(), first) == names.end()) names.push_back(first);
  }
  return names;
}

std::vector<std::string> request_names() {
  std::vector<std::string> names;
  const std::string prefix = std::string(kRequestWord) + " ";
  for (const EventSpec& s : kSpecs) {
    const std::string name = s.name;
    if (name.compare(0, prefix.size(), prefix) == 0) names.push_back(name.substr(prefix.size()));
  }
  return names;
}

// The n-th word of a usage string ("W SPEED[m/s] ..." -> "SPEED[m/s]" for n = 1).
std::string usage_word(const std::string& usage, std::size_t n) {
  std::istringstream words(usage);
  std::string word;
  for (std::size_t k = 0; words >> word; ++k) {
    if (k == n) return word;
  }
  return "";
}

std::string join(const std::vector<std::string>& words) {
  std::string out;
  for (const std::string& w : words) out += (out.empty() ? "" : ", ") + w;
  return out;
}

// ---- number formatting and parsing ---------------------------------------------------------

// A whole token as a double (locale-independent; one optional leading '+' or '-'). Returns
// false when the token is not a number; "nan" and "inf" are numbers here (callers check
// finiteness so that the message can say "not finite").
bool read_double(const std::string& token, double& out) {
  const char* begin = token.data();
  const char* end = begin + token.size();
  if (begin != end && *begin == '+') {
    ++begin;
    if (begin != end && (*begin == '+' || *begin == '-')) return false;  // "+-5"
  }
  const auto result = std::from_chars(begin, end, out);
  return begin != end && result.ec == std::errc() && result.ptr == end;
}

std::string quote(const std::string& text) {
  std::string out = "\"";
  for (char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    out += c;
  }
  return out + "\"";
}

// ---- tokens ---------------------------------------------------------------------------------

struct Token {
  std::string text;
  bool quoted = false;
};

// One line split into words; '#' outside quotes starts a comment; "..." is one word with \" and
// \\ escapes. Throws std::invalid_argument with the reason on a malformed line.
std::vector<Token> tokenize(const std::string& line) {
  std::vector<Token> tokens;
  std::size_t i = 0;
  while (i < line.size()) {
    const char c = line[i];
    if (c == ' ' || c == '\t') {
      ++i;
      continue;
    }
    if (c == '#') break;
    Token token;
    if (c == '"') {
      token.quoted = true;
      bool closed = false;
      for (++i; i < line.size(); ++i) {
        if (line[i] == '\\') {
          if (i + 1 == line.size()) break;
          token.text += line[++i];
        } else if (line[i] == '"') {
          closed = true;
          ++i;
          break;
        } else {
          token.text += line[i];
        }
      }
      if (!closed) throw std::invalid_argument("unterminated string (a '\"' is missing)");
      if (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '#')
        throw std::invalid_argument("no space after the closing '\"'");
    } else {
      while (i < line.size() && line[i] != ' ' && line[i] != '\t' && line[i] != '#') {
        if (line[i] == '"')
          throw std::invalid_argument("'\"' inside the word '" + token.text +
                                      "...' (quote the whole word)");
        token.text += line[i++];
      }
    }
    tokens.push_back(std::move(token));
  }
  return tokens;
}

// ---- one line -------------------------------------------------------------------------------

// The parts of one line; static functions that throw std::invalid_argument with the reason.
struct LineParser {
  [[noreturn]] static void fail(const std::string& reason) { throw std::invalid_argument(reason); }

  // A time [s]: seconds ("600", "3.6e3") or H:MM:SS[.s] ("1:30:00").
  static double parse_time_value(const std::string& text, const std::string& token) {
    double seconds = 0;
    if (text.find(':') == std::string::npos) {
      if (!read_double(text, seconds)) fail("'" + token + "' is not a time");
    } else {
      // H:MM:SS with whole hours and minutes, minutes and seconds below 60.
      const std::size_t c1 = text.find(':');
      const std::size_t c2 = text.find(':', c1 + 1);
      if (c2 == std::string::npos || text.find(':', c2 + 1) != std::string::npos)
        fail("'" + token + "' is not a time: use seconds or H:MM:SS");
      const std::string h = text.substr(0, c1), m = text.substr(c1 + 1, c2 - c1 - 1),
                        s = text.substr(c2 + 1);
      const auto whole = [](const std::string& w) {
        return !w.empty() &&
               std::all_of(w.begin(), w.end(), [](char ch) { return ch >= '0' && ch <= '9'; });
      };
      double sec = 0;
      if (!whole(h) || !whole(m) || m.size() != 2 || s.empty() || s[0] < '0' || s[0] > '9' ||
          !read_double(s, sec))
        fail("'" + token + "' is not a time: use seconds or H:MM:SS");
      const double hours = std::stod(h), minutes = std::stod(m);
      if (minutes >= 60 || !(sec < 60))
        fail("'" + token + "': minutes and seconds must be below 60");
      seconds = hours * 3600.0 + minutes * 60.0 + sec;
    }
    if (!std::isfinite(seconds)) fail("time '" + token + "' is not finite");
    if (seconds < 0) fail("time '" + token + "' is negative");
    return seconds;
  }

  static double parse_finite(const std::string& text, const std::string& what) {
    double x = 0;
    if (!read_double(text, x)) fail(what + ": '" + text + "' is not a number");
    if (!std::isfinite(x)) fail(what + ": '" + text + "' is not finite");
    return x;
  }

  static std::int32_t parse_tether(const std::string& text) {
    long long w = 0;
    const char* begin = text.data();
    const char* end = begin + text.size();
    if (begin != end && *begin == '+') ++begin;
    const auto result = std::from_chars(begin, end, w);
    if (result.ec != std::errc() || result.ptr != end) {
      double x = 0;
      if (read_double(text, x)) fail("tether index '" + text + "' is not a whole number");
      fail("tether index '" + text + "' is not a number");
    }
    if (w < 0) fail("tether index " + text + " is negative (tethers are numbered from 0)");
    if (w > std::numeric_limits<std::int32_t>::max())
      fail("tether index " + text + " is too large");
    return static_cast<std::int32_t>(w);
  }

  // Reads the arguments tokens[first..] of `spec` into `event`.
  static void parse_arguments(const EventSpec& spec, const std::vector<Token>& tokens,
                              std::size_t first, Event& event) {
    if (spec.shape == ArgShape::kFault) {
      parse_fault_arguments(tokens, first, event);
      return;
    }
    const std::size_t given = tokens.size() - first;
    std::size_t expected = 1;
    switch (spec.shape) {
      case ArgShape::kNone:
        expected = 0;
        break;
      case ArgShape::kNumbers:
        expected = static_cast<std::size_t>(spec.numbers);
        break;
      case ArgShape::kTetherAndNumbers:
        expected = 1 + static_cast<std::size_t>(spec.numbers);
        break;
      default:
        break;
    }
    if (given != expected) {
      std::string reason = std::string(spec.name) + " takes " + std::to_string(expected) +
                           (expected == 1 ? " argument" : " arguments");
      if (expected > 0) reason += " (" + std::string(spec.usage) + ")";
      reason += ", got " + std::to_string(given);
      if (spec.shape == ArgShape::kMessageText && given > 1)
        reason += " (put the text in double quotes)";
      fail(reason);
    }
    const std::string name = spec.name;
    switch (spec.shape) {
      case ArgShape::kNone:
      case ArgShape::kFault:  // parse_fault_arguments
        break;
      case ArgShape::kKeyChar: {
        const Token& t = tokens[first];
        if (!t.quoted && t.text == "space") {
          event.text = " ";
        } else if (t.text.size() == 1 && static_cast<unsigned char>(t.text[0]) >= 32 &&
                   static_cast<unsigned char>(t.text[0]) < 127) {
          event.text = t.text;
        } else if (!t.quoted && find_key_binding(t.text) != nullptr) {
          fail("key '" + t.text +
               "' is a viewer-only special key; scripts send one printable character");
        } else {
          fail("key takes one printable character (or the word space), got '" + t.text +
               "'; quote '#' and '\"' as \"#\" and \"\\\"\"");
        }
        break;
      }
      case ArgShape::kMessageText: {
        event.text = tokens[first].text;
        if (event.text.size() > kMaxEventMessageBytes)
          fail("message is " + std::to_string(event.text.size()) + " bytes long; at most " +
               std::to_string(kMaxEventMessageBytes) + " are shown");
        break;
      }
      case ArgShape::kOnOff: {
        const std::string& v = tokens[first].text;
        if (v == "on") {
          event.value[0] = 1;
        } else if (v == "off") {
          event.value[0] = 0;
        } else {
          fail(name + " takes on or off, got '" + v + "'");
        }
        break;
      }
      case ArgShape::kTurningMode: {
        const std::string& v = tokens[first].text;
        static const char* const kModes[] = {"-2", "-1", "0", "+1", "+2", "1", "2", "+0", "-0"};
        if (std::find_if(std::begin(kModes), std::end(kModes),
                         [&v](const char* m) { return v == m; }) == std::end(kModes))
          fail(name + " takes -2, -1, 0, +1 or +2 (-2/+2 reverse/Y-directed, -1/+1 " +
               "reverse/X-directed, 0 none), got '" + v + "'");
        event.value[0] = static_cast<double>(std::stoi(v));  // "-0" becomes +0.0
        break;
      }
      case ArgShape::kTetherAndNumbers:
        event.tether = parse_tether(tokens[first].text);
        ++first;
        [[fallthrough]];
      case ArgShape::kNumbers:
        for (std::size_t k = 0; k < static_cast<std::size_t>(spec.numbers); ++k) {
          // Name the argument as the usage does ("reel_speed SPEED[m/s]: ...").
          const std::size_t word = k + (spec.shape == ArgShape::kTetherAndNumbers ? 1 : 0);
          event.value[k] =
              parse_finite(tokens[first + k].text, name + " " + usage_word(spec.usage, word));
        }
        break;
    }
  }

  // fault KIND ARGS... [for DUR]: the catalogue checks KIND and ARGS, DUR is a time > 0.
  static void parse_fault_arguments(const std::vector<Token>& tokens, std::size_t first,
                                    Event& event) {
    std::vector<std::string> words;
    for (std::size_t k = first; k < tokens.size(); ++k) words.push_back(tokens[k].text);
    double duration_s = kPermanentFault;
    const std::size_t n = words.size();
    if (n >= 2 && words[n - 2] == "for") {
      duration_s = parse_time_value(words[n - 1], words[n - 1]);
      if (!(duration_s > 0))
        fail("fault " + words[0] + ": the duration after 'for' must be > 0 (leave 'for' out " +
             "for a permanent fault)");
      words.resize(n - 2);
    } else if (n >= 1 && words[n - 1] == "for") {
      fail("fault: 'for' needs a duration (seconds or H:MM:SS)");
    }
    event.fault = parse_fault(words);
    if (duration_s != kPermanentFault && fault_spec(event.fault.kind).permanent_only)
      fail("fault " + words[0] + " cannot clear (the damage is permanent): leave out 'for " +
           "DURATION'");
    event.fault.duration_s = duration_s;
    event.tether = event.fault.tether();
  }

  // The spec named by tokens[1] (and tokens[2] for "request"); `next` is set to the index of
  // the first argument.
  static const EventSpec& find_spec(const std::vector<Token>& tokens, std::size_t& next) {
    if (tokens.size() < 2) fail("an event name must follow the time");
    const std::string& word = tokens[1].text;
    if (word == kRequestWord) {
      if (tokens.size() < 3) fail("request needs a name: " + join(request_names()));
      const std::string full = std::string(kRequestWord) + " " + tokens[2].text;
      for (const EventSpec& s : kSpecs) {
        if (full == s.name) {
          next = 3;
          return s;
        }
      }
      fail("unknown request '" + tokens[2].text + "'; did you mean '" +
           nearest_name(tokens[2].text, request_names()).name +
           "'? (requests: " + join(request_names()) + ")");
    }
    for (const EventSpec& s : kSpecs) {
      if (word == s.name) {
        next = 2;
        return s;
      }
    }
    // A C API name: point to the event that mirrors it.
    for (const EventSpec& s : kSpecs) {
      if (*s.api_name != '\0' && word == s.api_name)
        fail("unknown event '" + word + "'; the event for " + word + "() is '" + s.name + "'");
    }
    fail("unknown event '" + word + "'; did you mean '" +
         nearest_name(word, top_level_names()).name + "'? (events: " + join(top_level_names()) +
         ")");
  }
};

}  // namespace

// ---- The key option ---------------------------------------------------------------------------

std::vector<Event> parse_key_option(const std::string& text) {
  std::vector<Event> out;
  std::size_t start = 0;
  while (start < text.size()) {
    std::size_t comma = text.find(',', start);
    if (comma == std::string::npos) comma = text.size();
    const std::string item = text.substr(start, comma - start);
    start = comma + 1;
    if (item.empty()) continue;
    const std::size_t colon = item.rfind(':');
    const std::string key = colon == std::string::npos ? "" : item.substr(colon + 1);
    char* end = nullptr;
    const std::string time_text = colon == std::string::npos ? item : item.substr(0, colon);
    const double t = std::strtod(time_text.c_str(), &end);
    if (key.empty() || (key.size() > 1 && find_key_binding(key) == nullptr) || time_text.empty() ||
        *end != '\0' || !std::isfinite(t) || t < 0)
      throw EventScriptError("option key", 0,
                             "'" + item +
                                 "' is not T:K (a time >= 0 in seconds and one character, or a "
                                 "key name such as Esc or Left)");
    Event e;
    e.time_s = t;
    e.kind = EventKind::kKey;
    e.text = key;
    e.file = "option key";
    out.push_back(e);
  }
  return out;
}

EventScript with_events(const EventScript& script, const std::vector<Event>& more) {
  if (more.empty()) return script;
  std::vector<Event> all = script.events();
  all.insert(all.end(), more.begin(), more.end());
  return EventScript(script.source_name(), std::move(all));
}

// ---- EventScriptError -------------------------------------------------------------------------

EventScriptError::EventScriptError(const std::string& file, int line, const std::string& message)
    : std::runtime_error((line > 0 ? file + ":" + std::to_string(line) : file) + ": " + message),
      file_(file),
      line_(line) {}

// ---- Event --------------------------------------------------------------------------------------

const char* event_name(EventKind kind) {
  return spec_of(kind).name;
}

std::size_t Event::value_count() const {
  const EventSpec& s = spec_of(kind);
  switch (s.shape) {
    case ArgShape::kOnOff:
    case ArgShape::kTurningMode:
      return 1;
    case ArgShape::kNumbers:
    case ArgShape::kTetherAndNumbers:
      return static_cast<std::size_t>(s.numbers);
    default:
      return 0;
  }
}

std::string Event::command_text() const {
  const EventSpec& s = spec_of(kind);
  std::string out = s.name;
  switch (s.shape) {
    case ArgShape::kNone:
      break;
    case ArgShape::kKeyChar:
      if (text == " ") {
        out += " space";
      } else if (text == "#" || text == "\"" || text == "\\") {
        out += " " + quote(text);
      } else {
        out += " " + text;
      }
      break;
    case ArgShape::kMessageText:
      out += " " + quote(text);
      break;
    case ArgShape::kFault:
      out += " " + fault.command_text();
      break;
    case ArgShape::kOnOff:
      out += on() ? " on" : " off";
      break;
    case ArgShape::kTurningMode:
      out += turning_mode() > 0 ? " +" + std::to_string(turning_mode())
                                : " " + std::to_string(turning_mode());
      break;
    case ArgShape::kTetherAndNumbers:
    case ArgShape::kNumbers:
      if (s.shape == ArgShape::kTetherAndNumbers) out += " " + std::to_string(tether);
      for (std::size_t k = 0; k < value_count(); ++k) out += " " + exact_number_text(value[k]);
      break;
  }
  return out;
}

std::string Event::where() const {
  return file + ":" + std::to_string(line);
}

std::string Event::describe() const {
  return "t=" + exact_number_text(time_s) + " s " + command_text() + " (" + where() + ")";
}

// ---- EventScript ----------------------------------------------------------------------------

EventScript::EventScript(std::string source_name, std::vector<Event> events)
    : source_name_(std::move(source_name)), events_(std::move(events)) {
  std::stable_sort(events_.begin(), events_.end(),
                   [](const Event& a, const Event& b) { return a.time_s < b.time_s; });
}

EventScript::Range EventScript::pop_due(double t_s) {
  if (std::isnan(t_s)) throw std::invalid_argument("EventScript::pop_due: the time t_s is NaN");
  const std::size_t first = next_;
  while (next_ < events_.size() && events_[next_].time_s <= t_s) ++next_;
  const Event* base = events_.data();
  return Range{base + first, base + next_};
}

double EventScript::next_time_s() const {
  return has_pending() ? events_[next_].time_s : std::numeric_limits<double>::infinity();
}

void EventScript::set_delivered_count(std::size_t n) {
  if (n > events_.size())
    throw std::invalid_argument("EventScript::set_delivered_count: " + std::to_string(n) +
                                " delivered events, but the script " +
                                (source_name_.empty() ? "" : "'" + source_name_ + "' ") +
                                "has only " + std::to_string(events_.size()));
  next_ = n;
}

std::uint64_t EventScript::fingerprint() const {
  Fnv1a64 f;
  f.add_value(events_.size());
  for (const Event& e : events_) {
    f.add_value(e.time_s);
    f.add_value(static_cast<int>(e.kind));
    f.add_value(e.tether);
    for (double v : e.value) f.add_value(v);
    f.add_value(e.text.size());
    f.add_text(e.text);
    if (e.kind == EventKind::kFault) {
      f.add_value(static_cast<int>(e.fault.kind));
      for (std::int32_t t : e.fault.target) f.add_value(t);
      for (double m : e.fault.magnitude) f.add_value(m);
      f.add_value(e.fault.duration_s);
    }
  }
  return f.value();
}

void EventScript::check_tether_indices(int tether_count) const {
  if (tether_count < 0)
    throw std::invalid_argument("EventScript::check_tether_indices: tether_count " +
                                std::to_string(tether_count) + " is negative");
  for (const Event& e : events_) {
    if (e.tether >= tether_count)
      throw EventScriptError(e.file, e.line,
                             std::string(event_name(e.kind)) + ": tether " +
                                 std::to_string(e.tether) + " does not exist (the rig has " +
                                 std::to_string(tether_count) + " tethers, numbered 0.." +
                                 std::to_string(tether_count - 1) + ")");
  }
}

// ---- parsing --------------------------------------------------------------------------------

EventScript parse_event_script_string(const std::string& text, const std::string& source_name,
                                      const EventParseOptions& options) {
  constexpr std::size_t kMaxReportedErrors = 20;
  std::vector<Event> events;
  std::vector<std::pair<int, std::string>> errors;  // line, reason
  double previous_time_s = 0;  // base of relative times: the previous event in file order
  int previous_line = 0;

  std::size_t pos = 0;
  if (text.compare(0, 3, "\xEF\xBB\xBF") == 0) pos = 3;  // UTF-8 byte order mark
  for (int line_number = 1; pos <= text.size(); ++line_number) {
    std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) end = text.size();
    std::string line = text.substr(pos, end - pos);
    pos = end + 1;
    if (!line.empty() && line.back() == '\r') line.pop_back();  // CRLF files

    try {
      const std::vector<Token> tokens = tokenize(line);
      if (tokens.empty()) continue;

      // The time: t=SECONDS, t=H:MM:SS, or t=+... relative to the previous event.
      const Token& time_token = tokens[0];
      if (time_token.quoted || time_token.text.compare(0, 2, "t=") != 0)
        throw std::invalid_argument(
            "a line must start with a time such as t=600, t=+60 or "
            "t=1:30:00; got '" +
            time_token.text + "'");
      std::string time_text = time_token.text.substr(2);
      const bool relative = !time_text.empty() && time_text[0] == '+';
      if (relative) time_text.erase(0, 1);
      if (relative && !time_text.empty() && (time_text[0] == '+' || time_text[0] == '-'))
        throw std::invalid_argument("'" + time_token.text + "' is not a time");
      if (time_text.empty()) throw std::invalid_argument("no time after '" + time_token.text + "'");
      const double value_s = LineParser::parse_time_value(time_text, time_token.text);

      Event event;
      event.time_s = relative ? previous_time_s + value_s : value_s;
      if (!options.allow_unordered_times && event.time_s < previous_time_s)
        throw std::invalid_argument(
            "time " + exact_number_text(event.time_s) + " s is before the previous event's time " +
            exact_number_text(previous_time_s) + " s (line " + std::to_string(previous_line) +
            "); times must not decrease in this script");
      std::size_t first_argument = 0;
      const EventSpec& spec = LineParser::find_spec(tokens, first_argument);
      event.kind = spec.kind;
      LineParser::parse_arguments(spec, tokens, first_argument, event);
      event.file = source_name;
      event.line = line_number;
      previous_time_s = event.time_s;
      previous_line = line_number;
      events.push_back(std::move(event));
    } catch (const std::invalid_argument& e) {
      errors.emplace_back(line_number, e.what());
    }
  }

  if (!errors.empty()) {
    // One exception for every bad line: the first in file()/line(), the rest appended.
    std::string message = errors[0].second;
    for (std::size_t k = 1; k < errors.size() && k < kMaxReportedErrors; ++k)
      message +=
          "\n" + source_name + ":" + std::to_string(errors[k].first) + ": " + errors[k].second;
    if (errors.size() > kMaxReportedErrors)
      message += "\n" + source_name + ": ... and " +
                 std::to_string(errors.size() - kMaxReportedErrors) + " more bad lines";
    throw EventScriptError(source_name, errors[0].first, message);
  }
  return EventScript(source_name, std::move(events));
}

EventScript parse_event_script(const std::string& path, const EventParseOptions& options) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    throw EventScriptError(path, 0, "is a directory, not an event script");
  std::ifstream in(path, std::ios::binary);
  if (!in)
    throw EventScriptError(path, 0,
                           std::string("cannot open the event script: ") + std::strerror(errno));
  std::ostringstream content;
  content << in.rdbuf();
  if (in.bad()) throw EventScriptError(path, 0, "read error in the event script");
  return parse_event_script_string(content.str(), path, options);
}

EventScript load_event_script(const std::string& path, bool required,
                              const EventParseOptions& options) {
  if (path.empty()) return EventScript();
  std::error_code ec;
  if (!required && !std::filesystem::exists(path, ec)) return EventScript();
  return parse_event_script(path, options);
}

bool apply_request_event(const Event& event, UserRequestState& state) {
  switch (event.kind) {
    case EventKind::kRequestDamping:
      state.damping_mode = event.on();
      return true;
    case EventKind::kRequestTurning:
      state.turning_mode = event.turning_mode();
      return true;
    case EventKind::kRequestInclinedThrust:
      state.inclined_thrust_maximisation = event.on();
      return true;
    case EventKind::kCutTether:
      if (event.tether == 0) state.tether0_cut = true;
      return true;
    default:
      return false;
  }
}

}  // namespace ves::io
