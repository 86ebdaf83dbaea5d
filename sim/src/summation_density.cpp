#include "stresswave/sim/summation_density.hpp"

#include <cmath>
#include <stdexcept>

#include "cluster_lanes.hpp"
#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

// Particle i against each neighbouring cluster, the cluster's eight particles in the vector
// lanes (cluster_list.hpp). No branch and no mask: W vanishes beyond its support by itself,
// and i's own cluster gives the self term m_i W(0, h_i).
template <int D>
void summation_density(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic) {
  using Kernel = CubicSpline<D>;
  constexpr int L = ClusterList::size;
  const std::size_t n = P.size();
  if (clusters.particles() != n) throw std::logic_error("summation_density: the cluster list is of another particle set");
  thread_local std::vector<double> x_kept[D], h_kept, m_kept;  // bound outside the parallel region
  std::vector<double>(&x_j)[D] = x_kept;
  lane_axes(clusters, P.x, far_away, x_j);
  lane_copy(clusters, P.h.data(), 1.0, h_kept);
  lane_copy(clusters, P.m.data(), 0.0, m_kept);
  const double *h = h_kept.data(), *m = m_kept.data();
  double length[D];
  for (int a = 0; a < D; ++a) length[a] = periodic.length[a];
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double x_i[D];
    for (int a = 0; a < D; ++a) x_i[a] = P.x[i][a];
    const double h_i = P.h[i];
    double rho[L] = {};
    for (std::size_t s = clusters.offset[i]; s < clusters.offset[i + 1]; ++s) {
      const std::size_t first = static_cast<std::size_t>(L) * clusters.index[s];
#pragma omp simd
      for (int l = 0; l < L; ++l) {
        const std::size_t j = first + l;
        double r2 = 0.0;
        for (int a = 0; a < D; ++a) {
          const double d = Periodicity<D>::wrap_component(x_i[a] - x_j[a][j], length[a]);
          r2 += d * d;
        }
        rho[l] += m[j] * Kernel::value(std::sqrt(r2), 0.5 * (h_i + h[j]));
      }
    }
    double sum = 0.0;
    for (int l = 0; l < L; ++l) sum += rho[l];
    if (!P.fixed[i]) P.rho[i] = sum;
  }
}

template void summation_density<1>(Particles<1>&, const ClusterList&, const Periodicity<1>&);
template void summation_density<2>(Particles<2>&, const ClusterList&, const Periodicity<2>&);
template void summation_density<3>(Particles<3>&, const ClusterList&, const Periodicity<3>&);

}  // namespace stresswave::sim
