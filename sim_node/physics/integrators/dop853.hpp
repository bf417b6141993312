// DOP853: the explicit Runge-Kutta method of order 8(5,3) of Dormand and Prince with Hairer's
// error estimator, PI step-size control, HINIT initial step, 7th-order dense output and
// stiffness detection.
// Reference: E. Hairer, S.P. Norsett, G. Wanner, "Solving Ordinary Differential Equations I.
// Nonstiff Problems", 2nd ed., Springer 1993, section II.10; Hairer's Fortran code dop853.f.
#pragma once

#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "physics/integrators/stepper.hpp"

namespace ves {

struct Dop853Options {
  double rtol = 1e-7;                // relative tolerance (scalar), ITOL = 0
  double atol = 1e-10;               // absolute tolerance (scalar)
  std::vector<double> rtol_vector;   // per component (ITOL = 1) when non-empty
  std::vector<double> atol_vector;   // per component; must be set together with rtol_vector
  double h_initial = 0.0;            // first step; 0 -> HINIT estimate
  double h_max = 0.0;                // largest step; 0 -> |t_end - t|
  double safety = 0.9;               // WORK(2)
  double fac1 = 0.333;               // WORK(3): lower bound of h_new / h_old
  double fac2 = 6.0;                 // WORK(4): upper bound of h_new / h_old
  double beta = 0.0;                 // WORK(5): PI stabilisation (0 = plain error control)
  double uround = 2.3e-16;           // WORK(1)
  long max_steps = 100000;           // IWORK(1)
  long stiffness_test_every = 1000;  // IWORK(4): test every N accepted steps; <= 0: never
  double fixed_step = 0.0;           // > 0: no error control, constant steps (convergence tests)
};

// Checks options for a system of dimension n; returns "" when valid, else what is wrong.
std::string dop853_options_error(const Dop853Options& options, std::size_t n);

// Called after every accepted step with its interval [t_old, t]; dense_output() may be used
// inside it for points of that interval. Return false to stop the integration.
using Dop853StepObserver = std::function<bool(double t_old, double t, const double* y)>;

class Dop853 final : public Stepper {
 public:
  enum Status {
    kSuccess = 0,
    kInterrupted = 1,  // the observer asked to stop
    kInputError = -1,
    kTooManySteps = -2,
    kStepTooSmall = -3,
    kProbablyStiff = -4,  // only if the caller asked to stop on stiffness
    kNonFinite = -5,      // the right-hand side produced NaN or infinity
  };

  explicit Dop853(Dop853Options options = {});

  std::string name() const override { return "DOP853"; }
  int order() const override { return 8; }
  int error_estimate_order() const { return 7; }

  // Integrates from t to t_end, continuing the step size and FSAL stage of the previous call
  // (a fresh integrator, or one after reset(), starts with HINIT or options.h_initial).
  int advance_to(OdeSystem& system, double& t, double* y, double t_end) override;
  void invalidate_rhs() override { fsal_valid_ = false; }
  const StepperCounters& counters() const override { return counters_; }

  // Forget everything carried between calls (step size, FSAL stage, counters).
  void reset();

  // Observer called after each accepted step. With dense_for_every_step the dense-output
  // coefficients are computed on every accepted step (3 extra NFCN each, Hairer's IOUT=2 with
  // every step dense); otherwise only on steps for which dense_needed(t_old, t) is true.
  void set_step_observer(Dop853StepObserver observer, bool dense_for_every_step,
                         std::function<bool(double t_old, double t)> dense_needed = {});
  // 7th-order interpolant of component i at time t within the last accepted step (Hairer's
  // CONTD8); valid only inside an observer call on a step with dense output.
  // Throws std::invalid_argument for i >= dimension, when no dense output is available, or for
  // t outside the step (beyond a relative slack of 1e-8 of the step).
  double dense_output(std::size_t i, double t) const;
  bool dense_available() const { return dense_valid_; }

  // Stiffness warnings (Hairer: "the problem seems to become stiff at x = ...").
  int stiffness_warnings() const { return stiffness_warnings_; }
  void set_stop_on_stiffness(bool stop) { stop_on_stiffness_ = stop; }
  const std::string& last_message() const { return message_; }

  // Everything carried between advance_to() calls, for dump/restore (options are not part of
  // it: restore them with set_options()). restore_carried_state() throws
  // std::invalid_argument for an inconsistent state.
  struct CarriedState {
    double h = 0.0;                // next step size to try [time unit of the system]
    bool fsal_valid = false;       // whether k1 holds f(t, y) of the current state
    std::vector<double> k1;        // first-same-as-last stage
    double facold = 1e-4;          // PI controller memory
    long nonstiff = 0, iasti = 0;  // stiffness detection counters
    double hlamb = 0.0;
    bool started = false;  // false -> next call starts with HINIT/h_initial
    StepperCounters counters;
    double t_fsal = 0.0;         // time and state at which k1 was evaluated (used to detect
    std::vector<double> y_fsal;  // a state changed outside the integrator)
    int stiffness_warnings = 0;
  };
  CarriedState carried_state() const;
  void restore_carried_state(const CarriedState& state);

  const Dop853Options& options() const { return options_; }
  void set_options(const Dop853Options& options);

 private:
  double hinit(OdeSystem& system, double t, const double* y, double t_end, double posneg);
  double error_scale(std::size_t i, double y_old, double y_new) const;
  void resize_work(std::size_t n);
  // Writes the dense-output coefficients of the accepted step [t, t + h] (3 more evaluations).
  void prepare_dense_output(OdeSystem& system, double t, const double* y, double h);
  // Index of the first non-finite entry of v[0..n), or n when all are finite.
  static std::size_t first_non_finite(const std::vector<double>& v, std::size_t n);

  Dop853Options options_;
  StepperCounters counters_;
  std::vector<double> k1_, k2_, k3_, k4_, k5_, k6_, k7_, k8_, k9_, k10_, y1_, ytmp_;
  std::vector<double> cont_;    // 8 * n dense-output coefficients
  std::vector<double> y_fsal_;  // state at which k1_ was evaluated
  double t_fsal_ = 0.0;
  std::size_t n_ = 0;  // dimension the work vectors are sized for
  bool dense_valid_ = false;
  double t_old_ = 0.0, h_old_ = 0.0;
  double h_ = 0.0;
  bool fsal_valid_ = false;
  bool started_ = false;
  double facold_ = 1e-4;
  long nonstiff_ = 0, iasti_ = 0;
  double hlamb_ = 0.0;
  int stiffness_warnings_ = 0;
  bool stop_on_stiffness_ = false;
  std::string message_;
  Dop853StepObserver observer_;
  std::function<bool(double, double)> dense_needed_;
  bool dense_every_step_ = false;
};

}  // namespace ves
