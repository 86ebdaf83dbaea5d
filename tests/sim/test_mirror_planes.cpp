// Symmetry planes (domain.mirror) in 3D: a uniform gas at rest beside one plane and in the
// corner of three stays at rest; the spherical Sedov blast on an octant, its centre where the
// three planes meet, grows as the exact solution and keeps its energy; and a solid with
// strength, loaded symmetrically, gives on the octant what the whole box gives there, to
// round-off (the ghosts' stress tensors reflected, the ghosts of ghosts at the edges and the
// corner), on 1 and 2 threads alike.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>

#include <fmt/format.h>

#include "sim/blast_radius.hpp"
#include "sim/run_capture.hpp"
#include "temp_path.hpp"

using namespace stresswave;

namespace {

double max_speed(const test::StoredSnapshot& s) {
  double speed = 0.0;
  for (std::size_t i = 0; i < s.density.size(); ++i) {
    double v2 = 0.0;
    for (int a = 0; a < s.dimension; ++a) v2 += s.velocity[s.dimension * i + a] * s.velocity[s.dimension * i + a];
    speed = std::max(speed, std::sqrt(v2));
  }
  return speed;
}

test::Run run_text(const std::string& name, const std::string& text, const std::vector<std::string>& overrides = {},
                   int threads = 0) {
  const auto path = test::temp_path(name);
  std::ofstream(path) << text;
  auto loaded = cli::read_scene(path.string(), overrides);
  if (threads > 0) loaded.scene.threads = threads;
  test::CaptureObserver observer;
  test::Run run;
  run.result = sim::run_simulation(loaded.scene, observer);
  run.snapshots = std::move(observer.snapshots);
  return run;
}

// A gas at rest (rho 1, p 1) in [0, 0.5]^3 beside the planes `mirror`, held on the other faces by
// three layers of fixed gas; the axes in `periodic` wrap instead.
std::string gas_at_rest(const std::string& mirror, const std::string& periodic, const std::string& moving_upper) {
  return fmt::format(R"([scene]
dimension = 3
t_end = 0.2
outputs = [0.2]
[domain]
lower = [0.0, 0.0, 0.0]
upper = [0.5, 0.5, 0.5]
mirror = {}
periodic = {}
[sph]
spacing = 0.05
h_factor = 1.2
[materials.gas]
eos = "ideal_gas"
gamma = 1.4
[regions.wall]
material = "gas"
shape = {{ box = {{ lower = [0.0, 0.0, 0.0], upper = [0.5, 0.5, 0.5] }} }}
density = 1.0
pressure = 1.0
fixed = true
[regions.gas]
material = "gas"
shape = {{ box = {{ lower = [0.0, 0.0, 0.0], upper = {} }} }}
density = 1.0
pressure = 1.0
)",
                     mirror, periodic, moving_upper);
}

}  // namespace

TEST(MirrorPlanes, UniformGasAtRestStaysAtRestBesideOnePlaneAndInACornerOfThree) {
  struct Case {
    const char* name;
    std::string text;
  };
  const std::vector<Case> cases = {
      // z = 0 a plane, x and y periodic: the mirror's sums with periodic images
      {"one plane", gas_at_rest(R"(["z"])", "[true, true, false]", "[0.5, 0.5, 0.25]")},
      // the corner of three planes: ghosts, ghosts of ghosts on the edges, one more at the corner
      {"three planes", gas_at_rest(R"(["x", "y", "z"])", "[false, false, false]", "[0.25, 0.25, 0.25]")}};
  // (Volume continuity: with summed density the fixed walls' own kernel-sum error moves the
  // gas, as in the 2D box of test_axisymmetric.cpp; the octant test below checks summation.)
  for (const auto& c : cases) {
    const auto run = run_text("mirror_at_rest.toml", c.text);
    ASSERT_TRUE(run.result.stable) << c.name << ": " << run.result.failure;
    EXPECT_GT(run.result.steps, 10);
    // c = 1.18: a force that did not cancel to round-off would move the gas at ~1e-2 by t = 0.2
    EXPECT_LT(max_speed(run.snapshots.back()), 1e-12) << c.name;
  }
}

TEST(MirrorPlanes, SedovBlastInAnOctantMatchesTheExactRadius) {
  const auto run = test::run_scene("sedov_octant_3d.toml", {"sph.spacing=0.025"});
  ASSERT_TRUE(run.result.stable) << run.result.failure;
  ASSERT_EQ(run.snapshots.size(), 3u);
  const auto radii = test::blast_radii(run, 3, 8);
  // The front is measured as its leading edge, half way down from the density peak; the exact
  // solution is measured the same way as an SPH sum sees it, through the kernel of the ambient
  // gas the shock runs into (h = h_factor x spacing).
  const double h = 1.2 * 0.025;
  const double early = test::smoothed_exact_front(radii.sedov, run.snapshots[1].time, h);
  const double late = test::smoothed_exact_front(radii.sedov, run.snapshots[2].time, h);
  RecordProperty("radius_0.09", fmt::format("{:.4f} (exact {:.4f}, its kernel-smoothed edge {:.4f})", radii.measured_late,
                                            radii.exact_late, late));
  EXPECT_NEAR(radii.measured_late, late, 0.03 * late);
  EXPECT_NEAR(radii.measured_early, early, 0.03 * early);
  // Energy is conserved over the octant's particles (no flux through the planes) to the time
  // integration's error at the blast's violent start (summed density, as the axisymmetric
  // blast's 5.2e-4).
  EXPECT_LT(run.result.energy_error, 1e-3);
  EXPECT_LT(run.result.momentum_error, 1e-12);  // along the planes' normals no total is kept
}

