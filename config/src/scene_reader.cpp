#include "stresswave/config/scene_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <sstream>

#include <fmt/format.h>

#include "stresswave/sim/shape.hpp"
#include "stresswave/config/toml_reader.hpp"

namespace stresswave::cli {

namespace {

using sim::Scene;

// One value of an option: its name, what it selects, and the older names still accepted
// (the paper's equation numbers; docs/equations.md maps them).
template <class Enum>
struct Named {
  std::string name;
  Enum value;
  std::vector<std::string> aliases = {};
};

// The first name is the default.
template <class Enum>
Enum read_enum(TomlReader& t, std::string_view key, const std::vector<Named<Enum>>& names) {
  std::vector<std::string> accepted;
  for (const auto& n : names) {
    accepted.push_back(n.name);
    accepted.insert(accepted.end(), n.aliases.begin(), n.aliases.end());
  }
  const std::string value = t.choice_or(key, names.front().name, accepted);
  for (const auto& n : names)
    if (n.name == value || std::find(n.aliases.begin(), n.aliases.end(), value) != n.aliases.end()) return n.value;
  return names.front().value;
}

sim::Eos read_eos(TomlReader& t) {
  const std::string kind = t.choice("eos", {"ideal_gas", "mie_gruneisen", "jwl"});
  const auto positive = Bounds::positive();
  if (kind == "ideal_gas") return sim::IdealGas{t.number("gamma", {1.0, 10.0, true, false})};
  if (kind == "mie_gruneisen")
    return sim::MieGruneisen{t.number("rho0", positive), t.number("c0", positive),
                             t.number("s", {0.0, 10.0}), t.number("gamma0", {0.0, 10.0})};
  return sim::Jwl{t.number("rho0", positive),        t.number("A", Bounds::non_negative()),
                  t.number("B", Bounds::non_negative()), t.number("R1", positive),
                  t.number("R2", positive),          t.number("omega", {0.0, 2.0, true, false})};
}

// A programmed burn: a JWL explosive, D > 0, lit at a point of the domain.
sim::Burn read_burn(TomlReader& parent, const sim::Material& material, const Scene& scene) {
  if (!std::holds_alternative<sim::Jwl>(material.eos))
    parent.fail("burn", fmt::format("is a programmed burn, and material {} is a {}; allowed: burn only for eos = \"jwl\"",
                                    material.name, sim::eos_name(material.eos)));
  TomlReader t = parent.table("burn");
  sim::Burn burn;
  burn.detonation_velocity = t.number("detonation_velocity", Bounds::positive());
  burn.origin = t.numbers("origin", scene.dimension);
  for (int k = 0; k < scene.dimension; ++k)
    if (burn.origin[k] < scene.domain_lower[k] || burn.origin[k] > scene.domain_upper[k])
      t.fail("origin", fmt::format("lies outside the domain on axis {} ({:g} against [{:g}, {:g}]); allowed: a point "
                                   "within [domain] lower..upper", k, burn.origin[k], scene.domain_lower[k],
                                   scene.domain_upper[k]));
  burn.time = t.number_or("time", 0.0, Bounds::non_negative());
  t.finish();
  return burn;
}

// Strength (shear_modulus, yield_stress) only on a solid: a material whose EOS carries tension.
// shear_modulus = 0 is none (a fluid), as where it is absent, whatever yield_stress says.
void read_strength(TomlReader& t, sim::Material& material) {
  const bool has_modulus = t.has("shear_modulus");
  if (!has_modulus && !t.has("yield_stress")) return;
  const char* key = has_modulus ? "shear_modulus" : "yield_stress";
  if (!sim::carries_tension(material.eos))
    t.fail(key, fmt::format("gives strength, and a {} is a fluid; allowed: strength only on a solid (mie_gruneisen)",
                            sim::eos_name(material.eos)));
  if (has_modulus) material.shear_modulus = t.number("shear_modulus", Bounds::non_negative());
  if (!t.has("yield_stress")) return;
  if (!has_modulus) t.fail("yield_stress", "needs shear_modulus (Pa) on the same material");
  const double yield = t.number("yield_stress", Bounds::positive());
  // shear_modulus = 0 turns a solid's strength off (--set on a scene that has it): its yield
  // stress then has no part
  if (material.has_strength()) material.yield_stress = yield;
}

// The artificial stress's epsilon (default 0.3, 0 none), a term of the stress: with strength only.
void read_artificial_stress(TomlReader& t, sim::Material& material) {
  if (!t.has("artificial_stress")) return;
  if (!t.has("shear_modulus"))
    t.fail("artificial_stress", "needs shear_modulus (Pa) on the same material; allowed: artificial_stress only on a "
                                "solid with strength");
  material.artificial_stress = t.number("artificial_stress", Bounds::non_negative());
}

// The spall strength: a tension the EOS can hold with a real sound speed, on a solid.
void read_spall(TomlReader& t, sim::Material& material) {
  if (!t.has("spall_stress")) return;
  if (!sim::carries_tension(material.eos))
    t.fail("spall_stress", fmt::format("is a tensile failure, and a {} carries no tension; allowed: spall_stress only "
                                       "on a solid (mie_gruneisen)", sim::eos_name(material.eos)));
  material.spall_stress = t.number("spall_stress", {0.0, -sim::min_pressure(material.eos), true, true});
}

// Grady-Kipp damage (docs/equations.md, Damage): on a solid with strength, in place of a
// spall strength.
void read_damage(TomlReader& t, sim::Material& material) {
  if (!t.has("damage")) return;
  if (!sim::carries_tension(material.eos))
    t.fail("damage", fmt::format("is a tensile failure, and a {} carries no tension; allowed: [damage] only on a solid "
                                 "(mie_gruneisen) with shear_modulus", sim::eos_name(material.eos)));
  if (!material.has_strength())
    t.fail("damage", "needs shear_modulus (Pa) > 0 on the same material (damage takes the deviatoric stress); "
                     "allowed: [damage] only on a solid with strength");
  if (material.can_spall())
    t.fail("spall_stress", "and [damage] are two tensile failure models; allowed: one of them");
  TomlReader d = t.table("damage");
  d.choice("model", {"grady_kipp"});
  sim::GradyKipp model;
  model.weibull_k = d.number("weibull_k", Bounds::positive());
  model.weibull_m = d.number("weibull_m", Bounds::positive());
  model.crack_speed = d.number_or("crack_speed", model.crack_speed, {0.0, 1.0, true, false});
  model.seed = static_cast<std::uint64_t>(d.integer_or("seed", 1, 0, std::numeric_limits<long long>::max()));
  d.finish();
  material.damage = model;
}

// The tensile floor p_min must be a tension the EOS can hold with a real sound speed.
sim::Material read_material(TomlReader& t, const std::string& name, const Scene& scene) {
  sim::Material material{name, read_eos(t)};
  if (t.has("burn")) material.burn = read_burn(t, material, scene);
  read_strength(t, material);
  read_artificial_stress(t, material);
  read_spall(t, material);
  read_damage(t, material);
  if (!t.has("p_min")) return material;
  const double deepest = sim::min_pressure(material.eos);
  if (!sim::carries_tension(material.eos))
    t.fail("p_min", fmt::format("is a tensile floor, and a {} carries no tension; allowed: p_min only for a "
                                "material that does (mie_gruneisen)", sim::eos_name(material.eos)));
  material.p_min = t.number("p_min", {deepest, 0.0, true, false});
  return material;
}

sim::Shape read_shape(TomlReader& region, int dim) {
  TomlReader shape = region.table("shape");
  const bool box = shape.has("box"), circle = shape.has("circle"), polygon = shape.has("polygon"),
             cylinder = shape.has("cylinder");
  if (box + circle + polygon + cylinder != 1)
    shape.fail("", "needs exactly one of box = {lower, upper}, circle = {center, radius}, polygon = {points}, "
                   "cylinder = {center, axis, radius, length}");
  sim::Shape out;
  if (box) {
    TomlReader b = shape.table("box");
    sim::Box s{b.numbers("lower", dim), b.numbers("upper", dim)};
    for (int k = 0; k < dim; ++k)
      if (s.upper[k] <= s.lower[k]) b.fail("upper", "must exceed lower on every axis");
    b.finish();
    out = s;
  } else if (circle) {
    TomlReader c = shape.table("circle");
    out = sim::Circle{c.numbers("center", dim), c.number("radius", Bounds::positive())};
    c.finish();
  } else if (cylinder) {
    TomlReader c = shape.table("cylinder");
    if (dim != 3) c.fail("", fmt::format("cylinders need dimension = 3 (in 2D a box is the cut through one); this scene has {}", dim));
    sim::Cylinder s{c.numbers("center", 3), c.numbers("axis", 3), c.number("radius", Bounds::positive()),
                    c.number("length", Bounds::positive())};
    const double norm = std::sqrt(s.axis[0] * s.axis[0] + s.axis[1] * s.axis[1] + s.axis[2] * s.axis[2]);
    if (!(norm > 0.0) || !std::isfinite(norm))
      c.fail("axis", "is the zero vector; allowed: any non-zero direction, e.g. [1, 0, 0]");
    for (double& a : s.axis) a /= norm;
    c.finish();
    out = s;
  } else {
    TomlReader p = shape.table("polygon");
    if (dim != 2) p.fail("points", fmt::format("polygons need dimension = 2; this scene has {}", dim));
    sim::Polygon s{p.number_rows("points", 2)};
    if (s.points.size() < 3) p.fail("points", "needs at least 3 vertices");
    p.finish();
    out = s;
  }
  shape.finish();
  return out;
}

int material_index(TomlReader& t, std::string_view key, const Scene& scene) {
  const std::string name = t.string(key);
  for (std::size_t m = 0; m < scene.materials.size(); ++m)
    if (scene.materials[m].name == name) return static_cast<int>(m);
  std::string known;
  for (const auto& m : scene.materials) known += (known.empty() ? "" : ", ") + m.name;
  t.fail(key, fmt::format("unknown material \"{}\"; allowed: the [materials] tables ({})", name, known));
}

void read_region(TomlReader& t, const std::string& name, Scene& scene) {
  const int dim = scene.dimension;
  sim::Region r;
  r.name = name;
  r.material = material_index(t, "material", scene);
  r.shape = read_shape(t, dim);
  r.spacing = t.number_or("spacing", scene.sph.spacing, Bounds::positive());
  r.density = t.number("density", Bounds::positive());
  const bool has_p = t.has("pressure"), has_e = t.has("specific_energy");
  if (has_p == has_e) t.fail("pressure", "give exactly one of pressure (Pa) and specific_energy (J/kg)");
  if (has_p) r.pressure = t.number("pressure");
  else r.specific_energy = t.number("specific_energy");
  r.velocity = t.has("velocity") ? t.numbers("velocity", dim) : std::vector<double>(dim, 0.0);
  r.fixed = t.boolean_or("fixed", false);
  t.finish();

  const sim::Eos& eos = scene.materials[r.material].eos;
  const double e = r.specific_energy.value_or(sim::energy_for_pressure(eos, r.density, r.pressure.value_or(0.0)));
  // With no Gruneisen coupling (Gamma0 = 0, omega = 0) the pressure does not depend on e, so no
  // energy gives a pressure that is not the cold curve's.
  if (!std::isfinite(e))
    t.fail("pressure", fmt::format("cannot be reached by any specific energy with the {} EOS of material {} (its "
                                   "pressure does not depend on the energy); allowed: specific_energy (J/kg)",
                                   sim::eos_name(eos), scene.materials[r.material].name));
  if (!sim::carries_tension(eos) && e < 0.0)
    t.fail(has_p ? "pressure" : "specific_energy",
           fmt::format("gives a negative specific energy ({:.4g} J/kg) for material {}; allowed: a state with e >= 0",
                       e, scene.materials[r.material].name));
  if (!(r.density < sim::max_density(eos)))
    t.fail("density", fmt::format("is past where the {} EOS of material {} holds; allowed: rho < {:.6g}",
                                  sim::eos_name(eos), scene.materials[r.material].name, sim::max_density(eos)));
  const sim::Extent box = sim::bounding_box(r.shape, dim);
  const double tol = 1e-9 * (scene.domain_upper[0] - scene.domain_lower[0]);
  // A shape may cross the axis or a mirror plane x_k = 0: only its part at x_k >= 0 is filled.
  for (int k = 0; k < dim; ++k)
    if ((box.lower[k] < scene.domain_lower[k] - tol && !(scene.mirror[k] || (k == 1 && scene.geometry == sim::Geometry::axisymmetric))) ||
        box.upper[k] > scene.domain_upper[k] + tol)
      t.fail("shape", fmt::format("reaches outside the domain on axis {} ([{:g}, {:g}] against the domain's [{:g}, {:g}])",
                                  k, box.lower[k], box.upper[k], scene.domain_lower[k], scene.domain_upper[k]));
  scene.regions.push_back(std::move(r));
}

// domain.mirror: the axes whose plane x_a = 0 is a symmetry plane; it must be the domain's lower
// face on that axis (the particles lie on its side x_a >= 0) and not periodic. domain.mirror_y
// (2D) is mirror = ["y"].
void read_mirror(TomlReader& d, Scene& scene) {
  const int dim = scene.dimension;
  const std::vector<std::string> names{"x", "y", "z"};
  std::vector<std::string> listed = d.has("mirror") ? d.strings("mirror") : std::vector<std::string>{};
  for (const auto& axis : listed) {
    const auto it = std::find(names.begin(), names.end(), axis);
    if (it == names.end())
      d.fail("mirror", fmt::format("names the axis \"{}\"; allowed: \"x\", \"y\", \"z\"", axis));
    const int a = static_cast<int>(it - names.begin());
    if (a >= dim)
      d.fail("mirror", fmt::format("names the axis {} of a {}D scene; allowed: the first {} of x, y, z", axis, dim, dim));
    if (scene.mirror[a]) d.fail("mirror", fmt::format("names the axis {} twice; allowed: each axis once", axis));
    scene.mirror[a] = true;
  }
  if (d.boolean_or("mirror_y", false)) {
    if (dim != 2 || scene.domain_lower[1] != 0.0)
      d.fail("mirror_y", "needs dimension = 2 and lower[1] = 0 (the mirror is the plane y = 0)");
    scene.mirror[1] = true;
  }
  for (int a = 0; a < dim; ++a) {
    if (!scene.mirror[a]) continue;
    if (scene.domain_lower[a] != 0.0)
      d.fail("mirror", fmt::format("puts a plane at {} = 0, but the domain's lower face on that axis is at {:g} m; "
                                   "allowed: lower[{}] = 0 (a mirror is the plane through the origin at the lower face)",
                                   names[a], scene.domain_lower[a], a));
    if (scene.periodic[a])
      d.fail("mirror", fmt::format("mirrors the periodic axis {}; allowed: an axis that is not periodic", names[a]));
  }
}

void read_sph(TomlReader t, Scene& scene) {
  auto& s = scene.sph;
  s.spacing = t.number("spacing", Bounds::positive());
  t.choice_or("kernel", "cubic_spline", {"cubic_spline"});
  s.h_factor = t.number_or("h_factor", s.h_factor, {0.5, 5.0});
  s.pressure_gradient = read_enum<sim::PressureGradient>(
      t, "pressure_gradient",
      {{"density_product", sim::PressureGradient::eq9, {"eq9"}},
       {"symmetric", sim::PressureGradient::eq8, {"eq8"}},
       {"grad_h", sim::PressureGradient::grad_h}});
  s.smoothing = read_enum<sim::Smoothing>(t, "smoothing",
                                          {{"neighbour_count", sim::Smoothing::eq7, {"eq7"}},
                                           {"density", sim::Smoothing::density},
                                           {"fixed", sim::Smoothing::fixed}});
  s.continuity = read_enum<sim::Continuity>(t, "continuity",
                                            {{"volume", sim::Continuity::volume},
                                             {"mass", sim::Continuity::eq10, {"eq10"}},
                                             {"summation", sim::Continuity::summation}});
  s.energy = read_enum<sim::EnergyEquation>(
      t, "energy",
      {{"compatible", sim::EnergyEquation::compatible}, {"pair_average", sim::EnergyEquation::eq10, {"eq10"}}});
  s.neighbour_search = read_enum<sim::NeighbourSearch>(
      t, "neighbour_search", {{"cell_list", sim::NeighbourSearch::cell_list}, {"tree", sim::NeighbourSearch::tree}});
  s.viscosity_alpha = t.number_or("viscosity_alpha", s.viscosity_alpha, Bounds::non_negative());
  s.viscosity_beta = t.number_or("viscosity_beta", s.viscosity_beta, Bounds::non_negative());
  s.viscosity_switch = read_enum<sim::ViscositySwitch>(
      t, "viscosity_switch",
      {{"none", sim::ViscositySwitch::none}, {"morris_monaghan", sim::ViscositySwitch::morris_monaghan}});
  s.viscosity_alpha_min = t.number_or("viscosity_alpha_min", std::min(s.viscosity_alpha_min, s.viscosity_alpha), {0.0, s.viscosity_alpha});
  s.balsara = t.boolean_or("balsara", s.balsara);
  s.conductivity_alpha = t.number_or("conductivity_alpha", s.conductivity_alpha, Bounds::non_negative());
  s.kernel_correction = t.boolean_or("kernel_correction", s.kernel_correction);
  s.deconvolve_stress = t.boolean_or("deconvolve_stress", s.deconvolve_stress);
  s.strength_gradient = read_enum<sim::StrengthGradient>(
      t, "strength_gradient",
      {{"kernel", sim::StrengthGradient::kernel},
       {"quadratic", sim::StrengthGradient::quadratic},
       {"total_lagrangian", sim::StrengthGradient::total_lagrangian}});
  s.hourglass = t.number_or("hourglass", s.hourglass, Bounds::non_negative());
  // grad-h solves h from the summed density (docs/equations.md "Grad-h"): planar, no mirror ghosts
  if (s.pressure_gradient == sim::PressureGradient::grad_h) {
    const bool mirrored = std::find(scene.mirror.begin(), scene.mirror.end(), true) != scene.mirror.end();
    if (s.continuity != sim::Continuity::summation || s.smoothing != sim::Smoothing::density ||
        scene.geometry != sim::Geometry::planar || mirrored)
      t.fail("pressure_gradient", "\"grad_h\" needs continuity = \"summation\", smoothing = \"density\", planar "
                                  "geometry and no mirror; allowed otherwise: \"density_product\", \"symmetric\"");
  }
  s.fixed_dt = t.number_or_keyword("dt", "cfl", Bounds::positive());
  s.cfl = t.number_or("cfl", s.cfl, {0.0, 1.0, true, false});
  s.max_h_growth = t.number_or("max_h_growth", s.max_h_growth, {1.0, 1e6, true, false});
  s.min_dt_fraction = t.number_or("min_dt_fraction", s.min_dt_fraction, {0.0, 1.0, false, true});
  s.neighbour_skin = t.number_or("neighbour_skin", s.neighbour_skin, {0.0, 2.0});
  s.relaxation_steps = static_cast<int>(t.integer_or("relaxation_steps", s.relaxation_steps, 0, 100000));
  if (s.relaxation_steps > 0 && scene.geometry == sim::Geometry::axisymmetric)
    t.fail("relaxation_steps", "relaxes planar kernel sums, and the ring weights of an axisymmetric scene are not "
                               "those (there it made a spacing jump worse: docs/verification.md, \"Spacing jumps\"); "
                               "allowed: 0 in an axisymmetric scene");
  t.finish();
}

// The quadratic gradient (sph_rates_quadratic.hpp) and total Lagrangian SPH (total_lagrangian.hpp)
// are written for one solid in 2D planar geometry, with the fixed scheme's viscosity and an
// integrated density; they replace the kernel-gradient correction. Total Lagrangian SPH takes
// its kernel, neighbours and volumes from the initial configuration: fixed smoothing lengths,
// no periodic axis; it has no tensile instability, and its stress is the material's alone (no
// artificial stress, and the tensile failures are not written for it).
void check_strength_gradient(const TomlReader& t, const Scene& scene) {
  const auto& s = scene.sph;
  if (s.strength_gradient == sim::StrengthGradient::kernel) return;
  const bool total_lagrangian = s.strength_gradient == sim::StrengthGradient::total_lagrangian;
  const bool mirrored = std::find(scene.mirror.begin(), scene.mirror.end(), true) != scene.mirror.end();
  const bool one_solid = std::all_of(scene.regions.begin(), scene.regions.end(), [&](const sim::Region& r) {
    return r.material == scene.regions.front().material && scene.materials[r.material].has_strength();
  });
  if (scene.dimension != 2 || scene.geometry != sim::Geometry::planar || mirrored || !one_solid ||
      s.continuity == sim::Continuity::summation || s.pressure_gradient == sim::PressureGradient::grad_h ||
      s.energy != sim::EnergyEquation::compatible || s.kernel_correction || s.deconvolve_stress ||
      s.viscosity_switch != sim::ViscositySwitch::none || s.balsara || s.conductivity_alpha != 0.0)
    t.fail("strength_gradient",
           fmt::format("\"{}\" needs dimension = 2, planar geometry, no mirror, every region of one material with "
                       "shear_modulus, continuity \"mass\" or \"volume\", energy \"compatible\", no kernel_correction, "
                       "deconvolve_stress, viscosity_switch, balsara or conductivity_alpha; allowed otherwise: \"kernel\"",
                       total_lagrangian ? "total_lagrangian" : "quadratic"));
  if (!total_lagrangian) return;
  const sim::Material& solid = scene.materials[scene.regions.front().material];
  const bool periodic = std::find(scene.periodic.begin(), scene.periodic.end(), true) != scene.periodic.end();
  if (s.smoothing != sim::Smoothing::fixed || periodic || solid.artificial_stress != 0.0 || solid.can_fail_in_tension())
    t.fail("strength_gradient",
           fmt::format("\"total_lagrangian\" needs smoothing = \"fixed\", no periodic axis, and on the solid ({}) "
                       "artificial_stress = 0 and no spall_stress or damage; allowed otherwise: \"kernel\"",
                       solid.name));
}

// The blast's centre lies in the domain; its radius, 2 h of the scene unless given, reaches at
// least one lattice spacing, so that some particle takes the energy.
sim::EnergyDeposit read_blast(TomlReader& t, const Scene& scene) {
  const int dim = scene.dimension;
  sim::EnergyDeposit blast;
  blast.energy = t.number("energy", Bounds::positive());
  blast.center = t.numbers("center", dim);
  for (int k = 0; k < dim; ++k)
    if (blast.center[k] < scene.domain_lower[k] || blast.center[k] > scene.domain_upper[k])
      t.fail("center", "lies outside the domain; allowed: a point within [domain] lower..upper");
  double spacing = scene.sph.spacing;
  for (const auto& r : scene.regions) spacing = std::max(spacing, r.spacing);
  blast.radius = t.number_or("radius", 2.0 * scene.sph.h_factor * scene.sph.spacing, {spacing, std::numeric_limits<double>::infinity()});
  t.finish();
  return blast;
}

}  // namespace

LoadedScene read_scene(const std::string& path, const std::vector<std::string>& overrides) {
  toml::table root = parse_toml_file(path);
  for (const auto& o : overrides) apply_override(root, o, path);
  LoadedScene out;
  {
    std::ostringstream text;
    text << root;
    out.text = text.str();
  }
  {
    toml::table decisive = root;
    if (auto* s = decisive["scene"].as_table())
      for (const char* key : {"threads", "checkpoint_every"}) s->erase(key);
    std::ostringstream text;
    text << decisive;
    out.decisive_text = text.str();
  }
  Scene& scene = out.scene;
  TomlReader top(root, path);

  TomlReader s = top.table("scene");
  scene.dimension = static_cast<int>(s.integer("dimension", 1, 3));
  const int dim = scene.dimension;
  const std::string geometry = s.choice_or("geometry", "planar", {"planar", "axisymmetric"});
  if (geometry == "axisymmetric") {
    if (dim != 2) s.fail("geometry", "axisymmetric needs dimension = 2 (x the axis, y the radius)");
    scene.geometry = sim::Geometry::axisymmetric;
  }
  scene.t_end = s.number("t_end", Bounds::positive());
  scene.outputs = s.has("outputs") ? s.numbers("outputs", -1, {0.0, scene.t_end}) : std::vector<double>{};
  scene.threads = static_cast<int>(s.integer_or("threads", 0, 0, 1024));
  scene.checkpoint_every = s.number_or("checkpoint_every", scene.checkpoint_every, Bounds::non_negative());
  s.finish();

  TomlReader d = top.table("domain");
  scene.domain_lower = d.numbers("lower", dim);
  scene.domain_upper = d.numbers("upper", dim);
  for (int k = 0; k < dim; ++k)
    if (scene.domain_upper[k] <= scene.domain_lower[k]) d.fail("upper", "must exceed lower on every axis");
  scene.periodic = d.has("periodic") ? d.booleans("periodic", dim) : std::vector<bool>(dim, false);
  read_mirror(d, scene);
  if (scene.geometry == sim::Geometry::axisymmetric && scene.domain_lower[1] < 0.0)
    d.fail("lower", "reaches below the axis; allowed: lower[1] >= 0 (y is the radius in an axisymmetric scene)");
  d.finish();

  const TomlReader sph = top.table("sph");
  read_sph(sph, scene);

  TomlReader materials = top.table("materials");
  for (auto& [name, m] : materials.tables_in_order()) {
    scene.materials.push_back(read_material(m, name, scene));
    m.finish();
  }
  if (scene.materials.empty()) materials.fail("", "needs at least one [materials.NAME] table");

  TomlReader regions = top.table("regions");
  for (auto& [name, r] : regions.tables_in_order()) read_region(r, name, scene);
  if (scene.regions.empty()) regions.fail("", "needs at least one [regions.NAME] table");
  check_strength_gradient(sph, scene);

  if (auto blast = top.optional_table("blast")) scene.blast = read_blast(*blast, scene);

  if (auto gauges = top.optional_table("gauges")) {
    for (auto& [name, g] : gauges->tables_in_order()) {
      sim::GaugeSpec spec;
      spec.name = name;
      spec.position = g.numbers("position", dim);
      std::vector<std::string> quantities{"pressure", "density", "velocity_x"};
      if (dim >= 2) quantities.push_back("velocity_y");
      if (dim >= 3) quantities.push_back("velocity_z");
      spec.quantity = g.choice_or("quantity", "pressure", quantities);
      if (g.has("material")) spec.material = material_index(g, "material", scene);
      if (g.has("distance_m")) spec.distance_m = g.number("distance_m", Bounds::positive());
      g.finish();
      scene.gauges.push_back(spec);
    }
  }
  out.shadowgraph = read_shadowgraph(top, root, scene);
  top.finish();
  return out;
}

}  // namespace stresswave::cli
