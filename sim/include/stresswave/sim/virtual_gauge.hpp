#pragma once
// A virtual gauge: a quantity at a fixed point, interpolated from the particles whose kernel
// reaches it with Shepard's normalisation, f(x) = sum V_j f_j W_j / sum V_j W_j (V_j = m_j /
// rho_j), optionally from one material only (a piezo gauge on PMMA sees PMMA, not the air).
#include <optional>

#include "stresswave/sim/particles.hpp"
#include "stresswave/sim/scene.hpp"
#include "stresswave/sim/simulation.hpp"

namespace stresswave::sim {

// The value, or nothing when no particle reaches the point.
template <int D>
std::optional<double> sample_gauge(const Particles<D>& particles, const GaugeSpec& gauge);

// The arrival of the first pulse: the time the trace's departure from its initial value first
// reaches half of the first pulse's peak, interpolated between samples. The first pulse is the
// first departure beyond `gate` of the record's largest one, followed to its first extremum, so
// that later and larger waves (the tension behind it, reflections) do not set its level. Half
// the peak, because the kernel and the viscosity spread a jump about where it is: a front
// smeared symmetrically reaches half its height where the sharp front would stand (the foot
// runs ahead by the smearing's width, which shrinks only as the spacing does). Nothing for a
// trace that never moves.
std::optional<double> arrival_time(const GaugeTrace& trace, double gate = 0.1);

// The unit of a gauge quantity (Pa, kg/m3, m/s).
const char* gauge_unit(const std::string& quantity);

}  // namespace stresswave::sim
