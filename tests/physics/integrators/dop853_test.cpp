// DOP853 behaviour: order of convergence, dense output, tolerance scaling, per-component
// tolerances, continuation between advance_to() calls (first-same-as-last stage, carried step
// size, dump/restore), stiffness detection, and errors on bad input or non-finite values.
// Exact solutions are given with the problems (ode_test_problems.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "physics/integrators/dop853.hpp"
#include "physics/integrators/ode_test_problems.hpp"

namespace ves {
namespace {

using test::max_abs_difference;

// Fixed-step global error at t_end of SmoothExact with n_steps steps.
double fixed_step_error(int n_steps, double t_end) {
  test::SmoothExact problem;
  Dop853Options options;
  options.fixed_step = t_end / n_steps;
  Dop853 integrator(options);
  std::vector<double> y = test::SmoothExact::exact(0.0);
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(problem, t, y.data(), t_end), Dop853::kSuccess);
  EXPECT_EQ(integrator.counters().n_steps, n_steps);
  EXPECT_EQ(integrator.counters().n_rejected, 0);
  return max_abs_difference(y, test::SmoothExact::exact(t_end));
}

TEST(Dop853, FixedStepConvergesWithOrderEight) {
  // Halving h divides the error by 2^8 = 256 in the asymptotic range.
  const double e1 = fixed_step_error(8, 4.0);
  const double e2 = fixed_step_error(16, 4.0);
  const double e3 = fixed_step_error(32, 4.0);
  ASSERT_GT(e3, 1e-13) << "errors must stay above round-off for the ratio to mean anything";
  EXPECT_GE(e1 / e2, 200.0);
  EXPECT_LE(e1 / e2, 300.0);
  EXPECT_GE(e2 / e3, 200.0);
  EXPECT_LE(e2 / e3, 300.0);
  RecordProperty("ratio_8_16", std::to_string(e1 / e2));
  RecordProperty("ratio_16_32", std::to_string(e2 / e3));
}

// Largest dense-output error against the exact solution at 9 interior points of every step.
struct DenseCheck {
  double max_error = 0.0;
  double max_endpoint_mismatch = 0.0;  // dense output at the step ends vs. the step results
  double max_step_end_error = 0.0;     // global error at the step ends
  long dense_steps = 0;
};

DenseCheck check_dense(const Dop853Options& options, double t_end) {
  test::SmoothExact problem;
  Dop853 integrator(options);
  DenseCheck check;
  std::vector<double> y_old = test::SmoothExact::exact(0.0);
  integrator.set_step_observer(
      [&](double t_old, double t, const double* y) {
        ++check.dense_steps;
        for (int k = 1; k <= 9; ++k) {
          const double s = t_old + (t - t_old) * k / 10.0;
          const std::vector<double> exact = test::SmoothExact::exact(s);
          for (std::size_t i = 0; i < 4; ++i) {
            check.max_error =
                std::fmax(check.max_error, std::abs(integrator.dense_output(i, s) - exact[i]));
          }
        }
        const std::vector<double> exact_end = test::SmoothExact::exact(t);
        for (std::size_t i = 0; i < 4; ++i) {
          check.max_step_end_error =
              std::fmax(check.max_step_end_error, std::abs(y[i] - exact_end[i]));
          check.max_endpoint_mismatch = std::fmax(
              check.max_endpoint_mismatch, std::abs(integrator.dense_output(i, t_old) - y_old[i]) +
                                               std::abs(integrator.dense_output(i, t) - y[i]));
          y_old[i] = y[i];
        }
        return true;
      },
      true);
  std::vector<double> y = test::SmoothExact::exact(0.0);
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(problem, t, y.data(), t_end), Dop853::kSuccess);
  // Every accepted step had dense output: 3 more evaluations each.
  const StepperCounters& c = integrator.counters();
  EXPECT_EQ(c.n_function_evals, 2 + 11 * c.n_steps + c.n_accepted + 3 * c.n_accepted);
  EXPECT_EQ(check.dense_steps, c.n_accepted);
  return check;
}

