// Google Benchmark micro-benchmarks of the solver's inner parts on a 2D lattice of N particles
// with the bench shock tube's kernel support of 4 spacings (h = 2 spacings, about 50
// neighbours): the kernel, the neighbour search (half list, cell list), the summation-density
// pass and the force pass. items_per_second counts pairs within the support (each pair once).
//   build/bin/sim_micro_benchmarks [--benchmark_filter=Density]
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "stresswave/sim/kernel.hpp"
#include "stresswave/sim/neighbour_list.hpp"
#include "stresswave/sim/spatial_order.hpp"
#include "stresswave/sim/sph_rates.hpp"
#include "stresswave/sim/summation_density.hpp"

using namespace stresswave::sim;

namespace {

// A jittered square lattice of spacing 1, at rest but for small random velocities, ideal gas
// at rho = 1, p = 1 (gamma = 1.4), in the solver's Morton order.
Particles<2> lattice(std::size_t n_side) {
  Particles<2> P;
  P.resize(n_side * n_side);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> jitter(-0.05, 0.05);
  for (std::size_t k = 0; k < P.size(); ++k) {
    P.x[k] = {static_cast<double>(k % n_side) + jitter(rng), static_cast<double>(k / n_side) + jitter(rng)};
    P.v[k] = {jitter(rng), jitter(rng)};
    P.rho[k] = 1.0;
    P.p[k] = 1.0;
    P.c[k] = std::sqrt(1.4);
    P.e[k] = 2.5;
    P.m[k] = 1.0;
    P.h[k] = P.h0[k] = 2.0;
  }
  reorder(P, morton_order(P.x, 4.0));
  return P;
}

std::size_t pairs_in_support(const Particles<2>& P, const NeighbourList& nl) {
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < P.size(); ++i)
    for (std::size_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s)
      pairs += (P.x[i] - P.x[nl.index[s]]).norm() < P.h[i] + P.h[nl.index[s]];
  return pairs;
}

void BM_KernelDerivative(benchmark::State& state) {
  double r = 0.0, sum = 0.0;
  for (auto _ : state) {
    sum += CubicSpline<2>::derivative(r, 2.0);
    r = r < 4.0 ? r + 0.001 : 0.0;
    benchmark::DoNotOptimize(sum);
  }
  state.SetItemsProcessed(state.iterations());
}

void BM_NeighbourSearch(benchmark::State& state) {
  const auto P = lattice(static_cast<std::size_t>(state.range(0)));
  NeighbourList nl;
  cell_list_neighbours<2>(P.x, P.h, {}, ListKind::half, nl);  // first touch of the memory, untimed
  for (auto _ : state) {
    cell_list_neighbours<2>(P.x, P.h, {}, ListKind::half, nl);  // as the solver does, into the kept list
    benchmark::DoNotOptimize(nl.index.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(nl.index.size()));
  state.counters["particles"] = static_cast<double>(P.size());
}

void BM_SummationDensity(benchmark::State& state) {
  auto P = lattice(static_cast<std::size_t>(state.range(0)));
  const auto nl = cell_list_neighbours<2>(P.x, P.h, {}, ListKind::half);
  for (auto _ : state) {
    summation_density(P, nl, Periodicity<2>{});
    benchmark::DoNotOptimize(P.rho.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs_in_support(P, nl)));
  state.counters["particles"] = static_cast<double>(P.size());
}

void BM_ForcePass(benchmark::State& state) {
  auto P = lattice(static_cast<std::size_t>(state.range(0)));
  const auto nl = cell_list_neighbours<2>(P.x, P.h, {}, ListKind::half);
  RateSettings settings;
  settings.pressure_gradient = PressureGradient::eq8;
  settings.continuity = Continuity::summation;
  settings.alpha = 0.75;
  settings.beta = 0.0;
  for (auto _ : state) {
    compute_rates(P, nl, settings, Periodicity<2>{});
    benchmark::DoNotOptimize(P.dv_dt.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs_in_support(P, nl)));
  state.counters["particles"] = static_cast<double>(P.size());
}

}  // namespace

BENCHMARK(BM_KernelDerivative);
BENCHMARK(BM_NeighbourSearch)->Arg(100)->Arg(224)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SummationDensity)->Arg(100)->Arg(224)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForcePass)->Arg(100)->Arg(224)->Arg(1000)->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