namespace {

// PMMA with strength in a box, a ball of it at 1 GPa at the centre: waves, shear, yield, the
// free faces' releases. The whole box [-6, 6] mm^3, or its octant [0, 6] mm^3 with three planes.
std::string loaded_cube(bool octant) {
  return fmt::format(R"([scene]
dimension = 3
t_end = 1.5e-6
outputs = [0.0, 1.5e-6]
[domain]
lower = {}
upper = [0.006, 0.006, 0.006]
{}
[sph]
spacing = 5.0e-4
[materials.pmma]
eos = "mie_gruneisen"
rho0 = 1180.0
c0 = 2260.0
s = 1.82
gamma0 = 0.75
shear_modulus = 1.555e9
yield_stress = 2.88e8
[regions.cube]
material = "pmma"
shape = {{ box = {{ lower = [-0.006, -0.006, -0.006], upper = [0.006, 0.006, 0.006] }} }}
density = 1180.0
pressure = 0.0
[regions.ball]
material = "pmma"
shape = {{ circle = {{ center = [0.0, 0.0, 0.0], radius = 0.002 }} }}
density = 1180.0
pressure = 1.0e9
)",
                     octant ? "[0.0, 0.0, 0.0]" : "[-0.006, -0.006, -0.006]",
                     octant ? R"(mirror = ["x", "y", "z"])" : "");
}

// Each particle's lattice site at t = 0, as a key.
std::array<long, 3> site(const test::StoredSnapshot& s, std::size_t i) {
  std::array<long, 3> k;
  for (int a = 0; a < 3; ++a) k[a] = std::lround(s.position[3 * i + a] / 5.0e-4 * 2.0);  // odd multiples of s/2
  return k;
}

}  // namespace

TEST(MirrorPlanes, OctantGivesWhatTheWholeBoxGivesThere) {
  for (const char* continuity : {"volume", "summation"}) {
    SCOPED_TRACE(continuity);
    const std::vector<std::string> form{std::string("sph.continuity=\"") + continuity + "\""};
    const auto whole = run_text("mirror_whole_cube.toml", loaded_cube(false), form);
    ASSERT_TRUE(whole.result.stable) << whole.result.failure;
    std::map<std::array<long, 3>, std::size_t> whole_index;
    for (std::size_t i = 0; i < whole.snapshots[0].density.size(); ++i) whole_index[site(whole.snapshots[0], i)] = i;
    const auto& W = whole.snapshots.back();
    for (int threads : {1, 2}) {
      const auto octant = run_text("mirror_octant_cube.toml", loaded_cube(true), form, threads);
      ASSERT_TRUE(octant.result.stable) << octant.result.failure;
      EXPECT_EQ(octant.result.steps, whole.result.steps);
      ASSERT_EQ(8 * octant.snapshots[0].density.size(), whole.snapshots[0].density.size());
      const auto& O = octant.snapshots.back();
      ASSERT_FALSE(O.deviatoric_stress.empty());
      double worst_x = 0.0, worst_v = 0.0, worst_rho = 0.0, worst_stress = 0.0, v_scale = 0.0, stress_scale = 0.0;
      for (std::size_t i = 0; i < O.density.size(); ++i) {
        const std::size_t j = whole_index.at(site(octant.snapshots[0], i));
        for (int a = 0; a < 3; ++a) {
          worst_x = std::max(worst_x, std::abs(O.position[3 * i + a] - W.position[3 * j + a]));
          worst_v = std::max(worst_v, std::abs(O.velocity[3 * i + a] - W.velocity[3 * j + a]));
          v_scale = std::max(v_scale, std::abs(W.velocity[3 * j + a]));
        }
        worst_rho = std::max(worst_rho, std::abs(O.density[i] - W.density[j]));
        for (int c = 0; c < 6; ++c) {
          worst_stress = std::max(worst_stress, std::abs(O.deviatoric_stress[6 * i + c] - W.deviatoric_stress[6 * j + c]));
          stress_scale = std::max(stress_scale, std::abs(W.deviatoric_stress[6 * j + c]));
        }
      }
      RecordProperty(fmt::format("largest_velocity_difference_{}_{}_threads", continuity, threads), fmt::format("{:.3g} of {:.3g} m/s", worst_v, v_scale));
      EXPECT_GT(v_scale, 10.0);         // the load moved the solid
      EXPECT_GT(stress_scale, 1.0e7);   // and sheared it
      EXPECT_LT(worst_x, 1e-12 * 0.006) << threads << " threads";
      EXPECT_LT(worst_v, 1e-9 * v_scale) << threads << " threads";
      EXPECT_LT(worst_rho, 1e-12 * 1180.0) << threads << " threads";
      EXPECT_LT(worst_stress, 1e-9 * stress_scale) << threads << " threads";
    }
  }
}
