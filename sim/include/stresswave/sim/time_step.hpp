#pragma once
// The largest stable time step (Monaghan 1992): a Courant condition with the artificial
// viscosity's signal speed, dt_cv = min h_i / (c_i + 1.2 (alpha c_i + beta max_j mu_ij)), and
// a force condition dt_f = min sqrt(h_i / |a_i|); the step is cfl x min(dt_cv, dt_f).
#include "stresswave/sim/particles.hpp"

namespace stresswave::sim {

template <int D>
double stable_time_step(const Particles<D>& particles, double cfl, double alpha, double beta);

// The particle whose bound sets that step (for the watchdog's message).
template <int D>
std::size_t time_step_limiter(const Particles<D>& particles, double alpha, double beta);

}  // namespace stresswave::sim
