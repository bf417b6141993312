// Gap filling: the OU bridge's analytic properties, determinism, and validation on the real
// 2020 OMNI data (../shared/data/omni/2020) by punching artificial gaps into well-covered
// stretches and comparing the filled values with the held-out truth. 2020 has no gap-free
// stretch longer than 306 minutes, so long test gaps are placed where at least 85 % of the
// minutes are real and the statistics are taken over the real (held-out) minutes only.
#include <gtest/gtest.h>

#include <cmath>

#include "environment/gap_fill.hpp"
#include "environment/omni_reader.hpp"
#include "omni_test_util.hpp"

namespace ves {
namespace {

const SolarWindSeries& year_2020() {
  static const SolarWindSeries series =
      build_solar_wind_series(read_omni_files(test::omni_2020_csv_files()));
  return series;
}

bool have_2020() {
  for (const auto& f : test::omni_2020_csv_files()) {
    if (!std::filesystem::exists(f)) return false;
  }
  return true;
}
#define VES_REQUIRE_2020() \
  if (!have_2020())        \
  GTEST_SKIP() << "shared test data missing: " << test::omni_data_dir() << "/2020/*.csv"

TEST(GapFill, OuBridgeHitsBothEdgesAndHasTheAnalyticVariance) {
  // OU bridge x_0 = 1, x_N = -1, N = 41: mean and variance at k from Gaussian conditioning:
  // E = mu + (x0-mu) phi^k (..) ..., checked here through Monte Carlo against
  // Var_k = sigma^2 (1 - phi^2k)(1 - phi^2(N-k)) / (1 - phi^2N).
  OuParameters ou;
  ou.mean = 0.0;
  ou.variance = 2.0;
  ou.phi = 0.9;
  ou.increment_variance = 2.0 * ou.variance * (1.0 - ou.phi);
  const std::size_t n_missing = 40, n_steps = 41, trials = 6000;
  std::vector<double> sum(n_missing, 0.0), squares(n_missing, 0.0), path(n_missing);
  for (std::size_t t = 0; t < trials; ++t) {
    ou_bridge(1.0, -1.0, n_missing, ou, 1000 + t, path.data());
    for (std::size_t k = 0; k < n_missing; ++k) {
      sum[k] += path[k];
      squares[k] += path[k] * path[k];
    }
  }
  for (std::size_t k : {std::size_t{1}, std::size_t{10}, std::size_t{20}, std::size_t{39}}) {
    const double kk = static_cast<double>(k + 1), nn = static_cast<double>(n_steps);
    const double mean = sum[k] / trials, variance = squares[k] / trials - mean * mean;
    const double p = ou.phi;
    const double expected_variance = ou.variance * (1 - std::pow(p, 2 * kk)) *
                                     (1 - std::pow(p, 2 * (nn - kk))) / (1 - std::pow(p, 2 * nn));
    // Conditional mean with mu = 0: (x0 sinh(theta (N-k)) + xN sinh(theta k)) / sinh(theta N).
    const double theta = -std::log(p);
    const double expected_mean =
        (1.0 * std::sinh(theta * (nn - kk)) + -1.0 * std::sinh(theta * kk)) / std::sinh(theta * nn);
    EXPECT_NEAR(variance / expected_variance, 1.0, 0.06) << "k = " << kk;
    EXPECT_NEAR(mean, expected_mean, 4.0 * std::sqrt(expected_variance / trials)) << "k = " << kk;
  }
}

TEST(GapFill, TrendBridgeIsContinuousAndDeterministic) {
  OuParameters ou;
  ou.variance = 0.01;
  ou.phi = 0.99;
  ou.increment_variance = 2 * ou.variance * (1 - ou.phi);
  std::vector<double> a(500), b(500), c(500);
  trend_ou_bridge(2.0, 3.0, 500, ou, 42, a.data());
  trend_ou_bridge(2.0, 3.0, 500, ou, 42, b.data());
  trend_ou_bridge(2.0, 3.0, 500, ou, 43, c.data());
  EXPECT_EQ(a, b);  // bitwise
  EXPECT_NE(a, c);
  // First and last values one increment away from the edges (5 standard deviations).
  const double step = std::sqrt(ou.increment_variance);
  EXPECT_LT(std::fabs(a.front() - 2.0), 5 * step);
  EXPECT_LT(std::fabs(a.back() - 3.0), 5 * step);
  // Random-walk limit and zero noise: the bridge is the straight line.
  OuParameters still;
  still.brownian = true;
  still.phi = 1.0;
  std::vector<double> line(3);
  trend_ou_bridge(0.0, 4.0, 3, still, 7, line.data());
  EXPECT_DOUBLE_EQ(line[0], 1.0);
  EXPECT_DOUBLE_EQ(line[1], 2.0);
  EXPECT_DOUBLE_EQ(line[2], 3.0);
}

struct GapStats {
  double var_fill = 0, var_truth = 0, var_linear = 0;  // in-gap variance (about the gap mean)
  double d1_fill = 0, d1_truth = 0, d1_linear = 0;     // squared 1-min increments
  double edge_fill = 0, edge_truth = 0;                // squared jump at the left edge
  double mean_err_fill = 0, mean_err_linear = 0, bias = 0, truth_sd = 0;
  int gaps = 0;
};

// Punches gaps of `length` minutes into channel x, fills them with fill_channel_gaps on a local
// segment (the real adjoining data around it), and accumulates statistics over the held-out
// real minutes.
GapStats punch_and_fill(const std::vector<double>& x, std::int64_t start_minute, int length,
                        std::uint64_t channel, int max_gaps) {
  const OuParameters long_term = fit_ou_long_term(x);
  GapFillOptions options;
  GapStats s;
  const std::size_t margin = 1500, L = static_cast<std::size_t>(length);
  for (std::size_t p = margin; p + L + margin < x.size() && s.gaps < max_gaps;) {
    std::size_t real = 0;
    for (std::size_t k = 0; k < L; ++k) real += std::isnan(x[p + k]) ? 0 : 1;
    const std::size_t needed = L < 30 ? L : (85 * L) / 100;
    if (std::isnan(x[p - 1]) || std::isnan(x[p + L]) || real < needed) {
      ++p;
      continue;
    }
    std::vector<double> seg(x.begin() + static_cast<long>(p - margin),
                            x.begin() + static_cast<long>(p + L + margin));
    for (std::size_t k = 0; k < L; ++k) seg[margin + k] = NAN;
    fill_channel_gaps(seg, start_minute + static_cast<std::int64_t>(p - margin), channel, long_term,
                      options);
    const double left = x[p - 1], right = x[p + L];
    auto linear = [&](std::ptrdiff_t k) {  // k = -1 .. L
      return left + (right - left) * static_cast<double>(k + 1) / static_cast<double>(L + 1);
    };
    auto fill = [&](std::ptrdiff_t k) {
      return seg[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(margin) + k)];
    };
    double mt = 0, mf = 0, ml = 0;
    int count = 0;
    for (std::size_t k = 0; k < L; ++k) {
      if (std::isnan(x[p + k])) continue;
      mt += x[p + k], mf += fill(k), ml += linear(k), ++count;
    }
    mt /= count, mf /= count, ml /= count;
    double vt = 0, vf = 0, vl = 0;
    for (std::size_t k = 0; k < L; ++k) {
      if (std::isnan(x[p + k])) continue;
      vt += (x[p + k] - mt) * (x[p + k] - mt);
      vf += (fill(k) - mf) * (fill(k) - mf);
      vl += (linear(k) - ml) * (linear(k) - ml);
    }
    double dt = 0, df = 0, dl = 0;
    int pairs = 0;
    for (std::ptrdiff_t k = -1; k < static_cast<std::ptrdiff_t>(L); ++k) {
      const double a = x[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + k)],
                   b = x[static_cast<std::size_t>(static_cast<std::ptrdiff_t>(p) + k + 1)];
      if (std::isnan(a) || std::isnan(b)) continue;
      dt += (b - a) * (b - a);
      df += (fill(k + 1) - fill(k)) * (fill(k + 1) - fill(k));
      dl += (linear(k + 1) - linear(k)) * (linear(k + 1) - linear(k));
      ++pairs;
    }
    s.var_truth += vt / count, s.var_fill += vf / count, s.var_linear += vl / count;
    s.d1_truth += dt / pairs, s.d1_fill += df / pairs, s.d1_linear += dl / pairs;
    s.edge_fill += (fill(0) - left) * (fill(0) - left);
    if (!std::isnan(x[p])) s.edge_truth += (x[p] - left) * (x[p] - left);
    s.mean_err_fill += (mf - mt) * (mf - mt), s.mean_err_linear += (ml - mt) * (ml - mt);
    s.bias += mf - mt;
    ++s.gaps;
    p += L + 720;  // the next gap well away
  }
  s.truth_sd = std::sqrt(s.var_truth / s.gaps);
  return s;
}

