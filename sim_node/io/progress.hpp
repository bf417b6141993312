// Progress line for long runs: at most once every `interval` wall seconds, one line with the
// simulated time, the speed as a multiple of real time (over the last interval and on average)
// and, when tmax is finite, the fraction done and the estimated wall time to go (ETA, from the
// average speed). The wall clock is injectable so that tests need no sleeping.
#pragma once

#include <functional>
#include <ostream>
#include <string>

namespace ves::io {

class ProgressReporter {
 public:
  // Monotonic wall time in seconds (any origin).
  using WallClock = std::function<double()>;

  // interval_wall_s: seconds between lines, 0 = no output at all (the `progress` option).
  // tmax_s < 0: no end time (no percentage, no ETA). clock: defaults to std::chrono::steady_clock.
  // Throws std::invalid_argument for a negative or non-finite interval.
  ProgressReporter(double interval_wall_s, double tmax_s, std::ostream& out,
                   WallClock clock = WallClock(), double sim_time_start_s = 0.0);

  // Cheap enough to call every step: prints a line if `interval` has passed since the last one
  // (or since the start). Returns whether a line was printed.
  bool update(double sim_time_s);

  // Prints the final line (total wall time and average speed) unless disabled.
  void finish(double sim_time_s);

  // The text of one line (no newline). eta_s < 0: unknown or no end time.
  static std::string format_line(double sim_time_s, double tmax_s, double speed_recent,
                                 double speed_average, double eta_s);
  // "1:02:03", or "2d 01:02:03" beyond a day; "?" for negative or non-finite.
  static std::string format_duration(double seconds);

 private:
  double interval_s_;
  double tmax_s_;
  std::ostream& out_;
  WallClock clock_;
  double wall_start_s_;
  double sim_start_s_;
  double wall_last_s_;
  double sim_last_s_;
};

}  // namespace ves::io
