// Radius error against grain on the drawn paper scene at t = 24 us (the incident wave and
// the second wave, both about the charge, no reflection yet): the table in
// data/photos/README.md. For each grain level and 5 seeds: which true fronts come out as
// circles, their radius and centre errors, and how many fronts match no true front.
#include <cmath>
#include <cstdio>

#include <fmt/format.h>

#include "paper_scene.hpp"
#include "stresswave/imaging/film_degradation.hpp"
#include "stresswave/imaging/measure_fronts.hpp"

using namespace stresswave::imaging;

int main() {
  const cv::Size size(400, 400);
  const Calibration cal(synthetic::paper_framing(0.2731, 1.5, size), size);
  const synthetic::PaperScene scene(24.0);
  const cv::Mat clean = synthetic::render_paper_scene(scene, cal);
  FrontOptions options;
  options.specimen = Specimen(scene.polygon_mm);
  options.detector.min_radius_mm = 8.0;
  std::printf("| grain sigma (of full scale) | grain / ISW2 contrast | ISW found | ISW2 found | max radius error mm (px) | max centre error mm | fronts matching no truth |\n");
  std::printf("|---|---|---|---|---|---|---|\n");
  for (double grain : {0.0, 0.01, 0.02, 0.04, 0.06, 0.08, 0.10, 0.13, 0.16, 0.20}) {
    int found[2] = {0, 0}, wrong = 0;
    double max_dr = 0.0, max_dc = 0.0;
    for (std::uint64_t seed = 1; seed <= 5; ++seed) {
      FilmDegradation film{1.2, 0.35, 0.25, grain, 8};
      const cv::Mat photo = degrade_like_film(clean, film, seed);
      const Detection d = measure_fronts(photo, cal, options);
      for (const auto& f : d.fronts) {
        bool matched = false;
        for (std::size_t k = 0; k < 2; ++k) {
          const auto& truth = scene.circles[k];
          double median = 0.0;
          std::vector<double> dist;
          for (const auto& q : f.points_mm) dist.push_back(std::abs((q - truth.center_mm).norm() - truth.radius_mm));
          std::nth_element(dist.begin(), dist.begin() + dist.size() / 2, dist.end());
          median = dist[dist.size() / 2];
          if (median > 1.0) continue;
          matched = true;
          if (f.circle_mm) {
            ++found[k];
            max_dr = std::max(max_dr, std::abs(f.circle_mm->radius - truth.radius_mm));
            max_dc = std::max(max_dc, (f.circle_mm->center - truth.center_mm).norm());
          }
        }
        if (!matched) ++wrong;
      }
    }
    std::printf("| %.2f | %.2f | %d/5 | %d/5 | %s | %s | %d |\n", grain, grain / (0.18 * 0.6), found[0], found[1],
                found[0] + found[1] ? fmt::format("{:.3f} ({:.2f})", max_dr, max_dr / cal.mm_per_pixel()).c_str() : "-",
                found[0] + found[1] ? fmt::format("{:.3f}", max_dc).c_str() : "-", wrong);
  }
  return 0;
}
