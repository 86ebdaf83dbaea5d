#pragma once
// The scale of a photograph from the specimen itself: two of its straight, parallel edges (its
// width or height, known in millimetres) found in the image near where the user roughly
// marked them. Edges are sharper and longer than any two hand-placed marks, and the plate's
// width is known to a tenth of a millimetre.
#include <array>
#include <optional>

#include <Eigen/Core>
#include <opencv2/core.hpp>

#include "stresswave/imaging/calibration.hpp"

namespace stresswave::imaging {

struct StraightEdge {
  Eigen::Vector2d point_px;   // a point on the edge (the centroid of its samples)
  Eigen::Vector2d direction;  // unit vector along it, in pixels (y down)
  double rms_px = 0.0;        // of the samples about the fitted line
  std::size_t samples = 0;
};

// The straight brightness step within `search_px` of the segment `rough_px` and within 5 deg
// of its direction: Canny edges and a probabilistic Hough transform (Matas et al. 2000) find
// it, then the gradient peak across it, to a fraction of a pixel, at every pixel along it,
// gives the line (total least squares, outliers dropped). `grey`: CV_32FC1. nullopt when no
// such edge is there, or when the brightness step across it (the median over its length) is
// less than 3 times the image's grain (estimate_noise_sigma): a line in grain is no edge.
std::optional<StraightEdge> find_straight_edge(const cv::Mat& grey, const std::array<Eigen::Vector2d, 2>& rough_px,
                                               double search_px);

struct EdgeScale {
  double distance_px = 0.0;  // between the two edges
  double angle_deg = 0.0;    // their direction against the image x axis, counter-clockwise, in (-45, 45]
  double parallel_deg = 0.0; // the angle between them
};

// Both edges found (search: 5 % of each marked length, at least 8 px) and measured; throws
// std::invalid_argument starting "calibration.edges_px: " when an edge is marked too short or
// outside the image, cannot be found, or the two are not parallel within 1 deg or closer than
// 20 px.
EdgeScale measure_specimen_edges(const cv::Mat& grey, const SpecimenEdges& edges);

}  // namespace stresswave::imaging
