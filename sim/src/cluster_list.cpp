#include "stresswave/sim/cluster_list.hpp"

#include <algorithm>
#include <stdexcept>

namespace stresswave::sim {

template <int D>
void form_clusters(const std::vector<Vec<D>>& x, const std::vector<double>& h, double max_half_diagonal,
                   ClusterList& out) {
  constexpr std::size_t L = ClusterList::size;
  const std::size_t n = x.size();
  out.lane.clear();
  out.home.resize(n);
  Vec<D> lo, hi;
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
  out.half_width.resize(clusters);
  out.h_max.resize(clusters);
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
    out.half_width[c] = 0.5 * (hi - lo);
    out.h_max[c] = h_max;
    out.reach[c] = h_max + out.half_width[c].norm();
  }
}

template <int D>
void cluster_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Periodicity<D>& periodic,
                        const ClusterBoxes<D>& boxes, const NeighbourList& box_pairs, ClusterList& out) {
  if (box_pairs.kind != ListKind::full) throw std::logic_error("cluster_neighbours needs a full list of the boxes");
  const std::size_t n = x.size(), clusters = boxes.centre.size();
  // The candidates of cluster I's particles: I and its box neighbours, in increasing order,
  // each with its box, one array per field and axis (the test below is vectorised).
  thread_local std::vector<std::uint32_t> candidates_kept;
  thread_local std::vector<double> centre_kept[D], half_width_kept[D], h_max_kept;
  thread_local std::vector<std::size_t> candidate_offset_kept, upper_offset_kept;
  std::vector<std::uint32_t>& candidates = candidates_kept;
  std::vector<std::size_t>&candidate_offset = candidate_offset_kept, &upper_offset = upper_offset_kept;
  candidates.clear();
  candidate_offset.assign(clusters + 1, 0);
  for (std::size_t I = 0; I < clusters; ++I) {
    const std::size_t begin = candidates.size();
    candidates.push_back(static_cast<std::uint32_t>(I));
    candidates.insert(candidates.end(), box_pairs.index.begin() + static_cast<std::ptrdiff_t>(box_pairs.offset[I]),
                      box_pairs.index.begin() + static_cast<std::ptrdiff_t>(box_pairs.offset[I + 1]));
    std::sort(candidates.begin() + static_cast<std::ptrdiff_t>(begin), candidates.end());
    candidate_offset[I + 1] = candidates.size();
  }
  const std::size_t total = candidates.size();
  for (int a = 0; a < D; ++a) centre_kept[a].resize(total), half_width_kept[a].resize(total);
  h_max_kept.resize(total);
  for (std::size_t s = 0; s < total; ++s) {
    for (int a = 0; a < D; ++a)
      centre_kept[a][s] = boxes.centre[candidates[s]][a], half_width_kept[a][s] = boxes.half_width[candidates[s]][a];
    h_max_kept[s] = boxes.h_max[candidates[s]];
  }
  // Each particle writes its kept clusters into a stretch as long as its candidates (so that
  // threads never share a place), then the stretches are closed up in order.
  upper_offset.assign(n + 1, 0);
  for (std::size_t i = 0; i < n; ++i)
    upper_offset[i + 1] = upper_offset[i] + candidate_offset[out.home[i] + 1] - candidate_offset[out.home[i]];
  out.index.resize(upper_offset[n]);
  out.offset.assign(n + 1, 0);
  const double* h_max = h_max_kept.data();
  const double *centre[D], *half_width[D];
  for (int a = 0; a < D; ++a) centre[a] = centre_kept[a].data(), half_width[a] = half_width_kept[a].data();
#pragma omp parallel
  {
    std::vector<char> keep;
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      const std::size_t begin = candidate_offset[out.home[i]], count = candidate_offset[out.home[i] + 1] - begin;
      keep.resize(count);
      double x_i[D];
      for (int a = 0; a < D; ++a) x_i[a] = x[i][a];
      const double h_i = h[i];
      // Whether the candidate's box comes closer to particle i than h_i + h_max (its own
      // cluster always does: the self term of the sums).
#pragma omp simd
      for (std::size_t k = 0; k < count; ++k) {
        double gap2 = 0.0;
        for (int a = 0; a < D; ++a) {
          const double d = std::abs(Periodicity<D>::wrap_component(x_i[a] - centre[a][begin + k], periodic.length[a]));
          const double gap = std::max(d - half_width[a][begin + k], 0.0);
          gap2 += gap * gap;
        }
        const double limit = h_i + h_max[begin + k];
        keep[k] = gap2 < limit * limit;
      }
      std::size_t slot = upper_offset[i];
      for (std::size_t k = 0; k < count; ++k)
        if (keep[k]) out.index[slot++] = candidates[begin + k];
      out.offset[i + 1] = slot - upper_offset[i];
    }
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
                                      const Periodicity<D>&, const ClusterBoxes<D>&, const NeighbourList&, ClusterList&);
STRESSWAVE_INSTANTIATE(1)
STRESSWAVE_INSTANTIATE(2)
STRESSWAVE_INSTANTIATE(3)

}  // namespace stresswave::sim
