// The hierarchical tree search of the paper (Hernquist and Katz 1989, TREESPH): a binary
// tree of particle boxes, each node knowing the largest h below it. Particle i descends into
// a node only if the node's box comes closer than h_i + h_max(node), so the search is exact
// for r < h_i + h_j with any spread of smoothing lengths.
#include <algorithm>
#include <limits>
#include <numeric>
#include <stdexcept>

#include "stresswave/sim/neighbour_list.hpp"

namespace stresswave::sim {

namespace {

constexpr std::size_t leaf_size = 12;

template <int D>
struct Node {
  Vec<D> lo, hi;
  double h_max = 0.0;
  std::size_t begin = 0, end = 0;  // particles order[begin .. end)
  int left = -1, right = -1;       // children; -1 for a leaf
};

template <int D>
struct Tree {
  std::vector<Node<D>> nodes;
  std::vector<std::uint32_t> order;

  int build(const std::vector<Vec<D>>& x, const std::vector<double>& h, std::size_t begin,
            std::size_t end) {
    Node<D> node;
    node.begin = begin;
    node.end = end;
    node.lo = Vec<D>::Constant(std::numeric_limits<double>::max());
    node.hi = Vec<D>::Constant(std::numeric_limits<double>::lowest());
    for (std::size_t s = begin; s < end; ++s) {
      node.lo = node.lo.cwiseMin(x[order[s]]);
      node.hi = node.hi.cwiseMax(x[order[s]]);
      node.h_max = std::max(node.h_max, h[order[s]]);
    }
    const int id = static_cast<int>(nodes.size());
    nodes.push_back(node);
    if (end - begin > leaf_size) {
      int axis = 0;
      (node.hi - node.lo).maxCoeff(&axis);
      const std::size_t mid = begin + (end - begin) / 2;
      std::nth_element(order.begin() + begin, order.begin() + mid, order.begin() + end,
                       [&](std::uint32_t a, std::uint32_t b) {
                         return x[a][axis] < x[b][axis] || (x[a][axis] == x[b][axis] && a < b);
                       });
      const int left = build(x, h, begin, mid);
      const int right = build(x, h, mid, end);
      nodes[id].left = left;
      nodes[id].right = right;
    }
    return id;
  }
};

template <int D>
double box_distance_sq(const Vec<D>& p, const Vec<D>& lo, const Vec<D>& hi) {
  double d2 = 0.0;
  for (int a = 0; a < D; ++a) {
    const double gap = std::max({0.0, lo[a] - p[a], p[a] - hi[a]});
    d2 += gap * gap;
  }
  return d2;
}

}  // namespace

template <int D>
NeighbourList tree_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                              const Periodicity<D>& periodic) {
  const std::size_t n = x.size();
  NeighbourList out;
  out.offset.assign(n + 1, 0);
  if (n == 0) return out;
  Tree<D> tree;
  tree.order.resize(n);
  std::iota(tree.order.begin(), tree.order.end(), 0u);
  tree.build(x, h, 0, n);
  const Node<D>& root = tree.nodes[0];
  for (int a = 0; a < D; ++a)
    if (periodic.length[a] > 0.0 && periodic.length[a] < 4.0 * root.h_max)
      throw std::runtime_error("a periodic axis is shorter than two kernel supports");

  // Images of the query point on periodic axes: shifts of -L, 0, +L per axis.
  std::vector<Vec<D>> shifts{Vec<D>::Zero()};
  for (int a = 0; a < D; ++a) {
    if (periodic.length[a] <= 0.0) continue;
    const std::size_t m = shifts.size();
    for (std::size_t k = 0; k < m; ++k)
      for (double sign : {-1.0, 1.0}) {
        Vec<D> s = shifts[k];
        s[a] += sign * periodic.length[a];
        shifts.push_back(s);
      }
  }

  std::vector<std::vector<std::uint32_t>> per_particle(n);
#pragma omp parallel for schedule(dynamic, 256)
  for (std::size_t i = 0; i < n; ++i) {
    std::vector<int> stack;
    for (const Vec<D>& shift : shifts) {
      const Vec<D> q = x[i] + shift;
      stack.assign(1, 0);
      while (!stack.empty()) {
        const Node<D>& node = tree.nodes[stack.back()];
        stack.pop_back();
        const double limit = h[i] + node.h_max;
        if (box_distance_sq<D>(q, node.lo, node.hi) >= limit * limit) continue;
        if (node.left >= 0) {
          stack.push_back(node.left);
          stack.push_back(node.right);
          continue;
        }
        for (std::size_t s = node.begin; s < node.end; ++s) {
          const std::uint32_t j = tree.order[s];
          if (j == i) continue;
          const double support = h[i] + h[j];
          if ((q - x[j]).squaredNorm() < support * support) per_particle[i].push_back(j);
        }
      }
    }
    std::sort(per_particle[i].begin(), per_particle[i].end());
  }
  for (std::size_t i = 0; i < n; ++i) out.offset[i + 1] = out.offset[i] + per_particle[i].size();
  out.index.reserve(out.offset[n]);
  for (const auto& list : per_particle) out.index.insert(out.index.end(), list.begin(), list.end());
  return out;
}

template NeighbourList tree_neighbours<1>(const std::vector<Vec<1>>&, const std::vector<double>&,
                                          const Periodicity<1>&);
template NeighbourList tree_neighbours<2>(const std::vector<Vec<2>>&, const std::vector<double>&,
                                          const Periodicity<2>&);
template NeighbourList tree_neighbours<3>(const std::vector<Vec<3>>&, const std::vector<double>&,
                                          const Periodicity<3>&);

}  // namespace stresswave::sim
