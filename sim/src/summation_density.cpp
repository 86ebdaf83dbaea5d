#include "stresswave/sim/summation_density.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <omp.h>

#include "cluster_lanes.hpp"
#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

// Particle i against each neighbouring cluster, the cluster's eight particles in the vector
// lanes (cluster_list.hpp). No branch and no mask: W vanishes beyond its support by itself,
// and i's own cluster gives the self term m_i W(0, h_i).
template <int D>
void summation_density(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic,
                       ClustersInSupport* in_support) {
  using Kernel = CubicSpline<D>;
  constexpr int L = ClusterList::size;
  const std::size_t n = P.size();
  if (clusters.particles() != n) throw std::logic_error("summation_density: the cluster list is of another particle set");
  if (n == 0) return;
  thread_local std::vector<double> x_kept[D], h_kept, m_kept;  // bound outside the parallel region
  std::vector<double>(&x_j)[D] = x_kept;
  lane_axes(clusters, P.x, far_away, x_j);
  lane_copy(clusters, P.h.data(), 1.0, h_kept);
  lane_copy(clusters, P.m.data(), 0.0, m_kept);
  const double *h = h_kept.data(), *m = m_kept.data();
  const double *x0 = x_j[0].data(), *x1 = x_j[D > 1 ? 1 : 0].data(), *x2 = x_j[D > 2 ? 2 : 0].data();
  const double L0 = periodic.length[0], L1 = periodic.length[D > 1 ? 1 : 0], L2 = periodic.length[D > 2 ? 2 : 0];
  const auto [h_min, h_max] = std::minmax_element(P.h.begin(), P.h.end());
  const double reach = Kernel::support * *h_max;
  const bool uniform_h = *h_min == *h_max;  // then h_ij = h: no division per pair for 1/h_ij
  std::uint32_t* kept_index = nullptr;
  std::size_t* kept_end = nullptr;
  if (in_support) {
    in_support->index.resize(clusters.index.size());
    in_support->end.resize(n);
    kept_index = in_support->index.data(), kept_end = in_support->end.data();
  }
#pragma omp parallel
  {
    const auto share = share_of_work(clusters.offset, n, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = share.first; i < share.second; ++i) {
      double x_i[3] = {};
      for (int a = 0; a < D; ++a) x_i[a] = P.x[i][a];
      const double x_i0 = x_i[0], x_i1 = x_i[1], x_i2 = x_i[2], h_i = P.h[i];
      double rho[L] = {};
      // A particle farther than a support from every periodic face has all its pairs within
      // the support without the wrap: its loop leaves the wrap out.
      const auto pairs = [&]<bool Wrap, bool Uniform, bool Mark>() {
        std::size_t kept = clusters.offset[i];
        for (std::size_t s = clusters.offset[i]; s < clusters.offset[i + 1]; ++s) {
          const std::size_t first = static_cast<std::size_t>(L) * clusters.index[s];
          double within[L];
#pragma omp simd
          for (int l = 0; l < L; ++l) {
            const std::size_t j = first + l;
            // (the axes written out: the compiler does not vectorise the lanes over a loop on them)
            const double d0 = separation<D, Wrap>(x_i0, x0[j], L0);
            const double d1 = D < 2 ? 0.0 : separation<D, Wrap>(x_i1, x1[j], L1);
            const double d2 = D < 3 ? 0.0 : separation<D, Wrap>(x_i2, x2[j], L2);
            const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
            const double h_ij = Uniform ? h_i : 0.5 * (h_i + h[j]);
            rho[l] += m[j] * Kernel::value(std::sqrt(r2), h_ij);
            // (the force pass's test, as it writes it)
            if constexpr (Mark) within[l] = r2 < Kernel::support * Kernel::support * h_ij * h_ij ? 1.0 : 0.0;
          }
          if constexpr (Mark) {
            kept_index[kept] = clusters.index[s];
            kept += any_lane(within);
          }
        }
        if constexpr (Mark) kept_end[i] = kept;
      };
      with_flags(pairs, periodic.near_face(P.x[i], reach), uniform_h, in_support != nullptr);
      double sum = 0.0;
      for (int l = 0; l < L; ++l) sum += rho[l];
      if (!P.fixed[i]) P.rho[i] = sum;
    }
  }
}

template void summation_density<1>(Particles<1>&, const ClusterList&, const Periodicity<1>&, ClustersInSupport*);
template void summation_density<2>(Particles<2>&, const ClusterList&, const Periodicity<2>&, ClustersInSupport*);
template void summation_density<3>(Particles<3>&, const ClusterList&, const Periodicity<3>&, ClustersInSupport*);

}  // namespace stresswave::sim