TEST(GapFill, ArtificialGapsInRealDataKeepLevelVarianceAndIncrements) {
  VES_REQUIRE_2020();
  const SolarWindSeries& series = year_2020();
  std::vector<double> log_density(series.size()), log_speed(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    log_density[i] = std::log(series.density_m3[i]);
    log_speed[i] = std::log(series.speed_m_s[i]);
  }
  for (std::uint64_t channel : {0u, 1u}) {
    const std::vector<double>& x = channel == 0 ? log_density : log_speed;
    for (int length : {1, 5, 30, 120, 360}) {
      const GapStats s = punch_and_fill(x, series.start_minute, length, channel, 250);
      SCOPED_TRACE("channel " + std::to_string(channel) + " (0 = ln n, 1 = ln v), gap " +
                   std::to_string(length) + " min, " + std::to_string(s.gaps) + " gaps");
      ASSERT_GE(s.gaps, 200);
      // Short-time increments: the filler keeps them (measured 0.77-1.13), linear interpolation
      // removes them (0.51 at 1 min, below 0.08 from 5 min on).
      EXPECT_GT(s.d1_fill / s.d1_truth, 0.65);
      EXPECT_LT(s.d1_fill / s.d1_truth, 1.4);
      if (length >= 5) {
        EXPECT_LT(s.d1_linear / s.d1_truth, 0.1);
      }
      // In-gap variance: filler 0.86-1.57 of the truth, linear 0.25-0.48.
      if (length >= 5) {
        EXPECT_GT(s.var_fill / s.var_truth, 0.7);
        EXPECT_LT(s.var_fill / s.var_truth, 1.8);
        EXPECT_LT(s.var_linear / s.var_truth, 0.55);
      }
      // Level: no bias beyond a fifth of the in-gap spread (measured below 0.13), and the error
      // of the gap mean at most 1.6 times linear interpolation's (1.8 for 1-min gaps; the
      // filler adds fluctuations; measured 1.2-1.6).
      if (length >= 5) {
        EXPECT_LT(std::fabs(s.bias / s.gaps), 0.2 * s.truth_sd);
      }
      EXPECT_LT(std::sqrt(s.mean_err_fill / s.gaps),
                (length == 1 ? 1.8 : 1.6) * std::sqrt(s.mean_err_linear / s.gaps));
      // Continuity at the edge: the first filled minute jumps like the real data does
      // (measured RMS ratio 1.0-1.9; heavy-tailed real increments).
      EXPECT_LT(std::sqrt(s.edge_fill / s.edge_truth), 2.2);
    }
  }
}

