#include "stresswave/sim/virtual_gauge.hpp"

#include <algorithm>
#include <cmath>

#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

template <int D>
std::optional<double> sample_gauge(const Particles<D>& P, const GaugeSpec& gauge) {
  Vec<D> point;
  for (int a = 0; a < D; ++a) point[a] = gauge.position[a];
  const int component = gauge.quantity == "velocity_x" ? 0
                        : gauge.quantity == "velocity_y" ? 1
                        : gauge.quantity == "velocity_z" ? 2 : -1;
  double weight = 0.0, sum = 0.0;
  for (std::size_t j = 0; j < P.size(); ++j) {
    if (gauge.material && P.material[j] != *gauge.material) continue;
    const double r = (point - P.x[j]).norm();
    if (r >= CubicSpline<D>::support * P.h[j]) continue;
    const double w = P.m[j] / P.rho[j] * CubicSpline<D>::value(r, P.h[j]);
    const double f = gauge.quantity == "pressure"  ? P.p[j]
                     : gauge.quantity == "density" ? P.rho[j]
                     : (component >= 0 && component < D) ? P.v[j][component]
                                                   : 0.0;
    weight += w;
    sum += w * f;
  }
  if (weight <= 0.0) return std::nullopt;
  return sum / weight;
}

std::optional<double> arrival_time(const GaugeTrace& trace, double gate) {
  const auto& v = trace.value;
  if (v.empty()) return std::nullopt;
  const auto departure = [&](std::size_t k) { return std::abs(v[k] - v.front()); };
  double largest = 0.0;
  for (std::size_t k = 0; k < v.size(); ++k) largest = std::max(largest, departure(k));
  if (largest <= 0.0) return std::nullopt;
  std::size_t k = 0;
  while (departure(k) < gate * largest) ++k;
  while (k + 1 < v.size() && departure(k + 1) >= departure(k)) ++k;  // up to the first pulse's peak
  const double half = 0.5 * departure(k);
  std::size_t j = 1;  // (departure(0) is 0, below any half)
  while (departure(j) < half) ++j;
  const double a = departure(j - 1), b = departure(j);
  return trace.time[j - 1] + (half - a) / (b - a) * (trace.time[j] - trace.time[j - 1]);
}

const char* gauge_unit(const std::string& quantity) {
  if (quantity == "pressure") return "Pa";
  if (quantity == "density") return "kg/m3";
  return "m/s";
}

template std::optional<double> sample_gauge<1>(const Particles<1>&, const GaugeSpec&);
template std::optional<double> sample_gauge<2>(const Particles<2>&, const GaugeSpec&);
template std::optional<double> sample_gauge<3>(const Particles<3>&, const GaugeSpec&);

}  // namespace stresswave::sim
