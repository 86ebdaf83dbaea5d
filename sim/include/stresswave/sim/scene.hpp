#pragma once
// A scene: everything a simulation needs, as plain named parameters. The command line reads
// it from a TOML file (config/src/scene_reader.cpp); tests may build one in code. SI units.
#include <array>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "stresswave/sim/eos.hpp"

namespace stresswave::sim {

enum class Geometry { planar, axisymmetric };
// Eq. 9 (the paper's), Eq. 8 (standard symmetric), Eq. 8 with the grad-h terms (summed density)
enum class PressureGradient { eq9, eq8, grad_h };
enum class Smoothing { eq7, density, fixed };  // Eq. 7 update of h, h = h_factor (m/rho)^(1/D), or h0
enum class Continuity { eq10, volume, summation };  // Eq. 10's sum m_j v_ij.gradW, rho_i sum V_j v_ij.gradW,
                                                   // or no equation: rho_i = sum m_j W_ij
enum class EnergyEquation { compatible, eq10 };  // p_i only, or Eq. 10's (p_i + p_j) / 2
enum class NeighbourSearch { cell_list, tree };
enum class ViscositySwitch { none, morris_monaghan };  // alpha fixed, or each particle's alpha_i in time
// The velocity gradient of the stress rate and the stress forces: the kernel sums, the
// quadratic moving-least-squares gradient with its adjoint forces (sph_rates_quadratic.hpp), or
// total Lagrangian SPH on the initial configuration (total_lagrangian.hpp)
enum class StrengthGradient { kernel, quadratic, total_lagrangian };

// Shapes are given with up to three coordinates; only the first `dimension` are used.
struct Box {
  std::vector<double> lower, upper;
};
struct Circle {  // a disc in 2D, a ball in 3D, an interval in 1D
  std::vector<double> center;
  double radius = 0.0;
};
struct Polygon {  // 2D only, vertices in order
  std::vector<std::vector<double>> points;
};
struct Cylinder {  // 3D only: a finite circular cylinder about `center`, its axis along `axis`
  std::vector<double> center, axis;  // axis: any non-zero direction (normalised on reading)
  double radius = 0.0, length = 0.0;
};
using Shape = std::variant<Box, Circle, Polygon, Cylinder>;

struct Region {
  std::string name;
  int material = 0;  // index into Scene::materials
  Shape shape;
  double spacing = 0.0;            // lattice spacing of this region
  double density = 0.0;
  std::optional<double> pressure;  // exactly one of pressure and specific_energy is set
  std::optional<double> specific_energy;
  std::vector<double> velocity;
  bool fixed = false;
};

// A point explosion's energy E, deposited as heat smoothed with the kernel about a centre c, as
// SPH blast tests do (Springel and Hernquist 2002, MNRAS 333, 649, sect. 4, point-like energy
// injection): particle i gains the specific energy E W(|x_i - c|, h_b) / sum_j m_j W(|x_j - c|,
// h_b) with h_b = radius / 2, so that exactly E is deposited (ring masses in an axisymmetric
// scene: E is the whole blast's) over the particles within `radius` of c.
struct EnergyDeposit {
  std::vector<double> center;
  double energy = 0.0;
  double radius = 0.0;  // the kernel's support, 2 h_b
};

struct GaugeSpec {
  std::string name;
  std::vector<double> position;
  std::string quantity = "pressure";  // pressure | density | velocity_x | velocity_y | velocity_z
  std::optional<int> material;        // only particles of this material contribute
  std::optional<double> distance_m;   // from the charge: the summary gives distance / arrival
};

struct SphSettings {
  double spacing = 0.0;
  double h_factor = 1.2;
  PressureGradient pressure_gradient = PressureGradient::eq9;
  Smoothing smoothing = Smoothing::eq7;
  Continuity continuity = Continuity::volume;
  EnergyEquation energy = EnergyEquation::compatible;
  NeighbourSearch neighbour_search = NeighbourSearch::cell_list;
  double viscosity_alpha = 1.0;
  double viscosity_beta = 2.0;
  ViscositySwitch viscosity_switch = ViscositySwitch::none;
  double viscosity_alpha_min = 0.1;  // the switch's floor (Morris and Monaghan 1997)
  bool balsara = false;              // the Balsara (1995) shear limiter on the viscosity
  double conductivity_alpha = 0.0;   // Price (2008) artificial conductivity (0: none)
  bool kernel_correction = false;    // the velocity gradient of dS/dt corrected (Randles and Libersky 1996)
  bool deconvolve_stress = false;    // the forces read the stress deconvolved of the kernel (stress_deconvolution.hpp)
  StrengthGradient strength_gradient = StrengthGradient::kernel;
  double hourglass = 10.0;  // total Lagrangian SPH's hourglass coefficient (Ganzenmueller 2015); the others take none
  std::optional<double> fixed_dt;  // seconds; empty: CFL
  double cfl = 0.3;
  double max_h_growth = 10.0;      // h beyond this multiple of h0 counts as runaway
  double min_dt_fraction = 1e-3;   // a stable step below this fraction of the first one has collapsed (0: no check)
  double neighbour_skin = 0.2;     // Verlet skin of the neighbour list, in units of each h
  int relaxation_steps = 0;        // iterations of particle relaxation at spacing jumps (0: none)
};

struct Scene {
  int dimension = 2;
  Geometry geometry = Geometry::planar;
  double t_end = 0.0;
  std::vector<double> outputs;
  std::vector<double> domain_lower, domain_upper;
  std::vector<bool> periodic;
  // mirror[a]: a symmetry plane at x_a = 0, the domain's lower face (domain.mirror; mirror_y is
  // mirror[1] in 2D). Axisymmetric scenes always mirror at the axis y = 0, set here or not.
  std::array<bool, 3> mirror{};
  SphSettings sph;
  std::vector<Material> materials;
  std::vector<Region> regions;  // in file order; later regions override earlier ones
  std::vector<GaugeSpec> gauges;
  std::optional<EnergyDeposit> blast;
  int threads = 0;  // 0: OpenMP's default (OMP_NUM_THREADS or all cores)
  double checkpoint_every = 600.0;  // wall-clock seconds between checkpoints of `stresswave sim` (0: none)
};

}  // namespace stresswave::sim
