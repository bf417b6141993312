// DOP853 (Dormand-Prince 8(5,3)) following Hairer, Norsett, Wanner, "Solving Ordinary
// Differential Equations I", 2nd ed. 1993, sec. II.10 and the structure of Hairer's dop853.f
// (DOPCOR, HINIT, CONTD8). See docs/integrators.md for the continuation semantics.
#include "physics/integrators/dop853.hpp"

#include <algorithm>
#include <cmath>
#include <cstdarg>
#include <cstdio>
#include <cstring>
#include <stdexcept>
#include <utility>

#include "physics/integrators/dop853_coefficients.hpp"

namespace ves {

namespace {

// printf-style formatting into a std::string (used only on error and warning paths).
__attribute__((format(printf, 1, 2))) std::string format(const char* fmt, ...) {
  char buffer[512];
  va_list args;
  va_start(args, fmt);
  std::vsnprintf(buffer, sizeof buffer, fmt, args);
  va_end(args);
  return std::string(buffer);
}

bool finite_non_negative(double x) {
  return std::isfinite(x) && x >= 0.0;
}

}  // namespace

std::string dop853_options_error(const Dop853Options& o, std::size_t n) {
  if (o.rtol_vector.size() != o.atol_vector.size()) {
    return format("rtol_vector has %zu entries but atol_vector %zu (set both or neither)",
                  o.rtol_vector.size(), o.atol_vector.size());
  }
  if (!o.rtol_vector.empty()) {
    if (o.rtol_vector.size() != n) {
      return format("rtol_vector/atol_vector have %zu entries but the system has dimension %zu",
                    o.rtol_vector.size(), n);
    }
    for (std::size_t i = 0; i < n; ++i) {
      const double r = o.rtol_vector[i], a = o.atol_vector[i];
      if (!finite_non_negative(r) || !finite_non_negative(a) || r + a <= 0.0) {
        return format(
            "rtol_vector[%zu] = %g, atol_vector[%zu] = %g: tolerances must be finite, "
            ">= 0 and not both 0",
            i, r, i, a);
      }
    }
  } else if (!finite_non_negative(o.rtol) || !finite_non_negative(o.atol) ||
             o.rtol + o.atol <= 0.0) {
    return format("rtol = %g, atol = %g: tolerances must be finite, >= 0 and not both 0", o.rtol,
                  o.atol);
  }
  if (!std::isfinite(o.h_initial)) return format("h_initial = %g is not finite", o.h_initial);
  if (!finite_non_negative(o.h_max)) return format("h_max = %g must be finite and >= 0", o.h_max);
  if (!(o.safety > 1e-4 && o.safety < 1.0)) {
    return format("safety = %g must lie in (1e-4, 1)", o.safety);
  }
  if (!(o.fac1 > 0.0 && o.fac1 <= 1.0)) return format("fac1 = %g must lie in (0, 1]", o.fac1);
  if (!(o.fac2 >= 1.0 && std::isfinite(o.fac2))) {
    return format("fac2 = %g must be finite and >= 1", o.fac2);
  }
  if (!(o.beta >= 0.0 && o.beta <= 0.2)) return format("beta = %g must lie in [0, 0.2]", o.beta);
  if (!(o.uround > 1e-35 && o.uround < 1.0)) {
    return format("uround = %g must lie in (1e-35, 1)", o.uround);
  }
  if (o.max_steps <= 0) return format("max_steps = %ld must be > 0", o.max_steps);
  if (!finite_non_negative(o.fixed_step)) {
    return format("fixed_step = %g must be finite and >= 0", o.fixed_step);
  }
  return "";
}

Dop853::Dop853(Dop853Options options) : options_(std::move(options)) {}

void Dop853::set_options(const Dop853Options& options) {
  options_ = options;
}

void Dop853::reset() {
  counters_ = StepperCounters{};
  h_ = 0.0;
  fsal_valid_ = false;
  started_ = false;
  facold_ = 1e-4;
  nonstiff_ = 0;
  iasti_ = 0;
  hlamb_ = 0.0;
  stiffness_warnings_ = 0;
  dense_valid_ = false;
  message_.clear();
}

void Dop853::set_step_observer(Dop853StepObserver observer, bool dense_for_every_step,
                               std::function<bool(double, double)> dense_needed) {
  observer_ = std::move(observer);
  dense_every_step_ = dense_for_every_step;
  dense_needed_ = std::move(dense_needed);
}

Dop853::CarriedState Dop853::carried_state() const {
  CarriedState s;
  s.h = h_;
  s.fsal_valid = fsal_valid_;
  s.k1 = k1_;
  s.facold = facold_;
  s.nonstiff = nonstiff_;
  s.iasti = iasti_;
  s.hlamb = hlamb_;
  s.started = started_;
  s.counters = counters_;
  s.t_fsal = t_fsal_;
  s.y_fsal = y_fsal_;
  s.stiffness_warnings = stiffness_warnings_;
  return s;
}

void Dop853::restore_carried_state(const CarriedState& s) {
  if (s.fsal_valid && (s.k1.size() != s.y_fsal.size() || s.k1.empty())) {
    throw std::invalid_argument(
        format("Dop853::restore_carried_state: fsal_valid with k1 of %zu and y_fsal of %zu "
               "entries (they must be equal and non-empty)",
               s.k1.size(), s.y_fsal.size()));
  }
  if (!std::isfinite(s.h) || !std::isfinite(s.facold) || !std::isfinite(s.hlamb)) {
    throw std::invalid_argument(
        format("Dop853::restore_carried_state: non-finite h = %g, facold = %g or hlamb = %g", s.h,
               s.facold, s.hlamb));
  }
  if (s.fsal_valid) resize_work(s.k1.size());
  h_ = s.h;
  fsal_valid_ = s.fsal_valid;
  if (s.fsal_valid) {
    std::copy(s.k1.begin(), s.k1.end(), k1_.begin());
    std::copy(s.y_fsal.begin(), s.y_fsal.end(), y_fsal_.begin());
  }
  facold_ = s.facold;
  nonstiff_ = s.nonstiff;
  iasti_ = s.iasti;
  hlamb_ = s.hlamb;
  started_ = s.started;
  counters_ = s.counters;
  t_fsal_ = s.t_fsal;
  stiffness_warnings_ = s.stiffness_warnings;
  dense_valid_ = false;
}

void Dop853::resize_work(std::size_t n) {
  if (n == n_) return;
  n_ = n;
  for (std::vector<double>* v :
       {&k1_, &k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &k8_, &k9_, &k10_, &y1_, &ytmp_, &y_fsal_}) {
    v->assign(n, 0.0);
  }
  cont_.assign(8 * n, 0.0);
  fsal_valid_ = false;  // k1 belongs to another system
  dense_valid_ = false;
}

std::size_t Dop853::first_non_finite(const std::vector<double>& v, std::size_t n) {
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(v[i])) return i;
  }
  return n;
}

