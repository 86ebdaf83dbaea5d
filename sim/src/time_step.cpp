#include "stresswave/sim/time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace stresswave::sim {

template <int D>
double stable_time_step(const Particles<D>& P, double cfl, double alpha, double beta) {
  double dt = std::numeric_limits<double>::infinity();
  const std::size_t n = P.size();
  // Without a branch, so that the loop is vectorised: a zero signal speed or acceleration gives
  // h / 0 = infinity, which the minimum passes over.
#pragma omp parallel for simd reduction(min : dt) schedule(static)
  for (std::size_t i = 0; i < n; ++i) {
    const double signal = P.c[i] + 1.2 * (alpha * P.c[i] + beta * P.max_mu[i]);
    const double own = std::min(P.h[i] / signal, std::sqrt(P.h[i] / P.dv_dt[i].norm()));
    dt = std::min(dt, P.fixed[i] ? std::numeric_limits<double>::infinity() : own);
  }
  return cfl * dt;
}

template double stable_time_step<1>(const Particles<1>&, double, double, double);
template double stable_time_step<2>(const Particles<2>&, double, double, double);
template double stable_time_step<3>(const Particles<3>&, double, double, double);

}  // namespace stresswave::sim
