// Ornstein-Uhlenbeck gap filling (see gap_fill.hpp and docs/solar_wind.md).
#include "environment/gap_fill.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

#include "environment/gap_fill_random.hpp"

namespace ves {
namespace {

constexpr std::uint64_t kTagGap = 0x676170;     // "gap"
constexpr std::uint64_t kTagKnot = 0x6B6E6F74;  // "knot"
constexpr std::uint64_t kTagBlock = 0x626C6B;   // "blk"

// Mean squared difference of real pairs (i, i + lag) with both i and i + lag in [begin, end).
void accumulate_structure(const std::vector<double>& x, std::size_t begin, std::size_t end,
                          std::size_t lag, double& sum, std::size_t& count) {
  for (std::size_t i = begin; i + lag < end; ++i) {
    const double a = x[i], b = x[i + lag];
    if (!std::isnan(a) && !std::isnan(b)) {
      sum += (b - a) * (b - a);
      ++count;
    }
  }
}

// Solves sum_{j<m} phi^j = ratio for phi in [0, 1), i.e. D(m)/D(1) of an OU process,
// D(m) = 2 sigma^2 (1 - phi^m). The sum rises monotonically from 1 (phi = 0) to m (phi -> 1).
double phi_from_structure_ratio(double ratio, std::size_t m) {
  auto geometric_sum = [m](double phi) {
    if (phi <= 0.0) return 1.0;
    const double log_phi = std::log(phi);
    return std::expm1(static_cast<double>(m) * log_phi) / std::expm1(log_phi);
  };
  double lo = 0.0, hi = 1.0;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (geometric_sum(mid) < ratio ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

// OU parameters from mean, D(1) and phi.
OuParameters make_ou(double mean, double d1, double phi) {
  OuParameters ou;
  ou.mean = mean;
  ou.increment_variance = d1;
  if (d1 <= 0.0 || phi >= 1.0 - 1e-9) {  // no increments, or no measurable mean reversion
    ou.brownian = true;
    ou.phi = 1.0;
    ou.variance = std::numeric_limits<double>::infinity();
    return ou;
  }
  ou.phi = std::max(0.0, phi);
  ou.variance = d1 / (2.0 * (1.0 - ou.phi));
  return ou;
}

}  // namespace

OuParameters fit_ou_long_term(const std::vector<double>& x) {
  double sum = 0.0;
  std::size_t count = 0;
  for (double v : x) {
    if (!std::isnan(v)) {
      sum += v;
      ++count;
    }
  }
  if (count < 2) {
    throw std::invalid_argument("fit_ou_long_term: " + std::to_string(count) +
                                " real samples, at least 2 are needed");
  }
  const double mean = sum / static_cast<double>(count);
  double squares = 0.0;
  for (double v : x) {
    if (!std::isnan(v)) squares += (v - mean) * (v - mean);
  }
  const double variance = squares / static_cast<double>(count);
  double d1_sum = 0.0;
  std::size_t d1_count = 0;
  accumulate_structure(x, 0, x.size(), 1, d1_sum, d1_count);
  const double d1 = d1_count > 0 ? d1_sum / static_cast<double>(d1_count) : 0.0;
  if (variance <= 0.0) return make_ou(mean, 0.0, 1.0);  // a constant channel
  // D(1) = 2 sigma^2 (1 - phi) with sigma^2 the long-term variance.
  const double phi = std::clamp(1.0 - d1 / (2.0 * variance), 0.0, 1.0 - 1e-6);
  return make_ou(mean, d1 > 0.0 ? d1 : 2.0 * variance * (1.0 - phi), phi);
}

OuParameters fit_ou_for_gap(const std::vector<double>& x, std::size_t gap_begin,
                            std::size_t gap_end, const GapFillOptions& options,
                            const OuParameters& fallback) {
  const std::size_t n_missing = gap_end - gap_begin;
  const std::size_t span = n_missing + 1;  // steps from the left edge to the right edge
  const double wanted = options.window_per_gap * static_cast<double>(n_missing);
  const std::size_t window =
      static_cast<std::size_t>(std::clamp(wanted, static_cast<double>(options.min_window_min),
                                          static_cast<double>(options.max_window_min)));
  const std::size_t left_begin = gap_begin > window ? gap_begin - window : 0;
  const std::size_t right_end = std::min(x.size(), gap_end + window);

  // Level: mean of the real samples in both windows.
  double sum = 0.0;
  std::size_t count = 0;
  for (std::size_t i = left_begin; i < gap_begin; ++i) {
    if (!std::isnan(x[i])) sum += x[i], ++count;
  }
  for (std::size_t i = gap_end; i < right_end; ++i) {
    if (!std::isnan(x[i])) sum += x[i], ++count;
  }
  // Structure function at lag 1 and at the gap's span (capped to half a window).
  const std::size_t lag =
      std::clamp<std::size_t>((span + 1) / 2, 2, std::max<std::size_t>(2, window / 2));
  double d1_sum = 0.0, dm_sum = 0.0;
  std::size_t d1_count = 0, dm_count = 0;
  accumulate_structure(x, left_begin, gap_begin, 1, d1_sum, d1_count);
  accumulate_structure(x, gap_end, right_end, 1, d1_sum, d1_count);
  accumulate_structure(x, left_begin, gap_begin, lag, dm_sum, dm_count);
  accumulate_structure(x, gap_end, right_end, lag, dm_sum, dm_count);
  const std::size_t min_pairs = static_cast<std::size_t>(std::max(1, options.min_pairs));
  if (d1_count < min_pairs || dm_count < min_pairs) return fallback;

  const double mean = sum / static_cast<double>(count);
  const double d1 = d1_sum / static_cast<double>(d1_count);
  const double dm = dm_sum / static_cast<double>(dm_count);
  if (d1 <= 0.0) return make_ou(mean, 0.0, 1.0);
  const double ratio = dm / d1;
  double phi = 0.0;
  if (ratio >= static_cast<double>(lag)) {
    phi = 1.0;  // increments grow at least diffusively: a random walk
  } else if (ratio > 1.0) {
    phi = phi_from_structure_ratio(ratio, lag);
  }
  return make_ou(mean, d1, phi);
}

namespace {

// One exact AR(1) transition of the OU process over one minute.
double ou_step(double value, const OuParameters& ou, double step_sd, GapFillRandom& random) {
  return ou.brownian ? value + step_sd * random.normal()
                     : ou.mean + ou.phi * (value - ou.mean) + step_sd * random.normal();
}

double ou_step_sd(const OuParameters& ou) {
  return ou.brownian ? std::sqrt(ou.increment_variance)
                     : std::sqrt(ou.variance * (1.0 - ou.phi * ou.phi));
}

}  // namespace

void ou_forward(double anchor, std::size_t n, const OuParameters& ou, std::uint64_t key,
                double* out) {
  GapFillRandom random(key);
  const double step_sd = ou_step_sd(ou);
  double value = anchor;
  for (std::size_t k = 0; k < n; ++k) out[k] = value = ou_step(value, ou, step_sd, random);
}

void ou_bridge(double left, double right, std::size_t n_missing, const OuParameters& ou,
               std::uint64_t key, double* out) {
  if (n_missing == 0) return;
  const std::size_t span = n_missing + 1;
  // A free path y_1 .. y_N from y_0 = left (y_1 .. y_{N-1} stored in out) ...
  GapFillRandom random(key);
  const double step_sd = ou_step_sd(ou);
  double value = left;
  for (std::size_t k = 0; k < n_missing; ++k) out[k] = value = ou_step(value, ou, step_sd, random);
  const double y_end = ou_step(value, ou, step_sd, random);
  // ... then conditioned on y_N = right (Gaussian conditioning, exact for the OU process):
  // x_k = y_k + w_k (right - y_N), w_k = Cov(y_k, y_N) / Var(y_N) = phi^(N-k) (1 - phi^2k) / (1 -
  // phi^2N) = sinh(theta k) / sinh(theta N), and k / N for the random walk.
  const double miss = right - y_end;
  const double n_steps = static_cast<double>(span);
  if (ou.brownian || ou.phi >= 1.0) {
    for (std::size_t k = 1; k <= n_missing; ++k) {
      out[k - 1] += miss * static_cast<double>(k) / n_steps;
    }
    return;
  }
  if (ou.phi <= 0.0) return;  // white noise: the far edge says nothing about the interior
  const double log_phi = std::log(ou.phi);
  const double denominator = -std::expm1(2.0 * n_steps * log_phi);
  for (std::size_t k = 1; k <= n_missing; ++k) {
    const double kd = static_cast<double>(k);
    const double weight =
        std::exp((n_steps - kd) * log_phi) * -std::expm1(2.0 * kd * log_phi) / denominator;
    out[k - 1] += miss * weight;
  }
}

void trend_ou_bridge(double left, double right, std::size_t n_missing, const OuParameters& ou,
                     std::uint64_t key, double* out) {
  if (n_missing == 0) return;
  // The residual r = x - (straight line between the edges) is an OU process with mean 0 pinned
  // to 0 at both edges: the exact OU bridge of ou_bridge() with left = right = mean = 0.
  OuParameters residual = ou;
  residual.mean = 0.0;
  ou_bridge(0.0, 0.0, n_missing, residual, key, out);
  const double n_steps = static_cast<double>(n_missing + 1);
  for (std::size_t k = 1; k <= n_missing; ++k) {
    out[k - 1] += left + (right - left) * static_cast<double>(k) / n_steps;
  }
}

std::size_t fill_channel_gaps(std::vector<double>& x, std::int64_t start_minute,
                              std::uint64_t channel, const OuParameters& long_term,
                              const GapFillOptions& options) {
  const std::vector<double> original = x;  // fits read only the real data
  const std::size_t n = x.size();
  std::size_t gaps = 0;
  std::size_t i = 0;
  while (i < n) {
    if (!std::isnan(original[i])) {
      ++i;
      continue;
    }
    const std::size_t begin = i;
    while (i < n && std::isnan(original[i])) ++i;
    const std::size_t end = i;
    const std::size_t length = end - begin;
    ++gaps;
    const std::uint64_t key =
        gap_fill_key({options.seed, kTagGap, channel,
                      static_cast<std::uint64_t>(start_minute + static_cast<std::int64_t>(begin)),
                      static_cast<std::uint64_t>(length)});
    if (begin > 0 && end < n) {
      const OuParameters ou = fit_ou_for_gap(original, begin, end, options, long_term);
      trend_ou_bridge(original[begin - 1], original[end], length, ou, key, x.data() + begin);
    } else if (begin > 0) {  // open to the right: free OU path from the last real sample
      ou_forward(original[begin - 1], length, long_term, key, x.data() + begin);
    } else if (end < n) {  // open to the left: the OU process is time-reversible
      std::vector<double> backward(length);
      ou_forward(original[end], length, long_term, key, backward.data());
      for (std::size_t k = 0; k < length; ++k) x[end - 1 - k] = backward[k];
    } else {
      throw std::invalid_argument("fill_channel_gaps: channel " + std::to_string(channel) +
                                  " has no real sample to fill from");
    }
  }
  return gaps;
}

GapFillReport fill_solar_wind_gaps(SolarWindSeries& series, const GapFillOptions& options) {
  const std::size_t n = series.size();
  GapFillReport report;
  std::array<std::vector<double>, 4> channels;
  for (auto& channel : channels) channel.resize(n);
  std::size_t real_density = 0, real_speed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double density = series.density_m3[i];
    const double speed = series.speed_m_s[i];
    channels[0][i] = std::log(density);  // NaN stays NaN
    channels[1][i] = std::log(speed);
    channels[2][i] = series.dir_y[i];
    channels[3][i] = series.dir_z[i];
    real_density += std::isnan(density) ? 0 : 1;
    real_speed += std::isnan(speed) ? 0 : 1;
  }
  if (real_density < 2 || real_speed < 2) {
    throw std::invalid_argument("fill_solar_wind_gaps: the series of " + std::to_string(n) +
                                " minutes has " + std::to_string(real_density) +
                                " real densities and " + std::to_string(real_speed) +
                                " real speeds; at least 2 of each are needed");
  }
  for (std::size_t c = 0; c < 4; ++c) {
    report.long_term[c] = fit_ou_long_term(channels[c]);
    const std::size_t gaps =
        fill_channel_gaps(channels[c], series.start_minute, c, report.long_term[c], options);
    if (c == 0) report.density_gaps = gaps;
    if (c == 1) report.velocity_gaps = gaps;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (std::isnan(series.density_m3[i])) {
      series.flags[i] |= kDensityFilled;
      series.density_m3[i] = static_cast<float>(std::exp(channels[0][i]));
      ++report.density_filled_samples;
    }
    if (std::isnan(series.speed_m_s[i])) {
      series.flags[i] |= kVelocityFilled;
      series.speed_m_s[i] = static_cast<float>(std::exp(channels[1][i]));
      series.dir_y[i] = static_cast<float>(std::clamp(channels[2][i], -1.0, 1.0));
      series.dir_z[i] = static_cast<float>(std::clamp(channels[3][i], -1.0, 1.0));
      ++report.velocity_filled_samples;
    }
  }
  return report;
}

// --- extension beyond the data ------------------------------------------------------------------

SolarWindExtension::SolarWindExtension(const SolarWindSeries& filled_series,
                                       const GapFillOptions& options)
    : seed_(options.seed) {
  const std::size_t n = filled_series.size();
  if (n == 0) throw std::invalid_argument("SolarWindExtension: empty series");
  std::array<std::vector<double>, 4> real;
  for (auto& channel : real) channel.assign(n, std::numeric_limits<double>::quiet_NaN());
  for (std::size_t i = 0; i < n; ++i) {
    const std::uint8_t flag = filled_series.flags[i];
    if (!(flag & kDensityFilled)) real[0][i] = std::log(filled_series.density_m3[i]);
    if (!(flag & kVelocityFilled)) {
      real[1][i] = std::log(filled_series.speed_m_s[i]);
      real[2][i] = filled_series.dir_y[i];
      real[3][i] = filled_series.dir_z[i];
    }
  }
  double longest_correlation_min = 0.0;
  for (std::size_t c = 0; c < 4; ++c) {
    long_term_[c] = fit_ou_long_term(real[c]);
    if (!long_term_[c].brownian && long_term_[c].phi > 0.0) {
      longest_correlation_min =
          std::max(longest_correlation_min, -1.0 / std::log(long_term_[c].phi));
    }
    if (long_term_[c].brownian && long_term_[c].increment_variance > 0.0) {
      longest_correlation_min = 525600.0;
    }
  }
  // Blocks of at least 10 days and six correlation times, so knots drawn independently from the
  // stationary distribution misstate the correlation across a knot by at most exp(-6) = 0.25 %.
  block_minutes_ = static_cast<std::int64_t>(
      std::clamp(std::ceil(6.0 * longest_correlation_min), 14400.0, 525600.0));
  anchor_minute_ = filled_series.end_minute() - 1;
  anchor_[0] = std::log(filled_series.density_m3[n - 1]);
  anchor_[1] = std::log(filled_series.speed_m_s[n - 1]);
  anchor_[2] = filled_series.dir_y[n - 1];
  anchor_[3] = filled_series.dir_z[n - 1];
}

double SolarWindExtension::knot(std::size_t channel, std::int64_t block) const {
  if (block == 0) return anchor_[channel];
  const OuParameters& ou = long_term_[channel];
  if (ou.brownian)
    return ou.mean;  // a constant channel (the random-walk case has no stationary law)
  GapFillRandom random(gap_fill_key({seed_, kTagKnot, channel, static_cast<std::uint64_t>(block)}));
  return ou.mean + std::sqrt(ou.variance) * random.normal();
}

std::array<double, 4> SolarWindExtension::channels_at(std::int64_t unix_minute) const {
  const std::int64_t e = unix_minute - anchor_minute_;
  if (e < 0) {
    throw std::out_of_range(
        "SolarWindExtension::channels_at: minute " + std::to_string(unix_minute) +
        " lies inside the data (the extension starts at " + std::to_string(anchor_minute_) + ")");
  }
  const std::int64_t block = e / block_minutes_;
  const std::int64_t offset = e % block_minutes_;
  std::array<double, 4> values{};
  if (offset == 0) {
    for (std::size_t c = 0; c < 4; ++c) values[c] = knot(c, block);
    return values;
  }
  std::lock_guard<std::mutex> lock(cache_mutex_);
  if (cached_block_ != block) {
    const std::size_t interior = static_cast<std::size_t>(block_minutes_ - 1);
    for (std::size_t c = 0; c < 4; ++c) {
      cache_[c].resize(interior);
      const std::uint64_t key =
          gap_fill_key({seed_, kTagBlock, c, static_cast<std::uint64_t>(block)});
      ou_bridge(knot(c, block), knot(c, block + 1), interior, long_term_[c], key, cache_[c].data());
    }
    cached_block_ = block;
  }
  for (std::size_t c = 0; c < 4; ++c) values[c] = cache_[c][static_cast<std::size_t>(offset - 1)];
  return values;
}

}  // namespace ves
