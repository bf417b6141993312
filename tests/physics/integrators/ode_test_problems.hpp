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

// Pleiades problem (HNW I sec. II.10, problem PLEI): seven stars in the plane with masses
// m_i = i attracting each other, x_i'' = sum_{j != i} m_j (x_j - x_i) / r_ij^3, t in [0, 3].
// y = (x_1..x_7, y_1..y_7, x_1'..x_7', y_1'..y_7'); 28 equations.
class Pleiades final : public OdeSystem {
 public:
  std::size_t dimension() const override { return 28; }
  void derivative(double /*t*/, const double* y, double* f) override {
    const double* px = y;
    const double* py = y + 7;
    for (int i = 0; i < 14; ++i) f[i] = y[14 + i];
    for (int i = 0; i < 7; ++i) {
      double ax = 0.0, ay = 0.0;
      for (int j = 0; j < 7; ++j) {
        if (j == i) continue;
        const double dx = px[j] - px[i], dy = py[j] - py[i];
        const double r2 = dx * dx + dy * dy;
        const double r3 = r2 * std::sqrt(r2);
        ax += (j + 1) * dx / r3;
        ay += (j + 1) * dy / r3;
      }
      f[14 + i] = ax;
      f[21 + i] = ay;
    }
  }
};
constexpr double kPleiadesEnd = 3.0;
inline std::vector<double> pleiades_y0() {
  return {3.0, 3.0,  -1.0, -3.0,  2.0, -2.0, 2.0,   // x
          3.0, -3.0, 2.0,  0.0,   0.0, -4.0, 4.0,   // y
          0.0, 0.0,  0.0,  0.0,   0.0, 1.75, -1.5,  // x'
          0.0, 0.0,  0.0,  -1.25, 1.0, 0.0,  0.0};  // y'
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
