// String engine benchmark: the default rig of Table 1 (Nw 70, Np 30, L0init 20 km), steady
// spin, constant solar wind (E-sail force on), 1 and 2 threads, with and without the environment
// models (electric + thermal at their default cadences). Reports simulated seconds per
// wall second ("x_realtime") and nanoseconds per tether point per step.
#include <benchmark/benchmark.h>
#include <omp.h>

#include "physics/string/string_rig.hpp"

namespace {

void BM_StringRigDefault(benchmark::State& state) {
  const int threads = static_cast<int>(state.range(0));
  const bool reeling = state.range(1) != 0;
  const bool environment = state.range(2) != 0;
  omp_set_num_threads(threads);
  ves::StringRigParams p;   // Table 1 defaults
  p.t_forced_spinup = 0.0;  // start in steady spin
  p.omp_min_nodes = threads > 1 ? 0 : 1L << 40;
  // environment = 1: electrodynamics (electric_dt 10 s) and thermal model (thermal_dt 5 s) at
  // their default cadences; 0: fixed tether potential, no thermal expansion.
  p.electric_model = environment;
  p.thermal_model = environment;
  ves::StringRig rig(p);
  if (reeling)
    for (int w = 0; w < p.Nw; ++w) rig.set_reel_speed(w, 0.05, 10.0);
  const double chunk_s = 5.0;  // dt_flightalgo
  long steps = 0;
  double simulated = 0.0;
  for (auto _ : state) {
    steps += rig.advance_to(rig.get_time() + chunk_s);
    simulated += chunk_s;
  }
  const double points = static_cast<double>(rig.state().x.size());
  state.counters["x_realtime"] = benchmark::Counter(simulated, benchmark::Counter::kIsRate);
  state.counters["ns_per_point_step"] =
      benchmark::Counter(static_cast<double>(steps) * points * 1e-9,
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["dt_s"] = simulated / static_cast<double>(steps);
  state.counters["threads"] = threads;
}
BENCHMARK(BM_StringRigDefault)
    ->ArgsProduct({{1, 2}, {0, 1}, {0, 1}})
    ->ArgNames({"threads", "reeling", "environment"})
    ->Unit(benchmark::kMillisecond)
    ->MinTime(2.0)
    ->UseRealTime();

}  // namespace
