// Cell-list neighbour search with variable smoothing lengths.
//
// Cells have the side 2 h of the median particle, each cell remembers the largest h of its
// particles, and particle i visits a cell only if the cell's box comes
// closer than h_i + h_max(cell): exact for r < h_i + h_j, and cheap where h varies a lot.
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>

#include <omp.h>

#include "stresswave/sim/neighbour_list.hpp"

namespace stresswave::sim {

namespace {

template <int D>
struct CellGrid {
  Vec<D> lower;
  Vec<D> size;  // per axis: a periodic axis holds a whole number of cells
  std::array<long, D> count{};
  std::vector<std::size_t> start;  // particles of cell k: order[start[k] .. start[k + 1])
  std::vector<std::uint32_t> order;
  std::vector<double> h_max;

  long flat(const std::array<long, D>& c) const {
    long k = 0;
    for (int a = D - 1; a >= 0; --a) k = k * count[a] + c[a];
    return k;
  }
  std::array<long, D> cell_of(const Vec<D>& x) const {
    std::array<long, D> c;
    for (int a = 0; a < D; ++a)
      c[a] = std::clamp(static_cast<long>(std::floor((x[a] - lower[a]) / size[a])), 0L, count[a] - 1);
    return c;
  }
};

// What a build needs besides its result, kept between builds: fresh allocations of this size
// cost a page fault per page, which measured as much as the search itself.
template <int D>
struct Workspace {
  CellGrid<D> grid;
  std::vector<long> cell_of_particle;
  std::vector<std::size_t> counts;
  std::vector<std::vector<std::uint32_t>> block_index;  // per thread
  std::vector<std::size_t> block_begin;
  std::vector<double> sorted_h;
};

template <int D>
void build_grid(const std::vector<Vec<D>>& x, const std::vector<double>& h, const Periodicity<D>& periodic,
                Workspace<D>& work) {
  const std::size_t n = x.size();
  CellGrid<D>& grid = work.grid;
  Vec<D> lo = Vec<D>::Constant(std::numeric_limits<double>::max());
  Vec<D> hi = Vec<D>::Constant(std::numeric_limits<double>::lowest());
  double h_max = 0.0;
  for (std::size_t i = 0; i < n; ++i) {
    lo = lo.cwiseMin(x[i]);
    hi = hi.cwiseMax(x[i]);
    h_max = std::max(h_max, h[i]);
  }
  // Side 2 h of the median particle (a cell list of the clusters' boxes visits 9 cells a box
  // instead of 25 with 2 h_min: the build 12 % faster), never so small that there are many more
  // cells than particles; the cells' own largest h keeps particles of small h from visiting far
  // cells.
  Vec<D> extent = (hi - lo).cwiseMax(1e-300);
  double volume = 1.0;
  for (int a = 0; a < D; ++a) volume *= extent[a];
  std::vector<double>& middle = work.sorted_h;  // (for the median h)
  middle.assign(h.begin(), h.end());
  std::nth_element(middle.begin(), middle.begin() + static_cast<std::ptrdiff_t>(n / 2), middle.end());
  const double side = std::max(2.0 * middle[n / 2], std::pow(volume / (4.0 * static_cast<double>(n)), 1.0 / D));
  grid.lower = lo;
  for (int a = 0; a < D; ++a) {
    if (periodic.length[a] > 0.0) {
      // Periodic axes: the grid spans exactly one period so that cells wrap around, with
      // cells small enough that a search of reach 2 h_max visits each wrapped cell once.
      const double L = periodic.length[a];
      long count = std::max(1L, static_cast<long>(std::floor(L / side)));
      while (L > 4.0 * h_max && static_cast<double>((count - 1) / 2) * (L / static_cast<double>(count)) < 2.0 * h_max)
        ++count;
      grid.count[a] = count;
      grid.size[a] = L / static_cast<double>(count);
    } else {
      grid.count[a] = std::max(1L, static_cast<long>(std::floor(extent[a] / side)) + 1);
      grid.size[a] = side;
    }
  }
  long cells = 1;
  for (int a = 0; a < D; ++a) cells *= grid.count[a];
  std::vector<long>& cell_of_particle = work.cell_of_particle;
  std::vector<std::size_t>& counts = work.counts;
  cell_of_particle.resize(n);
  counts.assign(cells + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    cell_of_particle[i] = grid.flat(grid.cell_of(x[i]));
    ++counts[cell_of_particle[i] + 1];
  }
  for (long k = 0; k < cells; ++k) counts[k + 1] += counts[k];
  grid.start = counts;
  grid.order.resize(n);
  grid.h_max.assign(cells, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    const long k = cell_of_particle[i];
    grid.order[counts[k]++] = static_cast<std::uint32_t>(i);
    grid.h_max[k] = std::max(grid.h_max[k], h[i]);
  }
}

}  // namespace

template <int D>
void cell_list_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                          const Periodicity<D>& periodic, NeighbourList& out) {
  const std::size_t n = x.size();
  out.offset.assign(n + 1, 0);
  out.index.clear();
  if (n == 0) return;
  // Bound to a reference here: inside the parallel region the thread_local name would be each
  // worker's own copy.
  thread_local Workspace<D> kept;
  Workspace<D>& work = kept;
  build_grid(x, h, periodic, work);
  const CellGrid<D>& grid = work.grid;
  const double h_max_all = *std::max_element(h.begin(), h.end());
  for (int a = 0; a < D; ++a)
    if (periodic.length[a] > 0.0 && (grid.count[a] - 1) / 2 * grid.size[a] < 2.0 * h_max_all)
      throw std::runtime_error("a periodic axis is shorter than two kernel supports");

  // Each thread handles one contiguous block of particles; blocks are joined in order, so
  // the list is the same for any thread count.
  std::vector<std::vector<std::uint32_t>>& block_index = work.block_index;
  std::vector<std::size_t>& block_begin = work.block_begin;
#pragma omp parallel
  {
    const int threads = omp_get_num_threads(), tid = omp_get_thread_num();
#pragma omp single
    {
      block_index.resize(threads);
      block_begin.resize(threads + 1);
      for (int t = 0; t <= threads; ++t) block_begin[t] = n * t / threads;
    }
    std::vector<std::uint32_t>& local = block_index[tid];
    local.clear();
    local.reserve((block_begin[tid + 1] - block_begin[tid]) * 40);
    for (std::size_t i = block_begin[tid]; i < block_begin[tid + 1]; ++i) {
      const double reach = h[i] + h_max_all;
      const auto home = grid.cell_of(x[i]);
      std::array<long, D> lo_c, hi_c;
      for (int a = 0; a < D; ++a) {
        long r = static_cast<long>(std::ceil(reach / grid.size[a]));
        if (periodic.length[a] > 0.0) {
          r = std::min(r, (grid.count[a] - 1) / 2);
          lo_c[a] = home[a] - r;
          hi_c[a] = home[a] + r;
        } else {
          lo_c[a] = std::max(0L, home[a] - r);
          hi_c[a] = std::min(grid.count[a] - 1, home[a] + r);
        }
      }
      std::array<long, D> c = lo_c;
      while (true) {
        // The visited cell, wrapped onto the grid, and its nearest point to x_i.
        std::array<long, D> wrapped = c;
        double dist2 = 0.0;
        for (int a = 0; a < D; ++a) {
          if (periodic.length[a] > 0.0) wrapped[a] = ((c[a] % grid.count[a]) + grid.count[a]) % grid.count[a];
          const double cell_lo = grid.lower[a] + c[a] * grid.size[a];
          const double gap = std::max({0.0, cell_lo - x[i][a], x[i][a] - (cell_lo + grid.size[a])});
          dist2 += gap * gap;
        }
        const long k = grid.flat(wrapped);
        const double limit = h[i] + grid.h_max[k];
        if (grid.start[k + 1] > grid.start[k] && dist2 < limit * limit) {
          // Every candidate written, the next one over it unless it is a neighbour: no branch
          // (about half the candidates are neighbours, a branch on it mispredicted half the time).
          std::size_t kept = local.size();
          local.resize(kept + grid.start[k + 1] - grid.start[k]);
          for (std::size_t s = grid.start[k]; s < grid.start[k + 1]; ++s) {
            const std::uint32_t j = grid.order[s];
            const Vec<D> dx = periodic.wrap(x[i] - x[j]);
            const double support = h[i] + h[j];
            local[kept] = j;
            kept += static_cast<std::size_t>((j != i) & (dx.squaredNorm() < support * support));
          }
          local.resize(kept);
        }
        int a = 0;
        for (; a < D; ++a) {
          if (++c[a] <= hi_c[a]) break;
          c[a] = lo_c[a];
        }
        if (a == D) break;
      }
      out.offset[i + 1] = local.size();  // block-local for now
    }
  }
  // Join the blocks: make offsets global and concatenate.
  std::size_t total = 0;
  for (std::size_t t = 0; t + 1 < block_begin.size(); ++t) {
    for (std::size_t i = block_begin[t]; i < block_begin[t + 1]; ++i) out.offset[i + 1] += total;
    total += block_index[t].size();
  }
  out.index.reserve(total);
  for (auto& block : block_index) out.index.insert(out.index.end(), block.begin(), block.end());
}

