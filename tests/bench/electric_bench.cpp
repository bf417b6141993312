// Benchmarks of the electric, thermal and Coulomb models (proposed tests/bench/electric_bench.cpp).
#include <benchmark/benchmark.h>

#include <cmath>
#include <vector>

#include "physics/electric/charge_balance.hpp"
#include "physics/electric/coulomb_repulsion.hpp"
#include "physics/electric/tether_circuit.hpp"
#include "physics/thermal/wire_thermal.hpp"

namespace {
using namespace ves;
constexpr int kNp = 30, kNw = 70;
constexpr double kL = 20e3;

struct Rig {
  std::vector<std::vector<double>> seg, volt;
  std::vector<std::vector<Vec3>> pos;
  std::vector<TetherCircuitInput> in;
  std::vector<double*> vptr;
  std::vector<TetherPolyline> poly;
  Rig() {
    seg.assign(kNw, std::vector<double>(kNp - 1, kL / (kNp - 1)));
    volt.assign(kNw, std::vector<double>(kNp, 20e3));
    pos.assign(kNw, std::vector<Vec3>(kNp));
    in.resize(kNw);
    for (int w = 0; w < kNw; ++w) {
      const double phi = 2 * M_PI * w / kNw;
      for (int k = 0; k < kNp; ++k)
        pos[w][k] = (kL * k / (kNp - 1)) * Vec3(0, std::cos(phi), std::sin(phi));
      in[w].n_points = kNp;
      in[w].segment_length_m = seg[w].data();
      in[w].uniform_density_m3 = 7.3e6;
      in[w].potentiometer_Ohm = 1e6;
      vptr.push_back(volt[w].data());
    }
    for (int w = 0; w < kNw; ++w) poly.push_back({kNp, pos[w].data(), volt[w].data()});
  }
};

void BM_TetherCircuit(benchmark::State& st) {
  Rig rig;
  const TetherElectricParams p;
  for (auto _ : st) {
    auto r = solve_tether_circuit(rig.in[0], p, 20e3, rig.volt[0].data(), nullptr);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_TetherCircuit);

void BM_ChargeBalance70(benchmark::State& st) {
  Rig rig;
  for (auto _ : st) {
    auto r = solve_charge_balance(rig.in.data(), kNw, {}, {}, GunCommand{0.02, 20e3},
                                  rig.vptr.data(), nullptr, nullptr);
    benchmark::DoNotOptimize(r);
  }
}
BENCHMARK(BM_ChargeBalance70);

void BM_CoulombOneTether(benchmark::State& st) {
  Rig rig;
  std::vector<Vec3> f(kNp);
  for (auto _ : st) {
    coulomb_force_per_length(0, rig.poly.data(), kNw, {}, 7.3e6, f.data());
    benchmark::DoNotOptimize(f.data());
  }
}
BENCHMARK(BM_CoulombOneTether);

void BM_ThermalTether(benchmark::State& st) {
  Rig rig;
  std::vector<double> t(kNp, 300.0);
  const WireThermalParams p;
  for (auto _ : st) {
    advance_tether_temperatures(p, kNp, rig.pos[0].data(), Vec3(-1, 0, 0), nullptr, 0.1, t.data());
    benchmark::DoNotOptimize(t.data());
  }
}
BENCHMARK(BM_ThermalTether);
}  // namespace