double Dop853::error_scale(std::size_t i, double y_old, double y_new) const {
  const double y_abs = std::max(std::abs(y_old), std::abs(y_new));
  if (options_.rtol_vector.empty()) return options_.atol + options_.rtol * y_abs;
  return options_.atol_vector[i] + options_.rtol_vector[i] * y_abs;
}

// HINIT of dop853.f: a first guess h = 0.01 |y|/|f| for an explicit Euler step, then
// h^8 max(|f0|, |f'|) = 0.01. Uses k1_ = f(t, y) and writes k2_, k3_. Returns NaN when the
// trial evaluation is not finite.
double Dop853::hinit(OdeSystem& system, double t, const double* y, double t_end, double posneg) {
  const std::size_t n = n_;
  const double h_max = options_.h_max > 0.0 ? options_.h_max : std::abs(t_end - t);
  double dnf = 0.0, dny = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sk = error_scale(i, y[i], 0.0);
    dnf += (k1_[i] / sk) * (k1_[i] / sk);
    dny += (y[i] / sk) * (y[i] / sk);
  }
  double h = (dnf <= 1e-10 || dny <= 1e-10) ? 1e-6 : std::sqrt(dny / dnf) * 0.01;
  h = std::min(h, h_max);
  h = std::copysign(h, posneg);
  // Explicit Euler step, then an estimate of the second derivative.
  for (std::size_t i = 0; i < n; ++i) k3_[i] = y[i] + h * k1_[i];
  system.derivative(t + h, k3_.data(), k2_.data());
  if (first_non_finite(k2_, n) < n) return std::nan("");
  double der2 = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    const double sk = error_scale(i, y[i], 0.0);
    der2 += ((k2_[i] - k1_[i]) / sk) * ((k2_[i] - k1_[i]) / sk);
  }
  der2 = std::sqrt(der2) / h;
  const double der12 = std::max(std::abs(der2), std::sqrt(dnf));
  const double h1 = der12 <= 1e-15 ? std::max(1e-6, std::abs(h) * 1e-3)
                                   : std::pow(0.01 / der12, 1.0 / 8.0);  // IORD = 8
  h = std::min({100.0 * std::abs(h), h1, h_max});
  return std::copysign(h, posneg);
}

