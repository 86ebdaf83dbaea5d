#include "stresswave/output/shadowgraph_calibration.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <variant>

#include <fmt/format.h>

namespace stresswave::cli {

namespace {

bool is_pmma(const sim::Scene& scene, const sim::Region& region) {
  std::string name = scene.materials.at(static_cast<std::size_t>(region.material)).name;
  for (auto& c : name) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return name == "pmma";
}

bool holds(const sim::Box& outer, const sim::Box& inner) {
  for (int k = 0; k < 2; ++k)
    if (inner.lower[k] < outer.lower[k] || inner.upper[k] > outer.upper[k]) return false;
  return true;
}

// A TOML float: always with a point or an exponent, so it never reads as an integer.
std::string toml_number(double v) {
  std::string s = fmt::format("{}", v);
  if (s.find_first_of(".eE") == std::string::npos) s += ".0";
  return s;
}

}  // namespace

imaging::CalibrationParams shadowgraph_calibration(const sim::PixelGrid& grid, int upscale) {
  const double dx = grid.pixel_size / upscale;  // m per picture pixel
  imaging::CalibrationParams p;
  p.mm_per_pixel = dx * 1e3;
  p.origin_px = {(0.0 - grid.x0) / dx - 0.5, (grid.y_top - 0.0) / dx - 0.5};
  p.rotation_deg = 0.0;
  return p;
}

SceneSpecimen scene_specimen(const sim::Scene& scene) {
  std::vector<const sim::Box*> boxes;
  bool only_boxes = true;
  for (const auto& region : scene.regions) {
    if (!is_pmma(scene, region)) continue;
    if (const auto* box = std::get_if<sim::Box>(&region.shape)) boxes.push_back(box);
    else only_boxes = false;
  }
  SceneSpecimen out;
  if (boxes.empty() && only_boxes) {
    out.uniform = imaging::Medium::air;
    out.note = "no PMMA in the scene: the whole field is gas";
    return out;
  }
  const auto outer = std::find_if(boxes.begin(), boxes.end(), [&](const sim::Box* b) {
    return std::all_of(boxes.begin(), boxes.end(), [&](const sim::Box* other) { return holds(*b, *other); });
  });
  if (!only_boxes || outer == boxes.end()) {
    out.note = "the scene's PMMA is not one box: outline it by hand";
    return out;
  }
  const sim::Box& b = **outer;
  const bool mirrored = (scene.geometry == sim::Geometry::axisymmetric || scene.mirror[1]) && b.lower[1] == 0.0;
  const double y_low = mirrored ? -b.upper[1] : b.lower[1];
  out.polygon_mm = {{b.lower[0] * 1e3, y_low * 1e3},
                    {b.upper[0] * 1e3, y_low * 1e3},
                    {b.upper[0] * 1e3, b.upper[1] * 1e3},
                    {b.lower[0] * 1e3, b.upper[1] * 1e3}};
  out.note = mirrored ? "the scene's PMMA box with its mirror image in y = 0" : "the scene's PMMA box";
  return out;
}

std::string shadowgraph_calibration_toml(const sim::PixelGrid& grid, int upscale, int png_rows, double time,
                                         const sim::Scene& scene, const std::string& png_name,
                                         const std::string& compression_inside) {
  const imaging::CalibrationParams cal = shadowgraph_calibration(grid, upscale);
  const int width = static_cast<int>(grid.cols) * upscale, height = static_cast<int>(grid.rows) * upscale;
  std::string text = fmt::format(
      "# Calibration of {} for `stresswave photo` (written by `stresswave sim`): the synthetic\n"
      "# shadowgraph's own frame, the scene's origin (the charge centre) at origin_px, y up.\n"
      "[photo]\n"
      "time_s = {}\n"
      "picture_px = [[0, 0], [{}, {}]]   # the picture; the caption strip below it ({} rows) is not searched\n"
      "\n"
      "[calibration]\n"
      "mm_per_pixel = {}   # pixel_size / the PNG's upscale factor {}\n"
      "origin_px = [{}, {}]\n"
      "rotation_deg = 0.0\n",
      png_name, toml_number(time), width - 1, height - 1, png_rows - height, toml_number(*cal.mm_per_pixel), upscale,
      toml_number(cal.origin_px.x()), toml_number(cal.origin_px.y()));
  const SceneSpecimen specimen = scene_specimen(scene);
  text += "\n";
  if (!specimen.polygon_mm.empty()) {
    std::string points;
    for (const auto& q : specimen.polygon_mm)
      points += fmt::format("{}[{}, {}]", points.empty() ? "" : ", ", toml_number(q.x()), toml_number(q.y()));
    text += fmt::format("[specimen]   # {}\npolygon_mm = [{}]\n", specimen.note, points);
  } else if (specimen.uniform) {
    text += fmt::format("[specimen]   # {}\nmedium = \"{}\"\n", specimen.note, imaging::to_string(*specimen.uniform));
  } else {
    text += fmt::format("# [specimen]: {}\n", specimen.note);
  }
  const SimulatedFrontBands bands = simulated_front_bands(scene);
  text += fmt::format(
      "\n[detector]   # the simulated front: a band pair about 5 smoothing lengths wide, its bands unequal\n"
      "band_width_mm = {}\n"
      "band_balance = {}\n"
      "compression_inside = \"{}\"   # the band of a compression's pair toward the charge\n",
      toml_number(bands.width_mm), toml_number(bands.balance), compression_inside);
  return text;
}

SimulatedFrontBands simulated_front_bands(const sim::Scene& scene) {
  const double h0_mm = scene.sph.h_factor * scene.sph.spacing * 1e3;
  return {5.0 * h0_mm, 0.2};
}

}  // namespace stresswave::cli
