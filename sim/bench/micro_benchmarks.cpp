// Google Benchmark micro-benchmarks of the solver's inner parts on a 2D lattice of N particles
// with the bench shock tube's kernel support of 4 spacings (h = 2 spacings, about 50
// neighbours): the kernel, the neighbour search (each particle's neighbour clusters, see
// cluster_list.hpp), the summation-density pass and the force pass. items_per_second counts
// pairs within the support (each pair once) for the passes, particles for the search.
//   build/bin/sim_micro_benchmarks [--benchmark_filter=Density]
#include <benchmark/benchmark.h>

#include <cmath>
#include <random>

#include "stresswave/sim/kernel.hpp"
#include "stresswave/sim/neighbour_cache.hpp"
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

// Each pair within the support once.
std::size_t pairs_in_support(const Particles<2>& P) {
  return cell_list_neighbours<2>(P.x, P.h).index.size() / 2;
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

// The solver's search (neighbour_cache.hpp, no skin): the clusters within reach of each
// particle. items_per_second counts particles.
void BM_NeighbourSearch(benchmark::State& state) {
  const auto P = lattice(static_cast<std::size_t>(state.range(0)));
  NeighbourCache<2> cache(0.0, state.range(1) ? NeighbourSearch::tree : NeighbourSearch::cell_list);
  cache.build(P.x, P.h, P.size(), {});  // first touch of the memory, untimed
  for (auto _ : state) {
    cache.build(P.x, P.h, P.size(), {});
    benchmark::DoNotOptimize(cache.clusters().index.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(P.size()));
  state.counters["clusters_per_particle"] =
      static_cast<double>(cache.clusters().index.size()) / static_cast<double>(P.size());
}

// The density and force passes on the solver's clusters (skin 0.2 h); with range(1) = 1 the
// density pass also marks the clusters in support, and the force pass visits only those.
void BM_SummationDensity(benchmark::State& state) {
  auto P = lattice(static_cast<std::size_t>(state.range(0)));
  NeighbourCache<2> cache(0.2, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, P.size(), {});
  ClustersInSupport in_support;
  for (auto _ : state) {
    summation_density(P, cache.clusters(), Periodicity<2>{}, state.range(1) ? &in_support : nullptr);
    benchmark::DoNotOptimize(P.rho.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs_in_support(P)));
  state.counters["particles"] = static_cast<double>(P.size());
}

void BM_ForcePass(benchmark::State& state) {
  auto P = lattice(static_cast<std::size_t>(state.range(0)));
  NeighbourCache<2> cache(0.2, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, P.size(), {});
  ClustersInSupport in_support;
  summation_density(P, cache.clusters(), Periodicity<2>{}, &in_support);
  RateSettings settings;
  settings.pressure_gradient = PressureGradient::eq8;
  settings.continuity = Continuity::summation;
  settings.alpha = 0.75;
  settings.beta = 0.0;
  for (auto _ : state) {
    compute_rates(P, cache.clusters(), settings, Periodicity<2>{}, state.range(1) ? &in_support : nullptr);
    benchmark::DoNotOptimize(P.dv_dt.data());
  }
  state.SetItemsProcessed(state.iterations() * static_cast<std::int64_t>(pairs_in_support(P)));
  state.counters["particles"] = static_cast<double>(P.size());
}

}  // namespace

BENCHMARK(BM_KernelDerivative);
BENCHMARK(BM_NeighbourSearch)
    ->ArgsProduct({{100, 224, 1000}, {0, 1}})  // lattice side; cell list (0) or tree (1)
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_SummationDensity)
    ->ArgsProduct({{100, 224, 1000}, {0, 1}})  // lattice side; without or with the marks
    ->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ForcePass)
    ->ArgsProduct({{100, 224, 1000}, {0, 1}})  // lattice side; all clusters within reach, or those in support
    ->Unit(benchmark::kMillisecond);

BENCHMARK_MAIN();
