#pragma once
// Cache-friendly particle order: particles that are neighbours in space become neighbours in
// memory, so that a particle's neighbour sums read a few cache lines instead of scattering over
// the whole state. The order follows a Morton (Z-order) curve over cells of about a kernel
// support; the solver applies it once, before the first step.
#include <cstdint>
#include <vector>

#include "stresswave/sim/particles.hpp"

namespace stresswave::sim {

// The permutation: order[k] is the index of the particle that goes to place k.
template <int D>
std::vector<std::uint32_t> morton_order(const std::vector<Vec<D>>& x, double cell_size);

// Rearranges every per-particle field of P into the given order.
template <int D>
void reorder(Particles<D>& P, const std::vector<std::uint32_t>& order);

}  // namespace stresswave::sim
