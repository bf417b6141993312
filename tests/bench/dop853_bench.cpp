// DOP853 cost per step on the Arenstorf orbit at tol 1e-10 (2785 NFCN, 237 steps per period)
// and on the Pleiades problem at tol 1e-10: the regression benchmarks for our integrator against
// Hairer's dop853.f (docs/performance.md has both figures from one machine); and on a larger
// linear system to show the cost per component of the integrator's own vector work.
#include <benchmark/benchmark.h>

#include <vector>

#include "../physics/integrators/ode_test_problems.hpp"
#include "physics/integrators/dop853.hpp"

namespace {

// Reports time per step and per function evaluation (inverted rates: seconds per item).
void report(benchmark::State& state, double steps, double evaluations) {
  state.counters["time_per_step"] =
      benchmark::Counter(steps, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["time_per_NFCN"] =
      benchmark::Counter(evaluations, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}

// Integrates `problem` from y0 over [0, t_end] at rtol = atol = 1e-10 once per iteration and
// reports the cost per step and per evaluation; returns the steps of all iterations.
template <typename Problem>
double integrate_tol1e10(benchmark::State& state, Problem problem, const std::vector<double>& y0,
                         double t_end) {
  ves::Dop853Options options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  ves::Dop853 integrator(options);
  double steps = 0, evaluations = 0;
  for (auto _ : state) {
    integrator.reset();
    std::vector<double> y = y0;
    double t = 0.0;
    integrator.advance_to(problem, t, y.data(), t_end);
    benchmark::DoNotOptimize(y.data());
    steps += static_cast<double>(integrator.counters().n_steps);
    evaluations += static_cast<double>(integrator.counters().n_function_evals);
  }
  report(state, steps, evaluations);
  return steps;
}

void BM_Dop853ArenstorfTol1e10(benchmark::State& state) {
  integrate_tol1e10(state, ves::test::Arenstorf{}, ves::test::arenstorf_y0(),
                    ves::test::kArenstorfPeriod);
}
BENCHMARK(BM_Dop853ArenstorfTol1e10);

void BM_Dop853PleiadesTol1e10(benchmark::State& state) {
  const double steps = integrate_tol1e10(state, ves::test::Pleiades{}, ves::test::pleiades_y0(),
                                         ves::test::kPleiadesEnd);
  state.counters["steps"] = steps / static_cast<double>(state.iterations());
}
BENCHMARK(BM_Dop853PleiadesTol1e10);

// The right-hand side alone, 2785 evaluations: the integrator's overhead is the difference.
void BM_ArenstorfRhsOnly(benchmark::State& state) {
  ves::test::Arenstorf problem;
  std::vector<double> y = ves::test::arenstorf_y0(), f(4);
  for (auto _ : state) {
    for (int k = 0; k < 2785; ++k) {
      problem.derivative(0.0, y.data(), f.data());
      y[2] += 1e-300 * f[0];  // a dependency so the calls are not hoisted
    }
    benchmark::DoNotOptimize(f.data());
  }
  report(state, 237.0 * static_cast<double>(state.iterations()),
         2785.0 * static_cast<double>(state.iterations()));
}
BENCHMARK(BM_ArenstorfRhsOnly);

// n/2 uncoupled harmonic oscillators: a cheap right-hand side, so the time per step is
// dominated by DOP853's own stage combinations (about 100 flops per component and step).
void BM_Dop853Oscillators(benchmark::State& state) {
  const std::size_t n = static_cast<std::size_t>(state.range(0));
  ves::test::FunctionSystem system(n, [n](double, const double* y, double* f) {
    for (std::size_t i = 0; i < n; i += 2) {
      f[i] = y[i + 1];
      f[i + 1] = -y[i];
    }
  });
  ves::Dop853Options options;
  options.rtol = 1e-10;
  options.atol = 1e-10;
  ves::Dop853 integrator(options);
  double steps = 0, evaluations = 0;
  for (auto _ : state) {
    integrator.reset();
    std::vector<double> y(n, 0.0);
    for (std::size_t i = 0; i < n; i += 2) y[i] = 1.0;
    double t = 0.0;
    integrator.advance_to(system, t, y.data(), 10.0);
    benchmark::DoNotOptimize(y.data());
    steps += static_cast<double>(integrator.counters().n_steps);
    evaluations += static_cast<double>(integrator.counters().n_function_evals);
  }
  report(state, steps, evaluations);
}
BENCHMARK(BM_Dop853Oscillators)->Arg(6000);

}  // namespace
