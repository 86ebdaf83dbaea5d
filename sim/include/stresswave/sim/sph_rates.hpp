#pragma once
// The SPH right-hand sides of the Euler equations (the paper's Eq. 10): density, velocity and
// energy rates of every particle from its neighbours, with Monaghan's artificial viscosity.
#include "stresswave/sim/cluster_list.hpp"
#include "stresswave/sim/particles.hpp"
#include "stresswave/sim/scene.hpp"

namespace stresswave::sim {

struct RateSettings {
  PressureGradient pressure_gradient = PressureGradient::eq9;
  Continuity continuity = Continuity::volume;
  EnergyEquation energy = EnergyEquation::compatible;
  double alpha = 1.0;  // Monaghan (1992) viscosity: linear term
  double beta = 2.0;   // quadratic term
};

// Fills dv_dt, drho_dt, de_dt and max_mu of every particle (fixed ones too: their rates are
// what the moving particles push into them, used to account for the boundary's work). With
// in_support (from the density pass on the same state), only those clusters are visited.
template <int D>
void compute_rates(Particles<D>& particles, const ClusterList& clusters, const RateSettings& settings,
                   const Periodicity<D>& periodic, const ClustersInSupport* in_support = nullptr);

}  // namespace stresswave::sim
