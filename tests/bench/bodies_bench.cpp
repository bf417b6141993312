// Bodies engine: ns per body per right-hand-side evaluation for a 1000-body spring chain
// (point masses, springs with viscous damping and hysteresis on every link), 1 and 2 OpenMP
// threads. Report: items_per_second is bodies per second; ns/body = 1e9 / that.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <cmath>
#include <vector>

#include "physics/bodies/body_model.hpp"

namespace {

void build_chain(ves::BodyModel& m, int n, double eta) {
  std::vector<ves::BodyHandle> b;
  for (int i = 0; i < n; ++i) {
    ves::BodyProperties p;
    p.mass = 1.0;
    p.rCM = ves::Vec3(i, 0.01 * std::sin(i), 0.0);
    p.v = ves::Vec3(0.0, 0.01 * i, 0.0);
    b.push_back(m.create_body(ves::BodyType::kPointMass, p));
  }
  for (int i = 0; i + 1 < n; ++i) {
    ves::InteractionForceProperties f;
    f.springconst = 10.0;
    f.r0 = 0.9;
    f.dampconst = 0.01;
    f.rel_lossmodulus = eta;
    m.define_interaction_force(b[static_cast<std::size_t>(i)], b[static_cast<std::size_t>(i + 1)],
                               ves::Vec3::Zero(), ves::Vec3::Zero(), f, 0.5);
  }
}

void BM_BodiesRhs(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const double eta = state.range(1) ? 0.02 : 0.0;
  omp_set_num_threads(threads);
  ves::BodyModel m;
  const int n = 1000;
  build_chain(m, n, eta);
  std::vector<double> dydt(m.dimension());
  for (auto _ : state) {
    m.derivative(1.0, m.state().data(), dydt.data());
    benchmark::DoNotOptimize(dydt.data());
  }
  state.SetItemsProcessed(state.iterations() * n);
  state.counters["ns_per_body"] =
      benchmark::Counter(static_cast<double>(n), benchmark::Counter::kIsIterationInvariantRate |
                                                     benchmark::Counter::kInvert);
  omp_set_num_threads(2);
}
BENCHMARK(BM_BodiesRhs)
    ->ArgsProduct({{1, 2}, {0, 1}})
    ->ArgNames({"threads", "hysteresis"})
    ->UseRealTime();

}  // namespace