TEST(Dop853, DenseOutputAgreesWithExactSolutionBetweenSteps) {
  for (double tol : {1e-6, 1e-9, 1e-12}) {
    Dop853Options options;
    options.rtol = tol;
    options.atol = tol;
    const DenseCheck check = check_dense(options, 10.0);
    EXPECT_LT(check.max_error, 30.0 * tol) << "tol " << tol;
    // Between the steps the interpolant adds little to the global error of the steps.
    EXPECT_LT(check.max_error, 2.0 * check.max_step_end_error + 0.1 * tol) << "tol " << tol;
    RecordProperty("dense_vs_step_end_error_tol_1e" + std::to_string(std::lround(std::log10(tol))),
                   std::to_string(check.max_error / check.max_step_end_error));
    EXPECT_LT(check.max_endpoint_mismatch, 1e-14) << "tol " << tol;
  }
}

TEST(Dop853, DenseOutputConvergesWithOrderEightAtFixedStep) {
  // The 7th-order interpolant has a local error O(h^8): with the global error, the error
  // between steps falls by about 256 when h is halved.
  Dop853Options coarse;
  coarse.fixed_step = 4.0 / 16;
  Dop853Options fine = coarse;
  fine.fixed_step = 4.0 / 32;
  const double e_coarse = check_dense(coarse, 4.0).max_error;
  const double e_fine = check_dense(fine, 4.0).max_error;
  EXPECT_GT(e_coarse / e_fine, 180.0);
  EXPECT_LT(e_coarse / e_fine, 360.0);
  RecordProperty("dense_ratio", std::to_string(e_coarse / e_fine));
}

TEST(Dop853, GlobalErrorScalesWithTolerance) {
  std::vector<double> log_tol, log_err;
  for (double tol = 1e-4; tol >= 1e-12 * 0.99; tol *= 1e-2) {
    test::SmoothExact problem;
    Dop853Options options;
    options.rtol = tol;
    options.atol = tol;
    Dop853 integrator(options);
    std::vector<double> y = test::SmoothExact::exact(0.0);
    double t = 0.0;
    ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 10.0), Dop853::kSuccess);
    const double err = max_abs_difference(y, test::SmoothExact::exact(10.0));
    EXPECT_LT(err, 20.0 * tol) << "tol " << tol;
    EXPECT_GT(err, 1e-3 * tol) << "tol " << tol;
    log_tol.push_back(std::log10(tol));
    log_err.push_back(std::log10(err));
  }
  // Least-squares slope of log(error) against log(tol): proportional means slope 1.
  const double n = static_cast<double>(log_tol.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < log_tol.size(); ++i) {
    sx += log_tol[i];
    sy += log_err[i];
    sxx += log_tol[i] * log_tol[i];
    sxy += log_tol[i] * log_err[i];
  }
  const double slope = (n * sxy - sx * sy) / (n * sxx - sx * sx);
  EXPECT_GT(slope, 0.85);
  EXPECT_LT(slope, 1.15);
  RecordProperty("error_vs_tol_slope", std::to_string(slope));
}

