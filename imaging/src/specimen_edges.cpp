#include "stresswave/imaging/specimen_edges.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

#include <Eigen/Dense>
#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "bilinear.hpp"
#include "stresswave/imaging/noise_estimate.hpp"

namespace stresswave::imaging {

namespace {

constexpr double kDeg = 180.0 / std::numbers::pi;

double cross(const Eigen::Vector2d& a, const Eigen::Vector2d& b) { return a.x() * b.y() - a.y() * b.x(); }

// The longest Hough segment in the band about the rough segment, within 5 deg of it, as two
// points in the image; nullopt when there is none.
std::optional<std::array<Eigen::Vector2d, 2>> hough_segment(const cv::Mat& blurred, const Eigen::Vector2d& p0,
                                                            const Eigen::Vector2d& u, double length, double search) {
  const Eigen::Vector2d n(-u.y(), u.x());
  cv::Rect box;
  {
    std::vector<cv::Point2f> corners;
    for (double t : {-0.05 * length, 1.05 * length})
      for (double s : {-search, search}) {
        const Eigen::Vector2d q = p0 + t * u + s * n;
        corners.emplace_back(static_cast<float>(q.x()), static_cast<float>(q.y()));
      }
    box = cv::boundingRect(corners) & cv::Rect(0, 0, blurred.cols, blurred.rows);
  }
  if (box.width < 3 || box.height < 3) return std::nullopt;
  cv::Mat roi8;
  cv::normalize(blurred(box), roi8, 0, 255, cv::NORM_MINMAX, CV_8U);
  cv::Mat gx, gy, magnitude;
  cv::Sobel(roi8, gx, CV_32F, 1, 0);
  cv::Sobel(roi8, gy, CV_32F, 0, 1);
  cv::magnitude(gx, gy, magnitude);
  double peak = 0.0;
  cv::minMaxLoc(magnitude, nullptr, &peak);
  if (peak <= 0.0) return std::nullopt;
  cv::Mat edges;
  cv::Canny(roi8, edges, 0.25 * peak, 0.5 * peak, 3, true);
  // Only the band itself: the rest of the box may hold other edges of the specimen.
  for (int y = 0; y < edges.rows; ++y)
    for (int x = 0; x < edges.cols; ++x) {
      const Eigen::Vector2d q = Eigen::Vector2d(x + box.x, y + box.y) - p0;
      const double t = q.dot(u);
      if (std::abs(q.dot(n)) > search || t < -0.05 * length || t > 1.05 * length) edges.at<uchar>(y, x) = 0;
    }
  std::vector<cv::Vec4i> lines;
  cv::HoughLinesP(edges, lines, 1.0, std::numbers::pi / 720.0, std::max(10, static_cast<int>(0.2 * length)),
                  0.25 * length, std::max(3.0, 0.05 * length));
  std::optional<std::array<Eigen::Vector2d, 2>> best;
  double best_length = 0.0;
  for (const auto& l : lines) {
    const Eigen::Vector2d a(l[0] + box.x, l[1] + box.y), b(l[2] + box.x, l[3] + box.y);
    const double len = (b - a).norm();
    if (len <= best_length || std::abs(cross((b - a) / len, u)) > std::sin(5.0 / kDeg)) continue;
    best = std::array<Eigen::Vector2d, 2>{a, b};
    best_length = len;
  }
  return best;
}

// Total least squares line through the points: centroid and direction.
std::pair<Eigen::Vector2d, Eigen::Vector2d> fit_line(const std::vector<Eigen::Vector2d>& points) {
  Eigen::Vector2d mean = Eigen::Vector2d::Zero();
  for (const auto& q : points) mean += q;
  mean /= static_cast<double>(points.size());
  Eigen::Matrix2d scatter = Eigen::Matrix2d::Zero();
  for (const auto& q : points) scatter += (q - mean) * (q - mean).transpose();
  return {mean, Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d>(scatter).eigenvectors().col(1)};
}

}  // namespace

std::optional<StraightEdge> find_straight_edge(const cv::Mat& grey, const std::array<Eigen::Vector2d, 2>& rough_px,
                                               double search_px) {
  const Eigen::Vector2d p0 = rough_px[0];
  const double length = (rough_px[1] - p0).norm();
  if (length < 2.0) return std::nullopt;
  const Eigen::Vector2d u = (rough_px[1] - p0) / length;
  cv::Mat blurred;
  cv::GaussianBlur(grey, blurred, cv::Size(), 1.5);
  const auto segment = hough_segment(blurred, p0, u, length, search_px);
  if (!segment) return std::nullopt;

  // Across the Hough line at every pixel along the marked stretch: the peak of the brightness
  // gradient, to a fraction of a pixel (a parabola through the three samples about it).
  const Eigen::Vector2d a = (*segment)[0];
  const Eigen::Vector2d v = ((*segment)[1] - a).normalized(), m(-v.y(), v.x());
  const double t0 = (p0 - a).dot(v), t1 = (rough_px[1] - a).dot(v);
  const double step = 0.25, reach = 6.0;
  std::vector<Eigen::Vector2d> points;
  std::vector<double> heights, steps;  // the gradient peak, and the brightness step across
  for (double t = std::min(t0, t1) + 0.05 * length; t <= std::max(t0, t1) - 0.05 * length; t += 1.0) {
    const Eigen::Vector2d c = a + t * v;
    std::vector<double> slope;
    for (double s = -reach; s <= reach + 1e-9; s += step) {
      const Eigen::Vector2d hi = c + (s + step) * m, lo = c + (s - step) * m;
      slope.push_back(std::abs(detail::bilinear(blurred, hi.x(), hi.y()) - detail::bilinear(blurred, lo.x(), lo.y())));
    }
    const auto k = static_cast<std::size_t>(std::max_element(slope.begin() + 1, slope.end() - 1) - slope.begin());
    if (k == 0 || k + 1 >= slope.size()) continue;
    const double denom = slope[k - 1] - 2.0 * slope[k] + slope[k + 1];
    const double offset = denom < 0.0 ? 0.5 * (slope[k - 1] - slope[k + 1]) / denom : 0.0;
    points.push_back(c + (-reach + (static_cast<double>(k) + offset) * step) * m);
    heights.push_back(slope[k]);
    const Eigen::Vector2d out = c + reach * m, in = c - reach * m;
    steps.push_back(std::abs(detail::bilinear(blurred, out.x(), out.y()) - detail::bilinear(blurred, in.x(), in.y())));
  }
  // Where the edge ends before the marks (a corner, a shadow), there is no step to follow;
  // and a "line" in grain is no edge: the step across a true one is several times the grain.
  if (points.size() < 20) return std::nullopt;
  std::vector<double> sorted = steps;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  if (sorted[sorted.size() / 2] < 3.0 * estimate_noise_sigma(grey)) return std::nullopt;
  sorted = heights;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double median_height = sorted[sorted.size() / 2];
  std::vector<Eigen::Vector2d> strong;
  for (std::size_t i = 0; i < points.size(); ++i)
    if (heights[i] >= 0.5 * median_height) strong.push_back(points[i]);
  if (strong.size() < 20) return std::nullopt;

  auto [centre, direction] = fit_line(strong);
  std::vector<double> residual;
  for (const auto& q : strong) residual.push_back(std::abs(cross(q - centre, direction)));
  sorted = residual;
  std::nth_element(sorted.begin(), sorted.begin() + static_cast<std::ptrdiff_t>(sorted.size() / 2), sorted.end());
  const double cut = std::max(0.5, 3.0 * 1.4826 * sorted[sorted.size() / 2]);
  std::vector<Eigen::Vector2d> kept;
  for (std::size_t i = 0; i < strong.size(); ++i)
    if (residual[i] <= cut) kept.push_back(strong[i]);
  if (kept.size() < 20) return std::nullopt;
  std::tie(centre, direction) = fit_line(kept);
  double sum2 = 0.0;
  for (const auto& q : kept) sum2 += std::pow(cross(q - centre, direction), 2);
  return StraightEdge{centre, direction, std::sqrt(sum2 / static_cast<double>(kept.size())), kept.size()};
}

EdgeScale measure_specimen_edges(const cv::Mat& grey, const SpecimenEdges& edges) {
  std::array<StraightEdge, 2> found;
  for (std::size_t k = 0; k < 2; ++k) {
    const auto& rough = edges.rough_px[k];
    const auto text = fmt::format("[[{:g}, {:g}], [{:g}, {:g}]]", rough[0].x(), rough[0].y(), rough[1].x(), rough[1].y());
    for (const auto& q : rough)
      if (!(q.x() >= 0.0 && q.y() >= 0.0 && q.x() <= grey.cols - 1.0 && q.y() <= grey.rows - 1.0))
        throw std::invalid_argument(fmt::format("calibration.edges_px: edge {} {} leaves the {} x {} px image; allowed: "
                                                "points inside it",
                                                k + 1, text, grey.cols, grey.rows));
    const double length = (rough[1] - rough[0]).norm();
    if (!(length >= 20.0))
      throw std::invalid_argument(fmt::format(
          "calibration.edges_px: edge {} {} is {:.3g} px long; allowed: two points at least 20 px apart on the edge", k + 1,
          text, length));
    const double search = std::max(8.0, 0.05 * length);
    const auto edge = find_straight_edge(grey, rough, search);
    if (!edge)
      throw std::invalid_argument(fmt::format("calibration.edges_px: edge {}: no straight edge found within {:.3g} px of {}; "
                                              "allowed: two points near a straight, sharp edge of the specimen",
                                              k + 1, search, text));
    found[k] = *edge;
  }
  EdgeScale scale;
  scale.parallel_deg = std::asin(std::min(1.0, std::abs(cross(found[0].direction, found[1].direction)))) * kDeg;
  if (scale.parallel_deg > 1.0)
    throw std::invalid_argument(fmt::format("calibration.edges_px: the two edges found are {:.2f} deg from parallel; "
                                            "allowed: two parallel edges (within 1 deg), the specimen's width or height",
                                            scale.parallel_deg));
  scale.distance_px = 0.5 * (std::abs(cross(found[1].point_px - found[0].point_px, found[0].direction)) +
                             std::abs(cross(found[0].point_px - found[1].point_px, found[1].direction)));
  if (scale.distance_px < 20.0)
    throw std::invalid_argument(fmt::format("calibration.edges_px: the two edges found are {:.3g} px apart; allowed: "
                                            "edges at least 20 px apart",
                                            scale.distance_px));
  // Counter-clockwise as seen in the image (y up), folded to (-45, 45].
  double angle = std::atan2(-found[0].direction.y(), found[0].direction.x()) * kDeg;
  angle -= 90.0 * std::ceil((angle - 45.0) / 90.0);
  scale.angle_deg = angle;
  return scale;
}

}  // namespace stresswave::imaging
