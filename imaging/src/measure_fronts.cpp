#include "stresswave/imaging/measure_fronts.hpp"

#include <stdexcept>

#include <fmt/format.h>

#include "stresswave/imaging/conditioning.hpp"
#include "stresswave/imaging/image_io.hpp"

namespace stresswave::imaging {

Detection measure_fronts(const cv::Mat& image, const Calibration& calibration, const FrontOptions& options) {
  const cv::Size size = calibration.image_size();
  auto check_size = [&](const cv::Mat& m, const char* what) {
    if (m.size() != size)
      throw std::invalid_argument(fmt::format("{}: is {} x {} px, the calibration is for {} x {} px; allowed: the same size",
                                              what, m.cols, m.rows, size.width, size.height));
  };
  check_size(image, "the image");
  if (!options.background.empty()) check_size(options.background, "photo.background");
  const cv::Rect picture = options.picture_px.value_or(cv::Rect({0, 0}, size));
  if (picture.empty() || (picture & cv::Rect({0, 0}, size)) != picture)
    throw std::invalid_argument(fmt::format(
        "photo.picture_px: [[{}, {}], [{}, {}]] is not inside the {} x {} px image; allowed: x in [0, {}], y in [0, {}]",
        picture.x, picture.y, picture.x + picture.width - 1, picture.y + picture.height - 1, size.width, size.height,
        size.width - 1, size.height - 1));
  const Calibration cal = calibration.cropped(picture);

  const cv::Mat grey = to_grey_float(image)(picture);
  const cv::Mat background = options.background.empty() ? cv::Mat() : to_grey_float(options.background)(picture);
  const double band_px = band_width_px(options.detector, cal.mm_per_pixel());
  const cv::Mat conditioned = condition_photograph(grey.clone(), background.empty() ? background : background.clone(),
                                                   {band_px});
  return detect_fronts(conditioned, cal, options.specimen, options.detector);
}

}  // namespace stresswave::imaging
