// The deconvolved stress (stress_deconvolution.hpp) on the exact dispersion of sound: on a
// periodic 1D lattice (h = 2 dp, where the kernel sums of a linear field are exact), a wave
// cos(k x) runs at c sqrt(G_c G_f), G_c and G_f the continuity's and the force's kernel sums
// of the wave's gradient over the exact one, read off compute_rates. At k h = 0.785 (16 dp a
// wavelength) the plain sums run it 9.8 % slow (the kernel's 1 - sigma_W^2 k^2 / 2 twice);
// with the deconvolved pressure the k^2 term cancels, and what remains is the O((k h)^4)
// term, 1.4 % on this lattice's sums. And on a 2D lattice: the Laplacian of a quadratic
// pressure, the particles a contact's support reaches left alone, the originals restored.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include <fmt/format.h>

#include "run_capture.hpp"
#include "stresswave/config/scene_reader.hpp"
#include "stresswave/sim/neighbour_cache.hpp"
#include "stresswave/sim/sph_rates.hpp"
#include "stresswave/sim/stress_deconvolution.hpp"

using namespace stresswave;
using namespace stresswave::sim;

namespace {

constexpr double rho0 = 1000.0;

// A uniform periodic 1D lattice of n particles on [0, 1), h = h_factor dp, at rest, p = 0.
Particles<1> lattice(std::size_t n, double h_factor) {
  Particles<1> P;
  P.resize(n);
  const double dp = 1.0 / static_cast<double>(n);
  for (std::size_t i = 0; i < n; ++i) {
    P.x[i][0] = (static_cast<double>(i) + 0.5) * dp;
    P.h[i] = P.h0[i] = h_factor * dp;
    P.m[i] = rho0 * dp, P.rho[i] = rho0, P.c[i] = 1.0, P.e[i] = 1.0, P.alpha[i] = 0.0;
  }
  return P;
}

// sum f_i g_i / sum g_i^2: the amplitude of f along the profile g
double along(const std::vector<double>& f, const std::vector<double>& g) {
  double fg = 0.0, gg = 0.0;
  for (std::size_t i = 0; i < f.size(); ++i) fg += f[i] * g[i], gg += g[i] * g[i];
  return fg / gg;
}

// The wave's speed over c: sqrt(G_c G_f).
double wave_speed(bool deconvolved) {
  const std::size_t n = 128, wavelength = 16;
  const double k = 2.0 * std::numbers::pi * static_cast<double>(n / wavelength);
  Particles<1> P = lattice(n, 2.0);
  Periodicity<1> periodic;
  periodic.length[0] = 1.0;
  NeighbourCache<1> cache(0.2, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, n, periodic);
  RateSettings settings;
  settings.alpha = settings.beta = 0.0;
  std::vector<double> sine(n);
  for (std::size_t i = 0; i < n; ++i) sine[i] = std::sin(k * P.x[i][0]);
  // continuity: v = cos(k x) gives drho/dt = rho0 k sin(k x) exactly
  for (std::size_t i = 0; i < n; ++i) P.v[i][0] = std::cos(k * P.x[i][0]);
  compute_rates(P, cache.clusters(), settings, periodic);
  std::vector<double> drho(n), dv(n);
  for (std::size_t i = 0; i < n; ++i) drho[i] = P.drho_dt[i] / (rho0 * k);
  // force: p = cos(k x) gives dv/dt = k sin(k x) / rho0 exactly
  for (std::size_t i = 0; i < n; ++i) P.v[i][0] = 0.0, P.p[i] = std::cos(k * P.x[i][0]);
  StressDeconvolution<1> deconvolution({0});
  if (deconvolved) EXPECT_EQ(deconvolution.apply(P, n, cache.clusters(), periodic), n);
  compute_rates(P, cache.clusters(), settings, periodic);
  for (std::size_t i = 0; i < n; ++i) dv[i] = P.dv_dt[i][0] * rho0 / k;
  return std::sqrt(along(drho, sine) * along(dv, sine));
}

}  // namespace