void Dop853::prepare_dense_output(OdeSystem& system, double t, const double* y, double h) {
  namespace dc = dop853_coefficients;
  const std::size_t n = n_;
  double* c = cont_.data();
  // Here k1 = f(t, y), k2 = stage 11, k3 = stage 12, k4 = f(t+h, y_new) (stage 13),
  // k5 = y_new, k6..k10 = stages 6-10 (dop853.f's register reuse).
  for (std::size_t i = 0; i < n; ++i) {
    const double ydiff = k5_[i] - y[i];
    const double bspl = h * k1_[i] - ydiff;
    c[i] = y[i];
    c[n + i] = ydiff;
    c[2 * n + i] = bspl;
    c[3 * n + i] = ydiff - h * k4_[i] - bspl;
    c[4 * n + i] = dc::d41 * k1_[i] + dc::d46 * k6_[i] + dc::d47 * k7_[i] + dc::d48 * k8_[i] +
                   dc::d49 * k9_[i] + dc::d410 * k10_[i] + dc::d411 * k2_[i] + dc::d412 * k3_[i];
    c[5 * n + i] = dc::d51 * k1_[i] + dc::d56 * k6_[i] + dc::d57 * k7_[i] + dc::d58 * k8_[i] +
                   dc::d59 * k9_[i] + dc::d510 * k10_[i] + dc::d511 * k2_[i] + dc::d512 * k3_[i];
    c[6 * n + i] = dc::d61 * k1_[i] + dc::d66 * k6_[i] + dc::d67 * k7_[i] + dc::d68 * k8_[i] +
                   dc::d69 * k9_[i] + dc::d610 * k10_[i] + dc::d611 * k2_[i] + dc::d612 * k3_[i];
    c[7 * n + i] = dc::d71 * k1_[i] + dc::d76 * k6_[i] + dc::d77 * k7_[i] + dc::d78 * k8_[i] +
                   dc::d79 * k9_[i] + dc::d710 * k10_[i] + dc::d711 * k2_[i] + dc::d712 * k3_[i];
  }
  // The three extra stages 14, 15, 16.
  for (std::size_t i = 0; i < n; ++i) {
    y1_[i] = y[i] + h * (dc::a141 * k1_[i] + dc::a147 * k7_[i] + dc::a148 * k8_[i] +
                         dc::a149 * k9_[i] + dc::a1410 * k10_[i] + dc::a1411 * k2_[i] +
                         dc::a1412 * k3_[i] + dc::a1413 * k4_[i]);
  }
  system.derivative(t + dc::c14 * h, y1_.data(), k10_.data());
  for (std::size_t i = 0; i < n; ++i) {
    y1_[i] = y[i] + h * (dc::a151 * k1_[i] + dc::a156 * k6_[i] + dc::a157 * k7_[i] +
                         dc::a158 * k8_[i] + dc::a1511 * k2_[i] + dc::a1512 * k3_[i] +
                         dc::a1513 * k4_[i] + dc::a1514 * k10_[i]);
  }
  system.derivative(t + dc::c15 * h, y1_.data(), k2_.data());
  for (std::size_t i = 0; i < n; ++i) {
    y1_[i] = y[i] + h * (dc::a161 * k1_[i] + dc::a166 * k6_[i] + dc::a167 * k7_[i] +
                         dc::a168 * k8_[i] + dc::a169 * k9_[i] + dc::a1613 * k4_[i] +
                         dc::a1614 * k10_[i] + dc::a1615 * k2_[i]);
  }
  system.derivative(t + dc::c16 * h, y1_.data(), k3_.data());
  counters_.n_function_evals += 3;
  for (std::size_t i = 0; i < n; ++i) {
    c[4 * n + i] = h * (c[4 * n + i] + dc::d413 * k4_[i] + dc::d414 * k10_[i] + dc::d415 * k2_[i] +
                        dc::d416 * k3_[i]);
    c[5 * n + i] = h * (c[5 * n + i] + dc::d513 * k4_[i] + dc::d514 * k10_[i] + dc::d515 * k2_[i] +
                        dc::d516 * k3_[i]);
    c[6 * n + i] = h * (c[6 * n + i] + dc::d613 * k4_[i] + dc::d614 * k10_[i] + dc::d615 * k2_[i] +
                        dc::d616 * k3_[i]);
    c[7 * n + i] = h * (c[7 * n + i] + dc::d713 * k4_[i] + dc::d714 * k10_[i] + dc::d715 * k2_[i] +
                        dc::d716 * k3_[i]);
  }
  t_old_ = t;
  h_old_ = h;
  dense_valid_ = true;
}

