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
namespace {

// The grad-h pass (summation_density.hpp): per particle, Newton's method on
// f(h) = sum_j m_j W(r_ij, h) - m_i (h_factor / h)^D, f'(h) = sum_j m_j dW/dh + D m_i (h_factor / h)^D / h,
// dW/dh = -(D W + r dW/dr) / h.
template <int D>
void grad_h_density(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic, const GradH& g) {
  using Kernel = CubicSpline<D>;
  constexpr int L = ClusterList::size;
  constexpr int max_iterations = 30;
  constexpr double tolerance = 1e-12;  // |f| / rho_i
  const std::size_t n = P.size();
  thread_local std::vector<double> x_kept[D], m_kept;
  std::vector<double>(&x_j)[D] = x_kept;
  lane_axes(clusters, P.x, far_away, x_j);
  lane_copy(clusters, P.m.data(), 0.0, m_kept);
  const double* m = m_kept.data();
  const LanePositions<D> lanes(x_j, periodic);
  const double reach = Kernel::support * g.max_growth * *std::max_element(P.h.begin(), P.h.end());
  P.omega.resize(n);
#pragma omp parallel
  {
    const auto share = share_of_work(clusters.offset, n, omp_get_thread_num(), omp_get_num_threads());
    for (std::size_t i = share.first; i < share.second; ++i) {
      if (P.fixed[i]) {
        P.omega[i] = 1.0;
        continue;
      }
      const double x_i0 = P.x[i][0], x_i1 = D > 1 ? P.x[i][D > 1 ? 1 : 0] : 0.0, x_i2 = D > 2 ? P.x[i][D > 2 ? 2 : 0] : 0.0;
      const double h_top = std::min(g.max_growth * P.h[i], g.max_h_growth * P.h0[i]);
      const double target_scale = P.m[i] * std::pow(g.h_factor, D);  // m_i h_factor^D
      double h = std::min(P.h[i], h_top), rho = 0.0, drho_dh = 0.0;
      const bool wrap = periodic.near_face(P.x[i], reach);
      for (int it = 0;; ++it) {
        double w_sum[L] = {}, dh_sum[L] = {};
        const auto pairs = [&]<bool Wrap>() {
          for_each_lane<Wrap>(clusters, i, lanes, x_i0, x_i1, x_i2, [&](int l, std::size_t j, double r) {
            const double w = Kernel::value(r, h);
            w_sum[l] += m[j] * w;
            dh_sum[l] -= m[j] * (D * w + r * Kernel::derivative(r, h)) / h;
          });
        };
        with_flags(pairs, wrap);
        rho = 0.0, drho_dh = 0.0;
        for (int l = 0; l < L; ++l) rho += w_sum[l], drho_dh += dh_sum[l];
        const double target = target_scale / Kernel::h_power(h);
        const double f = rho - target;
        if (std::abs(f) <= tolerance * rho || it == max_iterations) break;
        const double next = std::clamp(h - f / (drho_dh + D * target / h), 0.5 * h, std::min(2.0 * h, h_top));
        if (next == h) break;  // held at the bound
        h = next;
      }
      P.h[i] = h;
      P.rho[i] = rho;
      // dh/drho = -h / (D rho) where h follows rho; a particle held at a bound does not
      const bool follows = std::abs(rho - target_scale / Kernel::h_power(h)) <= 1e-6 * rho;
      P.omega[i] = follows ? 1.0 + h / (D * rho) * drho_dh : 1.0;
    }
  }
}

// The sums with h_ij = (h_i + h_j) / 2 and the marks of the pairs within 2 h_ij; or, after the
// grad-h pass (Larger), the marks alone, of the pairs within 2 max(h_i, h_j) with the solved h.
template <int D, bool Larger>
void sum_and_mark(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic,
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
  const LanePositions<D> lanes(x_j, periodic);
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
            double d0, d1, d2;
            lanes.template separation_from<Wrap>(x_i0, x_i1, x_i2, j, d0, d1, d2);
            const double r2 = d0 * d0 + d1 * d1 + d2 * d2;
            const double h_ij = Larger ? std::max(h_i, h[j]) : Uniform ? h_i : 0.5 * (h_i + h[j]);
            if constexpr (!Larger) rho[l] += m[j] * Kernel::value(std::sqrt(r2), h_ij);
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
      if (!P.fixed[i] && !Larger) P.rho[i] = sum;
    }
  }
}

}  // namespace

template <int D>
void summation_density(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic,
                       ClustersInSupport* in_support, const GradH* grad_h) {
  if (!grad_h) return sum_and_mark<D, false>(P, clusters, periodic, in_support);
  if (clusters.particles() != P.size()) throw std::logic_error("summation_density: the cluster list is of another particle set");
  grad_h_density(P, clusters, periodic, *grad_h);
  if (in_support) sum_and_mark<D, true>(P, clusters, periodic, in_support);
}

template void summation_density<1>(Particles<1>&, const ClusterList&, const Periodicity<1>&, ClustersInSupport*,
                                   const GradH*);
template void summation_density<2>(Particles<2>&, const ClusterList&, const Periodicity<2>&, ClustersInSupport*,
                                   const GradH*);
template void summation_density<3>(Particles<3>&, const ClusterList&, const Periodicity<3>&, ClustersInSupport*,
                                   const GradH*);

}  // namespace stresswave::sim
