#include "stresswave/sim/summation_density.hpp"

#include <cmath>
#include <stdexcept>

#include "pair_scatter.hpp"
#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

// Over a half list: each pair's W_ij serves both particles. The pair loop has no branch: W
// vanishes beyond its support by itself, and a test per pair would be mispredicted for the
// list's skin.
template <int D>
void summation_density(Particles<D>& P, const NeighbourList& nl, const Periodicity<D>& periodic) {
  if (nl.kind != ListKind::half) throw std::logic_error("summation_density needs a half neighbour list");
  using Kernel = CubicSpline<D>;
  const std::size_t n = P.size();
  // Work arrays kept between calls; bound to references here because inside the parallel
  // region a thread_local name would mean each worker's own (empty) copy.
  thread_local PairScatter scatter_kept;
  thread_local std::vector<double> own_kept;
  PairScatter& scatter = scatter_kept;
  std::vector<double>& own = own_kept;
  scatter.prepare(n, 1);
  own.resize(n);
  const double* x = P.x.data()->data();
  const double *h = P.h.data(), *m = P.m.data();
  const std::uint32_t* index = nl.index.data();
  double length[D];
  for (int a = 0; a < D; ++a) length[a] = periodic.length[a];
#pragma omp parallel num_threads(scatter.threads())
  {
    double* theirs = scatter.mine();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const double h_i = h[i], m_i = m[i];
      double x_i[D];
      for (int a = 0; a < D; ++a) x_i[a] = x[D * i + a];
      double rho = m_i * Kernel::value(0.0, h_i);
      for (std::size_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
        const std::size_t j = index[s];
        double r2 = 0.0;
        for (int a = 0; a < D; ++a) {
          const double d = Periodicity<D>::wrap_component(x_i[a] - x[D * j + a], length[a]);
          r2 += d * d;
        }
        const double w = Kernel::value(std::sqrt(r2), 0.5 * (h_i + h[j]));
        rho += m[j] * w;
        theirs[j] += m_i * w;
      }
      own[i] = rho;
    }
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      if (!P.fixed[i]) P.rho[i] = own[i] + scatter.sum(i, 0);
  }
}

template void summation_density<1>(Particles<1>&, const NeighbourList&, const Periodicity<1>&);
template void summation_density<2>(Particles<2>&, const NeighbourList&, const Periodicity<2>&);
template void summation_density<3>(Particles<3>&, const NeighbourList&, const Periodicity<3>&);

}  // namespace stresswave::sim
