// Test problems for the ODE integrators, with their sources and, where known, exact solutions.
#pragma once

#include <cmath>
#include <cstddef>
#include <functional>
#include <vector>

#include "physics/integrators/stepper.hpp"

namespace ves {
namespace test {

// Van der Pol oscillator in Hairer's scaled form (dr_dop853.f, HNW I sec. II.10):
// y1' = y2, y2' = ((1 - y1^2) y2 - y1) / eps.
class VanDerPol final : public OdeSystem {
 public:
  explicit VanDerPol(double eps) : eps_(eps) {}
  std::size_t dimension() const override { return 2; }
  void derivative(double /*t*/, const double* y, double* f) override {
    f[0] = y[1];
    f[1] = ((1.0 - y[0] * y[0]) * y[1] - y[0]) / eps_;
  }

 private:
  double eps_;
};

// Arenstorf orbit of the restricted three-body problem (HNW I sec. II.0, eq. 0.1), periodic
// with period kArenstorfPeriod from kArenstorfY0.
class Arenstorf final : public OdeSystem {
 public:
  static constexpr double kMu = 0.012277471;
  std::size_t dimension() const override { return 4; }
  void derivative(double /*t*/, const double* y, double* f) override {
    const double mu = kMu, mu1 = 1.0 - kMu;
    // r^3 as r^2 sqrt(r^2), the form of Hairer's driver (FAREN).
    double d1 = (y[0] + mu) * (y[0] + mu) + y[1] * y[1];
    d1 = d1 * std::sqrt(d1);
    double d2 = (y[0] - mu1) * (y[0] - mu1) + y[1] * y[1];
    d2 = d2 * std::sqrt(d2);
    f[0] = y[2];
    f[1] = y[3];
    f[2] = y[0] + 2.0 * y[3] - mu1 * (y[0] + mu) / d1 - mu * (y[0] - mu1) / d2;
    f[3] = y[1] - 2.0 * y[2] - mu1 * y[1] / d1 - mu * y[1] / d2;
    ++evaluations;
  }
  long evaluations = 0;
};
constexpr double kArenstorfPeriod = 17.0652165601579625588917206249;
inline std::vector<double> arenstorf_y0() {
  return {0.994, 0.0, 0.0, -2.00158510637908252240537862224};
}

// A smooth non-linear system with a known solution:
// y1' = y1 cos t          -> y1 = exp(sin t)
// y2' = -2 t y2^2         -> y2 = 1 / (1 + t^2)
// y3' = y4, y4' = -4 y3   -> y3 = cos 2t, y4 = -2 sin 2t
class SmoothExact final : public OdeSystem {
 public:
  std::size_t dimension() const override { return 4; }
  void derivative(double t, const double* y, double* f) override {
    f[0] = y[0] * std::cos(t);
    f[1] = -2.0 * t * y[1] * y[1];
    f[2] = y[3];
    f[3] = -4.0 * y[2];
  }
  static std::vector<double> exact(double t) {
    return {std::exp(std::sin(t)), 1.0 / (1.0 + t * t), std::cos(2.0 * t),
            -2.0 * std::sin(2.0 * t)};
  }
};

// Any right-hand side given as a function (for one-off tests).
class FunctionSystem final : public OdeSystem {
 public:
  using Rhs = std::function<void(double, const double*, double*)>;
  FunctionSystem(std::size_t n, Rhs rhs) : n_(n), rhs_(std::move(rhs)) {}
  std::size_t dimension() const override { return n_; }
  void derivative(double t, const double* y, double* f) override {
    ++evaluations;
    rhs_(t, y, f);
  }
  long evaluations = 0;

 private:
  std::size_t n_;
  Rhs rhs_;
};

inline double max_abs_difference(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0.0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::fmax(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace test
}  // namespace ves
