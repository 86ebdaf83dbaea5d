#include "stresswave/sim/axis_mirror.hpp"

#include <algorithm>
#include <numbers>
#include <stdexcept>
#include <type_traits>

#include <fmt/format.h>

#include "stresswave/sim/summation_density.hpp"

namespace stresswave::sim {

namespace {

// The radius a ring's planar mass and hoop term use: y, but not below a tenth of h0, so that a
// ring that reaches the axis keeps a finite planar mass and divergence.
template <int D>
double radius(const Particles<D>& P, std::size_t i) {
  return std::max(P.x[i][1], 0.1 * P.h0[i]);
}

// A symmetric tensor's mirror image in the planes of the mask: the off-diagonal components with
// exactly one mirrored index change sign (a reflection in x_a = 0 is diag(..., -1, ...)).
Vec<6> tensor_image(Vec<6> t, unsigned planes) {
  const auto flipped = [planes](int a) { return (planes >> a & 1u) != 0; };
  if (flipped(0) != flipped(1)) t[Stress::xy] = -t[Stress::xy];
  if (flipped(0) != flipped(2)) t[Stress::xz] = -t[Stress::xz];
  if (flipped(1) != flipped(2)) t[Stress::yz] = -t[Stress::yz];
  return t;
}

// Particle k of P made its own mirror image in the planes of the mask: the components of every
// vector along a mirrored axis change sign, and every symmetric tensor is imaged.
template <int D>
void make_image(Particles<D>& P, std::size_t k, unsigned planes) {
  Particles<D>::for_each_field(P, [&](const FieldInfo&, auto& field) {
    using T = typename std::decay_t<decltype(field)>::value_type;
    if constexpr (std::is_same_v<T, Vec<D>>) {
      for (int a = 0; a < D; ++a)
        if (planes >> a & 1u) field[k][a] = -field[k][a];
    } else if constexpr (std::is_same_v<T, Vec<6>>) {
      field[k] = tensor_image(field[k], planes);
    }
  });
}

}  // namespace

template <int D>
AxisMirror<D>::AxisMirror(Particles<D>& P, std::array<bool, D> planes, bool rings, Continuity continuity)
    : planes_(planes), rings_(rings), ring_mass_(P.m) {
  if (!rings_) return;
  if constexpr (D == 2) {
    terms_.kernel_normaliser = continuity != Continuity::summation;
    normaliser_.resize(P.size());
    for (std::size_t i = 0; i < P.size(); ++i) {
      P.m[i] = ring_mass_[i] / (2.0 * std::numbers::pi * radius(P, i));
      normaliser_[i] = radius(P, i);  // until the first evaluation gives R
    }
  } else {
    throw std::logic_error("rings need a 2D scene");
  }
}

template <int D>
void AxisMirror<D>::reflect(Particles<D>& P) const {
  for (std::size_t i = 0; i < P.size(); ++i) {
    unsigned crossed = 0;
    for (int a = 0; a < D; ++a)
      if (planes_[a] && P.x[i][a] < 0.0) crossed |= 1u << a;
    if (crossed) make_image(P, i, crossed);
  }
}

template <int D>
Particles<D>& AxisMirror<D>::mirror(Particles<D>& P, bool choose_ghosts, double skin) {
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    for (int a = 0; a < D; ++a)
      if (planes_[a] && !(P.x[i][a] >= 0.0))
        throw std::runtime_error(fmt::format("particle {} is beyond the mirror on axis {} ({:.3g} m)", i, a, P.x[i][a]));
    if constexpr (D == 2)
      if (rings_) P.m[i] = ring_mass_[i] / (2.0 * std::numbers::pi * radius(P, i));
  }
  if (choose_ghosts) {
    // A ghost in the planes S is within h_i + h_j of some particle j only while x_a < h_i + h_max
    // on every axis a of S; with the skin, it stays so until the next build. A particle near
    // several planes has a ghost in each non-empty subset of them.
    const double h_max = *std::max_element(P.h.begin(), P.h.end());
    ghosts_.clear();
    for (std::size_t i = 0; i < n; ++i) {
      unsigned near = 0;
      for (int a = 0; a < D; ++a)
        if (planes_[a] && P.x[i][a] < (1.0 + skin) * (P.h[i] + h_max)) near |= 1u << a;
      for (unsigned s = near; s != 0; s = (s - 1) & near) ghosts_.push_back({i, s});
    }
  }
  Particles<D>& M = mirrored_;
  M = P;
  M.resize(n + ghosts_.size());
  Particles<D>::for_each_field(M, [&](const FieldInfo&, auto& field) {
    for (std::size_t g = 0; g < ghosts_.size(); ++g) field[n + g] = field[ghosts_[g].source];
  });
  for (std::size_t g = 0; g < ghosts_.size(); ++g) make_image(M, n + g, ghosts_[g].planes);
  if constexpr (D == 2)
    if (rings_) {
      const std::size_t total = M.size();
      for (auto* f : {&terms_.mass_per_radian, &terms_.radius, &terms_.normaliser}) f->resize(total);
      for (std::size_t k = 0; k < total; ++k) {
        const std::size_t i = k < n ? k : ghosts_[k - n].source;
        terms_.mass_per_radian[k] = ring_mass_[i] / (2.0 * std::numbers::pi);
        terms_.radius[k] = radius(P, i);
        terms_.normaliser[k] = normaliser_[i];
      }
    }
  return M;
}

