// Pickers on synthetic records with known onsets (over seeds and SNRs), on pure noise, on the
// firing-pulse (EMI) case, and on a real record's edge.
#include <cmath>
#include <string>

#include <gtest/gtest.h>

#include "stresswave/gauges/baseline.hpp"
#include "stresswave/gauges/picker.hpp"
#include "stresswave/gauges/trace_reader.hpp"
#include "synthetic_signals.hpp"
#include "test_data.hpp"

namespace stresswave::gauges {
namespace {

constexpr double kDt = 1e-8, kOnset = 26.5e-6 + 3.7e-9;  // off the sample grid

PickWindow quiet_then_search() {
  PickWindow w;
  w.noise_begin_s = -10e-6;
  w.noise_end_s = 0.0;
  w.search_begin_s = 0.0;
  return w;
}

Trace pulse(double snr, uint64_t seed) {
  Trace t = test::empty_record(-10e-6, kDt, 6000);
  test::add_stress_pulse(t, kOnset, 1.0, 1e-6);
  test::add_noise(t, 1.0 / snr, seed);
  return t;
}

Trace pin_step(double snr, uint64_t seed) {
  Trace t = test::empty_record(-10e-6, kDt, 6000);
  test::add_step(t, kOnset, 5.0, 0.3, 2e-8);
  test::add_noise(t, 4.7 / snr, seed);
  return t;
}

struct Case {
  PickMethod method;
  double snr;
  double max_error_s;  // every seed's error must stay under this ...
  double coverage;     // ... and at least this fraction within 2 stated uncertainties
};

class PickerOnKnownOnsets : public ::testing::TestWithParam<Case> {};

TEST_P(PickerOnKnownOnsets, ErrorAndStatedUncertainty) {
  const Case c = GetParam();
  int covered = 0, picks = 0;
  const int seeds = 40;
  for (int seed = 0; seed < seeds; ++seed) {
    const Trace t = c.method == PickMethod::step ? pin_step(c.snr, 100 + seed) : pulse(c.snr, 100 + seed);
    const Pick p = pick_onset(c.method, t, quiet_then_search(), {});
    if (!p.ok()) {  // an edge the picker does not resolve (docs/equations.md)
      EXPECT_NE(p.reason.find("not resolved"), std::string::npos) << "seed " << seed << ": " << p.reason;
      continue;
    }
    ++picks;
    EXPECT_EQ(p.method, method_name(c.method));
    const double error = p.onset_s - kOnset;
    EXPECT_LT(std::abs(error), c.max_error_s) << "seed " << seed;
    EXPECT_GT(p.uncertainty_s, 0.0);
    covered += std::abs(error) <= 2.0 * p.uncertainty_s;
  }
  EXPECT_GE(picks, seeds - seeds / 10);
  EXPECT_GE(covered, c.coverage * picks);
}

// Error bounds from the study in data/traces/README.md (pick error against SNR). A right sigma
// covers the error at 2 sigma in 95.4 % of picks: at least 34 of 40 but for a chance of 0.2 %.
INSTANTIATE_TEST_SUITE_P(
    SyntheticPulses, PickerOnKnownOnsets,
    ::testing::Values(Case{PickMethod::threshold, 10, 300e-9, 0.85}, Case{PickMethod::threshold, 50, 60e-9, 0.85},
                      Case{PickMethod::threshold, 1000, 8e-9, 0.85}, Case{PickMethod::aic, 10, 200e-9, 0.85},
                      Case{PickMethod::aic, 50, 50e-9, 0.85}, Case{PickMethod::aic, 1000, 8e-9, 0.85},
                      Case{PickMethod::sta_lta, 20, 200e-9, 0.85}, Case{PickMethod::sta_lta, 100, 60e-9, 0.85},
                      Case{PickMethod::step, 20, 30e-9, 0.85}, Case{PickMethod::step, 1000, 8e-9, 0.85}),
    [](const ::testing::TestParamInfo<Case>& info) {
      return method_name(info.param.method) + "_snr" + std::to_string(static_cast<int>(info.param.snr));
    });

TEST(Pickers, PureNoiseIsNoPickForEveryMethod) {
  for (int seed = 0; seed < 50; ++seed) {
    Trace t = test::empty_record(-10e-6, kDt, 6000);
    test::add_noise(t, 1.0, 500 + seed);
    for (PickMethod m : {PickMethod::threshold, PickMethod::sta_lta, PickMethod::aic, PickMethod::step}) {
      const Pick p = pick_onset(m, t, quiet_then_search(), {});
      EXPECT_FALSE(p.ok()) << method_name(m) << " seed " << seed << " picked " << p.onset_s;
      EXPECT_FALSE(p.reason.empty());
      EXPECT_TRUE(std::isnan(p.onset_s));
    }
  }
}

TEST(Pickers, PulseUnderTheNoiseIsNoPick) {
  for (int seed = 0; seed < 20; ++seed) {
    const Trace t = pulse(2.0, 900 + seed);
    for (PickMethod m : {PickMethod::threshold, PickMethod::sta_lta, PickMethod::aic})
      EXPECT_FALSE(pick_onset(m, t, quiet_then_search(), {}).ok()) << method_name(m) << " seed " << seed;
  }
}

TEST(Pickers, TooShortWindowsAreNoPickWithAReason) {
  const Trace t = pulse(50, 1);
  PickWindow w = quiet_then_search();
  w.noise_begin_s = -0.05e-6;  // 5 samples of noise
  const Pick p = pick_threshold(t, w);
  EXPECT_FALSE(p.ok());
  EXPECT_NE(p.reason.find("noise window holds 5 samples"), std::string::npos) << p.reason;
}

// The firing pulse at t = 0 rings on the piezo line far above the noise: searched from the
// trigger it is what every amplitude picker finds; searched from the initiation plus the
// shortest travel time (85 mm at 10 km/s: 8.5 us) the arrival is found.
TEST(Pickers, FiringPulseIsNotTakenForTheArrival) {
  Trace t = test::empty_record(-20e-6, kDt, 10000);
  test::add_burst(t, 0.0, 0.4, 8e6, 0.4e-6);
  test::add_stress_pulse(t, kOnset, 0.25, 1e-6);
  test::add_noise(t, 0.005, 77);
  PickWindow naive;
  naive.noise_begin_s = -20e-6;
  naive.noise_end_s = 0.0;
  naive.search_begin_s = 0.0;
  PickWindow after_travel = naive;
  after_travel.search_begin_s = 0.085 / 10000.0;
  after_travel.noise_end_s = after_travel.search_begin_s;  // the burst inside: the MAD ignores it
  for (PickMethod m : {PickMethod::threshold, PickMethod::sta_lta, PickMethod::aic}) {
    const Pick wrong = pick_onset(m, t, naive, {});
    ASSERT_TRUE(wrong.ok());
    EXPECT_LT(wrong.onset_s, 0.5e-6) << method_name(m);  // the burst
    const Pick right = pick_onset(m, t, after_travel, {});
    ASSERT_TRUE(right.ok()) << right.reason;
    EXPECT_NEAR(right.onset_s, kOnset, std::max(3.0 * right.uncertainty_s, 30e-9)) << method_name(m);
  }
}

TEST(Pickers, SpreadBetweenPickersWidensTheUncertainty) {
  Pick a, b, c;
  a.status = b.status = c.status = PickStatus::ok;
  a.onset_s = 1.0e-6, b.onset_s = 1.2e-6, c.onset_s = 1.4e-6;
  a.uncertainty_s = 0.1e-6;
  const Pick combined = with_picker_spread(a, {a, b, c, no_pick("aic", "none")});
  // Sample standard deviation of 1.0, 1.2, 1.4 us is 0.2 us; hypot(0.1, 0.2) us.
  EXPECT_NEAR(combined.uncertainty_s, std::hypot(0.1e-6, 0.2e-6), 1e-15);
  EXPECT_DOUBLE_EQ(combined.onset_s, 1.0e-6);
  EXPECT_DOUBLE_EQ(with_picker_spread(a, {a}).uncertainty_s, 0.1e-6);
}

// A real record: agilent_1.bin (Keysight DSO-X 1102G) rises from -2.0 V to 1.8 V; the samples
// (0.5 us apart) read -2.05 V at index 997 and -1.849 V at 998, where the edge leaves the
// low level.
TEST(Pickers, StepFindsTheEdgeOfARealRecord) {
  TraceRequest r;
  r.path = test::trace_file("rigolwfm/agilent_1.bin");
  const Trace t = read_trace(r);
  ASSERT_NEAR(t.value[997], -2.05, 0.01);
  ASSERT_NEAR(t.value[998], -1.849, 0.01);
  PickWindow w;
  w.search_begin_s = t.time(980);
  w.search_end_s = t.time(1015);
  const Pick p = pick_step(t, w);
  ASSERT_TRUE(p.ok()) << p.reason;
  EXPECT_GT(p.onset_s, t.time(997));
  EXPECT_LT(p.onset_s, t.time(998));
  EXPECT_GT(p.snr, 30.0);
}

// The pin's fall (20 ns, sampled every 10 ns) at SNR 1000, starting at three places within a
// sample interval: the ramp fit finds each start to a fiftieth of a sample, where a pick bound
// to the sample grid is off by up to half a sample.
TEST(Pickers, StepOnsetIsNotBoundToTheSampleGrid) {
  for (const double phase : {0.1, 0.37, 0.8}) {
    const double truth = 26.5e-6 + phase * kDt;
    Trace t = test::empty_record(-10e-6, kDt, 6000);
    test::add_step(t, truth, 5.0, 0.3, 2e-8);
    test::add_noise(t, 4.7 / 1000.0, 11);
    const Pick p = pick_onset(PickMethod::step, t, quiet_then_search(), {});
    ASSERT_TRUE(p.ok()) << p.reason;
    EXPECT_NEAR(p.onset_s, truth, 0.02 * kDt) << "phase " << phase;
    EXPECT_LE(std::abs(p.onset_s - truth), 3.0 * p.uncertainty_s) << "phase " << phase;
  }
}

// White noise of sigma 0.01 on an 8-bit digitiser's steps of 2.5/256 (about one step): the
// MAD is a whole number of steps (1.4826 x 0.0098 = 0.0145); the noise, rounding included, is
// sqrt(0.01^2 + q^2 / 12) = 0.0104. Without the digitiser the sigma is the noise's.
TEST(Noise, OnADigitisersStepsIsTheNoiseNotAWholeNumberOfSteps) {
  const double sigma = 0.01, q = 2.5 / 256.0;
  Trace t = test::empty_record(0.0, kDt, 4000);
  test::add_noise(t, sigma, 5);
  EXPECT_NEAR(estimate_noise(t, 0.0, 1.0).sigma, sigma, 0.05 * sigma);
  for (double& v : t.value) v = q * std::round(v / q);
  EXPECT_NEAR(estimate_noise(t, 0.0, 1.0).sigma, std::sqrt(sigma * sigma + q * q / 12.0), 0.05 * sigma);
}

}  // namespace
}  // namespace stresswave::gauges