TEST(StressDeconvolution, ShortWavesRunAtTheSoundSpeed) {
  const double plain = wave_speed(false), deconvolved = wave_speed(true);
  RecordProperty("plain", fmt::format("{:.4f}", plain));
  RecordProperty("deconvolved", fmt::format("{:.4f}", deconvolved));
  EXPECT_NEAR(plain, 0.902, 0.002);         // [sin(k h / 2) / (k h / 2)]^4 = 0.9018, the spline's transform
  EXPECT_LT(std::abs(deconvolved - 1.0), 0.02);
  EXPECT_GT(deconvolved, plain + 0.07);
}

// A square lattice of a solid (material 0) with a column of a fluid (material 1) at its right;
// p = x^2 + y^2 and the solid's S_xy = 2 p, whose Laplacians are 4 and 8 (the lattice's own
// second moment, 0.9908 per axis at h = 1.2 dp, takes 1 % of them); one particle has spalled.
TEST(StressDeconvolution, LaplacianOfAQuadraticAwayFromAContact) {
  const int side = 24;
  const double dp = 1.0 / side, h = 1.2 * dp;
  Particles<2> P;
  P.resize(side * side);
  for (int a = 0; a < side; ++a)
    for (int b = 0; b < side; ++b) {
      const std::size_t i = static_cast<std::size_t>(a * side + b);
      P.x[i] = Vec<2>((a + 0.5) * dp, (b + 0.5) * dp);
      P.h[i] = P.h0[i] = h;
      P.m[i] = rho0 * dp * dp, P.rho[i] = rho0;
      P.material[i] = a >= side - 3 ? 1 : 0;
      P.p[i] = P.x[i].squaredNorm();
      P.stress[i][Stress::xy] = P.material[i] == 0 ? 2.0 * P.p[i] : 0.0;
    }
  // an interior particle that has spalled keeps its stress
  const std::size_t spalled = static_cast<std::size_t>(side / 2 * side + side / 2);
  P.spalled[spalled] = 1;
  NeighbourCache<2> cache(0.2, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, P.size(), Periodicity<2>{});
  const std::vector<double> p = P.p;
  const std::vector<Vec<6>> stress = P.stress;
  StressDeconvolution<2> deconvolution({1, 0});
  deconvolution.apply(P, P.size(), cache.clusters(), Periodicity<2>{});
  const double c = kernel_axis_variance<2>() * h * h;
  int interior = 0;
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double x = P.x[i][0], y = P.x[i][1];
    const double contact = (side - 3) * dp, reach = 2.0 * h;
    const bool inside = x > reach && y > reach && y < 1.0 - reach && x < contact - reach;
    const bool near_other = std::abs(x - contact) < reach || x > contact;
    if (i == spalled) {
      EXPECT_EQ(P.p[i], p[i]);
      EXPECT_EQ(P.stress[i], stress[i]);
    } else if (inside) {
      ++interior;
      EXPECT_NEAR((p[i] - P.p[i]) / c, 4.0, 0.04) << "particle " << i;
      EXPECT_NEAR((stress[i][Stress::xy] - P.stress[i][Stress::xy]) / c, 8.0, 0.08) << "particle " << i;
    } else if (near_other || x < dp || y < dp || y > 1.0 - dp) {
      EXPECT_EQ(P.p[i], p[i]) << "particle " << i << " at (" << x << ", " << y << ")";
      EXPECT_EQ(P.stress[i], stress[i]) << "particle " << i;
    }
  }
  EXPECT_GT(interior, 200);
  deconvolution.restore(P);
  EXPECT_EQ(P.p, p);
  EXPECT_EQ(P.stress, stress);
}

TEST(StressDeconvolution, RefusedWhereTheGradientIsNotTheKernelSum) {
  try {
    cli::read_scene(test::scene_path("oscillating_plate_2d.toml"),
                    {"sph.strength_gradient=\"total_lagrangian\"", "sph.deconvolve_stress=true"});
  } catch (const cli::InputError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("deconvolve_stress"), std::string::npos) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return;
  }
  ADD_FAILURE() << "read";
}
