// Both neighbour searches (cell list, hierarchical tree) find exactly the brute-force pairs
// r < h_i + h_j, with smoothing lengths spread over a factor of 10 and with periodic axes.
#include <gtest/gtest.h>

#include <algorithm>

#include "random_particles.hpp"
#include "stresswave/sim/neighbour_list.hpp"

using namespace stresswave::sim;

namespace {

template <int D>
std::vector<std::vector<std::uint32_t>> sets(const NeighbourList& list) {
  std::vector<std::vector<std::uint32_t>> out(list.offset.size() - 1);
  for (std::size_t i = 0; i < out.size(); ++i) {
    out[i].assign(list.index.begin() + list.offset[i], list.index.begin() + list.offset[i + 1]);
    std::sort(out[i].begin(), out[i].end());
  }
  return out;
}

template <int D>
void check_against_brute_force(std::size_t n, double h_spread, bool periodic_first_axis) {
  const auto [x, h, base] = random_particles<D>(n, h_spread, 7 + D);
  Periodicity<D> periodic;
  if (periodic_first_axis) periodic.length[0] = 1.0;
  const auto truth = sets<D>(brute_force_neighbours<D>(x, h, periodic));
  const auto cells = sets<D>(cell_list_neighbours<D>(x, h, periodic));
  const auto tree = sets<D>(tree_neighbours<D>(x, h, periodic));
  std::size_t pairs = 0;
  for (std::size_t i = 0; i < n; ++i) {
    ASSERT_EQ(cells[i], truth[i]) << "cell list, particle " << i;
    ASSERT_EQ(tree[i], truth[i]) << "tree, particle " << i;
    pairs += truth[i].size();
  }
  EXPECT_GT(pairs, n * 4);  // the test means something only if there are many neighbours
}

}  // namespace

TEST(Neighbours, MatchBruteForce1D) { check_against_brute_force<1>(800, 10.0, false); }
TEST(Neighbours, MatchBruteForce2D) { check_against_brute_force<2>(1500, 10.0, false); }
TEST(Neighbours, MatchBruteForce3D) { check_against_brute_force<3>(1500, 5.0, false); }
TEST(Neighbours, MatchBruteForcePeriodic2D) { check_against_brute_force<2>(1500, 3.0, true); }
TEST(Neighbours, MatchBruteForcePeriodic3D) { check_against_brute_force<3>(1500, 2.0, true); }