TEST(Dop853, PerComponentTolerancesEqualToScalarGiveIdenticalResults) {
  test::Arenstorf a, b;
  Dop853Options scalar;
  scalar.rtol = 1e-9;
  scalar.atol = 1e-9;
  Dop853Options vector = scalar;
  vector.rtol_vector.assign(4, 1e-9);
  vector.atol_vector.assign(4, 1e-9);
  Dop853 ia(scalar), ib(vector);
  std::vector<double> ya = test::arenstorf_y0(), yb = ya;
  double ta = 0.0, tb = 0.0;
  ASSERT_EQ(ia.advance_to(a, ta, ya.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  ASSERT_EQ(ib.advance_to(b, tb, yb.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  EXPECT_EQ(ya, yb);  // bitwise
  EXPECT_EQ(ia.counters().n_function_evals, ib.counters().n_function_evals);
}

// Two decoupled harmonic oscillators: a fast one (omega = 10, components 0-1) and a slow one
// (omega = 1, components 2-3); exact solution cos/sin.
struct TwoOscillators {
  test::FunctionSystem system{4, [](double, const double* y, double* f) {
                                f[0] = y[1];
                                f[1] = -100.0 * y[0];
                                f[2] = y[3];
                                f[3] = -y[2];
                              }};
  static std::vector<double> exact(double t) {
    return {std::cos(10.0 * t), -10.0 * std::sin(10.0 * t), std::cos(t), -std::sin(t)};
  }
};

TEST(Dop853, PerComponentTolerancesAreHonoured) {
  auto run = [](double tol_fast, double tol_slow, std::vector<double>& error) {
    TwoOscillators problem;
    Dop853Options options;
    options.rtol_vector = {tol_fast, tol_fast, tol_slow, tol_slow};
    options.atol_vector = options.rtol_vector;
    Dop853 integrator(options);
    std::vector<double> y = TwoOscillators::exact(0.0);
    double t = 0.0;
    EXPECT_EQ(integrator.advance_to(problem.system, t, y.data(), 5.0), Dop853::kSuccess);
    const std::vector<double> exact = TwoOscillators::exact(5.0);
    error = {std::fmax(std::abs(y[0] - exact[0]), std::abs(y[1] - exact[1]) / 10.0),
             std::fmax(std::abs(y[2] - exact[2]), std::abs(y[3] - exact[3]))};
    return integrator.counters().n_accepted;
  };
  std::vector<double> e_tight, e_loose_fast;
  const long steps_tight = run(1e-11, 1e-11, e_tight);
  const long steps_loose_fast = run(1e-5, 1e-11, e_loose_fast);
  // The fast oscillator dictates the steps: loosening only its tolerance saves most of them,
  // and each component's error follows its own tolerance.
  EXPECT_LT(2 * steps_loose_fast, steps_tight);
  RecordProperty("accepted_tight", std::to_string(steps_tight));
  RecordProperty("accepted_loose_fast", std::to_string(steps_loose_fast));
  EXPECT_LT(e_tight[0], 1e-9);
  EXPECT_GT(e_loose_fast[0], 1e3 * e_tight[0]);
  EXPECT_LT(e_loose_fast[0], 1e-2);  // 50 periods: the global error grows past the tolerance
  EXPECT_LT(e_loose_fast[1], 1e-9);
}

TEST(Dop853, StaleFirstSameAsLastStageIsReusedUnlessInvalidated) {
  // y' = a with a changed between two calls. A Runge-Kutta method integrates a constant
  // exactly, so any error comes from reusing k1 = f(t, y) of the old right-hand side.
  auto run = [](bool invalidate, long& evals_second_call) {
    double a = 1.0;
    test::FunctionSystem system(1, [&a](double, const double*, double* f) { f[0] = a; });
    Dop853Options options;
    options.rtol = 1e-7;
    options.atol = 1e-7;
    Dop853 integrator(options);
    std::vector<double> y = {0.0};
    double t = 0.0;
    EXPECT_EQ(integrator.advance_to(system, t, y.data(), 1.0), Dop853::kSuccess);
    a = 2.0;
    if (invalidate) integrator.invalidate_rhs();
    const StepperCounters before = integrator.counters();
    const long real_before = system.evaluations;
    EXPECT_EQ(integrator.advance_to(system, t, y.data(), 2.0), Dop853::kSuccess);
    const StepperCounters& c = integrator.counters();
    evals_second_call = c.n_function_evals - before.n_function_evals;
    EXPECT_EQ(evals_second_call, system.evaluations - real_before);  // counters are honest
    EXPECT_EQ(evals_second_call, 11 * (c.n_steps - before.n_steps) +
                                     (c.n_accepted - before.n_accepted) + (invalidate ? 1 : 0));
    return y[0];
  };
  long evals_stale = 0, evals_fresh = 0;
  const double y_stale = run(false, evals_stale);
  const double y_fresh = run(true, evals_fresh);
  EXPECT_NEAR(y_fresh, 3.0, 1e-13);
  EXPECT_GT(std::abs(y_stale - 3.0), 1e-9);  // the stale stage leaves a visible error
}

TEST(Dop853, StateChangedOutsideTheIntegratorIsDetected) {
  // y' = -y; doubling y between calls must not reuse k1 of the old state.
  test::FunctionSystem system(1, [](double, const double* y, double* f) { f[0] = -y[0]; });
  Dop853Options options;
  options.rtol = 1e-12;
  options.atol = 1e-12;
  Dop853 integrator(options);
  std::vector<double> y = {1.0};
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(system, t, y.data(), 1.0), Dop853::kSuccess);
  y[0] *= 2.0;
  const long evals_before = integrator.counters().n_function_evals;
  const long steps_before = integrator.counters().n_steps;
  const long accepted_before = integrator.counters().n_accepted;
  ASSERT_EQ(integrator.advance_to(system, t, y.data(), 2.0), Dop853::kSuccess);
  EXPECT_NEAR(y[0], 2.0 * std::exp(-2.0), 1e-11);
  EXPECT_EQ(integrator.counters().n_function_evals - evals_before,
            1 + 11 * (integrator.counters().n_steps - steps_before) +
                (integrator.counters().n_accepted - accepted_before));
}

// End times of the accepted steps of one Arenstorf integration that were not preceded by a
// rejected attempt (a call ending there makes the same first attempt as the single call).
std::vector<double> arenstorf_step_times(Dop853& integrator, std::vector<double>& y_end) {
  test::Arenstorf problem;
  std::vector<double> times;
  long rejected_before = 0;
  integrator.set_step_observer(
      [&](double, double t, const double*) {
        const long rejected = integrator.counters().n_rejected;
        if (rejected == rejected_before) times.push_back(t);
        rejected_before = rejected;
        return true;
      },
      false);
  y_end = test::arenstorf_y0();
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(problem, t, y_end.data(), test::kArenstorfPeriod),
            Dop853::kSuccess);
  integrator.set_step_observer({}, false);
  return times;
}

Dop853Options arenstorf_options(double tol) {
  Dop853Options options;
  options.rtol = tol;
  options.atol = tol;
  return options;
}

TEST(Dop853, ContinuationAtStepBoundariesReproducesOneCall) {
  Dop853 single(arenstorf_options(1e-10));
  std::vector<double> y_single;
  const std::vector<double> times = arenstorf_step_times(single, y_single);
  ASSERT_GT(times.size(), 90u);

  // Call boundaries on every 4th of those step ends: the same steps are taken (the last step
  // of each call is "shortened" to t_end only by round-off, so the controller's new proposal
  // carries on, as in the single call).
  test::Arenstorf problem;
  Dop853 split(arenstorf_options(1e-10));
  std::vector<double> y = test::arenstorf_y0();
  double t = 0.0;
  int calls = 0;
  for (std::size_t k = 3; k < times.size(); k += 4) {
    ASSERT_EQ(split.advance_to(problem, t, y.data(), times[k]), Dop853::kSuccess);
    ++calls;
  }
  ASSERT_EQ(split.advance_to(problem, t, y.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  EXPECT_GT(calls, 20);
  EXPECT_EQ(split.counters().n_steps, single.counters().n_steps);
  EXPECT_EQ(split.counters().n_accepted, single.counters().n_accepted);
  EXPECT_EQ(split.counters().n_rejected, single.counters().n_rejected);
  EXPECT_EQ(split.counters().n_function_evals, single.counters().n_function_evals);
  EXPECT_LT(max_abs_difference(y, y_single), 1e-9);
}

TEST(Dop853, ContinuationAcrossManyCallsKeepsAccuracyAndCost) {
  Dop853 single(arenstorf_options(1e-10));
  test::Arenstorf problem;
  std::vector<double> y_single = test::arenstorf_y0();
  double t = 0.0;
  ASSERT_EQ(single.advance_to(problem, t, y_single.data(), test::kArenstorfPeriod),
            Dop853::kSuccess);
  const double error_single = max_abs_difference(y_single, test::arenstorf_y0());

  // 100 calls alternating short (1% of the mean) and long intervals, as a periodic task would
  // cut the run. The controller's step size survives the short calls.
  Dop853 split(arenstorf_options(1e-10));
  std::vector<double> y = test::arenstorf_y0();
  t = 0.0;
  const int calls = 100;
  const double dt = test::kArenstorfPeriod / (calls / 2);
  for (int k = 0; k < calls / 2; ++k) {
    ASSERT_EQ(split.advance_to(problem, t, y.data(), k * dt + 0.01 * dt), Dop853::kSuccess);
    ASSERT_EQ(split.advance_to(problem, t, y.data(),
                               k + 1 == calls / 2 ? test::kArenstorfPeriod : (k + 1) * dt),
              Dop853::kSuccess);
  }
  EXPECT_EQ(t, test::kArenstorfPeriod);
  const double error_split = max_abs_difference(y, test::arenstorf_y0());
  EXPECT_LT(error_split, 3.0 * error_single);
  // At most one extra (shortened) step per call, and the FSAL stage was never recomputed.
  EXPECT_LE(split.counters().n_accepted, single.counters().n_accepted + calls);
  EXPECT_EQ(split.counters().n_function_evals,
            2 + 11 * split.counters().n_steps + split.counters().n_accepted);
  RecordProperty("accepted_single", std::to_string(single.counters().n_accepted));
  RecordProperty("accepted_split", std::to_string(split.counters().n_accepted));
}

TEST(Dop853, ShortCallsDoNotShrinkTheStep) {
  // Calls much shorter than the natural step: each takes exactly one (shortened) step, and
  // the next call still proposes the controller's step, not one grown from the short step.
  test::SmoothExact problem;
  Dop853Options options;
  options.rtol = 1e-6;
  options.atol = 1e-6;
  Dop853 integrator(options);
  std::vector<double> y = test::SmoothExact::exact(0.0);
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 1.0), Dop853::kSuccess);
  const double h_carried = integrator.carried_state().h;
  ASSERT_GT(h_carried, 0.05);
  const long accepted_before = integrator.counters().n_accepted;
  for (int k = 1; k <= 100; ++k) {
    ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 1.0 + k * 1e-3), Dop853::kSuccess);
  }
  EXPECT_EQ(integrator.counters().n_accepted - accepted_before, 100);
  EXPECT_EQ(integrator.carried_state().h, h_carried);
  EXPECT_LT(max_abs_difference(y, test::SmoothExact::exact(t)), 1e-5);
}