template <int D>
void AxisMirror<D>::summation_density(Particles<D>& P, const ClusterList& clusters, const Periodicity<D>& periodic,
                                      ClustersInSupport* in_support) {
  const std::size_t n = P.size();
  Particles<D>& M = mirrored_;
  sim::summation_density(M, clusters, periodic, in_support);
  std::copy(M.rho.begin(), M.rho.begin() + n, P.rho.begin());
  for (std::size_t g = 0; g < ghosts_.size(); ++g) M.rho[n + g] = P.rho[ghosts_[g].source];
}

template <int D>
void AxisMirror<D>::take_pressure(Particles<D>& P) const {
  const std::size_t n = P.size();
  std::copy(mirrored_.p.begin(), mirrored_.p.begin() + n, P.p.begin());
  std::copy(mirrored_.c.begin(), mirrored_.c.begin() + n, P.c.begin());
}

template <int D>
void AxisMirror<D>::image_stress(std::size_t n) {
  Particles<D>& M = mirrored_;
  const bool strength = M.stress.size() == M.size();
  for (std::size_t g = 0; g < ghosts_.size(); ++g) {
    const std::size_t i = ghosts_[g].source;
    M.p[n + g] = M.p[i];
    if (strength) M.stress[n + g] = tensor_image(M.stress[i], ghosts_[g].planes);
  }
}

template <int D>
void AxisMirror<D>::take_rates(Particles<D>& P) {
  const std::size_t n = P.size();
  for (std::size_t i = 0; i < n; ++i) {
    P.dv_dt[i] = mirrored_.dv_dt[i];
    P.max_mu[i] = mirrored_.max_mu[i];
    P.neighbour_count[i] = mirrored_.neighbour_count[i];
    P.drho_dt[i] = mirrored_.drho_dt[i];
    P.de_dt[i] = mirrored_.de_dt[i];
    P.dalpha_dt[i] = mirrored_.dalpha_dt[i];
    P.balsara[i] = mirrored_.balsara[i];
    P.stress_rate[i] = mirrored_.stress_rate[i];
  }
  if (rings_) std::copy(terms_.next_normaliser.begin(), terms_.next_normaliser.begin() + n, normaliser_.begin());
}

template <int D>
void AxisMirror<D>::set_normaliser(const std::vector<double>& normaliser) {
  normaliser_ = normaliser;
}

template class AxisMirror<1>;
template class AxisMirror<2>;
template class AxisMirror<3>;

}  // namespace stresswave::sim
