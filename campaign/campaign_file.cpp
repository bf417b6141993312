#include "campaign_file.hpp"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calendar_dates.hpp"
#include "io/nearest_name.hpp"
#include "io/options.hpp"
#include "physics/common/number_text.hpp"
#include "summary_quantities.hpp"

namespace ves::campaign {
namespace {

namespace fs = std::filesystem;

const std::vector<std::string> kSections = {"campaign", "base", "vary", "random"};
const std::vector<std::string> kCampaignKeys = {
    "name", "output_dir", "workers",  "domain_ids",  "partition", "flight",        "algorithm",
    "keep", "summary",    "sim_node", "flight_node", "plots",     "slurm_options", "slurm_chunk"};
// sim_node options the campaign sets for every run itself.
const std::vector<std::string> kReservedOptions = {"output",    "restore", "domain_id",
                                                   "partition", "pacing",  "algorithm"};
// sim_node options whose values are file or folder names (relative: to the campaign file).
const std::vector<std::string> kPathOptions = {"config", "eventfile", "model", "omni_dir",
                                               "qos_file"};

bool contains(const std::vector<std::string>& list, const std::string& s) {
  for (const auto& x : list)
    if (x == s) return true;
  return false;
}

std::string trim(const std::string& s) {
  std::size_t a = 0, b = s.size();
  while (a < b && std::isspace(static_cast<unsigned char>(s[a]))) ++a;
  while (b > a && std::isspace(static_cast<unsigned char>(s[b - 1]))) --b;
  return s.substr(a, b - a);
}

std::string did_you_mean(const std::string& word, const std::vector<std::string>& names) {
  const io::NearestName near = io::nearest_name(word, names, io::LetterCase::kIgnored);
  if (near.name.empty() || near.distance > std::max<std::size_t>(2, word.size() / 3)) return "";
  return "; did you mean '" + near.name + "'?";
}

[[noreturn]] void fail(const std::string& origin, const std::string& reason) {
  throw CampaignFileError(origin + ": " + reason);
}

// Comma-separated items; "..." items may hold commas and spaces (the quotes are removed).
std::vector<std::string> split_list(const std::string& text, const std::string& origin) {
  std::vector<std::string> items;
  std::string cur;
  bool quoted = false, was_quoted = false;
  for (char c : text) {
    if (c == '"') {
      quoted = !quoted;
      was_quoted = true;
    } else if (c == ',' && !quoted) {
      items.push_back(was_quoted ? cur : trim(cur));
      cur.clear();
      was_quoted = false;
    } else if (!(was_quoted && !quoted && std::isspace(static_cast<unsigned char>(c)))) {
      if (!(cur.empty() && !quoted && std::isspace(static_cast<unsigned char>(c)))) cur += c;
    }
  }
  if (quoted) fail(origin, "unbalanced quotes in '" + text + "'");
  items.push_back(was_quoted ? cur : trim(cur));
  return items;
}

std::vector<std::string> split_words(const std::string& text) {
  std::istringstream in(text);
  std::vector<std::string> words;
  for (std::string w; in >> w;) words.push_back(w);
  return words;
}

double number(const std::string& text, const std::string& what, const std::string& origin) {
  char* end = nullptr;
  const double v = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(v))
    fail(origin, what + ": '" + text + "' is not a number");
  return v;
}

long long whole_number(const std::string& text, const std::string& what,
                       const std::string& origin) {
  const double v = number(text, what, origin);
  if (v != std::floor(v)) fail(origin, what + ": '" + text + "' is not a whole number");
  return static_cast<long long>(v);
}

// The registered sim_node option of a [base]/[vary]/[random] line, or a clear error.
const io::OptionSpec& sim_node_option(const std::string& name, const std::string& origin) {
  const io::OptionSpec* spec = io::find_option(name);
  if (!spec) {
    const std::string near = io::nearest_option_name(name);
    fail(origin, "unknown sim_node option '" + name + "'" +
                     (near.empty() ? "" : "; did you mean '" + near + "'?") +
                     " (sim_node --help lists every option)");
  }
  if (contains(kReservedOptions, spec->name))
    fail(origin, "option " + spec->name +
                     " is set by the campaign for each run (output folder, DDS domain and "
                     "partition, pacing and algorithm come from [campaign]); remove it");
  return *spec;
}

std::string resolve_path(const std::string& folder, const std::string& value) {
  if (value.empty() || fs::path(value).is_absolute()) return value;
  return (fs::path(folder) / value).lexically_normal().string();
}

// A sim_node option value as the run gets it: paths made absolute.
std::string run_value(const io::OptionSpec& spec, const std::string& folder,
                      const std::string& value) {
  return contains(kPathOptions, spec.name) ? resolve_path(folder, value) : value;
}

std::vector<std::string> expand_axis(const io::OptionSpec& spec, const std::string& value,
                                     const std::string& origin) {
  const std::vector<std::string> words = split_words(value);
  const std::string what = "[vary] " + spec.name;
  if (!words.empty() && words[0] == "grid") {
    if (words.size() != 4) fail(origin, what + ": expected 'grid FROM TO COUNT'");
    const double from = number(words[1], what + " FROM", origin);
    const double to = number(words[2], what + " TO", origin);
    const long long count = whole_number(words[3], what + " COUNT", origin);
    if (count < 1) fail(origin, what + ": COUNT must be at least 1");
    std::vector<std::string> out;
    for (long long i = 0; i < count; ++i) {
      const double v = count == 1 ? from : from + (to - from) * double(i) / double(count - 1);
      if (spec.type() == io::OptionType::kInt && v != std::floor(v))
        fail(origin, what + " is an integer option; grid value " + exact_number_text(v) +
                         " is not a whole number");
      out.push_back(spec.type() == io::OptionType::kInt ? std::to_string((long long)v)
                                                        : exact_number_text(v));
    }
    return out;
  }
  if (!words.empty() && words[0] == "dates") {
    if (words.size() != 4) fail(origin, what + ": expected 'dates FROM TO DAYS' (YYYYMMDD)");
    const long long from = whole_number(words[1], what + " FROM", origin);
    const long long to = whole_number(words[2], what + " TO", origin);
    const long long step = whole_number(words[3], what + " DAYS", origin);
    if (!io::is_valid_yyyymmdd(from))
      fail(origin, what + ": FROM " + words[1] + " is not a date YYYYMMDD");
    if (!io::is_valid_yyyymmdd(to))
      fail(origin, what + ": TO " + words[2] + " is not a date YYYYMMDD");
    if (step < 1) fail(origin, what + ": DAYS must be at least 1");
    if (to < from) fail(origin, what + ": TO is before FROM");
    std::vector<std::string> out;
    for (long long d = days_from_yyyymmdd(from); d <= days_from_yyyymmdd(to); d += step)
      out.push_back(std::to_string(yyyymmdd_from_days(d)));
    return out;
  }
  std::vector<std::string> items = split_list(value, origin);
  if (!words.empty() && words[0] == "list") items = split_list(trim(value).substr(4), origin);
  return items;
}

void parse_campaign_key(CampaignFile& c, const SettingLine& s) {
  const std::string& v = s.value;
  if (s.name == "name") {
    if (v.empty() || v.find_first_of("/ \t") != std::string::npos)
      fail(s.origin, "name must be a non-empty word without '/' or spaces");
    c.name = v;
  } else if (s.name == "output_dir") {
    c.output_dir = resolve_path(c.folder, v);
  } else if (s.name == "workers") {
    c.workers = int(whole_number(v, "workers", s.origin));
    if (c.workers < 0) fail(s.origin, "workers must be >= 0 (0: the number of cores)");
  } else if (s.name == "domain_ids") {
    const std::size_t dash = v.find('-');
    const std::string a = trim(v.substr(0, dash));
    const std::string b = dash == std::string::npos ? a : trim(v.substr(dash + 1));
    c.first_domain_id = int(whole_number(a, "domain_ids", s.origin));
    c.last_domain_id = int(whole_number(b, "domain_ids", s.origin));
    if (c.first_domain_id < 0 || c.last_domain_id > 232 || c.last_domain_id < c.first_domain_id)
      fail(s.origin, "domain_ids must be FIRST-LAST within 0-232 (Fast DDS domain ids)");
  } else if (s.name == "partition") {
    if (v.empty()) fail(s.origin, "partition must not be empty");
    c.partition = v;
  } else if (s.name == "flight") {
    if (v == "in-process")
      c.flight = FlightPlacement::kInProcess;
    else if (v == "lockstep")
      c.flight = FlightPlacement::kLockstep;
    else
      fail(s.origin, "flight must be 'in-process' or 'lockstep', not '" + v + "'" +
                         did_you_mean(v, {"in-process", "lockstep"}));
  } else if (s.name == "algorithm") {
    c.flight_algorithm = v.find('/') != std::string::npos ? resolve_path(c.folder, v) : v;
  } else if (s.name == "keep") {
    c.keep.clear();  // empty: keep only the status and summary
    for (const std::string& k : v.empty() ? std::vector<std::string>{} : split_list(v, s.origin)) {
      if (!contains(keepable_outputs(), k))
        fail(s.origin, "keep: unknown output '" + k + "'" + did_you_mean(k, keepable_outputs()) +
                           " (outputs: csv nc events log checkpoint)");
      c.keep.push_back(k);
    }
  } else if (s.name == "summary") {
    c.summary.clear();
    std::vector<std::string> names;
    for (const QuantitySpec& q : summary_quantity_specs()) names.push_back(q.name);
    for (const std::string& q : split_list(v, s.origin)) {
      if (!find_summary_quantity(q))
        fail(s.origin, "summary: unknown quantity '" + q + "'" + did_you_mean(q, names) +
                           " (docs/campaigns.md lists them)");
      c.summary.push_back(q);
    }
  } else if (s.name == "sim_node") {
    c.sim_node = resolve_path(c.folder, v);
  } else if (s.name == "flight_node") {
    c.flight_node = resolve_path(c.folder, v);
  } else if (s.name == "plots") {
    if (!io::parse_bool_text(v, c.plots)) fail(s.origin, "plots must be true or false");
  } else if (s.name == "slurm_options") {
    c.slurm_options = v;
  } else if (s.name == "slurm_chunk") {
    c.slurm_chunk = int(whole_number(v, "slurm_chunk", s.origin));
    if (c.slurm_chunk < 1) fail(s.origin, "slurm_chunk must be at least 1");
  }
}

void parse_random_line(CampaignFile& c, const SettingLine& s) {
  if (s.name == "draws") {
    c.draws = int(whole_number(s.value, "[random] draws", s.origin));
    if (c.draws < 1) fail(s.origin, "[random] draws must be at least 1");
    return;
  }
  if (s.name == "seed") {
    c.random_seed = std::uint64_t(whole_number(s.value, "[random] seed", s.origin));
    return;
  }
  const io::OptionSpec& spec = sim_node_option(s.name, s.origin);
  if (spec.type() != io::OptionType::kDouble)
    fail(s.origin, "[random] " + spec.name + " is a " + io::option_type_name(spec.type()) +
                       " option; only real-valued (double) options can be drawn at random");
  const std::vector<std::string> w = split_words(s.value);
  Dispersion d;
  d.option = spec.name;
  d.origin = s.origin;
  if (w.size() != 3 || (w[0] != "uniform" && w[0] != "normal"))
    fail(s.origin, "[random] " + spec.name + ": expected 'uniform LOW HIGH' or 'normal MEAN SD'" +
                       (w.empty() ? "" : did_you_mean(w[0], {"uniform", "normal"})));
  d.kind = w[0] == "uniform" ? Dispersion::Kind::kUniform : Dispersion::Kind::kNormal;
  d.a = number(w[1], "[random] " + spec.name, s.origin);
  d.b = number(w[2], "[random] " + spec.name, s.origin);
  if (d.kind == Dispersion::Kind::kUniform && !(d.b > d.a))
    fail(s.origin, "[random] " + spec.name + ": uniform needs LOW < HIGH");
  if (d.kind == Dispersion::Kind::kNormal && !(d.b >= 0))
    fail(s.origin, "[random] " + spec.name + ": normal needs SD >= 0");
  c.dispersions.push_back(d);
}

}  // namespace

