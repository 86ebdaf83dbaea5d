// The paper's plate in 3D (data/scenes/pmma_slab_3d.toml), on its quarter y >= 0, z >= 0: the
// photographs' rays cross the plate's whole 20 mm, its mirrored half included, and the plate
// beside the plane y = 0 is as thick as anywhere; a coarse run keeps mass, momentum and energy.
#include <gtest/gtest.h>

#include <cmath>

#include "sim/run_capture.hpp"
#include "stresswave/sim/through_thickness.hpp"

using namespace stresswave;

namespace {

// The path through the PMMA of the ray at (x, y), from the column sums.
double path_at(const sim::ColumnSums& sums, int pmma, double x, double y) {
  const auto& g = sums.grid;
  const auto c = static_cast<std::size_t>((x - g.x0) / g.pixel_size);
  const auto r = static_cast<std::size_t>((g.y_top - y) / g.pixel_size);
  return sums.path[pmma][r * g.cols + c];
}

}  // namespace

TEST(PmmaSlab3D, RaysCrossTheWholeThicknessBesideBothMirrorPlanes) {
  const auto loaded = cli::read_scene(test::scene_path("pmma_slab_3d.toml"),
                                      {"sph.spacing=2e-3", "scene.t_end=1e-7", "scene.outputs=[0.0]", "shadowgraph.times=[1e-7]"});
  ASSERT_TRUE(loaded.shadowgraph);
  test::CaptureObserver observer;
  const auto result = sim::run_simulation(loaded.scene, observer);
  ASSERT_TRUE(result.stable) << result.failure;
  const auto& start = observer.snapshots.at(0);
  ASSERT_EQ(start.time, 0.0);
  const int pmma = 0;  // the scene's first material
  const auto sums = sim::column_sums(start.view(), {}, loaded.shadowgraph->settings);
  // The scene holds z in [0, 10] mm; the rays cross its image in z = 0 as well. Beside y = 0 the
  // kernel sums take the image in y = 0 too, else they would find half the plate there.
  EXPECT_NEAR(path_at(sums, pmma, 0.040, 0.050), 0.020, 0.02 * 0.020);
  EXPECT_NEAR(path_at(sums, pmma, 0.040, 0.0005), 0.020, 0.02 * 0.020);
  EXPECT_NEAR(path_at(sums, pmma, 0.100, 0.050), 0.0, 1e-9);  // beyond the free face x = 85 mm
}

TEST(PmmaSlab3D, CoarseRunConservesMassMomentumAndEnergy) {
  const auto run = test::run_scene("pmma_slab_3d.toml", {"sph.spacing=3e-3", "scene.t_end=5e-6", "scene.outputs=[5e-6]",
                                                         "shadowgraph.times=[5e-6]"});
  ASSERT_TRUE(run.result.stable) << run.result.failure;
  EXPECT_EQ(run.result.mass_error, 0.0);
  // the charge's 6 GPa gas drives the plate: momentum along x (the planes keep y and z) and
  // energy are conserved to the time integration's error (the 2D scene: 6.9e-5 at 1 mm)
  EXPECT_LT(run.result.momentum_error, 1e-10);
  EXPECT_LT(run.result.energy_error, 1e-3);
}
