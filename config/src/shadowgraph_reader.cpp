#include "stresswave/config/shadowgraph_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <iterator>
#include <map>

#include <fmt/format.h>

namespace stresswave::cli {

namespace {

std::string lower_case(std::string s) {
  for (auto& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

std::string material_list(const sim::Scene& scene) {
  std::string out;
  for (const auto& m : scene.materials) out += (out.empty() ? "" : ", ") + m.name;
  return out;
}

bool is_material(const sim::Scene& scene, const std::string& name) {
  return std::any_of(scene.materials.begin(), scene.materials.end(), [&](const auto& m) { return m.name == name; });
}

// The times the simulation writes a snapshot at: scene.outputs and t_end, sorted, no repeats.
std::vector<double> snapshot_times(const sim::Scene& scene) {
  std::vector<double> t = scene.outputs;
  t.push_back(scene.t_end);
  std::sort(t.begin(), t.end());
  t.erase(std::unique(t.begin(), t.end()), t.end());
  return t;
}

std::string join_times(const std::vector<double>& times) {
  std::string out;
  for (double t : times) out += (out.empty() ? "" : ", ") + fmt::format("{:g}", t);
  return out;
}

std::vector<ShadowgraphProduct> read_products(TomlReader& t, const toml::table& raw) {
  const std::vector<ShadowgraphProduct> all{ShadowgraphProduct::density, ShadowgraphProduct::laplacian,
                                            ShadowgraphProduct::optical, ShadowgraphProduct::max_shear,
                                            ShadowgraphProduct::principal_stress};
  if (!t.has("products")) return {all.begin(), all.begin() + 3};
  const std::string allowed = "a non-empty array of \"density\", \"laplacian\", \"optical\", \"max_shear\", "
                              "\"principal_stress\" (each at most once)";
  const toml::array* array = raw.get("products")->as_array();
  if (!array || array->empty()) t.fail("products", "is not " + allowed);
  std::vector<ShadowgraphProduct> out;
  for (const auto& item : *array) {
    const auto name = item.value_exact<std::string>();
    if (!name) t.fail("products", "holds an entry that is not a string; allowed: " + allowed);
    const auto it = std::find_if(all.begin(), all.end(), [&](auto p) { return *name == product_name(p); });
    if (it == all.end()) t.fail("products", fmt::format("holds \"{}\"; allowed: {}", *name, allowed));
    if (std::find(out.begin(), out.end(), *it) != out.end())
      t.fail("products", fmt::format("names \"{}\" twice; allowed: {}", *name, allowed));
    out.push_back(*it);
  }
  return out;
}

std::vector<double> read_times(TomlReader& t, const sim::Scene& scene) {
  const std::vector<double> snapshots = snapshot_times(scene);
  if (!t.has("times")) return snapshots;
  const std::vector<double> asked = t.numbers("times", -1, Bounds::non_negative());
  if (asked.empty()) t.fail("times", "is empty; allowed: snapshot times (scene.outputs or scene.t_end)");
  const double tol = 1e-9 * scene.t_end;
  std::vector<double> out;
  for (double a : asked) {
    const auto it = std::find_if(snapshots.begin(), snapshots.end(), [&](double s) { return std::abs(s - a) <= tol; });
    if (it == snapshots.end())
      t.fail("times", fmt::format("holds {:g}, which is not a snapshot time; allowed: times in scene.outputs or "
                                  "scene.t_end ({})",
                                  a, join_times(snapshots)));
    if (std::find(out.begin(), out.end(), *it) == out.end()) out.push_back(*it);  // the exact snapshot time
  }
  std::sort(out.begin(), out.end());
  return out;
}

// A [shadowgraph.NAME] table keyed by material name: every key must be a material of the scene;
// `read` reads one entry. User entries replace the defaults of the same (case-insensitive) name.
template <class T, class Read>
void read_per_material(TomlReader& t, const toml::table& raw, std::string_view key, const sim::Scene& scene,
                       std::map<std::string, T>& table, Read read) {
  auto sub = t.optional_table(key);
  if (!sub) return;
  for (const auto& [name_key, node] : *raw.get(key)->as_table()) {
    const std::string name(name_key.str());
    if (!is_material(scene, name))
      sub->fail(name, fmt::format("is not a material of this scene; allowed: the [materials] tables ({})",
                                  material_list(scene)));
    const T value = read(*sub, name);
    for (auto it = table.begin(); it != table.end();)
      it = lower_case(it->first) == lower_case(name) ? table.erase(it) : std::next(it);
    table[name] = value;
  }
  sub->finish();
}

}  // namespace

const char* product_name(ShadowgraphProduct product) {
  switch (product) {
    case ShadowgraphProduct::density: return "density";
    case ShadowgraphProduct::laplacian: return "laplacian";
    case ShadowgraphProduct::optical: return "optical";
    case ShadowgraphProduct::max_shear: return "max_shear";
    case ShadowgraphProduct::principal_stress: return "principal_stress";
  }
  return "density";
}

std::optional<ShadowgraphRequest> read_shadowgraph(TomlReader& top, const toml::table& root,
                                                   const sim::Scene& scene) {
  auto table = top.optional_table("shadowgraph");
  if (!table) return std::nullopt;
  TomlReader& t = *table;
  const toml::table& raw = *root.get("shadowgraph")->as_table();
  if (scene.dimension == 1)
    top.fail("shadowgraph", "shadowgraphs need scene.dimension = 2 or 3 (a 3D scene is seen along z); this scene has 1");

  ShadowgraphRequest out;
  out.scene = scene;
  sim::ShadowgraphSettings& s = out.settings;
  s.geometry = scene.geometry;
  s.mirror_y = scene.dimension == 3 && scene.mirror[1];  // the snapshot's planes (a plane x = 0 is not seen along z)
  s.mirror_z = scene.dimension == 3 && scene.mirror[2];
  const auto lower = t.numbers("lower", 2), upper = t.numbers("upper", 2);
  for (int k = 0; k < 2; ++k)
    if (!(upper[k] > lower[k]))
      t.fail("upper", fmt::format("must exceed lower on both axes (the field of view is {:g} x {:g} m); allowed: "
                                  "a field of view of non-zero size",
                                  upper[0] - lower[0], upper[1] - lower[1]));
  s.lower = {lower[0], lower[1]};
  s.upper = {upper[0], upper[1]};
  s.pixel_size = t.number_or("pixel_size", s.pixel_size, Bounds::positive());
  try {
    (void)sim::pixel_grid(s);
  } catch (const std::invalid_argument&) {
    t.fail("pixel_size", fmt::format("gives {:.0f} x {:.0f} pixels; allowed: at most 64 Mpixel (a larger pixel_size)",
                                     (upper[0] - lower[0]) / s.pixel_size, (upper[1] - lower[1]) / s.pixel_size));
  }
  out.times = read_times(t, scene);
  out.products = read_products(t, raw);

  if (scene.dimension == 3 && t.has("plate_thickness"))
    t.fail("plate_thickness", "is for 2D scenes; allowed: nothing in a 3D scene, whose rays cross its particles' own thickness");
  s.plate_thickness = t.number_or("plate_thickness", s.plate_thickness, Bounds::positive());
  s.image_distance = t.number_or("image_distance", s.image_distance, Bounds::non_negative());
  s.gladstone_dale_default = t.number_or("gladstone_dale_default", s.gladstone_dale_default, Bounds::non_negative());
  s.laplacian_same_material = t.boolean_or("laplacian_same_material", s.laplacian_same_material);
  if (t.has("laplacian_range")) s.laplacian_range = t.number("laplacian_range", Bounds::positive());
  s.laplacian_percentile = t.number_or("laplacian_percentile", s.laplacian_percentile, {0.0, 100.0, true, false});
  if (t.has("stress_range")) s.stress_range = t.number("stress_range", Bounds::positive());
  s.stress_percentile = t.number_or("stress_percentile", s.stress_percentile, {0.0, 100.0, true, false});
  s.coverage_threshold = t.number_or("coverage_threshold", s.coverage_threshold, {0.0, 1.0, true, true});
  s.axisymmetric_mass = t.choice_or("axisymmetric_mass", "ring", {"ring", "plane"}) == "plane"
                            ? sim::AxisymmetricMass::plane
                            : sim::AxisymmetricMass::ring;

  read_per_material(t, raw, "density_range", scene, s.density_range, [](TomlReader& r, const std::string& name) {
    const auto v = r.numbers(name, 2, Bounds::non_negative());
    if (!(v[1] > v[0])) r.fail(name, fmt::format("is [{:g}, {:g}]; allowed: [lo, hi] with hi > lo (kg/m3)", v[0], v[1]));
    return std::array<double, 2>{v[0], v[1]};
  });
  read_per_material(t, raw, "gladstone_dale", scene, s.gladstone_dale, [](TomlReader& r, const std::string& name) {
    return r.number(name, Bounds::non_negative());
  });
  t.finish();
  return out;
}

}  // namespace stresswave::cli
