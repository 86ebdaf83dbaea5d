#include "edge_line.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

#include <fmt/format.h>
#include <gsl/gsl_fit.h>

namespace stresswave::gauges::detail {

namespace {

// The line through the samples after `b` (the last within 2 sigma) to as far past the exceedance.
EdgeLine line_after(const Trace& trace, const SearchRange& range, std::size_t hit, std::size_t b, double sign) {
  EdgeLine e;
  e.sign = sign;
  auto off = [&](std::size_t i) { return e.sign * (trace.value[i] - range.noise.level); };
  e.before = b;
  e.last = std::min(range.end - 1, std::max(hit + (hit - b), b + 3));
  std::vector<double> t, x;
  for (std::size_t i = b + 1; i <= e.last; ++i) t.push_back(trace.time(i) - trace.time(b)), x.push_back(off(i));
  double c0, c1, cov00, cov01, cov11, sumsq;
  gsl_fit_linear(t.data(), 1, x.data(), 1, t.size(), &c0, &c1, &cov00, &cov01, &cov11, &sumsq);
  e.slope = c1;
  if (!(c1 > 0.0)) return e;
  e.length_s = trace.time(hit) - trace.time(b);
  e.foot_at_bound = -c0 / c1 < -e.length_s;
  const double foot = std::clamp(-c0 / c1, -e.length_s, trace.dt_s);
  e.foot_s = trace.time(b) + foot;
  e.fit_variance_s2 =
      t.size() > 2 ? std::max(0.0, cov00 + 2.0 * foot * cov01 + foot * foot * cov11) / (c1 * c1) : 0.0;
  return e;
}

}  // namespace

std::optional<EdgeLine> fit_edge(const Trace& trace, const SearchRange& range, std::size_t hit) {
  const double sign = trace.value[hit] > range.noise.level ? 1.0 : -1.0;
  std::size_t b = hit;
  while (b > range.begin && sign * (trace.value[b] - range.noise.level) > 2.0 * range.noise.sigma) --b;
  if (sign * (trace.value[b] - range.noise.level) > 2.0 * range.noise.sigma) return std::nullopt;
  return line_after(trace, range, hit, b, sign);
}

std::optional<double> lead_in_excess(const Trace& trace, const PickWindow& window, const SearchRange& range,
                                     const EdgeLine& edge) {
  const std::size_t a = trace.index_at(window.noise_begin_s), b = std::max(a, trace.index_at(window.noise_end_s));
  const std::size_t n = std::min((b - a) / 4, std::max<std::size_t>(16, edge.last - edge.before));
  const std::size_t foot = edge.slope > 0.0 ? trace.index_at(edge.foot_s) : edge.before + 1;
  if (n < 16 || foot < n) return std::nullopt;
  std::vector<double> sum(b - a + 1, 0.0);  // prefix sums of the noise window less the baseline
  for (std::size_t i = a; i < b; ++i) sum[i - a + 1] = sum[i - a] + trace.value[i] - range.noise.level;
  double square = 0.0;
  for (std::size_t i = n; i <= b - a; ++i) square += std::pow((sum[i] - sum[i - n]) / static_cast<double>(n), 2);
  const double spread = std::sqrt(square / static_cast<double>(b - a - n + 1));
  if (!(spread > 0.0)) return std::nullopt;
  double lead = 0.0;
  for (std::size_t i = foot - n; i < foot; ++i) lead += edge.sign * (trace.value[i] - range.noise.level);
  return lead / static_cast<double>(n) / spread;
}

std::optional<std::string> unresolved_edge(const Trace& trace, const PickWindow& window, const SearchRange& range,
                                           const EdgeLine& edge, std::size_t hit) {
  if (!(edge.slope > 0.0) && hit != edge.before + 1)
    return fmt::format("the edge is not resolved: the {} samples between the 2-sigma band and the exceedance hold "
                       "no rising line", hit - edge.before - 1);
  if (const auto lead = lead_in_excess(trace, window, range, edge); lead && *lead > kLeadInLimit)
    return fmt::format("the edge is not resolved: the samples before its foot stand {:.1f} standard errors off "
                       "the baseline", *lead);
  return std::nullopt;
}

}  // namespace stresswave::gauges::detail