template <int D>
NeighbourList cell_list_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                   const Periodicity<D>& periodic) {
  NeighbourList out;
  cell_list_neighbours(x, h, periodic, out);
  return out;
}

template <int D>
NeighbourList brute_force_neighbours(const std::vector<Vec<D>>& x, const std::vector<double>& h,
                                     const Periodicity<D>& periodic) {
  NeighbourList out;
  out.offset.assign(x.size() + 1, 0);
  for (std::size_t i = 0; i < x.size(); ++i) {
    for (std::size_t j = 0; j < x.size(); ++j) {
      if (j == i) continue;
      const double support = h[i] + h[j];
      if (periodic.wrap(x[i] - x[j]).squaredNorm() < support * support)
        out.index.push_back(static_cast<std::uint32_t>(j));
    }
    out.offset[i + 1] = out.index.size();
  }
  return out;
}

#define STRESSWAVE_INSTANTIATE(D)                                                               \
  template NeighbourList cell_list_neighbours<D>(const std::vector<Vec<D>>&, const std::vector<double>&, \
                                                 const Periodicity<D>&);                               \
  template void cell_list_neighbours<D>(const std::vector<Vec<D>>&, const std::vector<double>&,          \
                                        const Periodicity<D>&, NeighbourList&);                         \
  template NeighbourList brute_force_neighbours<D>(const std::vector<Vec<D>>&, const std::vector<double>&, \
                                                   const Periodicity<D>&);
STRESSWAVE_INSTANTIATE(1)
STRESSWAVE_INSTANTIATE(2)
STRESSWAVE_INSTANTIATE(3)

}  // namespace stresswave::sim
