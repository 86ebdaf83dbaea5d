#pragma once
// Neighbour clusters: the particles, in their spatial (Morton) order, taken up to eight at a
// time into compact clusters, and for each particle i the clusters that hold a neighbour of it
// within the (skin-widened) reach, its own included. The pair loops take particle i against a
// whole cluster at once, the cluster's eight particles in the vector lanes: every load is
// contiguous, nothing is gathered or scattered, and each particle's sums are written by one
// thread only. The lanes beyond the kernel's support count for nothing; they cost less than a
// particle-by-particle loop loses on gathers and scatters.
//
// The search runs on the clusters' boxes: a cluster is a point at its box's centre with the
// reach of its largest h plus the box's half-diagonal, so that the neighbour search of those
// points (cell list or tree, as for particles) finds every pair of clusters that can hold a
// pair of neighbours, among eight times fewer points; each particle then keeps those of its
// cluster's candidates with a particle within reach, eight lanes at a time.
#include <cstddef>
#include <cstdint>
#include <vector>

#include "stresswave/sim/neighbour_list.hpp"

namespace stresswave::sim {

struct ClusterList {
  static constexpr int size = 8;  // lanes per cluster: one vector of eight doubles
  static constexpr std::uint32_t none = UINT32_MAX;
  std::vector<std::uint32_t> lane;   // the particle in lane l of cluster c: lane[size c + l], or none
  std::vector<std::uint32_t> home;   // per particle, its cluster
  std::vector<std::size_t> offset;   // per particle, as in NeighbourList
  std::vector<std::uint32_t> index;  // the clusters within reach
  std::size_t particles() const { return home.size(); }
  std::size_t clusters() const { return lane.size() / size; }
};

// Of each particle's clusters within reach, those that hold a pair within the kernel's support
// at the positions and smoothing lengths the density pass saw; the force pass on the same state
// visits only these (a quarter fewer with the usual skin), since every pair beyond the support
// gives it nothing. Particle i's are index[offset[i]] ... index[end[i] - 1], offset that of the
// ClusterList; the marks are symmetric (pair ij within from one side is within from the other),
// so every pair is still evaluated from both sides or from neither.
struct ClustersInSupport {
  std::vector<std::uint32_t> index;
  std::vector<std::size_t> end;
};

// Walks the particles in their order and closes a cluster when it is full or when the next
// particle would stretch its box beyond 4 h of that particle (two kernel radii) on some axis,
// as where the Morton curve jumps: a cluster never spans far more than a particle's support.
// Nor is its box's half-diagonal longer than max_half_diagonal (in a narrow periodic domain,
// the boxes' reach must stay below a quarter period, as a particle's h must).
template <int D>
void form_clusters(const std::vector<Vec<D>>& x, const std::vector<double>& h, double max_half_diagonal,
                   ClusterList& out);

template <int D>
struct ClusterBoxes {
  std::vector<Vec<D>> centre;
  std::vector<double> reach;  // the largest h of the cluster's particles plus the half-diagonal
};

// The boxes of the formed clusters of particles at x with smoothing lengths h.
template <int D>
void cluster_boxes(const std::vector<Vec<D>>& x, const std::vector<double>& h, const ClusterList& clusters,
                   ClusterBoxes<D>& out);

// Each particle's clusters within reach (some particle j of it has |x_i - x_j| < h_i + h_j),
// each once, from the full neighbour list of the box centres with their reach; into the formed
// clusters' list.
template <int D>
void cluster_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Periodicity<D>& periodic,
                        const NeighbourList& box_pairs, ClusterList& clusters);

}  // namespace stresswave::sim
