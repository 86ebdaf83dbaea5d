#include "stresswave/sim/neighbour_cache.hpp"

#include <algorithm>
#include <limits>

namespace stresswave::sim {

template <int D>
bool NeighbourCache<D>::stale(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                              const Periodicity<D>& periodic) const {
  if (builds_ == 0 || skin_ <= 0.0) return true;
  const std::size_t n = x_built_.size();
  int used_up = 0;
#pragma omp parallel for reduction(max : used_up) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double moved = periodic.wrap(x[i] - x_built_[i]).norm() + std::max(h[i] - h_built_[i], 0.0);
    if (moved > skin_ * h_built_[i]) used_up = 1;
  }
  return used_up != 0;
}

template <int D>
void NeighbourCache<D>::build(const std::vector<Vec<D>>& x, const std::vector<double>& h, std::size_t n_tracked,
                              const Periodicity<D>& periodic) {
  widened_.resize(h.size());
  for (std::size_t i = 0; i < h.size(); ++i) widened_[i] = (1.0 + skin_) * h[i];
  // The search runs on the clusters' boxes (cluster_list.hpp).
  // The searches need every reach below a quarter of a period (cell_list.cpp, tree.cpp).
  double max_half_diagonal = std::numeric_limits<double>::infinity();
  const double h_max = widened_.empty() ? 0.0 : *std::max_element(widened_.begin(), widened_.end());
  for (int a = 0; a < D; ++a)
    if (periodic.length[a] > 0.0) max_half_diagonal = std::min(max_half_diagonal, 0.24 * periodic.length[a] - h_max);
  form_clusters(x, widened_, std::max(max_half_diagonal, 0.0), clusters_);
  cluster_boxes(x, widened_, clusters_, boxes_);
  if (search_ == NeighbourSearch::tree) box_pairs_ = tree_neighbours<D>(boxes_.centre, boxes_.reach, periodic);
  else cell_list_neighbours<D>(boxes_.centre, boxes_.reach, periodic, box_pairs_);
  cluster_neighbours(x, widened_, periodic, box_pairs_, clusters_);
  x_built_.assign(x.begin(), x.begin() + static_cast<std::ptrdiff_t>(n_tracked));
  h_built_.assign(h.begin(), h.begin() + static_cast<std::ptrdiff_t>(n_tracked));
  ++builds_;
}

template class NeighbourCache<1>;
template class NeighbourCache<2>;
template class NeighbourCache<3>;

}  // namespace stresswave::sim
