// The clusters in support (cluster_list.hpp) that the density pass marks for the force pass:
// for each particle, exactly those of its clusters within the skin-widened reach that hold a
// particle within the kernel's support (brute force), and a force pass over them alone gives
// the rates of the pass over all, to the bit. Random particles with smoothing lengths spread
// over a factor of 5 (2 in 3D, for the period), two materials, a periodic axis, in the solver's Morton order.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "random_particles.hpp"
#include "stresswave/sim/kernel.hpp"
#include "stresswave/sim/neighbour_cache.hpp"
#include "stresswave/sim/spatial_order.hpp"
#include "stresswave/sim/sph_rates.hpp"
#include "stresswave/sim/summation_density.hpp"

using namespace stresswave::sim;

namespace {

template <int D>
Particles<D> random_gas(std::size_t n, double h_spread, unsigned seed) {
  const auto [x, h, base] = random_particles<D>(n, h_spread, seed);
  const auto order = morton_order(x, 2.0 * base);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  Particles<D> P;
  P.resize(n);
  for (std::size_t k = 0; k < n; ++k) {
    P.x[k] = x[order[k]], P.h[k] = h[order[k]];
    for (int a = 0; a < D; ++a) P.v[k][a] = unit(rng) - 0.5;
    P.m[k] = 1.0 + unit(rng);
    P.p[k] = 1.0 + unit(rng);
    P.c[k] = 1.0 + unit(rng);
    P.material[k] = P.x[k][1] < 0.5 ? 0 : 1;
  }
  return P;
}

template <int D>
void check_in_support(std::size_t n, double h_spread) {
  Particles<D> P = random_gas<D>(n, h_spread, 5 + D);
  Periodicity<D> periodic;
  periodic.length[0] = 1.0;
  NeighbourCache<D> cache(0.3, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, n, periodic);
  const ClusterList& c = cache.clusters();
  ClustersInSupport in_support;
  summation_density(P, c, periodic, &in_support);

  constexpr double support = CubicSpline<D>::support;
  std::size_t kept = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> expected;
    for (std::size_t s = c.offset[i]; s < c.offset[i + 1]; ++s) {
      bool within = false;
      for (std::size_t k = ClusterList::size * c.index[s]; k < ClusterList::size * (c.index[s] + 1); ++k) {
        if (c.lane[k] == ClusterList::none) continue;
        const double h_ij = 0.5 * (P.h[i] + P.h[c.lane[k]]);
        within |= periodic.wrap(P.x[i] - P.x[c.lane[k]]).norm() < support * h_ij;
      }
      if (within) expected.push_back(c.index[s]);
    }
    ASSERT_LE(in_support.end[i], c.offset[i + 1]) << "particle " << i;
    const std::vector<std::uint32_t> marked(in_support.index.begin() + static_cast<std::ptrdiff_t>(c.offset[i]),
                                            in_support.index.begin() + static_cast<std::ptrdiff_t>(in_support.end[i]));
    ASSERT_EQ(marked, expected) << "particle " << i;
    kept += marked.size();
  }
  EXPECT_LT(kept, c.index.size());  // the skin's clusters are left out: the test means something

  RateSettings settings;
  Particles<D> all = P, some = P;
  compute_rates(all, c, settings, periodic);
  compute_rates(some, c, settings, periodic, &in_support);
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(all.dv_dt[i], some.dv_dt[i]) << "particle " << i;
    ASSERT_EQ(all.drho_dt[i], some.drho_dt[i]) << "particle " << i;
    ASSERT_EQ(all.de_dt[i], some.de_dt[i]) << "particle " << i;
    ASSERT_EQ(all.max_mu[i], some.max_mu[i]) << "particle " << i;
    ASSERT_EQ(all.neighbour_count[i], some.neighbour_count[i]) << "particle " << i;
  }
}

}  // namespace

TEST(ClustersInSupport, MarkedAndRatesUnchanged2D) { check_in_support<2>(1500, 5.0); }
TEST(ClustersInSupport, MarkedAndRatesUnchanged3D) { check_in_support<3>(1500, 2.0); }
