// See progress.hpp.
#include "io/progress.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <stdexcept>

namespace ves::io {

namespace {
double steady_seconds() {
  using namespace std::chrono;
  return duration<double>(steady_clock::now().time_since_epoch()).count();
}

std::string format_speed(double speed) {
  if (!std::isfinite(speed) || speed < 0.0) return "?";
  char buf[32];
  if (speed >= 100.0) {
    std::snprintf(buf, sizeof buf, "%.0f", speed);
  } else {
    std::snprintf(buf, sizeof buf, "%.3g", speed);
  }
  return buf;
}
}  // namespace

ProgressReporter::ProgressReporter(double interval_wall_s, double tmax_s, std::ostream& out,
                                   WallClock clock, double sim_time_start_s)
    : interval_s_(interval_wall_s),
      tmax_s_(tmax_s),
      out_(out),
      clock_(clock ? std::move(clock) : WallClock(steady_seconds)),
      sim_start_s_(sim_time_start_s),
      sim_last_s_(sim_time_start_s) {
  if (!(interval_wall_s >= 0.0) || !std::isfinite(interval_wall_s)) {
    throw std::invalid_argument("ProgressReporter: interval " + std::to_string(interval_wall_s) +
                                " s must be finite and >= 0 (0 = no progress output)");
  }
  wall_start_s_ = clock_();
  wall_last_s_ = wall_start_s_;
}

std::string ProgressReporter::format_duration(double seconds) {
  if (!std::isfinite(seconds) || seconds < 0.0) return "?";
  const long long total = static_cast<long long>(std::llround(seconds));
  const long long days = total / 86400, h = (total / 3600) % 24, m = (total / 60) % 60,
                  s = total % 60;
  char buf[48];
  if (days > 0) {
    std::snprintf(buf, sizeof buf, "%lldd %02lld:%02lld:%02lld", days, h, m, s);
  } else {
    std::snprintf(buf, sizeof buf, "%lld:%02lld:%02lld", h, m, s);
  }
  return buf;
}

std::string ProgressReporter::format_line(double sim_time_s, double tmax_s, double speed_recent,
                                          double speed_average, double eta_s) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", sim_time_s);
  std::string line = "t = " + std::string(buf) + " s (" + format_duration(sim_time_s) + ")";
  if (tmax_s >= 0.0) {
    std::snprintf(buf, sizeof buf, "%.1f", tmax_s > 0.0 ? 100.0 * sim_time_s / tmax_s : 100.0);
    line += " of " + format_duration(tmax_s) + ", " + buf + "%";
  }
  line +=
      " | " + format_speed(speed_recent) + "x real time (avg " + format_speed(speed_average) + "x)";
  if (tmax_s >= 0.0) line += " | ETA " + format_duration(eta_s);
  return line;
}

bool ProgressReporter::update(double sim_time_s) {
  if (interval_s_ <= 0.0) return false;
  const double now = clock_();
  if (now - wall_last_s_ < interval_s_) return false;
  const double recent = (sim_time_s - sim_last_s_) / (now - wall_last_s_);
  const double elapsed = now - wall_start_s_;
  const double average = elapsed > 0.0 ? (sim_time_s - sim_start_s_) / elapsed : -1.0;
  double eta = -1.0;
  if (tmax_s_ >= 0.0 && average > 0.0) eta = std::max(0.0, tmax_s_ - sim_time_s) / average;
  out_ << format_line(sim_time_s, tmax_s_, recent, average, eta) << std::endl;
  wall_last_s_ = now;
  sim_last_s_ = sim_time_s;
  return true;
}

void ProgressReporter::finish(double sim_time_s) {
  if (interval_s_ <= 0.0) return;
  const double elapsed = clock_() - wall_start_s_;
  const double average = elapsed > 0.0 ? (sim_time_s - sim_start_s_) / elapsed : -1.0;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.1f", sim_time_s);
  out_ << "done: t = " << buf << " s (" << format_duration(sim_time_s) << ") in "
       << format_duration(elapsed) << " wall, " << format_speed(average) << "x real time"
       << std::endl;
}

}  // namespace ves::io
