#pragma once
// Mirrors at coordinate planes x_a = 0: the axis of an axisymmetric scene, or symmetry planes
// of a planar (1D, 2D or 3D) one (domain.mirror, domain.mirror_y).
//
// Axisymmetric SPH on the meridian plane (x the axis, y the radius), with ring masses as in
// García-Senz, Relaño, Cabezón and Bravo (2009, MNRAS 392, 346); the equations, and how they
// conserve energy, are in docs/equations.md ("Axisymmetric"):
//  - a particle is a ring of mass M_i; the density sum uses the planar mass mu_i = M_i /
//    (2 pi r_i), r_i = max(y_i, h0_i / 10), so that it estimates the density as in planar 2D;
//  - the axis is a mirror: particles within a kernel reach of it get ghosts at (x, -y) with
//    v_y reversed, which complete the kernel sums and keep the radial flux through the axis 0;
//  - the rates (sph_rates.hpp) take the pairs with the ring masses per radian, the hoop terms
//    and the axis normaliser R_i, which this class keeps from one evaluation to the next;
//  - the kernel gradient vanishes at zero distance, so a particle and its own ghost do not
//    repel as it reaches the axis: a particle that crosses the axis is reflected (the mirror
//    image of its ghost crossing the other way).
// A planar symmetry plane is the same mirror with plain masses and no hoop terms. Where two or
// three planes meet, a particle near all of them has a ghost in each plane and in each pair and
// triple of them (the images of its images), so that the sums at an edge or corner are whole.
// A ghost is its source's mirror image: every field copied, the vectors' components along the
// mirrored axes and the stress tensors' off-diagonal components with one mirrored index negated
// (docs/equations.md, "Symmetry planes").
#include <array>
#include <vector>

#include "stresswave/sim/cluster_list.hpp"
#include "stresswave/sim/neighbour_list.hpp"
#include "stresswave/sim/particles.hpp"
#include "stresswave/sim/scene.hpp"
#include "stresswave/sim/sph_rates.hpp"

namespace stresswave::sim {

template <int D>
class AxisMirror {
 public:
  // planes[a]: a mirror at x_a = 0, the particles on its side x_a >= 0. rings (D = 2, a mirror
  // at y = 0): the particles are rings (axisymmetric); their masses are taken from
  // `particles.m` and the planar masses are left there. The continuity form chooses the
  // near-axis closure (RingTerms::kernel_normaliser).
  AxisMirror(Particles<D>& particles, std::array<bool, D> planes, bool rings, Continuity continuity);

  const std::vector<double>& mass() const { return ring_mass_; }
  bool mirrors(int axis) const { return planes_[axis]; }

  // Particles that crossed a plane in a drift, replaced by their mirror images.
  void reflect(Particles<D>& particles) const;
  // (Rings: mu_i = M_i / (2 pi y_i).) Then the particles with their mirror ghosts appended: the
  // set the neighbour search and the SPH sums run on. The ghosts' particles are chosen anew when
  // choose_ghosts (at a neighbour-list build with that skin), else kept.
  Particles<D>& mirror(Particles<D>& particles, bool choose_ghosts, double skin);
  // Density by summation on the mirrored set with the planar masses, rho_i = sum_j mu_j W_ij,
  // given to the particles and their ghosts. (The ring-mass form sum_j M_j W_ij / (2 pi y_i)
  // overestimates rho by up to 2.7x in the first rows off the axis, where |y_j| of the ghosts
  // does not average to y_i; the planar-mass form keeps a uniform lattice uniform.)
  void summation_density(Particles<D>& particles, const ClusterList& clusters, const Periodicity<D>& periodic,
                         ClustersInSupport* in_support);
  // After the EOS on the mirrored set: pressure and sound speed back to the particles.
  void take_pressure(Particles<D>& particles) const;
  // The pressure and stress of the first n members of the mirrored set (the particles), changed
  // after the EOS (stress_deconvolution.hpp), given to their ghosts again as mirror images.
  void image_stress(std::size_t n);
  // The ring terms of the mirrored set for the rates (rings only; else null).
  RingTerms* ring_terms() { return rings_ ? &terms_ : nullptr; }
  // After the rates on the mirrored set: the particles' rates, and the normaliser R for the next.
  void take_rates(Particles<D>& particles);
  // R_i of the particles, which the next evaluation divides by (rings only; else empty): the
  // state a checkpoint keeps, and sets again on resuming (one value a particle).
  const std::vector<double>& normaliser() const { return normaliser_; }
  void set_normaliser(const std::vector<double>& normaliser);

 private:
  struct Ghost {
    std::size_t source;
    unsigned planes;  // bit a: reflected in the plane x_a = 0
  };
  std::array<bool, D> planes_;
  bool rings_;
  std::vector<double> ring_mass_;  // the particles' masses (rings when rings_)
  std::vector<Ghost> ghosts_;
  Particles<D> mirrored_;
  std::vector<double> normaliser_;  // R_i of the particles (rings only)
  RingTerms terms_;
};

}  // namespace stresswave::sim
