#include "physics/bodies/hysteresis.hpp"

#include <Eigen/Dense>
#include <cmath>
#include <sstream>

#include "physics/bodies/model_error.hpp"

namespace ves {

namespace {
constexpr double kTwoPi = 6.283185307179586;
constexpr double kElementsPerDecade = 2.0;
constexpr double kExtensionDecades = 0.5;  // elements extend this far beyond the band
constexpr int kFitPointsPerDecade = 12;
constexpr double kOutOfBandWeight = 0.2;
}  // namespace

void complex_stiffness(const MaxwellSpectrum& spectrum, double angular_frequency_rad_s,
                       double* storage_relative, double* loss_relative) {
  double storage = 1.0, loss = 0.0;
  for (std::size_t i = 0; i < spectrum.size(); ++i) {
    const double wt = angular_frequency_rad_s * spectrum.relaxation_time_s[i];
    const double denom = 1.0 + wt * wt;
    storage += spectrum.relative_stiffness[i] * wt * wt / denom;
    loss += spectrum.relative_stiffness[i] * wt / denom;
  }
  *storage_relative = storage;
  *loss_relative = loss;
}

double loss_factor(const MaxwellSpectrum& spectrum, double angular_frequency_rad_s) {
  double storage = 0.0, loss = 0.0;
  complex_stiffness(spectrum, angular_frequency_rad_s, &storage, &loss);
  return loss / storage;
}

MaxwellSpectrum fit_constant_loss_spectrum(double eta, double shortest_period_s,
                                           double longest_period_s, const char* call) {
  auto fail = [&](const std::string& what) {
    std::ostringstream msg;
    msg.precision(17);
    msg << call << ": " << what << " (rel_lossmodulus = " << eta
        << ", shortest_rateindependent_period = " << shortest_period_s
        << " s, longest_rateindependent_period = " << longest_period_s << " s)";
    throw ModelError(msg.str());
  };
  if (!(eta > 0.0 && eta <= 1.0)) fail("rel_lossmodulus must be in (0, 1]");
  if (!(shortest_period_s > 0.0 && std::isfinite(shortest_period_s)))
    fail("the shortest rate-independent period must be positive and finite");
  if (!(longest_period_s > shortest_period_s && std::isfinite(longest_period_s)))
    fail("longest_rateindependent_period must be finite and longer than the shortest period");

  // Relaxation times: two per decade, half a decade beyond the band at each end.
  const double tau_lo = shortest_period_s / kTwoPi * std::pow(10.0, -kExtensionDecades);
  const double tau_hi = longest_period_s / kTwoPi * std::pow(10.0, kExtensionDecades);
  const double decades = std::log10(tau_hi / tau_lo);
  const int n = static_cast<int>(std::ceil(decades * kElementsPerDecade)) + 1;
  MaxwellSpectrum spectrum;
  spectrum.relaxation_time_s.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i)
    spectrum.relaxation_time_s[static_cast<std::size_t>(i)] =
        tau_lo * std::pow(tau_hi / tau_lo, static_cast<double>(i) / (n - 1));

  // Least squares: K''(w) - eta K'(w) = 0 for w on the span of the elements, i.e.
  // sum_i w_i (w tau_i - eta (w tau_i)^2) / (1 + (w tau_i)^2) = eta.
  const int m = static_cast<int>(std::ceil(decades * kFitPointsPerDecade)) + 1;
  Eigen::MatrixXd a(m + n, n);
  Eigen::VectorXd b(m + n);
  const double ridge = 1e-3 * eta;  // weak pull toward the continuous-spectrum weight
  const double w_continuous = 2.0 * eta / 3.141592653589793 * std::log(tau_hi / tau_lo) / (n - 1);
  for (int j = 0; j < m; ++j) {
    const double omega = std::pow(10.0, static_cast<double>(j) / (m - 1) * decades) / tau_hi;
    // Full weight inside the band, a small one beyond it (where only a smooth fall-off
    // is wanted).
    const bool in_band = omega >= kTwoPi / longest_period_s * (1.0 - 1e-9) &&
                         omega <= kTwoPi / shortest_period_s * (1.0 + 1e-9);
    const double weight = in_band ? 1.0 : kOutOfBandWeight;
    for (int i = 0; i < n; ++i) {
      const double wt = omega * spectrum.relaxation_time_s[static_cast<std::size_t>(i)];
      a(j, i) = weight * (wt - eta * wt * wt) / (1.0 + wt * wt);
    }
    b(j) = weight * eta;
  }
  for (int i = 0; i < n; ++i) {
    for (int c = 0; c < n; ++c) a(m + i, c) = (i == c) ? ridge : 0.0;
    b(m + i) = ridge * w_continuous;
  }
  const Eigen::VectorXd w = a.colPivHouseholderQr().solve(b);
  spectrum.relative_stiffness.resize(static_cast<std::size_t>(n));
  for (int i = 0; i < n; ++i) {
    if (!(w(i) > 0.0)) fail("no positive Maxwell weights reproduce this loss factor");
    spectrum.relative_stiffness[static_cast<std::size_t>(i)] = w(i);
  }
  return spectrum;
}

}  // namespace ves
