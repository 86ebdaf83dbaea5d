#include "stresswave/sim/stress_deconvolution.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "cluster_lanes.hpp"
#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

namespace {

// A particle's support is whole when its kernel sum of volumes, sum_j V_j W_ij over all
// materials, is 1 within this: a flat free surface gives 0.5, a missing outer row a few
// per cent, the lattices and their disorder in the bulk a few tenths of one.
constexpr double whole_support = 0.02;

}  // namespace

// Particle i against each neighbouring cluster, the cluster's eight particles in the vector
// lanes (cluster_lanes.hpp), as the density pass does: an empty lane is far away and has no
// volume, so every sum over it is zero.
template <int D>
std::size_t StressDeconvolution<D>::apply(Particles<D>& S, std::size_t owned, const ClusterList& clusters,
                                          const Periodicity<D>& periodic) {
  using Kernel = CubicSpline<D>;
  constexpr int L = ClusterList::size;
  // the components the pair sums read: xx; yy, xy and the hoop zz in 2D; xz, yz in 3D
  constexpr int component[6] = {Stress::xx, Stress::yy, Stress::xy, Stress::zz, Stress::xz, Stress::yz};
  constexpr int T = D == 1 ? 1 : D == 2 ? 4 : 6;
  const std::size_t n = S.size();
  if (clusters.particles() != n) throw std::logic_error("deconvolve_stress: the cluster list is of another set");
  const bool strength = S.stress.size() == n;
  p_ = S.p;
  if (strength) stress_ = S.stress;
  thread_local std::vector<double> x_kept[D], h_kept, volume_kept, material_kept, p_kept, stress_kept[T], volume;
  std::vector<double>(&x_j)[D] = x_kept;  // (bound outside the parallel region: cluster_lanes.hpp)
  volume.resize(n);
  double* V_of = volume.data();  // (bound outside the parallel region, as above)
#pragma omp parallel for schedule(static)
  for (std::size_t j = 0; j < n; ++j) V_of[j] = S.m[j] / S.rho[j];
  lane_axes(clusters, S.x, far_away, x_j);
  lane_copy(clusters, S.h.data(), 1.0, h_kept);
  lane_copy(clusters, volume.data(), 0.0, volume_kept);
  lane_copy(clusters, S.material.data(), -1.0, material_kept);
  lane_copy(clusters, p_.data(), 0.0, p_kept);
  if (strength)
    for (int c = 0; c < T; ++c) lane_component(clusters, stress_, component[c], stress_kept[c]);
  const LanePositions<D> lanes(x_j, periodic);
  const double *h = h_kept.data(), *V = volume_kept.data(), *material = material_kept.data(), *p = p_kept.data();
  const double* stress_j[T];
  for (int c = 0; c < T; ++c) stress_j[c] = stress_kept[c].data();
  const double reach = Kernel::support * *std::max_element(S.h.begin(), S.h.end());
  std::size_t deconvolved = 0;
#pragma omp parallel for schedule(static) reduction(+ : deconvolved)
  for (std::size_t i = 0; i < owned; ++i) {
    // a fixed particle's stress is the boundary's; a spalled or damaged one is where the stress
    // field breaks (held at the tensile floor, or cut by (1 - D)), which no Laplacian describes
    if (S.fixed[i] || S.spalled[i] || S.damage[i] > 0.0) continue;
    const double x_i0 = S.x[i][0], x_i1 = D > 1 ? S.x[i][D > 1 ? 1 : 0] : 0.0, x_i2 = D > 2 ? S.x[i][D > 2 ? 2 : 0] : 0.0;
    const double h_i = S.h[i], p_i = p_[i], material_i = S.material[i];
    // a fluid's S is zero, and its support holds only its own material
    const bool solid = strength && solid_[S.material[i]];
    double s_i[T] = {};
    if (solid)
      for (int c = 0; c < T; ++c) s_i[c] = stress_[i][component[c]];
    double support[L] = {}, foreign[L] = {}, lap_p[L] = {}, lap_s[T][L] = {};
    const auto pairs = [&]<bool Wrap, bool Stressed>() {
      for_each_lane<Wrap>(clusters, i, lanes, x_i0, x_i1, x_i2, [&](int l, std::size_t j, double r) {
        const double h_ij = 0.5 * (h_i + h[j]);
        const double inside = r < Kernel::support * h_ij ? 1.0 : 0.0;
        foreign[l] += material[j] != material_i ? inside : 0.0;
        support[l] += V[j] * Kernel::value(r, h_ij);
        // Brookshaw's pair weight 2 V_j W'(r) / r (W' vanishes at r = 0, i's own lane)
        const double weight = 2.0 * V[j] * Kernel::derivative(r, h_ij) / std::max(r, 1e-300);
        lap_p[l] += weight * (p_i - p[j]);
        if constexpr (Stressed)
          for (int c = 0; c < T; ++c) lap_s[c][l] += weight * (s_i[c] - stress_j[c][j]);
      });
    };
    with_flags(pairs, periodic.near_face(S.x[i], reach), solid);
    double sum_support = 0.0, sum_foreign = 0.0, sum_p = 0.0, sum_s[T] = {};
    for (int l = 0; l < L; ++l) {
      sum_support += support[l], sum_foreign += foreign[l], sum_p += lap_p[l];
      for (int c = 0; c < T; ++c) sum_s[c] += lap_s[c][l];
    }
    if (sum_foreign > 0.0 || std::abs(sum_support - 1.0) > whole_support) continue;
    // sigma = -p I + S, so sigma* = sigma - c lap(sigma) is p* = p - c lap(p), S* = S - c lap(S)
    const double c = kernel_axis_variance<D>() * h_i * h_i;
    S.p[i] = p_i - c * sum_p;
    if (solid)
      for (int k = 0; k < T; ++k) S.stress[i][component[k]] = s_i[k] - c * sum_s[k];
    ++deconvolved;
  }
  return deconvolved;
}

template <int D>
void StressDeconvolution<D>::restore(Particles<D>& S) {
  S.p.swap(p_);
  if (!stress_.empty()) S.stress.swap(stress_);
}

template class StressDeconvolution<1>;
template class StressDeconvolution<2>;
template class StressDeconvolution<3>;

}  // namespace stresswave::sim
