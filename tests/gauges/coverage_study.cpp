// How often each picker's stated uncertainty covers its true error (a study, not a test):
// synthetic records with known onsets across SNR, rise time, EMI pick-up and quantisation; the
// share of picks within 1 and within 2 stated sigmas, per picker and SNR, and of the pair
// velocities from a pin's step and each pulse picker's arrival. Ideal: 68 % and 95 %; beside each
// share, the range in which a right sigma's share falls in 95 % of studies of as many picks.
// `gauges_coverage_study [README]` prints the table, and with a path writes it into that file
// between the lines "<!-- coverage table -->" and "<!-- end coverage table -->".
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <utility>
#include <vector>

#include "stresswave/gauges/picker.hpp"
#include "stresswave/gauges/velocity.hpp"
#include "coverage_trials.hpp"

using namespace stresswave::gauges;

namespace {

// Records per SNR: more where few are picked, so that a cell's binomial scatter does not hide a
// wrong sigma (whole turns of the 12 kinds of record).
int trials(double snr) { return snr < 7.0 ? 4800 : snr < 15.0 ? 1200 : 400; }
constexpr double kPinSnr = 100.0, kSpeed = 3200.0, kPinOnset = 1e-6;

// Picks within 1 and 2 stated sigmas, the records declined, and the table row that says so. A
// record is either under the detection limit (the 5-sigma gate, the step picker's least step)
// or declined by the picker's model of its edge (not resolved, or not holding under new noise).
struct Coverage {
  int records = 0, picks = 0, one = 0, two = 0, declined = 0;
  void add(double error, double sigma) {
    ++picks;
    one += std::abs(error) <= sigma;
    two += std::abs(error) <= 2.0 * sigma;
  }
  void add(const Pick& p, double truth) {
    if (p.ok()) add(p.onset_s - truth, p.uncertainty_s);
    else declined += p.reason.find("stays under") == std::string::npos &&
                     p.reason.find("the largest step is") == std::string::npos;
  }
  // `counts`: with the columns of records under the limit and declined (the pickers' table).
  std::string row(double snr, const std::string& what, bool counts) const {
    char r[240];
    int n = std::snprintf(r, sizeof r, "| %g | %s | %d/%d |", snr, what.c_str(), picks, records);
    if (counts) n += std::snprintf(r + n, sizeof r - n, " %d | %d |", records - picks - declined, declined);
    if (picks == 0) {
      std::snprintf(r + n, sizeof r - n, " | | | |\n");
      return r;
    }
    for (auto [covered, p] : {std::pair{one, 0.683}, std::pair{two, 0.954}}) {
      const auto [low, high] = test::binomial_bounds(picks, p, 0.025);
      n += std::snprintf(r + n, sizeof r - n, " %.1f %% | %.0f-%.0f %% |", 100.0 * covered / picks, 100.0 * low / picks,
                         100.0 * high / picks);
    }
    std::snprintf(r + n, sizeof r - n, "\n");
    return r;
  }
};

std::string table() {
  const PickWindow window = test::coverage_window();
  const double snrs[] = {5.0, 10.0, 20.0, 50.0, 100.0};
  const PickMethod pulse_pickers[] = {PickMethod::threshold, PickMethod::sta_lta, PickMethod::aic};
  const std::string range = " right sigma, 95 % |";
  std::ostringstream out;
  out << "| SNR | picker | picks | under the detection limit | declined | within 1 sigma |" << range
      << " within 2 sigma |" << range << "\n|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
  // arrivals[s][m][k]: trial k's pick by pulse picker m at snrs[s], kept for the velocities.
  std::vector<std::vector<std::vector<Pick>>> arrivals(std::size(snrs), std::vector<std::vector<Pick>>(3));
  for (std::size_t s = 0; s < std::size(snrs); ++s)
    for (PickMethod m : {PickMethod::threshold, PickMethod::sta_lta, PickMethod::aic, PickMethod::step}) {
      Coverage c;
      c.records = trials(snrs[s]);
      for (int k = 0; k < c.records; ++k) {
        const double truth = test::coverage_truth(k);
        const Pick p = pick_onset(m, test::coverage_record(m, snrs[s], k, truth), window, {});
        c.add(p, truth);
        if (m != PickMethod::step) arrivals[s][static_cast<std::size_t>(m)].push_back(p);
      }
      out << c.row(snrs[s], method_name(m), true);
    }
  // Pair velocities: trial k's pin (its own noise) and its gauge's pulse at the row's SNR; the
  // distance is the travel at kSpeed, exact, so that only the onsets' uncertainties count.
  const int pins = trials(snrs[0]);
  std::vector<double> pin_truth(pins);
  std::vector<Pick> pin(pins);
  for (int k = 0; k < pins; ++k) {
    pin_truth[k] = test::coverage_truth(pins + k) - test::kCoverageOnset + kPinOnset;
    pin[k] = pick_onset(PickMethod::step, test::coverage_record(PickMethod::step, kPinSnr, pins + k, pin_truth[k]),
                        window, {});
  }
  out << "\n| SNR | velocity from step and | pairs | within 1 sigma |" << range << " within 2 sigma |" << range
      << "\n|---:|---|---:|---:|---:|---:|---:|\n";
  for (std::size_t s = 0; s < std::size(snrs); ++s)
    for (PickMethod m : pulse_pickers) {
      Coverage c;
      c.records = trials(snrs[s]);
      for (int k = 0; k < c.records; ++k) {
        const double truth = test::coverage_truth(k);
        const Pick& arrival = arrivals[s][static_cast<std::size_t>(m)][k];
        if (!arrival.ok() || !pin[k].ok()) continue;
        const double distance = kSpeed * (truth - pin_truth[k]);
        const auto v = pair_velocity(distance, 0.0, pin[k].onset_s, pin[k].uncertainty_s, arrival.onset_s,
                                     arrival.uncertainty_s);
        if (v) c.add(v->velocity_m_s - kSpeed, v->uncertainty_m_s);
      }
      out << c.row(snrs[s], method_name(m), false);
    }
  return out.str();
}

}  // namespace

int main(int argc, char** argv) {
  const std::string t = table();
  std::fputs(t.c_str(), stdout);
  if (argc < 2) return 0;
  std::ifstream in(argv[1]);
  std::stringstream text;
  text << in.rdbuf();
  std::string s = text.str();
  const std::string open = "<!-- coverage table -->\n", close = "<!-- end coverage table -->";
  const auto a = s.find(open), b = s.find(close);
  if (a == std::string::npos || b == std::string::npos || b < a) {
    std::fprintf(stderr, "%s: no '<!-- coverage table -->' ... '<!-- end coverage table -->' lines\n", argv[1]);
    return 2;
  }
  s.replace(a + open.size(), b - a - open.size(), t);
  std::ofstream(argv[1]) << s;
  return 0;
}