TEST(Dop853, CarriedStateRoundTripContinuesBitwise) {
  test::Arenstorf problem_a, problem_b;
  Dop853 a(arenstorf_options(1e-9));
  std::vector<double> y = test::arenstorf_y0();
  double t = 0.0;
  ASSERT_EQ(a.advance_to(problem_a, t, y.data(), 5.0), Dop853::kSuccess);
  const Dop853::CarriedState dump = a.carried_state();
  const std::vector<double> y_dump = y;
  const double t_dump = t;
  ASSERT_EQ(a.advance_to(problem_a, t, y.data(), test::kArenstorfPeriod), Dop853::kSuccess);

  Dop853 b(arenstorf_options(1e-9));
  b.restore_carried_state(dump);
  std::vector<double> y_b = y_dump;
  double t_b = t_dump;
  ASSERT_EQ(b.advance_to(problem_b, t_b, y_b.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  EXPECT_EQ(y_b, y);  // bitwise
  EXPECT_EQ(t_b, t);
  EXPECT_EQ(b.counters().n_function_evals, a.counters().n_function_evals);
  EXPECT_EQ(b.counters().n_steps, a.counters().n_steps);
  EXPECT_EQ(b.counters().n_rejected, a.counters().n_rejected);
  EXPECT_EQ(b.carried_state().h, a.carried_state().h);
  EXPECT_EQ(b.carried_state().k1, a.carried_state().k1);
  EXPECT_EQ(problem_b.evaluations + (dump.counters.n_function_evals),
            b.counters().n_function_evals);  // b needed no new k1

  // An inconsistent state is refused with a clear error.
  Dop853::CarriedState broken = dump;
  broken.y_fsal.pop_back();
  EXPECT_THROW(b.restore_carried_state(broken), std::invalid_argument);
}

TEST(Dop853, InterruptedByObserverAndContinuedGivesTheSameResult) {
  test::Arenstorf problem_a, problem_b;
  Dop853 a(arenstorf_options(1e-9)), b(arenstorf_options(1e-9));
  std::vector<double> ya = test::arenstorf_y0(), yb = ya;
  double ta = 0.0, tb = 0.0;
  ASSERT_EQ(a.advance_to(problem_a, ta, ya.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  int steps = 0;
  b.set_step_observer([&steps](double, double, const double*) { return ++steps != 40; }, false);
  ASSERT_EQ(b.advance_to(problem_b, tb, yb.data(), test::kArenstorfPeriod), Dop853::kInterrupted);
  EXPECT_LT(tb, test::kArenstorfPeriod);
  EXPECT_NE(b.last_message().find("interrupted"), std::string::npos);
  ASSERT_EQ(b.advance_to(problem_b, tb, yb.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  EXPECT_EQ(ya, yb);
  EXPECT_EQ(a.counters().n_function_evals, b.counters().n_function_evals);
}

TEST(Dop853, IntegratesBackwardInTime) {
  test::SmoothExact problem;
  Dop853Options options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  Dop853 integrator(options);
  std::vector<double> y = test::SmoothExact::exact(6.0);
  double t = 6.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), -2.0), Dop853::kSuccess);
  EXPECT_EQ(t, -2.0);
  EXPECT_LT(max_abs_difference(y, test::SmoothExact::exact(-2.0)), 1e-8);
}

TEST(Dop853, MaximumStepIsHonoured) {
  test::SmoothExact problem;
  Dop853Options options;
  options.h_max = 0.05;
  Dop853 integrator(options);
  double longest = 0.0;
  integrator.set_step_observer(
      [&longest](double t_old, double t, const double*) {
        longest = std::fmax(longest, t - t_old);
        return true;
      },
      false);
  std::vector<double> y = test::SmoothExact::exact(0.0);
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 3.0), Dop853::kSuccess);
  EXPECT_LE(longest, 0.05 * (1.0 + 1e-12));
  EXPECT_GT(longest, 0.049);
  EXPECT_GE(integrator.counters().n_accepted, 60);
}

// y1' = -lambda (y1 - cos t): stiff for lambda = 2000, where DOP853 runs along its stability
// boundary |h lambda| ~ 6.
test::FunctionSystem stiff_linear() {
  return test::FunctionSystem(
      1, [](double t, const double* y, double* f) { f[0] = -2000.0 * (y[0] - std::cos(t)); });
}

TEST(Dop853, StiffnessDetectionWarnsOnStiffProblem) {
  test::FunctionSystem system = stiff_linear();
  Dop853Options options;
  options.rtol = 1e-6;
  options.atol = 1e-6;
  options.stiffness_test_every = 100;
  Dop853 integrator(options);
  std::vector<double> y = {1.0};
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(system, t, y.data(), 5.0), Dop853::kSuccess);
  EXPECT_GE(integrator.stiffness_warnings(), 1);
  EXPECT_NE(integrator.last_message().find("stiff"), std::string::npos);

  // On request the integration stops there instead.
  Dop853 stopping(options);
  stopping.set_stop_on_stiffness(true);
  y = {1.0};
  t = 0.0;
  EXPECT_EQ(stopping.advance_to(system, t, y.data(), 5.0), Dop853::kProbablyStiff);
  EXPECT_LT(t, 5.0);
  EXPECT_GT(t, 0.0);
}

