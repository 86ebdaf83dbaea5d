#pragma once
// From traced curves to fronts: split by medium, circles pulled out of each curve, pieces of
// one circle joined, everything else kept apart.
#include <vector>

#include <Eigen/Core>

#include "stresswave/imaging/front.hpp"
#include "stresswave/imaging/specimen.hpp"

namespace stresswave::imaging {

struct GroupingParams {
  std::size_t min_points = 30;       // smaller pieces are dropped
  double min_length_mm = 5.0;        // so are shorter fronts (length along the front, gaps left out)
  double point_spacing_mm = 0.1;     // points closer than this along a front are thinned out
  double inlier_tolerance_mm = 0.5;  // a point this close to a circle belongs to it
  double circle_rms_mm = 0.4;        // a piece fitting worse than this is not a circle
  double max_radius_mm = 1000.0;     // flatter than this is a line, not a circle
  // An arc whose sagitta is smaller than this, or than `min_sagitta_fraction` of its radius,
  // does not fix its circle (centre and radius trade off along its bisector: with points good
  // to 0.03 mm, a 34 mm arc of radius 100 mm fits radii 4 mm apart equally well): it is kept
  // as a front without a circle.
  double min_sagitta_mm = 1.0;
  double min_sagitta_fraction = 0.04;
  // Nor does one whose radius is uncertain by more than this (its standard error by the block
  // jackknife over tenths of the arc, checked on the final fronts): on short arcs centre and
  // radius trade off, and the points' scatter says little of it (on a 38 deg arc of radius
  // 60 mm with grain: rms 0.012 mm, jackknife 0.19 mm, the fit 0.56 mm off).
  double max_radius_sd_mm = 1e9;
};

// `curves_mm`: traced curves in millimetres. A curve is split where it changes medium; from
// each part circles are taken out one by one by RANSAC (two fronts that touch are two
// circles); parts holding no circle stay as they are, non-circular fronts; circles of one
// medium that fit as one circle are merged (pieces too short to fix a circle alone included); points are put in order along each front and
// thinned. Fronts come out circles first, by radius.
std::vector<Front> group_fronts(const std::vector<std::vector<Eigen::Vector2d>>& curves_mm,
                                const Specimen& specimen, const GroupingParams& params);

}  // namespace stresswave::imaging
