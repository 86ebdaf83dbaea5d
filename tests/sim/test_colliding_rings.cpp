// The colliding rubber rings of Gray, Monaghan and Swift (2001) (docs/verification.md,
// "Artificial stress"): two elastic rings meet at 0.118 c0, bounce and part, in tension. The
// measure of clumping is the number of particles whose nearest neighbour is closer than half the
// initial spacing: an elastic strain of the order of v / c0 = 0.06 brings no pair that close, a
// pair clumped by the tensile instability does. With the artificial stress there are none;
// without it the rings clump.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "run_capture.hpp"

using namespace stresswave;

namespace {

constexpr double spacing = 0.002;  // the scene's (tools/elastic_scenes.py)

// Particles whose nearest neighbour is nearer than half the spacing, over every snapshot.
std::size_t clumped(const std::vector<test::StoredSnapshot>& snapshots) {
  std::size_t most = 0;
  for (const auto& s : snapshots) {
    const std::size_t n = s.density.size();
    std::size_t count = 0;
    for (std::size_t i = 0; i < n; ++i) {
      double nearest = std::numeric_limits<double>::infinity();
      for (std::size_t j = 0; j < n; ++j)
        if (j != i)
          nearest = std::min(nearest, std::hypot(s.position[2 * i] - s.position[2 * j],
                                                 s.position[2 * i + 1] - s.position[2 * j + 1]));
      if (nearest < 0.5 * spacing) ++count;
    }
    most = std::max(most, count);
  }
  return most;
}

}  // namespace

TEST(CollidingRings, WithTheArtificialStressNoParticlesClump) {
  const auto run = test::run_scene("colliding_rings_2d.toml");
  ASSERT_TRUE(run.result.stable) << run.result.failure;
  EXPECT_EQ(clumped(run.snapshots), 0u);
}

TEST(CollidingRings, WithoutItTheRingsClump) {
  const auto run = test::run_scene("colliding_rings_2d.toml", {"materials.solid.artificial_stress=0"});
  EXPECT_GT(clumped(run.snapshots), 0u);
}
