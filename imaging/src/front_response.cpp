#include "stresswave/imaging/front_response.hpp"

#include <algorithm>
#include <cmath>

#include <opencv2/imgproc.hpp>

#include "bilinear.hpp"

namespace stresswave::imaging {

namespace {

using detail::bilinear;

cv::Mat smoothed(const cv::Mat& image, double sigma_px) {
  cv::Mat out;
  cv::GaussianBlur(image, out, cv::Size(), sigma_px, sigma_px, cv::BORDER_REPLICATE);
  return out;
}

// Central differences of the smoothed image (Sobel's 3 x 3 with its 1/8, 1/4 weights).
cv::Mat derivative(const cv::Mat& image, int dx, int dy) {
  cv::Mat out;
  const double scale = (dx + dy == 1) ? 1.0 / 8.0 : 1.0 / 4.0;
  cv::Sobel(image, out, CV_32F, dx, dy, 3, scale, 0.0, cv::BORDER_REPLICATE);
  return out;
}

}  // namespace

FrontResponse band_pair_response(const cv::Mat& image, double sigma_px, double min_band_ratio) {
  const cv::Mat L = smoothed(image, sigma_px);
  const cv::Mat Lx = derivative(L, 1, 0), Ly = derivative(L, 0, 1);
  FrontResponse r{cv::Mat(L.size(), CV_32F), cv::Mat(L.size(), CV_32F), cv::Mat(L.size(), CV_32F),
                  cv::Mat(L.size(), CV_8U, cv::Scalar(0))};
  const double near = 1.5 * sigma_px, far = 4.0 * sigma_px;
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const double gx = Lx.at<float>(y, x), gy = Ly.at<float>(y, x);
      const double g = std::hypot(gx, gy);
      const double nx = g > 0 ? gx / g : 1.0, ny = g > 0 ? gy / g : 0.0;
      r.strength.at<float>(y, x) = static_cast<float>(sigma_px * g);
      r.normal_x.at<float>(y, x) = static_cast<float>(nx);
      r.normal_y.at<float>(y, x) = static_cast<float>(ny);
      const double a = bilinear(L, x - near * nx, y - near * ny), b = bilinear(L, x + near * nx, y + near * ny);
      const double fa = bilinear(L, x - far * nx, y - far * ny), fb = bilinear(L, x + far * nx, y + far * ny);
      const double level = 0.5 * (fa + fb);
      const double da = a - level, db = b - level;
      const bool opposite = da * db < 0.0;
      const bool both = std::min(std::abs(da), std::abs(db)) >= min_band_ratio * std::max(std::abs(da), std::abs(db));
      const bool level_again = std::abs(fb - fa) <= 0.5 * std::abs(b - a);
      if (opposite && both && level_again) r.profile_ok.at<uchar>(y, x) = 255;
    }
  return r;
}

FrontResponse dark_line_response(const cv::Mat& image, double sigma_px) {
  const cv::Mat L = smoothed(image, sigma_px);
  const cv::Mat Lxx = derivative(L, 2, 0), Lyy = derivative(L, 0, 2), Lxy = derivative(L, 1, 1);
  FrontResponse r{cv::Mat(L.size(), CV_32F), cv::Mat(L.size(), CV_32F), cv::Mat(L.size(), CV_32F),
                  cv::Mat(L.size(), CV_8U, cv::Scalar(0))};
  const double side = 2.5 * sigma_px;
  for (int y = 0; y < L.rows; ++y)
    for (int x = 0; x < L.cols; ++x) {
      const double a = Lxx.at<float>(y, x), b = Lxy.at<float>(y, x), c = Lyy.at<float>(y, x);
      // Larger eigenvalue of [[a, b], [b, c]] and its eigenvector: the curvature across a valley.
      const double half_diff = 0.5 * (a - c), root = std::hypot(half_diff, b);
      const double lambda = 0.5 * (a + c) + root;
      double nx = b, ny = lambda - a;
      if (std::hypot(nx, ny) < 1e-12) { nx = lambda - c; ny = b; }
      const double len = std::hypot(nx, ny);
      if (len < 1e-12) { nx = 1.0; ny = 0.0; } else { nx /= len; ny /= len; }
      r.strength.at<float>(y, x) = static_cast<float>(sigma_px * sigma_px * std::max(lambda, 0.0));
      r.normal_x.at<float>(y, x) = static_cast<float>(nx);
      r.normal_y.at<float>(y, x) = static_cast<float>(ny);
      const double centre = L.at<float>(y, x);
      const double s1 = bilinear(L, x - side * nx, y - side * ny) - centre;
      const double s2 = bilinear(L, x + side * nx, y + side * ny) - centre;
      if (s1 > 0.0 && s2 > 0.0 && std::abs(s1 - s2) <= 0.5 * std::max(s1, s2))
        r.profile_ok.at<uchar>(y, x) = 255;
    }
  return r;
}

FrontResponse front_response(const cv::Mat& image, FrontProfile profile, double sigma_px, double min_band_ratio) {
  return profile == FrontProfile::band_pair ? band_pair_response(image, sigma_px, min_band_ratio)
                                            : dark_line_response(image, sigma_px);
}

}  // namespace stresswave::imaging
