#pragma once
// Where a front crosses each pixel, and how strongly: the local response of the image to the
// front's profile at one scale, with the direction across the front.
#include <opencv2/core.hpp>

namespace stresswave::imaging {

// What a front looks like across it.
enum class FrontProfile {
  band_pair,  // a shadowgraph front: a dark and a bright band side by side (either order)
  dark_line,  // a schlieren shock or a thin shadow: one dark line on a lighter background
};

struct FrontResponse {
  cv::Mat strength;     // CV_32F, scale-normalised response, larger on a front
  cv::Mat normal_x;     // CV_32F unit vector across the front
  cv::Mat normal_y;
  cv::Mat profile_ok;   // CV_8U, 255 where the neighbourhood has the profile's shape
};

// Edge response of a dark/bright band pair: the Gaussian-derivative gradient at `sigma_px`
// peaks on the zero crossing between the two bands, which is where the density jump is. A
// pixel passes the profile test when the image is darker than the local background on one side
// and brighter on the other, the weaker band at least `min_band_ratio` of the stronger, and
// level again further out (a step edge, a silhouette or the specimen's outline is not a front).
FrontResponse band_pair_response(const cv::Mat& image, double sigma_px, double min_band_ratio = 0.35);

// Ridge response of a dark line: the larger Hessian eigenvalue at `sigma_px` (Steger, 1998),
// with the profile test that both sides are lighter, alike (not the dark side of a step).
FrontResponse dark_line_response(const cv::Mat& image, double sigma_px);

FrontResponse front_response(const cv::Mat& image, FrontProfile profile, double sigma_px, double min_band_ratio = 0.35);

}  // namespace stresswave::imaging