const std::vector<std::string>& keepable_outputs() {
  static const std::vector<std::string> outputs = {"csv", "nc", "events", "log", "checkpoint"};
  return outputs;
}

CampaignFile parse_campaign_text(const std::string& text, const std::string& path) {
  CampaignFile c;
  c.path = path;
  c.folder = fs::absolute(fs::path(path)).parent_path().lexically_normal().string();
  c.name = fs::path(path).stem().string();
  c.first_domain_id = 100;
  c.last_domain_id = 199;
  c.flight_algorithm = "spin_control";
  c.keep = {"csv", "events", "log"};
  c.summary = {"final_delta_v",     "min_root_tension", "max_root_tension",
               "spin_period_drift", "slack_events",     "fault_recovery_time"};

  std::istringstream in(text);
  std::string line, section;
  int line_no = 0;
  std::vector<SettingLine> campaign_lines;
  std::vector<std::string> seen;  // "section.name", for duplicates
  bool random_section = false;
  io::Options base_check;  // [base] values through the option registry
  while (std::getline(in, line)) {
    ++line_no;
    const std::string origin = path + ":" + std::to_string(line_no);
    bool quoted = false;
    std::size_t cut = line.size();
    for (std::size_t i = 0; i < line.size(); ++i) {
      if (line[i] == '"') quoted = !quoted;
      if (line[i] == '#' && !quoted) {
        cut = i;
        break;
      }
    }
    const std::string content = trim(line.substr(0, cut));
    if (content.empty()) continue;
    if (content.front() == '[') {
      if (content.back() != ']') fail(origin, "a section header is [NAME]");
      section = trim(content.substr(1, content.size() - 2));
      if (!contains(kSections, section))
        fail(origin, "unknown section [" + section + "]" + did_you_mean(section, kSections) +
                         " (sections: [campaign] [base] [vary] [random])");
      random_section = random_section || section == "random";
      continue;
    }
    const std::size_t eq = content.find('=');
    if (eq == std::string::npos) fail(origin, "expected 'name = value'");
    SettingLine s{trim(content.substr(0, eq)), trim(content.substr(eq + 1)), origin};
    if (s.name.empty()) fail(origin, "missing name before '='");
    if (section.empty())
      fail(origin, "'" + s.name + "' is outside a section; start with [campaign]");
    const std::string key = section + "." + s.name;
    if (contains(seen, key)) fail(origin, "[" + section + "] " + s.name + " is given twice");
    seen.push_back(key);
    // A whole quoted value (not lists: [vary] items are quoted one by one).
    if (section != "vary" && s.value.size() >= 2 && s.value.front() == '"' && s.value.back() == '"')
      s.value = s.value.substr(1, s.value.size() - 2);

    if (section == "campaign") {
      if (!contains(kCampaignKeys, s.name))
        fail(origin, "unknown [campaign] setting '" + s.name + "'" +
                         did_you_mean(s.name, kCampaignKeys) + " (docs/campaigns.md lists them)");
      campaign_lines.push_back(s);
    } else if (section == "base") {
      const io::OptionSpec& spec = sim_node_option(s.name, origin);
      s.name = spec.name;
      s.value = run_value(spec, c.folder, s.value);
      try {
        base_check.set(s.name, s.value, origin);
      } catch (const io::OptionError& e) {
        throw CampaignFileError(e.what());
      }
      c.base.push_back(s);
    } else if (section == "vary") {
      const io::OptionSpec& spec = sim_node_option(s.name, origin);
      Axis axis{spec.name, {}, origin};
      for (const std::string& v : expand_axis(spec, s.value, origin))
        axis.values.push_back(run_value(spec, c.folder, v));
      if (axis.values.empty()) fail(origin, "[vary] " + spec.name + " has no values");
      c.axes.push_back(axis);
    } else {
      parse_random_line(c, s);
    }
  }
  // [campaign] after the file's folder is known, so that output_dir resolves from it.
  for (const SettingLine& s : campaign_lines) parse_campaign_key(c, s);
  if (c.output_dir.empty()) c.output_dir = (fs::path(c.folder) / c.name).string();
  if (c.partition.empty()) c.partition = "vescampaign_" + c.name;
  if (random_section && c.dispersions.empty() && c.draws > 0)
    fail(path, "[random] has draws but no option to draw");
  if (!c.dispersions.empty() && c.draws == 0) c.draws = 1;
  // A varied or drawn option is not also a base option (one place for each value).
  for (const Axis& a : c.axes)
    for (const SettingLine& b : c.base)
      if (b.name == a.option)
        fail(a.origin, a.option + " is varied here and also set in [base] at " + b.origin);
  for (const Dispersion& d : c.dispersions) {
    for (const Axis& a : c.axes)
      if (a.option == d.option)
        fail(d.origin, d.option + " is drawn here and also varied at " + a.origin);
    for (const SettingLine& b : c.base)
      if (b.name == d.option)
        fail(d.origin, d.option + " is drawn here and also set in [base] at " + b.origin);
  }
  return c;
}

CampaignFile read_campaign_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw CampaignFileError("campaign file '" + path + "' cannot be opened");
  std::ostringstream text;
  text << in.rdbuf();
  return parse_campaign_text(text.str(), path);
}

}  // namespace ves::campaign
