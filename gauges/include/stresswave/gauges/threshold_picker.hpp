#pragma once
// Threshold picker: once the trace has run k pre-trigger noise sigmas from its baseline, the
// onset is the foot of its edge: the least-squares line through the edge samples (from the
// last one within 2 sigma of the baseline to as far past the crossing), extrapolated back to
// the baseline, kept between the edge's own length before it and its first sample. An edge the
// line does not resolve (its lead-in off the baseline; docs/equations.md) is a no_pick.
#include "stresswave/gauges/exceedance.hpp"
#include "stresswave/gauges/pick.hpp"
#include "stresswave/gauges/trace.hpp"

namespace stresswave::gauges {

struct ThresholdParams {
  ExceedanceParams detect;  // k (default 5) and hold (default 3 samples)
};

Pick pick_threshold(const Trace& trace, const PickWindow& window, const ThresholdParams& params = {});

}  // namespace stresswave::gauges
