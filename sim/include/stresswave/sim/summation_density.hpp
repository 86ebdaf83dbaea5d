#pragma once
// Density by summation, rho_i = sum_j m_j W(r_ij, h_ij) (self term included), the alternative to
// integrating a continuity equation. Exact for any particle arrangement within one material
// (it sees a particle's neighbours leave: strong expansions, the hot core of a blast), but it
// smears a density jump between materials over a kernel, so multi-material scenes integrate.
#include "stresswave/sim/cluster_list.hpp"
#include "stresswave/sim/particles.hpp"

namespace stresswave::sim {

// With in_support, also the clusters with a pair within the support (cluster_list.hpp), for the
// force pass that follows.
template <int D>
void summation_density(Particles<D>& particles, const ClusterList& clusters, const Periodicity<D>& periodic,
                       ClustersInSupport* in_support = nullptr);

}  // namespace stresswave::sim
