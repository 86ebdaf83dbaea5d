#pragma once
// The stress that the force sums read, deconvolved of the kernel's smoothing
// (docs/equations.md, "Deconvolved stress"; sph.deconvolve_stress).
//
// A kernel sum of a field is the field convolved with W, whose Fourier transform is
// 1 - sigma_W^2 k^2 / 2 + O(k^4), sigma_W^2 the kernel's variance along an axis. The continuity
// (or dS/dt) sum and the force sum each carry that factor, so a wave of wave number k runs at
// c (1 - sigma_W^2 k^2 / 2): short waves lag, and a step spreads behind its front as t^(1/3)
// (an Airy front) whatever the viscosity. The first step of van Cittert's deconvolution for the
// two smoothings together,
//   sigma*_i = sigma_i - sigma_W^2 lap(sigma)_i,
// with Brookshaw's (1985) kernel Laplacian lap(f)_i = 2 sum_j V_j (f_i - f_j) W'(r_ij) / r_ij,
// multiplies by 1 + sigma_W^2 k^2 and cancels the k^2 term of both factors: the scheme's waves are
// then right to O(k^4). The forces and the compatible energy equation both read sigma*, so every
// pair term stays antisymmetric and momentum and total energy are conserved as before.
// Only particles whose whole support holds their own material get sigma* (a one-sided sum at a
// surface or a contact is not a Laplacian); the others, and fixed, spalled or damaged particles,
// keep sigma.
#include <cstddef>
#include <utility>
#include <vector>

#include "stresswave/sim/cluster_list.hpp"
#include "stresswave/sim/neighbour_list.hpp"
#include "stresswave/sim/particles.hpp"

namespace stresswave::sim {

// sigma_W^2 / h^2 of the cubic spline (support 2 h) along one axis: 1/3 in 1D, 31/98 in 2D,
// 3/10 in 3D (docs/equations.md).
template <int D>
constexpr double kernel_axis_variance() {
  return D == 1 ? 1.0 / 3.0 : D == 2 ? 31.0 / 98.0 : 3.0 / 10.0;
}

template <int D>
class StressDeconvolution {
 public:
  // solid[k]: material k has strength (a deviatoric stress to deconvolve)
  explicit StressDeconvolution(std::vector<char> solid) : solid_(std::move(solid)) {}
  // The first `owned` particles of the sum set S get p* and S* in place of p and stress (the
  // set's other members, mirror ghosts, are the caller's to image); the originals are kept.
  // Returns how many particles were deconvolved.
  std::size_t apply(Particles<D>& S, std::size_t owned, const ClusterList& clusters, const Periodicity<D>& periodic);
  // The originals back, after the rates (swapped in: the kept copies then hold sigma*).
  void restore(Particles<D>& S);

 private:
  std::vector<char> solid_;
  std::vector<double> p_;
  std::vector<Vec<6>> stress_;
};

}  // namespace stresswave::sim