TEST(Dop853, NoStiffnessWarningOnArenstorf) {
  test::Arenstorf problem;
  Dop853Options options = arenstorf_options(1e-7);
  options.stiffness_test_every = 1;  // test on every accepted step
  Dop853 integrator(options);
  std::vector<double> y = test::arenstorf_y0();
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), test::kArenstorfPeriod), Dop853::kSuccess);
  EXPECT_EQ(integrator.stiffness_warnings(), 0);
  // Stiffness testing does not change the integration (the counts of the reference table).
  EXPECT_EQ(integrator.counters().n_function_evals, 1361);
}

TEST(Dop853, NonFiniteRightHandSideIsReportedWithTime) {
  test::FunctionSystem system(2, [](double t, const double* y, double* f) {
    f[0] = y[1];
    f[1] = t < 0.5 ? -y[0] : std::nan("");
  });
  Dop853 integrator;
  std::vector<double> y = {1.0, 0.0};
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(system, t, y.data(), 2.0), Dop853::kNonFinite);
  EXPECT_LE(t, 0.5);
  EXPECT_TRUE(std::isfinite(y[0]) && std::isfinite(y[1]));
  EXPECT_NE(integrator.last_message().find("non-finite"), std::string::npos);
  EXPECT_NE(integrator.last_message().find("t = "), std::string::npos);

  // Already at the start.
  test::FunctionSystem nan_at_start(
      1, [](double, const double*, double* f) { f[0] = std::numeric_limits<double>::infinity(); });
  Dop853 second;
  y = {1.0};
  t = 0.0;
  EXPECT_EQ(second.advance_to(nan_at_start, t, y.data(), 1.0), Dop853::kNonFinite);
  EXPECT_EQ(t, 0.0);
  EXPECT_NE(second.last_message().find("t = 0"), std::string::npos);
}