// CONTD8 of dop853.f.
double Dop853::dense_output(std::size_t i, double t) const {
  if (!dense_valid_) {
    throw std::invalid_argument(format(
        "Dop853::dense_output(%zu, %.17g): no dense output for the last step (call it from a "
        "step observer on a step with dense output)",
        i, t));
  }
  if (i >= n_) {
    throw std::invalid_argument(
        format("Dop853::dense_output(%zu, %.17g): component %zu out of range (dimension %zu)", i, t,
               i, n_));
  }
  const double s = (t - t_old_) / h_old_;
  if (!(s >= -1e-8 && s <= 1.0 + 1e-8)) {
    throw std::invalid_argument(
        format("Dop853::dense_output(%zu, %.17g): t outside the last step [%.17g, %.17g]", i, t,
               t_old_, t_old_ + h_old_));
  }
  const std::size_t n = n_;
  const double* c = cont_.data();
  const double s1 = 1.0 - s;
  const double conpar = c[4 * n + i] + s * (c[5 * n + i] + s1 * (c[6 * n + i] + s * c[7 * n + i]));
  return c[i] + s * (c[n + i] + s1 * (c[2 * n + i] + s * (c[3 * n + i] + s1 * conpar)));
}

int Dop853::advance_to(OdeSystem& system, double& t, double* y, double t_end) {
  namespace dc = dop853_coefficients;
  message_.clear();
  const std::size_t n = system.dimension();
  // --- Input checks: a clear message and kInputError, never an abort.
  if (n == 0) {
    message_ = "Dop853::advance_to: the system has dimension 0";
    return kInputError;
  }
  {
    const std::string problem = dop853_options_error(options_, n);
    if (!problem.empty()) {
      message_ = "Dop853::advance_to: invalid options: " + problem;
      return kInputError;
    }
  }
  if (!std::isfinite(t) || !std::isfinite(t_end)) {
    message_ = format("Dop853::advance_to: t = %g, t_end = %g must be finite", t, t_end);
    return kInputError;
  }
  if (y == nullptr) {
    message_ = "Dop853::advance_to: y is a null pointer";
    return kInputError;
  }
  for (std::size_t i = 0; i < n; ++i) {
    if (!std::isfinite(y[i])) {
      message_ = format("Dop853::advance_to: y[%zu] = %g at t = %.17g is not finite", i, y[i], t);
      return kInputError;
    }
  }
  if (t_end == t) return kSuccess;

  resize_work(n);
  dense_valid_ = false;
  const double posneg = t_end > t ? 1.0 : -1.0;
  const bool fixed = options_.fixed_step > 0.0;
  const double explicit_h_max = options_.h_max;  // 0: none (steps are clipped at t_end anyway)
  const double safe = options_.safety;
  const double facc1 = 1.0 / options_.fac1;
  const double facc2 = 1.0 / options_.fac2;
  const double beta = options_.beta;
  const double expo1 = 1.0 / 8.0 - beta * 0.2;
  const double uround = options_.uround;
  const long nstiff = options_.stiffness_test_every;
  const bool scalar_tol = options_.rtol_vector.empty();
  const double atol = options_.atol, rtol = options_.rtol;
  const double* atolv = options_.atol_vector.data();
  const double* rtolv = options_.rtol_vector.data();

  // The stage k1 = f(t, y) is reused (first same as last) only if it belongs to this t and y:
  // a state changed outside the integrator is detected here; a changed right-hand side is not
  // detectable and needs invalidate_rhs().
  if (fsal_valid_ && (t != t_fsal_ || std::memcmp(y, y_fsal_.data(), n * sizeof(double)) != 0)) {
    fsal_valid_ = false;
  }

  double h = 0.0;
  if (!started_ || !fsal_valid_) {
    system.derivative(t, y, k1_.data());
    const std::size_t bad = first_non_finite(k1_, n);
    if (bad < n) {
      message_ = format(
          "Dop853::advance_to: the right-hand side returned a non-finite value (component %zu "
          "= %g) at t = %.17g",
          bad, k1_[bad], t);
      return kNonFinite;
    }
  }
  if (!started_) {
    // Hairer's convention: NFCN += 2 for f(t0, y0) and HINIT's trial evaluation, whether or
    // not HINIT runs.
    if (fixed) {
      h = options_.fixed_step;
    } else if (options_.h_initial != 0.0) {
      h = options_.h_initial;
    } else {
      h = hinit(system, t, y, t_end, posneg);
      if (!std::isfinite(h)) {
        message_ = format(
            "Dop853::advance_to: the right-hand side returned a non-finite value in the initial "
            "step estimate near t = %.17g",
            t);
        return kNonFinite;
      }
    }
    counters_.n_function_evals += 2;
    facold_ = 1e-4;
  } else {
    if (!fsal_valid_) counters_.n_function_evals += 1;
    h = fixed ? options_.fixed_step : h_;
    if (h == 0.0) h = hinit(system, t, y, t_end, posneg);
    if (!std::isfinite(h)) {
      message_ = format("Dop853::advance_to: no valid carried step size at t = %.17g", t);
      return kNonFinite;
    }
  }
  started_ = true;
  fsal_valid_ = true;
  t_fsal_ = t;
  std::copy(y, y + n, y_fsal_.begin());
  h = std::copysign(std::abs(h), posneg);
  if (explicit_h_max > 0.0 && !fixed) h = std::copysign(std::min(std::abs(h), explicit_h_max), h);

  double* k1 = k1_.data();
  double* k2 = k2_.data();
  double* k3 = k3_.data();
  double* k4 = k4_.data();
  double* k5 = k5_.data();
  double* k6 = k6_.data();
  double* k7 = k7_.data();
  double* k8 = k8_.data();
  double* k9 = k9_.data();
  double* k10 = k10_.data();
  double* y1 = y1_.data();

  bool reject = false;
  bool last = false;
  double h_unclipped = h;  // the controller's proposal before the last step was cut to t_end
  long steps_this_call = 0;

  // Leaves the carried state consistent for the next call (k1 = f(t, y) is valid).
  auto keep_state = [&](double h_next) {
    h_ = h_next;
    t_fsal_ = t;
    std::copy(y, y + n, y_fsal_.begin());
  };

  // --- Basic integration step (label 1 of DOPCOR).
  for (;;) {
    if (steps_this_call >= options_.max_steps) {
      keep_state(h);
      message_ = format("Dop853::advance_to: more than max_steps = %ld steps at t = %.17g",
                        options_.max_steps, t);
      return kTooManySteps;
    }
    if (0.1 * std::abs(h) <= std::abs(t) * uround) {
      keep_state(h);
      message_ = format("Dop853::advance_to: step size too small, h = %g at t = %.17g", h, t);
      return kStepTooSmall;
    }
    if ((t + 1.01 * h - t_end) * posneg > 0.0) {
      h_unclipped = h;
      h = t_end - t;
      last = true;
    }
    ++steps_this_call;
    ++counters_.n_steps;

    // --- The twelve stages (k2 and k3 are reused for stages 11 and 12).
    for (std::size_t i = 0; i < n; ++i) y1[i] = y[i] + h * dc::a21 * k1[i];
    system.derivative(t + dc::c2 * h, y1, k2);
    for (std::size_t i = 0; i < n; ++i) y1[i] = y[i] + h * (dc::a31 * k1[i] + dc::a32 * k2[i]);
    system.derivative(t + dc::c3 * h, y1, k3);
    for (std::size_t i = 0; i < n; ++i) y1[i] = y[i] + h * (dc::a41 * k1[i] + dc::a43 * k3[i]);
    system.derivative(t + dc::c4 * h, y1, k4);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a51 * k1[i] + dc::a53 * k3[i] + dc::a54 * k4[i]);
    }
    system.derivative(t + dc::c5 * h, y1, k5);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a61 * k1[i] + dc::a64 * k4[i] + dc::a65 * k5[i]);
    }
    system.derivative(t + dc::c6 * h, y1, k6);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a71 * k1[i] + dc::a74 * k4[i] + dc::a75 * k5[i] + dc::a76 * k6[i]);
    }
    system.derivative(t + dc::c7 * h, y1, k7);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a81 * k1[i] + dc::a84 * k4[i] + dc::a85 * k5[i] + dc::a86 * k6[i] +
                          dc::a87 * k7[i]);
    }
    system.derivative(t + dc::c8 * h, y1, k8);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a91 * k1[i] + dc::a94 * k4[i] + dc::a95 * k5[i] + dc::a96 * k6[i] +
                          dc::a97 * k7[i] + dc::a98 * k8[i]);
    }
    system.derivative(t + dc::c9 * h, y1, k9);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] =
          y[i] + h * (dc::a101 * k1[i] + dc::a104 * k4[i] + dc::a105 * k5[i] + dc::a106 * k6[i] +
                      dc::a107 * k7[i] + dc::a108 * k8[i] + dc::a109 * k9[i]);
    }
    system.derivative(t + dc::c10 * h, y1, k10);
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] =
          y[i] + h * (dc::a111 * k1[i] + dc::a114 * k4[i] + dc::a115 * k5[i] + dc::a116 * k6[i] +
                      dc::a117 * k7[i] + dc::a118 * k8[i] + dc::a119 * k9[i] + dc::a1110 * k10[i]);
    }
    system.derivative(t + dc::c11 * h, y1, k2);
    const double tph = t + h;
    for (std::size_t i = 0; i < n; ++i) {
      y1[i] = y[i] + h * (dc::a121 * k1[i] + dc::a124 * k4[i] + dc::a125 * k5[i] +
                          dc::a126 * k6[i] + dc::a127 * k7[i] + dc::a128 * k8[i] +
                          dc::a129 * k9[i] + dc::a1210 * k10[i] + dc::a1211 * k2[i]);
    }
    system.derivative(tph, y1, k3);
    counters_.n_function_evals += 11;
    // 8th-order solution: k4 = increment / h, k5 = y_new.
    for (std::size_t i = 0; i < n; ++i) {
      k4[i] = dc::b1 * k1[i] + dc::b6 * k6[i] + dc::b7 * k7[i] + dc::b8 * k8[i] + dc::b9 * k9[i] +
              dc::b10 * k10[i] + dc::b11 * k2[i] + dc::b12 * k3[i];
      k5[i] = y[i] + h * k4[i];
    }

    // --- Error estimation (HNW I, eq. II.10.8): the 5th-order estimate err5 and the
    // 3rd-order estimate err3 combined as err5^2 / sqrt(err5^2 + 0.01 err3^2).
    double err = 0.0, err2 = 0.0;
    for (std::size_t i = 0; i < n; ++i) {
      const double y_abs = std::max(std::abs(y[i]), std::abs(k5[i]));
      const double sk = scalar_tol ? atol + rtol * y_abs : atolv[i] + rtolv[i] * y_abs;
      double erri = k4[i] - dc::bhh1 * k1[i] - dc::bhh2 * k9[i] - dc::bhh3 * k3[i];
      err2 += (erri / sk) * (erri / sk);
      erri = dc::er1 * k1[i] + dc::er6 * k6[i] + dc::er7 * k7[i] + dc::er8 * k8[i] +
             dc::er9 * k9[i] + dc::er10 * k10[i] + dc::er11 * k2[i] + dc::er12 * k3[i];
      err += (erri / sk) * (erri / sk);
    }
    double deno = err + 0.01 * err2;
    if (deno <= 0.0) deno = 1.0;
    err = std::abs(h) * err * std::sqrt(1.0 / (static_cast<double>(n) * deno));

    if (!std::isfinite(err)) {
      // NaN or infinity in a stage: report it (the state stays at the start of the step).
      for (const std::vector<double>* v : {&k2_, &k3_, &k4_, &k5_, &k6_, &k7_, &k8_, &k9_, &k10_}) {
        const std::size_t bad = first_non_finite(*v, n);
        if (bad < n) {
          keep_state(h);
          message_ = format(
              "Dop853::advance_to: the right-hand side returned a non-finite value (component "
              "%zu) in the step from t = %.17g with h = %g",
              bad, t, h);
          return kNonFinite;
        }
      }
      err = 1e300;  // finite stages but an overflowing estimate: reject and shrink
    }

    // --- New step size (PI control with Lund stabilisation, HNW I sec. II.4).
    const double fac11 = std::pow(err, expo1);
    double fac = beta > 0.0 ? fac11 / std::pow(facold_, beta) : fac11;  // pow(x, 0) = 1
    fac = std::max(facc2, std::min(facc1, fac / safe));
    double hnew = h / fac;

    if (fixed || err <= 1.0) {
      // --- Step accepted.
      facold_ = std::max(err, 1e-4);
      ++counters_.n_accepted;
      system.derivative(tph, k5, k4);  // FSAL stage 13 = f(t+h, y_new)
      counters_.n_function_evals += 1;

      // --- Stiffness detection (HNW I sec. IV.2): |h lambda| estimated from the last two
      // stages at t + h; > 6.1 fifteen times in a row suggests stiffness.
      if (nstiff > 0 && (counters_.n_accepted % nstiff == 0 || iasti_ > 0)) {
        double stnum = 0.0, stden = 0.0;
        for (std::size_t i = 0; i < n; ++i) {
          stnum += (k4[i] - k3[i]) * (k4[i] - k3[i]);
          stden += (k5[i] - y1[i]) * (k5[i] - y1[i]);
        }
        if (stden > 0.0) hlamb_ = std::abs(h) * std::sqrt(stnum / stden);
        if (hlamb_ > 6.1) {
          nonstiff_ = 0;
          ++iasti_;
          if (iasti_ == 15) {
            ++stiffness_warnings_;
            message_ = format("Dop853: the problem seems to become stiff at t = %.17g", t);
          }
        } else {
          ++nonstiff_;
          if (nonstiff_ == 6) iasti_ = 0;
        }
      }
      const bool stiff_stop = stop_on_stiffness_ && iasti_ == 15;

      // --- Dense output for this step (3 more evaluations), if requested.
      bool dense = false;
      if (observer_) dense = dense_every_step_ || (dense_needed_ && dense_needed_(t, tph));
      if (dense) {
        prepare_dense_output(system, t, y, h);
      } else {
        dense_valid_ = false;
      }

      for (std::size_t i = 0; i < n; ++i) {
        k1[i] = k4[i];
        y[i] = k5[i];
      }
      const double t_old = t;
      t = last ? t_end : tph;  // land exactly on t_end

      // The step size for the next step (or the next call).
      double h_next = hnew;
      if (fixed) {
        h_next = options_.fixed_step;
      } else if (last && std::abs(h) < 0.99 * std::abs(h_unclipped)) {
        // The step was cut to land on t_end: continue with the controller's proposal.
        h_next = h_unclipped;
      } else {
        if (explicit_h_max > 0.0 && std::abs(hnew) > explicit_h_max) {
          hnew = posneg * explicit_h_max;
        }
        if (reject) hnew = posneg * std::min(std::abs(hnew), std::abs(h));
        h_next = hnew;
      }
      reject = false;
      h_ = h_next;

      const std::size_t bad = first_non_finite(k1_, n);
      if (bad < n) {
        keep_state(h_next);
        fsal_valid_ = false;
        message_ = format(
            "Dop853::advance_to: the right-hand side returned a non-finite value (component %zu "
            "= %g) at t = %.17g",
            bad, k1[bad], t);
        return kNonFinite;
      }
      if (observer_ && !observer_(t_old, t, y)) {
        keep_state(h_next);
        message_ = format("Dop853::advance_to: interrupted by the step observer at t = %.17g", t);
        return kInterrupted;
      }
      if (stiff_stop || last) {
        keep_state(h_next);
        return stiff_stop ? kProbablyStiff : kSuccess;
      }
      h = h_next;
    } else {
      // --- Step rejected.
      hnew = h / std::min(facc1, fac11 / safe);
      reject = true;
      if (counters_.n_accepted >= 1) ++counters_.n_rejected;
      last = false;
      h = hnew;
    }
  }
}

}  // namespace ves
