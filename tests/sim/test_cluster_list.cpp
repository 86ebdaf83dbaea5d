// The solver's neighbour clusters (cluster_list.hpp, built by NeighbourCache with either search):
// every particle's clusters hold every neighbour of it (r < h_i + h_j, against the brute-force
// pairs) and its own cluster, once each; the lanes hold every particle
// once, in order; no cluster spans more than 4 h on an axis. With smoothing lengths spread
// over a factor of 10, in the solver's Morton order, and with a periodic axis.
#include <gtest/gtest.h>

#include <algorithm>

#include "random_particles.hpp"
#include "stresswave/sim/neighbour_cache.hpp"
#include "stresswave/sim/spatial_order.hpp"

using namespace stresswave::sim;

namespace {

template <int D>
void check_clusters(std::size_t n, double h_spread, bool periodic_first_axis, NeighbourSearch search) {
  const auto [x, h, base] = random_particles<D>(n, h_spread, 11 + D);
  const auto order = morton_order(x, 2.0 * base);
  std::vector<Vec<D>> xs(n);
  std::vector<double> hs(n);
  for (std::size_t k = 0; k < n; ++k) xs[k] = x[order[k]], hs[k] = h[order[k]];
  Periodicity<D> periodic;
  if (periodic_first_axis) periodic.length[0] = 1.0;
  NeighbourCache<D> cache(0.0, search);  // no skin: the clusters of the pairs r < h_i + h_j
  cache.build(xs, hs, n, periodic);
  const ClusterList& c = cache.clusters();
  constexpr std::size_t L = ClusterList::size;

  ASSERT_EQ(c.particles(), n);
  std::vector<int> seen(n, 0);
  for (std::size_t k = 0; k < c.lane.size(); ++k) {
    if (c.lane[k] == ClusterList::none) continue;
    ASSERT_LT(c.lane[k], n);
    ++seen[c.lane[k]];
    if (k % L != 0) {
      ASSERT_NE(c.lane[k - 1], ClusterList::none) << "an empty lane before a full one, lane " << k;
      ASSERT_LT(c.lane[k - 1], c.lane[k]) << "lanes out of order, lane " << k;
    }
  }
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(seen[i], 1) << "particle " << i << " in " << seen[i] << " lanes";
    const auto home = c.lane.begin() + static_cast<std::ptrdiff_t>(L * c.home[i]);
    ASSERT_NE(std::find(home, home + L, i), home + L) << "particle " << i << " not in its home cluster";
  }
  for (std::size_t cl = 0; cl < c.clusters(); ++cl) {
    Vec<D> lo = xs[c.lane[L * cl]], hi = lo;
    double h_max = 0.0;
    for (std::size_t k = L * cl; k < L * cl + L && c.lane[k] != ClusterList::none; ++k)
      lo = lo.cwiseMin(xs[c.lane[k]]), hi = hi.cwiseMax(xs[c.lane[k]]), h_max = std::max(h_max, hs[c.lane[k]]);
    ASSERT_LE((hi - lo).maxCoeff(), 4.0 * h_max) << "cluster " << cl;
  }

  const NeighbourList truth = brute_force_neighbours<D>(xs, hs, periodic);
  std::size_t pairs = 0, lanes = 0;
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<std::uint32_t> mine(c.index.begin() + static_cast<std::ptrdiff_t>(c.offset[i]),
                                    c.index.begin() + static_cast<std::ptrdiff_t>(c.offset[i + 1]));
    std::sort(mine.begin(), mine.end());
    const auto begin = mine.begin(), end = mine.end();
    ASSERT_EQ(std::adjacent_find(begin, end), end) << "a cluster twice, particle " << i;
    ASSERT_TRUE(std::binary_search(begin, end, c.home[i])) << "own cluster missing, particle " << i;
    for (std::size_t s = truth.offset[i]; s < truth.offset[i + 1]; ++s)
      ASSERT_TRUE(std::binary_search(begin, end, c.home[truth.index[s]]))
          << "particle " << i << " lacks the cluster of its neighbour " << truth.index[s];
    pairs += truth.offset[i + 1] - truth.offset[i];
    lanes += L * static_cast<std::size_t>(end - begin);
  }
  EXPECT_GT(pairs, n * 4);  // the test means something only if there are many neighbours
  EXPECT_LT(lanes, 8 * pairs);  // and the clusters are not everything
}

}  // namespace

TEST(ClusterList, CoversEveryPair1D) { check_clusters<1>(800, 10.0, false, NeighbourSearch::cell_list); }
TEST(ClusterList, CoversEveryPair2D) { check_clusters<2>(1500, 10.0, false, NeighbourSearch::cell_list); }
TEST(ClusterList, CoversEveryPair2DTree) { check_clusters<2>(1500, 10.0, false, NeighbourSearch::tree); }
TEST(ClusterList, CoversEveryPair3D) { check_clusters<3>(1500, 5.0, false, NeighbourSearch::cell_list); }
TEST(ClusterList, CoversEveryPairPeriodic2D) { check_clusters<2>(1500, 3.0, true, NeighbourSearch::cell_list); }
TEST(ClusterList, CoversEveryPairPeriodic3D) { check_clusters<3>(1500, 2.0, true, NeighbourSearch::tree); }
