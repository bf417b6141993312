#include "summary_quantities.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include "csv_fields.hpp"

namespace ves::campaign {
namespace {

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
// Relative spin-period band a run must be back in (and stay in) to count as recovered.
constexpr double kRecoveryBand = 0.01;

// The time series as columns by name ("root_tension[3]" for vector elements).
struct Series {
  std::vector<std::string> names;
  std::vector<std::vector<double>> columns;
  std::size_t time_index = 0;  // read_series() makes sure there is a time column
  const std::vector<double>& time() const { return columns[time_index]; }
  const std::vector<double>* column(const std::string& name) const {
    for (std::size_t i = 0; i < names.size(); ++i)
      if (names[i] == name) return &columns[i];
    return nullptr;
  }
  std::vector<const std::vector<double>*> vector_columns(const std::string& base) const {
    std::vector<const std::vector<double>*> out;
    for (int i = 0;; ++i) {
      const auto* c = column(base + "[" + std::to_string(i) + "]");
      if (!c) return out;
      out.push_back(c);
    }
  }
};

Series read_series(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw std::runtime_error("cannot open the time series " + path);
  std::ostringstream whole;
  whole << in.rdbuf();
  const std::string text = whole.str();
  Series s;
  std::size_t pos = 0;
  bool header = true;
  while (pos < text.size()) {
    const std::size_t end = text.find('\n', pos);
    if (end == std::string::npos) break;  // a last line without newline: a killed writer's
    const std::vector<std::string> fields = split_csv_line(text.substr(pos, end - pos));
    pos = end + 1;
    if (header) {
      for (const std::string& f : fields) s.names.push_back(f.substr(0, f.find(" [")));
      s.columns.resize(s.names.size());
      header = false;
      continue;
    }
    if (fields.size() != s.names.size()) continue;
    for (std::size_t i = 0; i < fields.size(); ++i)
      s.columns[i].push_back(std::strtod(fields[i].c_str(), nullptr));
  }
  const auto time = std::find(s.names.begin(), s.names.end(), "time");
  if (time == s.names.end())
    throw std::runtime_error("the time series " + path + " has no time column");
  s.time_index = std::size_t(time - s.names.begin());
  return s;
}

struct Event {
  double time_s;
  std::string kind, text;
};

std::vector<Event> read_events(const std::string& path) {
  std::vector<Event> events;
  std::ifstream in(path);
  std::string line;
  bool header = true;
  while (std::getline(in, line)) {
    if (header) {
      header = false;
      continue;
    }
    const std::vector<std::string> f = split_csv_line(line);
    if (f.size() < 3) continue;
    events.push_back({std::strtod(f[0].c_str(), nullptr), f[1], f[2]});
  }
  return events;
}

// The tether index of a "tether N ..." event text, or -1.
int tether_of(const std::string& text) {
  if (text.rfind("tether ", 0) != 0) return -1;
  return std::atoi(text.c_str() + 7);
}

// When each cut tether was cut (its first tether_cut event).
std::map<int, double> cut_times(const std::vector<Event>& events) {
  std::map<int, double> cut_at_s;
  for (const Event& e : events)
    if (e.kind == "tether_cut" && tether_of(e.text) >= 0 && !cut_at_s.count(tether_of(e.text)))
      cut_at_s[tether_of(e.text)] = e.time_s;
  return cut_at_s;
}

// Whether tether W is intact at record I.
bool intact(const std::map<int, double>& cut_at_s, const std::vector<double>& time, int w,
            std::size_t i) {
  const auto cut = cut_at_s.find(w);
  return cut == cut_at_s.end() || time[i] < cut->second;
}

double final_delta_v(const Series& s) {
  const auto *x = s.column("delta_v_x"), *y = s.column("delta_v_y"), *z = s.column("delta_v_z");
  if (!x || !y || !z || x->empty()) return kNaN;
  return std::sqrt(x->back() * x->back() + y->back() * y->back() + z->back() * z->back());
}

double mean_thrust(const Series& s) {
  const auto *x = s.column("thrust_x"), *y = s.column("thrust_y"), *z = s.column("thrust_z");
  if (!x || !y || !z || x->empty()) return kNaN;
  double sum = 0;
  for (std::size_t i = 0; i < x->size(); ++i)
    sum += std::sqrt((*x)[i] * (*x)[i] + (*y)[i] * (*y)[i] + (*z)[i] * (*z)[i]);
  return sum / double(x->size());
}

// Min or max of the root tensions of the intact tethers over the records (NaN skipped).
double root_tension_extreme(const Series& s, const std::vector<Event>& events, bool want_max) {
  const std::map<int, double> cut_at_s = cut_times(events);
  const auto& time = s.time();
  const auto tethers = s.vector_columns("root_tension");
  double best = kNaN;
  for (std::size_t w = 0; w < tethers.size(); ++w)
    for (std::size_t i = 0; i < time.size(); ++i) {
      const double v = (*tethers[w])[i];
      if (intact(cut_at_s, time, int(w), i) && std::isfinite(v) &&
          (std::isnan(best) || (want_max ? v > best : v < best)))
        best = v;
    }
  return best;
}

// The spin period 2 pi / |spin_rate| at each record (NaN where the rig does not spin); the
// `spin_period` column only has values after a whole revolution, which short runs never see.
std::vector<double> spin_periods(const Series& s) {
  std::vector<double> out;
  const auto* rate = s.column("spin_rate");
  if (!rate) return out;
  const double two_pi = 6.283185307179586;
  for (double w : *rate) out.push_back(std::fabs(w) > 0 ? two_pi / std::fabs(w) : kNaN);
  return out;
}

double final_spin_period(const Series& s) {
  const std::vector<double> p = spin_periods(s);
  return p.empty() ? kNaN : p.back();
}

// Taut-to-slack transitions (root tension > 0, then <= 0 at the next record) of tethers that
// have not been cut by then.
double slack_events(const Series& s, const std::vector<Event>& events) {
  const std::map<int, double> cut_at_s = cut_times(events);
  const auto& time = s.time();
  const auto tethers = s.vector_columns("root_tension");
  if (tethers.empty()) return kNaN;
  int count = 0;
  for (std::size_t w = 0; w < tethers.size(); ++w) {
    const auto& T = *tethers[w];
    for (std::size_t i = 1; i < T.size() && intact(cut_at_s, time, int(w), i); ++i)
      if (T[i - 1] > 0 && T[i] <= 0) ++count;
  }
  return count;
}

double count_events(const std::vector<Event>& events, const std::string& kind) {
  double n = 0;
  for (const Event& e : events) n += e.kind == kind ? 1 : 0;
  return n;
}

// Seconds from the first tether cut until the spin period is back within kRecoveryBand of its
// last value before the cut and stays there to the end of the run.
double fault_recovery_time(const Series& s, const std::vector<Event>& events) {
  double fault_s = kNaN;
  for (const Event& e : events)
    if (e.kind == "tether_cut") {
      fault_s = e.time_s;
      break;
    }
  const std::vector<double> periods = spin_periods(s);
  const std::vector<double>* p = &periods;
  if (std::isnan(fault_s) || periods.empty()) return kNaN;
  const auto& time = s.time();
  double reference = kNaN;
  for (std::size_t i = 0; i < time.size() && time[i] < fault_s; ++i)
    if (std::isfinite((*p)[i])) reference = (*p)[i];
  if (!std::isfinite(reference)) return kNaN;
  double recovered_s = kNaN;
  for (std::size_t i = 0; i < time.size(); ++i) {
    if (time[i] < fault_s) continue;
    const bool inside =
        std::isfinite((*p)[i]) && std::fabs((*p)[i] / reference - 1.0) <= kRecoveryBand;
    if (!inside)
      recovered_s = kNaN;
    else if (std::isnan(recovered_s))
      recovered_s = time[i];
  }
  return recovered_s - fault_s;
}

}  // namespace

const std::vector<QuantitySpec>& summary_quantity_specs() {
  static const std::vector<QuantitySpec> specs = {
      {"final_time", "s", "simulated time of the last output record"},
      {"final_delta_v", "m/s", "magnitude of the accumulated delta-v at the last record"},
      {"mean_thrust", "N", "mean thrust magnitude over the output records"},
      {"min_root_tension", "N", "smallest root tension of the tethers not cut, over the records"},
      {"max_root_tension", "N", "largest root tension of the tethers not cut, over the records"},
      {"final_spin_period", "s", "2 pi / spin rate at the last record"},
      {"spin_period_drift", "s", "final_spin_period minus the run's target spinperiod option"},
      {"slack_events", "1",
       "root tension going from > 0 to <= 0 between two records, tethers not cut"},
      {"tether_cuts", "1", "tether_cut events"},
      {"clamped_commands", "1", "clamped events (commands beyond the hardware limits)"},
      {"fault_recovery_time", "s",
       "first tether cut until the spin period is back within 1% of its value before the cut "
       "and stays there (NaN: no cut or no recovery)"},
  };
  return specs;
}

const QuantitySpec* find_summary_quantity(const std::string& name) {
  for (const QuantitySpec& q : summary_quantity_specs())
    if (q.name == name) return &q;
  return nullptr;
}

std::vector<double> compute_summary_quantities(const std::vector<std::string>& names,
                                               const std::string& csv_path,
                                               const std::string& events_path,
                                               double target_spin_period_s) {
  const Series s = read_series(csv_path);
  const std::vector<Event> events = read_events(events_path);
  std::vector<double> out;
  for (const std::string& n : names) {
    const auto& time = s.time();
    if (n == "final_time")
      out.push_back(time.empty() ? kNaN : time.back());
    else if (n == "final_delta_v")
      out.push_back(final_delta_v(s));
    else if (n == "mean_thrust")
      out.push_back(mean_thrust(s));
    else if (n == "min_root_tension")
      out.push_back(root_tension_extreme(s, events, false));
    else if (n == "max_root_tension")
      out.push_back(root_tension_extreme(s, events, true));
    else if (n == "final_spin_period")
      out.push_back(final_spin_period(s));
    else if (n == "spin_period_drift")
      out.push_back(final_spin_period(s) - target_spin_period_s);
    else if (n == "slack_events")
      out.push_back(slack_events(s, events));
    else if (n == "tether_cuts")
      out.push_back(count_events(events, "tether_cut"));
    else if (n == "clamped_commands")
      out.push_back(count_events(events, "clamped"));
    else if (n == "fault_recovery_time")
      out.push_back(fault_recovery_time(s, events));
    else
      throw std::invalid_argument("unknown summary quantity " + n);
  }
  return out;
}

}  // namespace ves::campaign
