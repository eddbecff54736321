// Micro-benchmarks of the hot parts: kernel evaluation, the cell sort, one force evaluation, the monitor.
#include <benchmark/benchmark.h>
#include <omp.h>

#include <random>

#include "core/cell_index.hpp"
#include "physics/invariant_monitor.hpp"
#include "physics/kernels.hpp"
#include "physics/solver_registry.hpp"
#include "physics/viscosity.hpp"
#include "physics/wcsph_forces.hpp"

namespace wavesph {
namespace {

constexpr double kDx = 0.004;
constexpr double kH = 0.92 * 1.41421356237 * kDx;

// A block of fluid on a jittered lattice, n × n particles.
Particles fluid_block(int n) {
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> j(-0.1 * kDx, 0.1 * kDx), v(-0.1, 0.1);
  Particles s;
  for (int a = 0; a < n; ++a) {
    for (int b = 0; b < n; ++b) {
      const std::size_t i =
          s.push(Kind::kFluid, (a + 1) * kDx + j(rng), (b + 1) * kDx + j(rng), 1000 * kDx * kDx, 1000.5);
      s.vx[i] = v(rng);
      s.vz[i] = v(rng);
    }
  }
  return s;
}

template <class K>
void BM_Kernel(benchmark::State& state) {
  const K k(kH);
  double r = 0.1 * kH, sum = 0;
  for (auto _ : state) {
    sum += k.w(r) + k.f(r);
    r = r < 1.9 * kH ? r + 1e-3 * kH : 0.1 * kH;
  }
  benchmark::DoNotOptimize(sum);
}
BENCHMARK(BM_Kernel<QuadraticKernel>);
BENCHMARK(BM_Kernel<CubicSplineKernel>);
BENCHMARK(BM_Kernel<WendlandC2Kernel>);

void BM_CellSort(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Particles s = fluid_block(n);
  const CellGrid g = wcsph_grid(0, 0, (n + 2) * kDx, (n + 2) * kDx, kH);
  CellIndex ci;
  std::mt19937 rng(2);
  std::uniform_real_distribution<double> u(-0.01 * kDx, 0.01 * kDx);
  for (auto _ : state) {
    state.PauseTiming();
    for (std::size_t i = 0; i < s.size(); ++i) s.x[i] += u(rng);  // a step's worth of motion
    state.ResumeTiming();
    ci.sort(s, g);
  }
  state.SetItemsProcessed(state.iterations() * s.size());
}
BENCHMARK(BM_CellSort)->Args({300, 1})->Args({300, 2})->Unit(benchmark::kMillisecond);

// One force evaluation (pressure, EOS, pair loop); with kKgc also the kernel gradient correction's pass, as
// the breakwater cases run it (cases/breakwater/base.toml).
template <class Visc, bool kKgc = false>
void BM_ForceEvaluation(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  Particles s = fluid_block(n);
  SphParams prm;
  prm.dx = kDx;
  prm.h = kH;
  prm.c0 = 28;
  prm.depth = n * kDx;
  WcsphForces<QuadraticKernel, Visc, false, kKgc> f(prm, Visc::from(prm));
  CellIndex ci;
  ci.sort(s, wcsph_grid(0, 0, (n + 2) * kDx, (n + 2) * kDx, kH));
  for (auto _ : state) benchmark::DoNotOptimize(f.evaluate(s, ci));
  state.SetItemsProcessed(state.iterations() * s.size());  // items = particle evaluations
}
BENCHMARK(BM_ForceEvaluation<LaminarSpsViscosity>)->Args({300, 1})->Args({300, 2})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForceEvaluation<LaminarViscosity>)->Args({300, 1})->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForceEvaluation<LaminarSpsViscosity, true>)->Args({300, 1})->Args({300, 2})->Unit(benchmark::kMillisecond);

// The invariant monitor's pass after a step (physics/invariant_monitor.hpp): against one force evaluation of
// the same block (a step makes two), its cost per step.
void BM_InvariantMonitor(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  omp_set_num_threads(static_cast<int>(state.range(1)));
  const Particles s = fluid_block(n);
  InvariantMonitor m({}, {.rho0 = 1000, .c0 = 28, .dt_rest = 1e-4, .gravity = 9.81, .z_bed = 0}, s);
  Clock c;
  c.t = 1;
  c.dt_next = 1e-4;
  for (auto _ : state) benchmark::DoNotOptimize(m.check(s, c));
  state.SetItemsProcessed(state.iterations() * s.size());
}
BENCHMARK(BM_InvariantMonitor)->Args({300, 1})->Args({300, 2})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace wavesph

BENCHMARK_MAIN();
