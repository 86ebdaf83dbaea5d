#pragma once
// The synthetic records of the uncertainty-coverage study and its test: a known onset at
// 26.5 us plus a random part of a sample, 10 ns sampling, noise window -10..0 us, search from
// 0; trial k cycles through rise times of 0.2, 1 and 3 us (a stress pulse; the pin's step falls
// in 20 ns), with and without a 3.3 MHz EMI pick-up of one noise sigma, with and without an
// 8-bit digitiser over 1.25 times the signal.
#include <cmath>
#include <cstdint>
#include <utility>
#include <vector>

#include "stresswave/gauges/picker.hpp"
#include "synthetic_signals.hpp"

namespace stresswave::gauges::test {

constexpr double kCoverageDt = 1e-8, kCoverageOnset = 26.5e-6;

inline PickWindow coverage_window() {
  PickWindow window;
  window.noise_begin_s = -10e-6;
  window.noise_end_s = 0.0;
  window.search_begin_s = 0.0;
  return window;
}

// Trial k's true onset.
inline double coverage_truth(int k) {
  Noise u(1000 + static_cast<uint64_t>(k));
  return kCoverageOnset + kCoverageDt * (0.5 + 0.5 * u());
}

// Trial k's record at `snr` (signal height over the white noise sigma) with its onset at `truth`.
inline Trace coverage_record(PickMethod m, double snr, int k, double truth) {
  const double rises[] = {0.2e-6, 1e-6, 3e-6};
  Trace t = empty_record(-10e-6, kCoverageDt, 6000);
  if (m == PickMethod::step) add_step(t, truth, 0.0, -1.0, 2e-8);
  else add_stress_pulse(t, truth, 1.0, rises[k % 3]);
  add_noise(t, 1.0 / snr, 7 + static_cast<uint64_t>(k));
  if ((k / 3) % 2 == 1)  // EMI: a 3.3 MHz pick-up of one noise sigma, all through the record
    for (std::size_t i = 0; i < t.size(); ++i) t.value[i] += std::sin(2.0 * M_PI * 3.3e6 * t.time(i) + k) / snr;
  if ((k / 6) % 2 == 1) {  // an 8-bit digitiser over +-1.25 of the signal
    const double step = 2.5 / 256.0;
    for (double& v : t.value) v = step * std::round(v / step);
  }
  return t;
}

// The least count k with P(X < k) <= chance and the greatest with P(X > k) <= chance, X binomial
// (n, p): the range a right sigma's count of covered picks falls outside with a chance of at most
// 2 chance.
inline std::pair<int, int> binomial_bounds(int n, double p, double chance) {
  std::vector<double> pmf(n + 1);
  for (int k = 0; k <= n; ++k)
    pmf[k] = std::exp(std::lgamma(n + 1.0) - std::lgamma(k + 1.0) - std::lgamma(n - k + 1.0) + k * std::log(p) +
                      (n - k) * std::log1p(-p));
  int low = 0, high = n;
  for (double below = 0.0; below + pmf[low] <= chance; ++low) below += pmf[low];
  for (double above = 0.0; above + pmf[high] <= chance; --high) above += pmf[high];
  return {low, high};
}

}  // namespace stresswave::gauges::test
