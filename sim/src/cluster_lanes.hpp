#pragma once
// The second particles of the pair loops, cluster by cluster (cluster_list.hpp): copies of the
// fields the loops read, one contiguous array per field and axis, in the clusters' lanes. An
// empty lane holds a particle far beyond every support, at rest and with no mass: every pair
// with it is zero, so that no lane needs a mask.
#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>
#include <vector>

#include <immintrin.h>

#include "stresswave/sim/cluster_list.hpp"
#include "stresswave/sim/neighbour_list.hpp"
#include "stresswave/sim/vector.hpp"

namespace stresswave::sim {

inline constexpr double far_away = 1e30;  // an empty lane's coordinates

// x_i - x_j on one axis, wrapped (neighbour_list.hpp) only where the pair loop needs it.
template <int D, bool Wrap>
double separation(double x_i, double x_j, double length) {
  return Wrap ? Periodicity<D>::wrap_component(x_i - x_j, length) : x_i - x_j;
}

// The lanes' coordinates and the period, axis by axis as scalars: the compiler does not
// vectorise the lanes over an array indexed by the axis. An axis beyond D repeats the first and
// is never read.
template <int D>
struct LanePositions {
  const double *x0, *x1, *x2;
  double L0, L1, L2;
  LanePositions(const std::vector<double> (&x)[D], const Periodicity<D>& periodic)
      : x0(x[0].data()), x1(x[D > 1 ? 1 : 0].data()), x2(x[D > 2 ? 2 : 0].data()), L0(periodic.length[0]),
        L1(periodic.length[D > 1 ? 1 : 0]), L2(periodic.length[D > 2 ? 2 : 0]) {}
  // d = x_i - x_j of lane j, zero on the axes beyond D.
  template <bool Wrap>
  void separation_from(double x_i0, double x_i1, double x_i2, std::size_t j, double& d0, double& d1, double& d2) const {
    d0 = separation<D, Wrap>(x_i0, x0[j], L0);
    d1 = D < 2 ? 0.0 : separation<D, Wrap>(x_i1, x1[j], L1);
    d2 = D < 3 ? 0.0 : separation<D, Wrap>(x_i2, x2[j], L2);
  }
};

// body(l, j, r) for every lane j of particle i's clusters, l its place in the cluster and r the
// distance |x_i - x_j|, eight lanes at a time (the body inlined into the vector loop).
template <bool Wrap, int D, typename Body>
void for_each_lane(const ClusterList& clusters, std::size_t i, const LanePositions<D>& lanes, double x_i0, double x_i1,
                   double x_i2, const Body& body) {
  constexpr int L = ClusterList::size;
  for (std::size_t s = clusters.offset[i]; s < clusters.offset[i + 1]; ++s) {
    const std::size_t first = static_cast<std::size_t>(L) * clusters.index[s];
#pragma omp simd
    for (int l = 0; l < L; ++l) {
      const std::size_t j = first + l;
      double d0, d1, d2;
      lanes.template separation_from<Wrap>(x_i0, x_i1, x_i2, j, d0, d1, d2);
      body(l, j, std::sqrt(d0 * d0 + d1 * d1 + d2 * d2));
    }
  }
}

// body.template operator()<f1, f2, ...>() with runtime flags as template arguments: a pair loop
// compiled for each case (a wrap or none, one h or many), chosen per particle or per call.
template <bool... Known, typename Body>
void with_flags(const Body& body) {
  body.template operator()<Known...>();
}
template <bool... Known, typename Body, typename... Flags>
void with_flags(const Body& body, bool flag, Flags... rest) {
  if (flag) with_flags<Known..., true>(body, rest...);
  else with_flags<Known..., false>(body, rest...);
}

// Whether some lane's flag is non-zero: with AVX-512 one compare to a mask (a sum over the lanes
// made the density pass half as fast again).
inline bool any_lane(const double (&flags)[ClusterList::size]) {
#if defined(__AVX512F__)
  if constexpr (ClusterList::size == 8)
    return _mm512_cmp_pd_mask(_mm512_loadu_pd(flags), _mm512_setzero_pd(), _CMP_NEQ_UQ) != 0;
#endif
  double sum = 0.0;
  for (int l = 0; l < ClusterList::size; ++l) sum += flags[l];
  return sum != 0.0;
}

// Thread t's share of the particles 0 ... n - 1, whose work is prefix[i + 1] - prefix[i] (the
// length of i's list): one contiguous range each (each core keeps its own part of the lanes in
// its cache), with equal work, not equal counts. (Where a shock has compressed the gas, the
// particles have more neighbours: equal counts left one thread waiting a quarter of a pass.)
template <typename Offset>
std::pair<std::size_t, std::size_t> share_of_work(const std::vector<Offset>& prefix, std::size_t n, int t, int threads) {
  const auto at = [&](int k) {
    const double work = static_cast<double>(prefix[n] - prefix[0]) * k / threads;
    const auto found = std::lower_bound(prefix.begin(), prefix.begin() + static_cast<std::ptrdiff_t>(n),
                                        prefix[0] + static_cast<Offset>(work));
    return static_cast<std::size_t>(found - prefix.begin());
  };
  return {t == 0 ? 0 : at(t), t + 1 == threads ? n : at(t + 1)};
}

// to[lane] = from[the lane's particle], or `empty` in an empty lane.
template <typename T>
void lane_copy(const ClusterList& clusters, const T* from, double empty, std::vector<double>& to) {
  to.resize(clusters.lane.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < to.size(); ++k)
    to[k] = clusters.lane[k] == ClusterList::none ? empty : static_cast<double>(from[clusters.lane[k]]);
}

// One array per axis of a vector field (positions, velocities).
template <int D>
void lane_axes(const ClusterList& clusters, const std::vector<Vec<D>>& from, double empty, std::vector<double> (&to)[D]) {
  for (int a = 0; a < D; ++a) to[a].resize(clusters.lane.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < clusters.lane.size(); ++k)
    for (int a = 0; a < D; ++a) to[a][k] = clusters.lane[k] == ClusterList::none ? empty : from[clusters.lane[k]][a];
}

// One component of a fixed-size vector field (the stress tensor's), 0 in an empty lane.
template <int N>
void lane_component(const ClusterList& clusters, const std::vector<Eigen::Matrix<double, N, 1>>& from, int component,
                    std::vector<double>& to) {
  to.resize(clusters.lane.size());
#pragma omp parallel for schedule(static)
  for (std::size_t k = 0; k < to.size(); ++k)
    to[k] = clusters.lane[k] == ClusterList::none ? 0.0 : from[clusters.lane[k]][component];
}

}  // namespace stresswave::sim