TEST(Dop853, InvalidInputIsRefusedWithMessage) {
  struct Case {
    const char* name;
    void (*apply)(Dop853Options&);
    const char* expected;
  };
  const Case cases[] = {
      {"negative rtol", [](Dop853Options& o) { o.rtol = -1.0; }, "rtol"},
      {"zero tolerances", [](Dop853Options& o) { o.rtol = o.atol = 0.0; }, "not both 0"},
      {"NaN atol", [](Dop853Options& o) { o.atol = std::nan(""); }, "atol"},
      {"vector size", [](Dop853Options& o) { o.rtol_vector = o.atol_vector = {1e-6}; },
       "dimension"},
      {"only rtol_vector",
       [](Dop853Options& o) {
         o.rtol_vector = {1e-6, 1e-6};
       },
       "atol_vector"},
      {"safety", [](Dop853Options& o) { o.safety = 1.5; }, "safety"},
      {"fac1", [](Dop853Options& o) { o.fac1 = 0.0; }, "fac1"},
      {"fac2", [](Dop853Options& o) { o.fac2 = 0.5; }, "fac2"},
      {"beta", [](Dop853Options& o) { o.beta = 0.3; }, "beta"},
      {"uround", [](Dop853Options& o) { o.uround = 2.0; }, "uround"},
      {"max_steps", [](Dop853Options& o) { o.max_steps = 0; }, "max_steps"},
      {"h_max", [](Dop853Options& o) { o.h_max = -1.0; }, "h_max"},
      {"fixed_step", [](Dop853Options& o) { o.fixed_step = std::nan(""); }, "fixed_step"},
  };
  for (const Case& c : cases) {
    Dop853Options options;
    c.apply(options);
    Dop853 integrator(options);
    test::VanDerPol vdp(1.0);
    std::vector<double> y = {2.0, 0.0};
    double t = 0.0;
    EXPECT_EQ(integrator.advance_to(vdp, t, y.data(), 1.0), Dop853::kInputError) << c.name;
    EXPECT_NE(integrator.last_message().find(c.expected), std::string::npos)
        << c.name << ": " << integrator.last_message();
    EXPECT_EQ(integrator.counters().n_function_evals, 0) << c.name;
    EXPECT_EQ(t, 0.0);
  }
  // Bad times and states.
  Dop853 integrator;
  test::VanDerPol vdp(1.0);
  std::vector<double> y = {2.0, 0.0};
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(vdp, t, y.data(), std::nan("")), Dop853::kInputError);
  EXPECT_NE(integrator.last_message().find("t_end"), std::string::npos);
  y[1] = std::nan("");
  EXPECT_EQ(integrator.advance_to(vdp, t, y.data(), 1.0), Dop853::kInputError);
  EXPECT_NE(integrator.last_message().find("y[1]"), std::string::npos);
}

