// The scale from two parallel specimen edges found in the image, on a drawn plate of known
// size, scale and rotation, degraded like film; and the one-line errors of bad edge marks.
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <string>

#include <gtest/gtest.h>

#include "stresswave/imaging/calibration.hpp"
#include "stresswave/imaging/film_degradation.hpp"
#include "stresswave/imaging/specimen_edges.hpp"

using namespace stresswave::imaging;

namespace {

constexpr double kTrueMmPerPx = 0.2;
constexpr double kWidthMm = 60.0;   // between the two long edges
constexpr double kLengthMm = 80.0;  // between the two short edges
const Eigen::Vector2d kCentrePx(300.0, 225.0);

// The plate's corner (sx, sy = +-1) in pixels: a kLengthMm x kWidthMm rectangle about the
// image centre, its long side `rotation_deg` counter-clockwise from the image x axis.
Eigen::Vector2d corner_px(double sx, double sy, double rotation_deg) {
  const double a = rotation_deg * std::numbers::pi / 180.0;
  const Eigen::Vector2d up(sx * 0.5 * kLengthMm / kTrueMmPerPx, sy * 0.5 * kWidthMm / kTrueMmPerPx);
  const Eigen::Vector2d turned(std::cos(a) * up.x() - std::sin(a) * up.y(), std::sin(a) * up.x() + std::cos(a) * up.y());
  return {kCentrePx.x() + turned.x(), kCentrePx.y() - turned.y()};
}

// Transmitted light: 1 outside, 0.6 through the plate, each pixel weighted by how much of it
// the plate covers (signed distance to the outline, clamped to one pixel), then film.
cv::Mat plate_photograph(double rotation_deg, std::uint64_t seed) {
  const Eigen::Vector2d c[4] = {corner_px(-1, -1, rotation_deg), corner_px(1, -1, rotation_deg),
                                corner_px(1, 1, rotation_deg), corner_px(-1, 1, rotation_deg)};
  cv::Mat clean(450, 600, CV_32F);
  for (int y = 0; y < clean.rows; ++y)
    for (int x = 0; x < clean.cols; ++x) {
      double inside = 1e9;  // distance inside the convex outline (negative outside)
      for (int k = 0; k < 4; ++k) {
        const Eigen::Vector2d e = (c[(k + 1) % 4] - c[k]).normalized();
        const Eigen::Vector2d q = Eigen::Vector2d(x, y) - c[k];
        inside = std::min(inside, -(e.x() * q.y() - e.y() * q.x()));  // corners run clockwise in y-down pixels
      }
      clean.at<float>(y, x) = static_cast<float>(1.0 - 0.4 * std::clamp(inside + 0.5, 0.0, 1.0));
    }
  return degrade_like_film(clean, {1.2, 0.3, 0.2, 0.02, 8}, seed);
}

// The long edges marked roughly, as a person clicks them: 3 px off and a degree askew,
// inside the edges' ends.
SpecimenEdges rough_long_edges(double rotation_deg) {
  SpecimenEdges edges;
  edges.distance_mm = kWidthMm;
  for (int k = 0; k < 2; ++k) {
    const double sy = k == 0 ? -1.0 : 1.0;
    const Eigen::Vector2d a = corner_px(-1, sy, rotation_deg), b = corner_px(1, sy, rotation_deg);
    const Eigen::Vector2d n(0.0, 3.0);
    edges.rough_px[k] = {a + 0.1 * (b - a) + n, a + 0.9 * (b - a) - n};
  }
  return edges;
}

std::string error_of(const CalibrationParams& p, const cv::Mat& grey) {
  try {
    Calibration c(p, grey);
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  return "";
}

}  // namespace

TEST(SpecimenEdges, ScaleAndRotationFromTheWidthOfADrawnPlate) {
  for (double rotation : {-2.5, 0.0, 3.0}) {
    const cv::Mat grey = plate_photograph(rotation, 5);
    const EdgeScale found = measure_specimen_edges(grey, rough_long_edges(rotation));
    std::printf("rotation %.1f: mm/px %.6f (error %.3f %%), angle %.4f, parallel %.4f\n", rotation,
                kWidthMm / found.distance_px, 100.0 * (kWidthMm / found.distance_px / kTrueMmPerPx - 1.0),
                found.angle_deg, found.parallel_deg);
    // A quarter pixel on either edge is 0.5 px in 300 px: 0.17 %.
    EXPECT_NEAR(kWidthMm / found.distance_px, kTrueMmPerPx, 0.0017 * kTrueMmPerPx) << rotation;
    EXPECT_NEAR(found.angle_deg, rotation, 0.15) << rotation;  // 1 px over the 400 px edge
    EXPECT_LT(found.parallel_deg, 0.2) << rotation;

    CalibrationParams p;
    p.edges = rough_long_edges(rotation);
    p.origin_px = kCentrePx;
    p.rotation_deg = rotation;
    const Calibration cal(p, grey);
    EXPECT_NEAR(cal.mm_per_pixel(), kTrueMmPerPx, 0.0017 * kTrueMmPerPx);
    // The plate's far corner is where the calibration says it is, to within a pixel.
    EXPECT_LT((cal.to_mm(corner_px(1, 1, rotation)) - Eigen::Vector2d(40.0, 30.0)).norm(), kTrueMmPerPx);
  }
}

TEST(SpecimenEdges, BadMarksAreOneLineNamingTheKey) {
  const cv::Mat grey = plate_photograph(3.0, 7);
  CalibrationParams p;
  p.origin_px = kCentrePx;
  p.rotation_deg = 3.0;

  p.edges = rough_long_edges(3.0);
  const Eigen::Vector2d a = corner_px(1, -1, 3.0), b = corner_px(1, 1, 3.0);
  p.edges->rough_px[1] = {a + 0.1 * (b - a), a + 0.9 * (b - a)};  // a short edge: at right angles
  std::string e = error_of(p, grey);
  EXPECT_EQ(e.rfind("calibration.edges_px: the two edges found are 89.9", 0), 0u) << e;

  p.edges = rough_long_edges(3.0);
  p.edges->rough_px[0] = {Eigen::Vector2d(60.0, 425.0), Eigen::Vector2d(200.0, 425.0)};  // blank film below the plate
  e = error_of(p, grey);
  EXPECT_NE(e.find("calibration.edges_px: edge 1: no straight edge found"), std::string::npos) << e;

  p.edges = rough_long_edges(3.0);
  p.edges->rough_px[0][1] = p.edges->rough_px[0][0] + Eigen::Vector2d(5.0, 0.0);
  e = error_of(p, grey);
  EXPECT_NE(e.find("calibration.edges_px: edge 1"), std::string::npos) << e;
  EXPECT_NE(e.find("at least 20 px apart"), std::string::npos) << e;

  p.edges = rough_long_edges(3.0);
  p.rotation_deg = -3.0;  // the edges say +3
  e = error_of(p, grey);
  EXPECT_EQ(e.rfind("calibration.rotation_deg: -3 contradicts the specimen edges", 0), 0u) << e;

  p.rotation_deg = 3.0;
  p.mm_per_pixel = 0.2;  // a second scale
  e = error_of(p, grey);
  EXPECT_NE(e.find("more than one of mm_per_pixel, points_px and edges_px"), std::string::npos) << e;

  p.mm_per_pixel.reset();
  EXPECT_THROW(Calibration(p, grey.size()), std::invalid_argument);  // edges need the image
}
