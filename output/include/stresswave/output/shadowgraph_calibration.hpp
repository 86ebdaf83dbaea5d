#pragma once
// The photo calibration of a synthetic shadowgraph, so that `stresswave
// photo` measures the simulation's pictures exactly as it measures photographs. Written beside
// each shadowgraph PNG, same stem, `.toml` (the calibration format of docs/scene-format.md):
//   [photo]        time_s, the snapshot's; picture_px, the picture without the caption strip
//                  below it (scale bar, time, title), which is never searched for fronts
//   [calibration]  mm_per_pixel = pixel_size / upscale factor; origin_px, the scene's origin
//                  (the charge centre, x = y = 0); rotation_deg = 0 (the grid is the scene's)
//   [specimen]     the scene's PMMA as an outline, where that is one box (see scene_specimen)
//   [detector]     band_width_mm = 5 h0 (h0 = h_factor x spacing) and band_balance = 0.2: the
//                  simulated front is wider than a photographed one and its bands unequal
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Core>

#include "stresswave/imaging/calibration.hpp"
#include "stresswave/imaging/medium.hpp"
#include "stresswave/sim/scene.hpp"
#include "stresswave/sim/shadowgraph.hpp"

namespace stresswave::cli {

// The grid's pixels scaled up `upscale` times (nearest neighbour, as the PNG is). Pixel
// centres: column c of the grid covers x0 + [c, c + 1) dx, so picture pixel u (centre at u) is at
// x = x0 + (u + 1/2) dx / upscale; images have y down, the scene y up.
imaging::CalibrationParams shadowgraph_calibration(const sim::PixelGrid& grid, int upscale);

// Which points of the scene are PMMA, as a photograph's [specimen] says it: the materials
// named "pmma" (any case) are PMMA. No PMMA region: the whole field is `uniform` air (the
// gas). PMMA regions that are boxes, one holding all the others: `polygon_mm` is that box,
// mirrored about y = 0 when the scene is (axisymmetric, or mirrored at y = 0) and the box
// starts on y = 0; holes that later regions cut in it (the charge) are left out. Anything
// else: neither is set (no outline the detector could use without a person's check).
struct SceneSpecimen {
  std::vector<Eigen::Vector2d> polygon_mm;
  std::optional<imaging::Medium> uniform;
  std::string note;  // what the outline is, for the file's comment
};
SceneSpecimen scene_specimen(const sim::Scene& scene);

// What the detector looks for on the simulation's shadowgraphs: the simulated wave is smeared
// over a few smoothing lengths (its band pair 6 mm wide at h0 = 1.2 mm in the paper's scene),
// and sits on the broad halo of its own leading flank, which makes its bands unequal against
// the local level (0.3 to 1 of each other there): a band pair 5 h0 wide, balance 0.2.
struct SimulatedFrontBands {
  double width_mm;
  double balance;
};
SimulatedFrontBands simulated_front_bands(const sim::Scene& scene);

// The text of the calibration file of a shadowgraph PNG of `png_rows` rows whose picture is
// the grid scaled up by `upscale`, at `time` s.
// `compression_inside`: "bright" for a shadowgraph, "dark" for the Laplacian map (lighter where
// lap(rho) > 0), the band of a compression's pair toward the charge.
std::string shadowgraph_calibration_toml(const sim::PixelGrid& grid, int upscale, int png_rows, double time,
                                         const sim::Scene& scene, const std::string& png_name,
                                         const std::string& compression_inside);

}  // namespace stresswave::cli