TEST(Dop853, TooManyStepsIsReported) {
  test::Arenstorf problem;
  Dop853Options options = arenstorf_options(1e-10);
  options.max_steps = 10;
  Dop853 integrator(options);
  std::vector<double> y = test::arenstorf_y0();
  double t = 0.0;
  EXPECT_EQ(integrator.advance_to(problem, t, y.data(), test::kArenstorfPeriod),
            Dop853::kTooManySteps);
  EXPECT_EQ(integrator.counters().n_steps, 10);
  EXPECT_NE(integrator.last_message().find("max_steps"), std::string::npos);
}

TEST(Dop853, DenseOutputMisuseThrows) {
  test::SmoothExact problem;
  Dop853 integrator;
  EXPECT_THROW(integrator.dense_output(0, 0.0), std::invalid_argument);  // no step yet
  bool checked = false;
  integrator.set_step_observer(
      [&](double t_old, double t, const double*) {
        if (!checked) {
          EXPECT_THROW(integrator.dense_output(4, t), std::invalid_argument);
          EXPECT_THROW(integrator.dense_output(0, t + 2.0 * (t - t_old)), std::invalid_argument);
          EXPECT_NO_THROW(integrator.dense_output(0, 0.5 * (t_old + t)));
          checked = true;
        }
        return true;
      },
      true);
  std::vector<double> y = test::SmoothExact::exact(0.0);
  double t = 0.0;
  ASSERT_EQ(integrator.advance_to(problem, t, y.data(), 1.0), Dop853::kSuccess);
  EXPECT_TRUE(checked);
}

}  // namespace
}  // namespace ves

