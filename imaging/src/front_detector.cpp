#include "stresswave/imaging/front_detector.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>
#include <opencv2/imgproc.hpp>

#include "stresswave/imaging/front_grouping.hpp"
#include "stresswave/imaging/front_tracer.hpp"
#include "stresswave/imaging/noise_estimate.hpp"
#include "stresswave/imaging/polar_unwrap.hpp"

namespace stresswave::imaging {

namespace {

// Pixels that may hold a front: away from the image border (the filters see past it), from
// the charge hole and from the specimen outline (its own shadow is not a front).
cv::Mat allowed_pixels(const Calibration& cal, const Specimen& specimen, const DetectorParams& p, double sigma_px) {
  const cv::Size size = cal.image_size();
  const int border = static_cast<int>(std::ceil(4.0 * sigma_px)) + 2;
  const double outline_margin_mm = (2.5 * sigma_px + 1.0) * cal.mm_per_pixel();
  cv::Mat allowed(size, CV_8U, cv::Scalar(0));
  for (int y = border; y < size.height - border; ++y)
    for (int x = border; x < size.width - border; ++x) {
      const Eigen::Vector2d mm = cal.to_mm({x, y});
      if (mm.norm() >= p.min_radius_mm && specimen.distance_to_outline_mm(mm) >= outline_margin_mm)
        allowed.at<uchar>(y, x) = 255;
    }
  return allowed;
}

// Traced in the image unwrapped about the charge, smoothed along the angle: grain averages
// out along a circular front about the charge. The smoothing spans 4 sigma of arc at the
// largest radius (less nearer the charge).
std::vector<std::vector<Eigen::Vector2d>> trace_about_origin(const cv::Mat& image, const cv::Mat& allowed,
                                                             const Calibration& cal, const DetectorParams& p,
                                                             double sigma, const TraceParams& trace) {
  const cv::Point2d o(cal.origin_px().x(), cal.origin_px().y());
  double max_radius = 0.0;
  for (const cv::Point2d corner : {cv::Point2d(0, 0), cv::Point2d(image.cols - 1, 0), cv::Point2d(0, image.rows - 1),
                                   cv::Point2d(image.cols - 1, image.rows - 1)})
    max_radius = std::max(max_radius, std::hypot(corner.x - o.x, corner.y - o.y));
  const double sigma_rows = 4.0 * sigma;
  const PolarUnwrap polar(o, max_radius, static_cast<int>(std::ceil(3.0 * sigma_rows + 6.0 * sigma)));
  cv::Mat unwrapped = polar.unwrap(image);
  cv::Mat allowed_float;
  allowed.convertTo(allowed_float, CV_32F, 1.0 / 255.0);
  const cv::Mat allowed_polar = polar.unwrap(allowed_float) > 0.99f;
  const cv::Mat along = cv::getGaussianKernel(2 * static_cast<int>(std::ceil(3.0 * sigma_rows)) + 1, sigma_rows, CV_32F);
  cv::sepFilter2D(unwrapped, unwrapped, CV_32F, cv::Mat::ones(1, 1, CV_32F), along, cv::Point(-1, -1), 0.0,
                  cv::BORDER_REPLICATE);
  std::vector<std::vector<Eigen::Vector2d>> curves_mm;
  for (const auto& curve : trace_fronts(front_response(unwrapped, p.profile, sigma, p.band_balance), allowed_polar, trace)) {
    // The smoothing along the angle smears a front past its ends (a short arc would come out
    // longer than it is, and get a circle it cannot fix): 2 sigma of it are trimmed off each end.
    const auto [first, last] = std::minmax_element(curve.begin(), curve.end(),
                                                   [](const cv::Point2d& a, const cv::Point2d& b) { return a.y < b.y; });
    const double keep_from = first->y + 2.0 * sigma_rows, keep_to = last->y - 2.0 * sigma_rows;
    std::vector<Eigen::Vector2d> mm;
    for (const auto& q : curve) {
      if (q.y < keep_from || q.y > keep_to) continue;
      if (!polar.in_first_turn(q.y)) continue;  // the padding repeats the turn's start and end
      const cv::Point2d px = polar.to_image(q);
      mm.push_back(cal.to_mm({px.x, px.y}));
    }
    curves_mm.push_back(std::move(mm));
  }
  return curves_mm;
}

double median_distance_mm(const std::vector<Eigen::Vector2d>& points, const Circle& c) {
  std::vector<double> d;
  for (const auto& q : points) d.push_back(std::abs((q - c.center).norm() - c.radius));
  std::nth_element(d.begin(), d.begin() + static_cast<std::ptrdiff_t>(d.size() / 2), d.end());
  return d[d.size() / 2];
}

}  // namespace

double band_width_px(const DetectorParams& p, double mm_per_pixel) {
  return p.band_width_mm ? *p.band_width_mm / mm_per_pixel : 4.0;
}

Detection detect_fronts(const cv::Mat& image, const Calibration& cal, const Specimen& specimen,
                        const DetectorParams& p) {
  if (image.type() != CV_32FC1) throw std::invalid_argument("detect_fronts: a grey float (CV_32FC1) image is required");
  if (image.size() != cal.image_size())
    throw std::invalid_argument(fmt::format("detect_fronts: the image is {} x {} px but the calibration is for {} x {} px",
                                            image.cols, image.rows, cal.image_size().width, cal.image_size().height));
  const double mm_per_px = cal.mm_per_pixel();
  const double band_px = band_width_px(p, mm_per_px);
  // A band pair's bands sit ~1.4 sigma either side of its zero crossing once smoothed at
  // sigma; a line of width w answers best near sigma = w / 3.
  const double sigma = std::max(1.0, p.profile == FrontProfile::band_pair ? band_px / 2.0 : band_px / 3.0);
  const double min_length_px = p.min_length_mm ? *p.min_length_mm / mm_per_px : 30.0;

  Detection detection;
  detection.noise_sigma = estimate_noise_sigma(image);
  const cv::Mat allowed = allowed_pixels(cal, specimen, p, sigma);
  const TraceParams trace{p.threshold_sigmas, p.threshold_sigmas / 2.0,
                          static_cast<std::size_t>(std::max(10.0, min_length_px))};

  GroupingParams grouping;
  grouping.min_points = trace.min_points;
  grouping.min_length_mm = min_length_px * mm_per_px;
  grouping.point_spacing_mm = 0.5 * mm_per_px;
  grouping.inlier_tolerance_mm = 2.0 * mm_per_px;
  grouping.circle_rms_mm = 1.0 * mm_per_px;
  grouping.max_radius_mm = 3.0 * std::hypot(image.cols, image.rows) * mm_per_px;
  grouping.min_sagitta_mm = 4.0 * mm_per_px;
  grouping.max_radius_sd_mm = 0.5 * mm_per_px;

  // Every front, traced in the image itself.
  std::vector<std::vector<Eigen::Vector2d>> curves_mm;
  for (const auto& curve : trace_fronts(front_response(image, p.profile, sigma, p.band_balance), allowed, trace)) {
    std::vector<Eigen::Vector2d> mm;
    for (const auto& q : curve) mm.push_back(cal.to_mm({q.x, q.y}));
    curves_mm.push_back(std::move(mm));
  }
  std::vector<Front> fronts = group_fronts(curves_mm, specimen, grouping);
  if (p.unwrap_about_origin) {
    // Fronts about the charge once more, smoothed along their length in the unwrapped image;
    // they replace their noisier Cartesian traces (reflections and air shocks are not about
    // the charge, and only the Cartesian pass sees them undistorted).
    std::vector<Front> concentric;
    for (auto& f : group_fronts(trace_about_origin(image, allowed, cal, p, sigma, trace), specimen, grouping))
      if (f.circle_mm && f.circle_mm->center.norm() <= 0.05 * f.circle_mm->radius) concentric.push_back(std::move(f));
    std::erase_if(fronts, [&](const Front& f) {
      return std::any_of(concentric.begin(), concentric.end(), [&](const Front& c) {
        return c.medium == f.medium && median_distance_mm(f.points_mm, *c.circle_mm) <= 3.0 * mm_per_px;
      });
    });
    fronts.insert(fronts.begin(), concentric.begin(), concentric.end());
  }
  detection.fronts = std::move(fronts);
  return detection;
}

}  // namespace stresswave::imaging
