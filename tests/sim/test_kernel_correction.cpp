// The kernel-gradient correction of the velocity gradient (sph_rates_correction.hpp): on a
// plate of five layers of a square lattice in a linear velocity field v = A x, the corrected
// stress rate of every particle, those of its free surfaces and corners too, is Hooke's law of
// the exact strain rate; the uncorrected sum is wrong at the surfaces.
#include <gtest/gtest.h>

#include <cmath>

#include "stresswave/sim/neighbour_cache.hpp"
#include "stresswave/sim/sph_rates.hpp"

using namespace stresswave::sim;

namespace {

constexpr double dp = 1.0, G = 1.0;
constexpr int columns = 20, layers = 5;
constexpr double A[2][2] = {{0.3, -0.7}, {0.2, -0.1}};  // dv_a / dx_b

// The largest error of dS/dt over the largest component of the exact rate, and its particle.
std::pair<double, std::size_t> worst_error(bool correction) {
  Particles<2> P;
  P.resize(columns * layers);
  for (int c = 0; c < columns; ++c)
    for (int k = 0; k < layers; ++k) {
      const std::size_t i = c * layers + k;
      P.x[i] = Vec<2>{(c + 0.5) * dp, (k + 0.5) * dp};
      P.v[i] = Vec<2>{A[0][0] * P.x[i][0] + A[0][1] * P.x[i][1], A[1][0] * P.x[i][0] + A[1][1] * P.x[i][1]};
      P.h[i] = P.h0[i] = 1.3 * dp;
      P.m[i] = 1.0, P.rho[i] = 1.0, P.c[i] = 1.0;
    }
  RateSettings settings;
  settings.shear_modulus = {G};
  settings.kernel_correction = correction;
  NeighbourCache<2> cache(0.2, NeighbourSearch::cell_list);
  cache.build(P.x, P.h, P.size(), {});
  compute_rates(P, cache.clusters(), settings, {});
  // Hooke's law of the strain rate (A + A^T) / 2 (plane strain: eps_dot_zz = 0), S = 0
  const double third_trace = (A[0][0] + A[1][1]) / 3.0;
  Vec<6> exact = Vec<6>::Zero();
  exact[Stress::xx] = 2.0 * G * (A[0][0] - third_trace), exact[Stress::yy] = 2.0 * G * (A[1][1] - third_trace);
  exact[Stress::zz] = -2.0 * G * third_trace, exact[Stress::xy] = G * (A[0][1] + A[1][0]);
  std::pair<double, std::size_t> worst{0.0, 0};
  for (std::size_t i = 0; i < P.size(); ++i) {
    const double error = (P.stress_rate[i] - exact).cwiseAbs().maxCoeff() / exact.cwiseAbs().maxCoeff();
    if (error > worst.first) worst = {error, i};
  }
  return worst;
}

}  // namespace

TEST(KernelCorrection, StressRateOfALinearFieldIsExactAtFreeSurfaces) {
  const auto [error, i] = worst_error(true);
  EXPECT_LT(error, 1e-12) << "particle " << i;
}

TEST(KernelCorrection, WithoutItTheSurfacesTakeTooLittleStrain) {
  EXPECT_GT(worst_error(false).first, 0.1);
}