// The Pleiades problem of the DOP853 regression benchmark (tests/bench/dop853_bench.cpp): at tol
// 1e-10 over [0, 3] the energy and the (zero) linear momentum are conserved to the tolerance's
// order, and the end state matches the reference solution of the IVP test set (Mazzia & Magherini,
// "Test Set for IVP Solvers", problem PLEI, computed at very tight tolerance).
TEST(Dop853, PleiadesConservesEnergyAndMatchesTheReferenceSolution) {
  ves::test::Pleiades problem;
  auto energy = [](const std::vector<double>& y) {
    double e = 0.0;
    for (int i = 0; i < 7; ++i) {
      e += 0.5 * (i + 1) * (y[14 + i] * y[14 + i] + y[21 + i] * y[21 + i]);
      for (int j = i + 1; j < 7; ++j)
        e -= (i + 1) * (j + 1) / std::hypot(y[j] - y[i], y[7 + j] - y[7 + i]);
    }
    return e;
  };
  ves::Dop853Options options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  ves::Dop853 integrator(options);
  std::vector<double> y = ves::test::pleiades_y0();
  const double e0 = energy(y);
  double t = 0.0;
  integrator.advance_to(problem, t, y.data(), ves::test::kPleiadesEnd);
  EXPECT_NEAR(energy(y), e0, 1e-7 * std::fabs(e0));
  double px = 0.0, py = 0.0;
  for (int i = 0; i < 7; ++i) px += (i + 1) * y[14 + i], py += (i + 1) * y[21 + i];
  EXPECT_NEAR(px, 0.0, 1e-8);
  EXPECT_NEAR(py, 0.0, 1e-8);
  const double reference[14] = {0.3706139143970502,  3.237284092057233,  -3.222559032418324,
                                0.6597091455775310,  0.3425581707156584, 1.562172101400631,
                                -0.7003092922212495, -3.943437585517392, -3.271380973972550,
                                5.225081843456543,   -2.590612434977470, 1.198213693392275,
                                -0.2429682344935824, 1.091449240428980};
  for (int i = 0; i < 14; ++i) EXPECT_NEAR(y[i], reference[i], 1e-6) << "component " << i;
  EXPECT_GT(integrator.counters().n_steps, 100);  // a hard problem: close encounters
}
