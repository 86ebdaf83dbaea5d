#pragma once
// The whole of `stresswave photo` short of files: an image as it comes (a photograph, or a
// synthetic shadowgraph rendered in memory and framed like one) and its calibration in,
// fronts in millimetres out. Photographs and simulations are measured by this one call.
#include <optional>

#include <opencv2/core.hpp>

#include "stresswave/imaging/calibration.hpp"
#include "stresswave/imaging/front_detector.hpp"
#include "stresswave/imaging/specimen.hpp"

namespace stresswave::imaging {

struct FrontOptions {
  Specimen specimen;        // which points are PMMA and which air; default: all PMMA
  DetectorParams detector;  // the fronts' profile and band width, thresholds, ...
  cv::Mat background;       // a no-shot frame of the same size (any depth); empty: none
  // The part of the image that is the picture (the first and last pixel, inclusive): pixels
  // outside it (a caption strip, a data banner, the film's edge) are neither conditioned nor
  // searched for fronts. Unset: the whole image.
  std::optional<cv::Rect> picture_px;
};

// `image`: 8- or 16-bit or float, grey or BGR(A), the size `calibration` was made for. It is
// made grey on [0, 1], cropped to the picture, divided by the background, flattened and
// denoised (condition_photograph), and searched (detect_fronts). Throws std::invalid_argument
// for a size that does not match, a picture outside the image, or the charge centre outside
// the picture.
Detection measure_fronts(const cv::Mat& image, const Calibration& calibration, const FrontOptions& options);

}  // namespace stresswave::imaging
