#pragma once
// Neighbour lists: for each particle i, every j != i with |x_i - x_j| < h_i + h_j (the support
// of the pair kernel W(r, (h_i + h_j) / 2)). Stored compressed: the neighbours of i are
// index[offset[i] .. offset[i + 1]). Two builders find them, a cell list and the hierarchical
// tree of the paper (Hernquist and Katz 1989); both prune by the largest h in a cell or node,
// so that a few particles with a large h (expanding gas) cost only their own searches. The
// solver searches its particle clusters' boxes with them (cluster_list.hpp).
#include <cstddef>
#include <cstdint>
#include <vector>

#include "stresswave/sim/vector.hpp"

namespace stresswave::sim {

struct NeighbourList {
  std::vector<std::size_t> offset;  // size N + 1
  std::vector<std::uint32_t> index;
};

// Per-axis periodicity of the domain: a particle near one face sees those near the other.
template <int D>
struct Periodicity {
  Vec<D> length = Vec<D>::Zero();  // zero on axes that are not periodic
  Vec<D> lower = Vec<D>::Zero();   // where the period starts: particles stay in [lower, lower + length)
  // Whether a particle at x is within `reach` of a periodic face: only then can a pair of it
  // within that reach need the wrap.
  bool near_face(const Vec<D>& x, double reach) const {
    for (int k = 0; k < D; ++k)
      if (length[k] > 0.0 && (x[k] - lower[k] < reach || lower[k] + length[k] - x[k] < reach)) return true;
    return false;
  }
  // The nearest image of a separation of two particles inside the domain (|dx| < length).
  Vec<D> wrap(Vec<D> dx) const {
    for (int k = 0; k < D; ++k) dx[k] = wrap_component(dx[k], length[k]);
    return dx;
  }
  // The same for one component, without a branch (pair loops would mispredict one); exact
  // where the axis is not periodic (length 0).
  static double wrap_component(double d, double length) {
    return d - length * (static_cast<double>(d > 0.5 * length) - static_cast<double>(d < -0.5 * length));
  }
};

template <int D>
NeighbourList cell_list_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                   const Periodicity<D>& periodic = {});

// The same into an existing list, reusing its memory (the solver's rebuilds).
template <int D>
void cell_list_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Periodicity<D>& periodic,
                          NeighbourList& out);

template <int D>
NeighbourList tree_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                              const Periodicity<D>& periodic = {});

// O(N^2) reference for tests.
template <int D>
NeighbourList brute_force_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                     const Periodicity<D>& periodic = {});

}  // namespace stresswave::sim