TEST(GapFill, SeriesFillIsDeterministicAndIndependentOfTheLoadedWindow) {
  VES_REQUIRE_2020();
  SolarWindSeries whole = year_2020();
  SolarWindSeries again = year_2020();
  // Only February-April loaded.
  SolarWindSeries window =
      build_solar_wind_series(read_omni_files(test::omni_2020_csv_files(2, 4)));
  GapFillOptions options;
  const GapFillReport report = fill_solar_wind_gaps(whole, options);
  fill_solar_wind_gaps(again, options);
  fill_solar_wind_gaps(window, options);
  EXPECT_EQ(whole.density_m3, again.density_m3);  // bitwise
  EXPECT_EQ(whole.speed_m_s, again.speed_m_s);
  EXPECT_EQ(report.density_filled_samples, 122731u);
  EXPECT_EQ(report.velocity_gaps, 41393u);
  for (std::size_t i = 0; i < whole.size(); ++i) {
    ASSERT_TRUE(std::isfinite(whole.density_m3[i]) && whole.density_m3[i] > 0);
    ASSERT_TRUE(std::isfinite(whole.speed_m_s[i]) && whole.speed_m_s[i] > 0);
  }
  // March (far from the window's ends: the fit windows are at most 3 gap lengths, 1.5 days for
  // the longest 2020 gap) is filled identically whichever months are loaded.
  const std::size_t offset = static_cast<std::size_t>(window.start_minute - whole.start_minute);
  const std::size_t march_begin = (29 + 2) * 1440, march_end = march_begin + 31 * 1440;
  std::size_t compared = 0;
  for (std::size_t j = march_begin; j < march_end; ++j) {
    ASSERT_EQ(window.flags[j], whole.flags[j + offset]);
    ASSERT_EQ(window.density_m3[j], whole.density_m3[j + offset]) << "minute " << j;
    ASSERT_EQ(window.speed_m_s[j], whole.speed_m_s[j + offset]) << "minute " << j;
    compared += window.filled(j) ? 1 : 0;
  }
  EXPECT_GT(compared, 5000u);
  // Another seed changes the filled values, never the real ones.
  SolarWindSeries other = year_2020();
  GapFillOptions other_options;
  other_options.seed = 2;
  fill_solar_wind_gaps(other, other_options);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < whole.size(); ++i) {
    if (whole.filled(i)) {
      differ += whole.density_m3[i] != other.density_m3[i] ? 1 : 0;
    } else {
      ASSERT_EQ(whole.density_m3[i], other.density_m3[i]);
    }
  }
  EXPECT_GT(differ, 100000u);
}

