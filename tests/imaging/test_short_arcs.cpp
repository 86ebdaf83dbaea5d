// Arcs too short to fix a circle are reported as fronts with their points and no circle; arcs
// long enough get their circle. The rule (front_grouping.hpp): a circle needs a sagitta of at
// least 4 px and 4 % of its radius, which for a radius of 60 mm is an arc of 32.5 deg.
#include <cmath>
#include <numbers>

#include <gtest/gtest.h>

#include "stresswave/imaging/film_degradation.hpp"
#include "stresswave/imaging/measure_fronts.hpp"

using namespace stresswave::imaging;

namespace {

constexpr double kRadiusMm = 60.0;
constexpr double kDeg = std::numbers::pi / 180.0;

Calibration framing() {
  CalibrationParams p;
  p.mm_per_pixel = 0.25;
  p.origin_px = {40.0, 360.0};  // the charge near the lower-left corner, the arc about 45 deg
  return Calibration(p, {400, 400});
}

// One front about the charge from 45 - span/2 to 45 + span/2 deg, drawn as a shadowgraph band
// pair (dark outside, bright inside, the step at their zero crossing), then film.
cv::Mat arc_photograph(double span_deg, const Calibration& cal) {
  cv::Mat clean(cal.image_size(), CV_32F);
  for (int y = 0; y < clean.rows; ++y)
    for (int x = 0; x < clean.cols; ++x) {
      const Eigen::Vector2d mm = cal.to_mm({x, y});
      const double angle = std::atan2(mm.y(), mm.x()) / kDeg;
      const double u = (mm.norm() - kRadiusMm) / 0.45;
      const bool on_arc = std::abs(angle - 45.0) <= 0.5 * span_deg && std::abs(u) < 6.0;
      clean.at<float>(y, x) = static_cast<float>(1.0 - (on_arc ? 0.18 * u * std::exp(0.5 * (1.0 - u * u)) : 0.0));
    }
  return degrade_like_film(clean, {1.2, 0.3, 0.2, 0.02, 8}, 3);
}

double angular_span_deg(const std::vector<Eigen::Vector2d>& points) {
  double lo = 180.0, hi = -180.0;
  for (const auto& q : points) {
    lo = std::min(lo, std::atan2(q.y(), q.x()) / kDeg);
    hi = std::max(hi, std::atan2(q.y(), q.x()) / kDeg);
  }
  return hi - lo;
}

double median_offset_mm(const std::vector<Eigen::Vector2d>& points) {
  std::vector<double> d;
  for (const auto& q : points) d.push_back(std::abs(q.norm() - kRadiusMm));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

TEST(ShortArcs, TooShortToFixACircleIsACurveWithoutOne) {
  const Calibration cal = framing();
  // Sagitta 1.3 mm (5 px, 2.2 % of the radius) at 24 deg; 2.1 mm (3.5 %) at 30 deg.
  for (double span : {24.0, 30.0, 38.0}) {
    const Detection d = measure_fronts(arc_photograph(span, cal), cal, {});
    ASSERT_EQ(d.fronts.size(), 1u) << span;
    const Front& f = d.fronts[0];
    EXPECT_FALSE(f.circle_mm) << span << " deg: radius " << (f.circle_mm ? f.circle_mm->radius : 0.0);
    EXPECT_GT(angular_span_deg(f.points_mm), 0.8 * span) << span;  // the arc is still reported, nearly whole
    EXPECT_LT(median_offset_mm(f.points_mm), 0.1) << span;          // and where it is
  }
}

TEST(ShortArcs, LongEnoughArcsGetTheirCircle) {
  const Calibration cal = framing();
  // Sagitta 3.4 mm (5.6 %) at 38 deg; 10.9 mm at 70 deg.
  for (double span : {55.0, 70.0}) {
    const Detection d = measure_fronts(arc_photograph(span, cal), cal, {});
    ASSERT_EQ(d.fronts.size(), 1u) << span;
    const Front& f = d.fronts[0];
    ASSERT_TRUE(f.circle_mm) << span;
    EXPECT_LT(std::abs(f.circle_mm->radius - kRadiusMm), 0.5) << span;  // 2 px
    EXPECT_LT(f.circle_mm->center.norm(), 1.0) << span;
  }
}
