#pragma once
// Particles for the neighbour-search tests: n uniform random positions in the unit box, with
// smoothing lengths about half the mean spacing, spread by h_spread in a corner (x < 0.2: an
// expanding gas beside small h elsewhere).
#include <cmath>
#include <random>
#include <vector>

#include "stresswave/sim/vector.hpp"

template <int D>
struct RandomParticles {
  std::vector<stresswave::sim::Vec<D>> x;
  std::vector<double> h;
  double base_h;  // the h outside the corner is base_h times 0.5 ... 1.5
};

template <int D>
RandomParticles<D> random_particles(std::size_t n, double h_spread, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> unit(0.0, 1.0);
  RandomParticles<D> p{std::vector<stresswave::sim::Vec<D>>(n), std::vector<double>(n),
                       0.5 * std::pow(1.0 / static_cast<double>(n), 1.0 / D)};
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a) p.x[i][a] = unit(rng);
    p.h[i] = p.x[i][0] < 0.2 ? p.base_h * h_spread * (0.5 + unit(rng)) : p.base_h * (0.5 + unit(rng));
  }
  return p;
}
