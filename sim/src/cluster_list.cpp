#include "stresswave/sim/cluster_list.hpp"

#include <algorithm>

#include "cluster_lanes.hpp"

namespace stresswave::sim {

template <int D>
void form_clusters(const std::vector<Vec<D>>& x, const std::vector<double>& h, double max_half_diagonal,
                   ClusterList& out) {
  constexpr std::size_t L = ClusterList::size;
  const std::size_t n = x.size();
  out.lane.clear();
  out.home.resize(n);
  Vec<D> lo = Vec<D>::Zero(), hi = Vec<D>::Zero();  // the open cluster's box
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t filled = out.lane.size() % L;
    bool fits = filled != 0;
    if (fits) {
      const Vec<D> extent = hi.cwiseMax(x[i]) - lo.cwiseMin(x[i]);
      fits = extent.maxCoeff() <= 4.0 * h[i] && 0.5 * extent.norm() <= max_half_diagonal;
    }
    if (!fits) {
      if (filled != 0) out.lane.resize(out.lane.size() + L - filled, ClusterList::none);
      lo = hi = x[i];
    }
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
    out.home[i] = static_cast<std::uint32_t>(out.lane.size() / L);
    out.lane.push_back(static_cast<std::uint32_t>(i));
  }
  if (out.lane.size() % L != 0) out.lane.resize(out.lane.size() + L - out.lane.size() % L, ClusterList::none);
}

template <int D>
void cluster_boxes(const std::vector<Vec<D>>& x, const std::vector<double>& h, const ClusterList& cl,
                   ClusterBoxes<D>& out) {
  constexpr std::size_t L = ClusterList::size;
  const std::size_t clusters = cl.clusters();
  out.centre.resize(clusters);
  out.reach.resize(clusters);
#pragma omp parallel for schedule(static)
  for (std::size_t c = 0; c < clusters; ++c) {
    Vec<D> lo = x[cl.lane[L * c]], hi = lo;  // (lane 0 is never empty)
    double h_max = 0.0;
    for (std::size_t l = L * c; l < L * c + L && cl.lane[l] != ClusterList::none; ++l) {
      const std::size_t i = cl.lane[l];
      lo = lo.cwiseMin(x[i]);
      hi = hi.cwiseMax(x[i]);
      h_max = std::max(h_max, h[i]);
    }
    out.centre[c] = 0.5 * (lo + hi);
    out.reach[c] = h_max + 0.5 * (hi - lo).norm();
  }
}

template <int D>
void cluster_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Periodicity<D>& periodic,
                        const NeighbourList& box_pairs, ClusterList& out) {
  const std::size_t n = x.size(), clusters = out.clusters();
  // The candidates of cluster I's particles: I and its box neighbours, in the search's order
  // (sorting them measured slower and gained the pair loops nothing).
  thread_local std::vector<std::uint32_t> candidates_kept;
  thread_local std::vector<std::size_t> candidate_offset_kept, upper_offset_kept;
  thread_local std::vector<double> lane_x_kept[D], lane_h_kept;
  std::vector<std::uint32_t>& candidates = candidates_kept;
  std::vector<std::size_t>&candidate_offset = candidate_offset_kept, &upper_offset = upper_offset_kept;
  candidates.clear();
  candidate_offset.assign(clusters + 1, 0);
  for (std::size_t I = 0; I < clusters; ++I) {
    candidates.push_back(static_cast<std::uint32_t>(I));
    candidates.insert(candidates.end(), box_pairs.index.begin() + static_cast<std::ptrdiff_t>(box_pairs.offset[I]),
                      box_pairs.index.begin() + static_cast<std::ptrdiff_t>(box_pairs.offset[I + 1]));
    candidate_offset[I + 1] = candidates.size();
  }
  // The candidates' particles in their lanes (cluster_lanes.hpp), tested eight at a time.
  lane_axes(out, x, far_away, lane_x_kept);
  lane_copy(out, h.data(), 0.0, lane_h_kept);
  const double* lane_h = lane_h_kept.data();
  const double* lane_x[D];
  for (int a = 0; a < D; ++a) lane_x[a] = lane_x_kept[a].data();
  // Each particle writes its kept clusters into a stretch as long as its candidates (so that
  // threads never share a place), then the stretches are closed up in order.
  upper_offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    upper_offset[i + 1] = upper_offset[i] + candidate_offset[out.home[i] + 1] - candidate_offset[out.home[i]];
  out.index.resize(upper_offset[n]);
  out.offset.assign(n + 1, 0);
#pragma omp parallel for schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    double x_i[D];
    for (int a = 0; a < D; ++a) x_i[a] = x[i][a];
    const double h_i = h[i];
    std::size_t slot = upper_offset[i];
    for (std::size_t s = candidate_offset[out.home[i]]; s < candidate_offset[out.home[i] + 1]; ++s) {
      // Whether some particle of the candidate is within h_i + h_j (i's own cluster always
      // is: i itself, the self term of the sums).
      const std::size_t first = static_cast<std::size_t>(ClusterList::size) * candidates[s];
      double near = 0.0;
#pragma omp simd reduction(max : near)
      for (int l = 0; l < ClusterList::size; ++l) {
        double r2 = 0.0;
        for (int a = 0; a < D; ++a) {
          const double d = Periodicity<D>::wrap_component(x_i[a] - lane_x[a][first + l], periodic.length[a]);
          r2 += d * d;
        }
        const double limit = h_i + lane_h[first + l];
        near = std::max(near, r2 < limit * limit ? 1.0 : 0.0);
      }
      out.index[slot] = candidates[s];  // (kept without a branch: see cell_list.cpp)
      slot += static_cast<std::size_t>(near > 0.0);
    }
    out.offset[i + 1] = slot - upper_offset[i];
  }
  std::size_t closed = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const std::size_t kept = out.offset[i + 1];
    std::copy(out.index.begin() + static_cast<std::ptrdiff_t>(upper_offset[i]),
              out.index.begin() + static_cast<std::ptrdiff_t>(upper_offset[i] + kept),
              out.index.begin() + static_cast<std::ptrdiff_t>(closed));
    out.offset[i] = closed;
    closed += kept;
  }
  out.offset[n] = closed;
  out.index.resize(closed);
}

#define STRESSWAVE_INSTANTIATE(D)                                                                         \
  template void form_clusters<D>(const std::vector<Vec<D>>&, const std::vector<double>&, double, ClusterList&); \
  template void cluster_boxes<D>(const std::vector<Vec<D>>&, const std::vector<double>&, const ClusterList&, \
                                 ClusterBoxes<D>&);                                                         \
  template void cluster_neighbours<D>(const std::vector<Vec<D>>&, const std::vector<double>&,             \
                                      const Periodicity<D>&, const NeighbourList&, ClusterList&);
STRESSWAVE_INSTANTIATE(1)
STRESSWAVE_INSTANTIATE(2)
STRESSWAVE_INSTANTIATE(3)

}  // namespace stresswave::sim