TEST(GapFill, ExtensionIsStationaryAroundTheLongTermStatisticsAndContinuous) {
  VES_REQUIRE_2020();
  SolarWindSeries series = year_2020();
  GapFillOptions options;
  fill_solar_wind_gaps(series, options);
  const SolarWindExtension extension(series, options);
  const OuParameters& density_lt = extension.long_term()[0];
  const OuParameters& speed_lt = extension.long_term()[1];
  // Two years of extension, sampled every 7 minutes.
  const std::int64_t end = series.end_minute();
  double sum_n = 0, sq_n = 0, sum_v = 0, sq_v = 0;
  int count = 0;
  for (std::int64_t m = end; m < end + 2 * 527040; m += 7) {
    const auto x = extension.channels_at(m);
    sum_n += x[0], sq_n += x[0] * x[0], sum_v += x[1], sq_v += x[1] * x[1], ++count;
  }
  const double mean_n = sum_n / count, var_n = sq_n / count - mean_n * mean_n;
  const double mean_v = sum_v / count, var_v = sq_v / count - mean_v * mean_v;
  EXPECT_NEAR(mean_n, density_lt.mean, 0.1 * std::sqrt(density_lt.variance));
  EXPECT_NEAR(mean_v, speed_lt.mean, 0.25 * std::sqrt(speed_lt.variance));
  EXPECT_NEAR(var_n / density_lt.variance, 1.0, 0.15);
  EXPECT_NEAR(var_v / speed_lt.variance, 1.0, 0.35);  // correlation time ~1 day: fewer samples
  // Starts at the last data value; one minute later only one increment away.
  const auto first = extension.channels_at(end - 1);
  EXPECT_EQ(first[0], std::log(series.density_m3.back()));
  const auto next = extension.channels_at(end);
  EXPECT_LT(std::fabs(next[1] - first[1]), 6 * std::sqrt(speed_lt.increment_variance));
  // Random access gives the same values as sequential access (blocks are keyed, not streamed).
  const SolarWindExtension fresh(series, options);
  const std::int64_t far = end + 3 * 527040 + 12345;
  EXPECT_EQ(fresh.channels_at(far), extension.channels_at(far));
  EXPECT_THROW(extension.channels_at(end - 2), std::out_of_range);
}

TEST(GapFill, OpenEndsAndBadInput) {
  std::vector<double> x(200, NAN);
  for (std::size_t i = 50; i < 150; ++i) x[i] = std::sin(0.1 * static_cast<double>(i));
  const OuParameters lt = fit_ou_long_term(x);
  std::vector<double> y = x;
  EXPECT_EQ(fill_channel_gaps(y, 0, 0, lt, GapFillOptions()), 2u);
  for (double v : y) ASSERT_TRUE(std::isfinite(v));
  for (std::size_t i = 50; i < 150; ++i) ASSERT_EQ(y[i], x[i]);
  std::vector<double> empty(10, NAN);
  EXPECT_THROW(fit_ou_long_term(empty), std::invalid_argument);
  EXPECT_THROW(fill_channel_gaps(empty, 0, 0, lt, GapFillOptions()), std::invalid_argument);
}

}  // namespace
}  // namespace ves
