// The arrival read from a virtual gauge's trace (sim/src/virtual_gauge.cpp): the half-rise of
// the first pulse, on traces whose answer is known in closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <functional>

#include "stresswave/sim/virtual_gauge.hpp"

using namespace stresswave;

namespace {

sim::GaugeTrace sampled(const std::function<double(double)>& f, double t_end, double dt) {
  sim::GaugeTrace trace;
  for (double t = 0.0; t <= t_end; t += dt) trace.time.push_back(t), trace.value.push_back(f(t));
  return trace;
}

double gaussian(double t, double centre, double width) { return std::exp(-0.5 * std::pow((t - centre) / width, 2)); }

}  // namespace

TEST(GaugeArrival, ASmearedStepArrivesWhereTheSharpStepStands) {
  // a jump of 2 at t = 5 smeared by an error function of width 0.4, on a baseline of 3
  const auto trace = sampled([](double t) { return 3.0 + 1.0 + std::erf((t - 5.0) / 0.4); }, 10.0, 0.01);
  EXPECT_NEAR(*sim::arrival_time(trace), 5.0, 1e-4);
}

TEST(GaugeArrival, TheFirstPulseSetsTheLevelNotTheLargerWaveBehindIt) {
  // a compression of 1 peaking at t = 10 (width 1), then a tension three times as deep at 14:
  // half of the first peak is reached at 10 - sqrt(2 ln 2)
  const auto trace = sampled([](double t) { return gaussian(t, 10.0, 1.0) - 3.0 * gaussian(t, 14.0, 0.7); }, 20.0, 0.01);
  EXPECT_NEAR(*sim::arrival_time(trace), 10.0 - std::sqrt(2.0 * std::log(2.0)), 1e-4);
}

TEST(GaugeArrival, ATensionFirstIsAPulseToo) {
  const auto trace = sampled([](double t) { return -2.0 * gaussian(t, 6.0, 0.5) + 1.5 * gaussian(t, 9.0, 0.5); }, 12.0, 0.01);
  EXPECT_NEAR(*sim::arrival_time(trace), 6.0 - 0.5 * std::sqrt(2.0 * std::log(2.0)), 1e-4);
}

TEST(GaugeArrival, ATraceThatNeverMovesHasNoArrival) {
  EXPECT_FALSE(sim::arrival_time(sampled([](double) { return 101325.0; }, 1.0, 0.1)));
  EXPECT_FALSE(sim::arrival_time(sim::GaugeTrace{}));
}
