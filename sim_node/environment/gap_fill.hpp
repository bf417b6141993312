// Statistical gap filling of the solar wind series (the seed's "smooth and with similar
// statistical properties as the adjoining real data"); equations in docs/solar_wind.md.
//
// Each quantity is filled as a channel: x = ln(n), ln(|v|) and the two transverse components of
// the flow direction. Inside a gap between two real samples, x follows an Ornstein-Uhlenbeck
// (OU) bridge between the edge values: an exact AR(1) path on the 1-minute grid conditioned on
// the far edge, whose mean, one-minute increment variance and increment variance at the gap's
// length are fitted to the real data adjoining the gap. Gaps open on one side (at the ends of
// the series) and the extension beyond the data follow a stationary OU process around the
// long-term mean of the whole series. Random numbers are keyed by (seed, channel, the gap's
// first unix minute, its length): a gap is filled identically whichever data window is loaded,
// as long as the window holds the adjoining data.
#pragma once

#include <array>
#include <cstddef>
#include <cstdint>
#include <mutex>
#include <vector>

#include "environment/solar_wind_series.hpp"

namespace ves {

struct GapFillOptions {
  std::uint64_t seed = 1;       // global seed of all filled values
  int min_window_min = 360;     // adjoining real data used each side of a gap, at least [min]
  int max_window_min = 40320;   // ... at most [min] (28 days)
  double window_per_gap = 3.0;  // ... otherwise this many gap lengths
  int min_pairs = 30;           // fewer sample pairs in the windows -> long-term statistics
};

// OU process on the 1-minute grid: x_{k+1} = mean + phi (x_k - mean) + sqrt(variance (1 - phi^2))
// e_k with e_k standard normal. `brownian` marks phi = 1 (a random walk with increments of variance
// increment_variance, no mean reversion).
struct OuParameters {
  double mean = 0.0;
  double variance = 0.0;            // stationary variance sigma^2
  double phi = 0.0;                 // one-minute autocorrelation exp(-theta * 1 min), in [0, 1]
  double increment_variance = 0.0;  // D(1) = E[(x_{k+1} - x_k)^2] = 2 sigma^2 (1 - phi)
  bool brownian = false;
};

// Long-term OU parameters of a channel (NaN = missing): mean and variance of the real samples,
// phi from the one-minute increments, D(1) = 2 variance (1 - phi). Throws std::invalid_argument if
// the channel has fewer than two real samples.
OuParameters fit_ou_long_term(const std::vector<double>& x);

// OU parameters for the gap x[gap_begin, gap_end) (all NaN, real samples on both sides), fitted
// on the adjoining windows: mean, D(1), and D(m) at m = the gap's span; `fallback` is returned
// when the windows hold fewer than options.min_pairs pairs.
OuParameters fit_ou_for_gap(const std::vector<double>& x, std::size_t gap_begin,
                            std::size_t gap_end, const GapFillOptions& options,
                            const OuParameters& fallback);

// OU bridge: writes the n_missing values strictly between x_0 = left and x_{n_missing+1} = right.
void ou_bridge(double left, double right, std::size_t n_missing, const OuParameters& ou,
               std::uint64_t key, double* out);

// The gap filler's bridge: the straight line between the edges plus an OU residual (mean 0,
// parameters of `ou` except its mean) pinned to 0 at both edges. The level follows the edges, the
// fluctuations have the fitted variance and increments.
void trend_ou_bridge(double left, double right, std::size_t n_missing, const OuParameters& ou,
                     std::uint64_t key, double* out);

// Free OU path from x_0 = anchor: writes x_1 .. x_n.
void ou_forward(double anchor, std::size_t n, const OuParameters& ou, std::uint64_t key,
                double* out);

// Fills every NaN run of one channel in place (interior gaps by OU bridges, runs touching an end
// by a free OU path with `long_term` parameters). Fits use only the values that were real on
// entry. `start_minute` is the unix minute of x[0]. Returns the number of gaps filled.
std::size_t fill_channel_gaps(std::vector<double>& x, std::int64_t start_minute,
                              std::uint64_t channel, const OuParameters& long_term,
                              const GapFillOptions& options);

struct GapFillReport {
  std::size_t density_gaps = 0, density_filled_samples = 0;
  std::size_t velocity_gaps = 0, velocity_filled_samples = 0;
  std::array<OuParameters, 4> long_term{};  // ln n, ln |v|, dir_y, dir_z
};

// Fills all gaps of a series built by build_solar_wind_series and sets kDensityFilled /
// kVelocityFilled on the filled samples. Throws std::invalid_argument if the series has no real
// density or no real speed at all.
GapFillReport fill_solar_wind_gaps(SolarWindSeries& series, const GapFillOptions& options);

// The solar wind after the end of a filled series, for runs longer than the data: per channel a
// stationary OU process around the series' long-term mean that starts from the series' last
// value. Built from independent blocks (each an OU bridge between knots drawn from the stationary
// distribution, the block at least six correlation times long), so any minute is computed in O(1)
// memory. Thread-safe.
class SolarWindExtension {
 public:
  SolarWindExtension(const SolarWindSeries& filled_series, const GapFillOptions& options);

  // ln n, ln |v|, dir_y, dir_z at a unix minute >= series end - 1.
  std::array<double, 4> channels_at(std::int64_t unix_minute) const;

  std::int64_t block_minutes() const { return block_minutes_; }
  const std::array<OuParameters, 4>& long_term() const { return long_term_; }

 private:
  double knot(std::size_t channel, std::int64_t block) const;

  std::int64_t anchor_minute_ = 0;  // unix minute of the series' last sample (extension minute 0)
  std::array<double, 4> anchor_{};
  std::array<OuParameters, 4> long_term_{};
  std::int64_t block_minutes_ = 14400;
  std::uint64_t seed_ = 1;

  mutable std::mutex cache_mutex_;
  mutable std::int64_t cached_block_ = -1;
  mutable std::array<std::vector<double>, 4> cache_;
};

}  // namespace ves
