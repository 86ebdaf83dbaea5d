#include "stresswave/sim/simulation.hpp"

#include <array>
#include <algorithm>
#include <chrono>
#include <numeric>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>
#include <type_traits>

#include <fmt/format.h>
#include <omp.h>

#include "decomposition.hpp"
#include "stresswave/sim/axis_mirror.hpp"
#include "stresswave/sim/damage.hpp"
#include "stresswave/sim/eos_fields.hpp"
#include "stresswave/sim/initial_conditions.hpp"
#include "stresswave/sim/kernel.hpp"
#include "stresswave/sim/neighbour_cache.hpp"
#include "stresswave/sim/programmed_burn.hpp"
#include "stresswave/sim/run_state.hpp"
#include "stresswave/sim/smoothing_length.hpp"
#include "stresswave/sim/spall.hpp"
#include "stresswave/sim/spatial_order.hpp"
#include "stresswave/sim/sph_rates.hpp"
#include "stresswave/sim/strength.hpp"
#include "stresswave/sim/stress_deconvolution.hpp"
#include "stresswave/sim/summation_density.hpp"
#include "stresswave/sim/time_step.hpp"
#include "stresswave/sim/total_lagrangian.hpp"
#include "stresswave/sim/virtual_gauge.hpp"
#include "stresswave/sim/watchdog.hpp"

namespace stresswave::sim {

namespace {

using Clock = std::chrono::steady_clock;

double seconds_since(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

// Totals over the moving particles; fixed particles exchange momentum and energy with them,
// and what they exchanged is accumulated separately, so that the balance closes.
template <int D>
struct Totals {
  double mass = 0.0, energy = 0.0, momentum_scale = 0.0;
  Vec<D> momentum = Vec<D>::Zero();
};

// A particle field (or the neighbour list's record of one) as a named array, and back.
template <class T>
StateArray to_array(std::string name, std::string unit, const std::vector<T>& field) {
  StateArray a{std::move(name), std::move(unit), field.size(), 1, std::is_integral_v<T>, {}, {}};
  if constexpr (std::is_integral_v<T>) {
    a.whole.assign(field.begin(), field.end());
  } else if constexpr (std::is_floating_point_v<T>) {
    a.real = field;
  } else {
    a.components = static_cast<int>(T::RowsAtCompileTime);
    a.real.reserve(field.size() * a.components);
    for (const auto& v : field)
      for (int k = 0; k < a.components; ++k) a.real.push_back(v[k]);
  }
  return a;
}

template <class T>
void from_array(const RunState& state, const std::string& name, std::size_t rows, std::vector<T>& field) {
  const StateArray* a = state.array(name);
  int components = 1;
  if constexpr (!std::is_arithmetic_v<T>) components = static_cast<int>(T::RowsAtCompileTime);
  if (!a) throw std::invalid_argument(fmt::format("it lacks {}", name));
  if (a->rows != rows || a->components != components || a->integer != std::is_integral_v<T> ||
      (a->integer ? a->whole.size() : a->real.size()) != rows * components)
    throw std::invalid_argument(fmt::format("its {} is {} x {} where the scene makes {} x {}", name, a->rows,
                                            a->components, rows, components));
  field.resize(rows);
  for (std::size_t i = 0; i < rows; ++i) {
    if constexpr (std::is_integral_v<T>) field[i] = static_cast<T>(a->whole[i]);
    else if constexpr (std::is_floating_point_v<T>) field[i] = a->real[i];
    else
      for (int k = 0; k < components; ++k) field[i][k] = a->real[i * components + k];
  }
}

double number(const RunState& state, const std::string& name) {
  const auto it = state.numbers.find(name);
  if (it == state.numbers.end()) throw std::invalid_argument(fmt::format("it lacks the number {}", name));
  return it->second;
}

// The neighbour list's skin: the scene's, or with grad-h at least 1, so that the list, which
// keeps the pairs within (1 + skin) (h_i + h_j) (support 2), holds those within 2 max(h_i, h_j).
double list_skin(const SphSettings& sph) {
  return sph.pressure_gradient == PressureGradient::grad_h ? std::max(sph.neighbour_skin, 1.0) : sph.neighbour_skin;
}

template <int D>
class Solver {
 public:
  Solver(const Scene& scene, bool across_ranks)
      : scene_(scene), P_(make_particles<D>(scene)), neighbours_(list_skin(scene.sph), scene.sph.neighbour_search) {
    if (P_.size() > 0) reorder(P_, morton_order(P_.x, 2.0 * *std::min_element(P_.h.begin(), P_.h.end())));
    for (int a = 0; a < D; ++a)
      if (a < static_cast<int>(scene.periodic.size()) && scene.periodic[a])
        periodic_.length[a] = scene.domain_upper[a] - scene.domain_lower[a], periodic_.lower[a] = scene.domain_lower[a];
    if (across_ranks) ranks_ = decompose<D>(periodic_);
    if (ranks_) ranks_->keep_share(P_);
    rates_ = rate_settings(scene.sph, scene.materials);
    if (scene.sph.pressure_gradient == PressureGradient::grad_h)
      grad_h_ = GradH{scene.sph.h_factor, scene.sph.max_h_growth, 1.1};
    strength_ = !rates_.shear_modulus.empty();
    const bool total_lagrangian = rates_.strength_gradient == StrengthGradient::total_lagrangian;
    stressed_fixed_ = strength_ && (rates_.strength_gradient == StrengthGradient::quadratic || total_lagrangian);
    if (total_lagrangian && ranks_) throw std::invalid_argument("total Lagrangian SPH runs on one process, not across MPI ranks");
    if (total_lagrangian) total_lagrangian_.emplace(P_, scene.materials, rates_, scene.sph.hourglass);
    if (scene.sph.deconvolve_stress && ranks_)
      throw std::invalid_argument("sph.deconvolve_stress runs on one process, not across MPI ranks");
    if (scene.sph.deconvolve_stress) {
      std::vector<char> solid;
      for (const Material& m : scene.materials) solid.push_back(m.has_strength());
      deconvolution_.emplace(std::move(solid));
    }
    rings_ = scene.geometry == Geometry::axisymmetric;
    for (int a = 0; a < D; ++a) planes_[a] = scene.mirror[a] || (rings_ && a == 1);
    if (std::find(planes_.begin(), planes_.end(), true) != planes_.end()) mirror_.emplace(P_, planes_, rings_, scene.sph.continuity);
  }

  RunResult run(RunObserver& observer, const RunState* resume);

 private:
  // What the particles weigh: ring masses in axisymmetric runs (P_.m then holds the planar
  // masses that the SPH sums use).
  const std::vector<double>& mass() const {
    if (mirror_) return mirror_->mass();
    return P_.m;
  }
  // The list is rebuilt only when some particle has used up its skin; the mirror chooses its
  // ghosts at each build, with the same skin, and moves them with their particles in between.
  void find_neighbours() {
    if (ranks_) return find_neighbours_across_ranks();
    const bool rebuild = neighbours_.stale(P_.x, P_.h, periodic_);
    if (mirror_) sums_ = &mirror_->mirror(P_, rebuild, neighbours_.skin());
    if (rebuild) neighbours_.build(sums_->x, sums_->h, P_.size(), periodic_);
  }
  // Across ranks (decomposition.hpp): the halo of the last build, with its owners' state now (and
  // their axis normaliser R); at a build (the list stale on some rank) particles go to their
  // owners, the halo is chosen anew, and the mirror is made again on the new set. The ring
  // masses and, within a step, the half-step state travel with the particles.
  void find_neighbours_across_ranks() {
    const std::size_t n = ranks_->owned();
    const bool rings = mirror_ && mirror_->ring_terms();
    std::vector<double> R, M;
    if (rings) R.assign(mirror_->normaliser().begin(), mirror_->normaliser().begin() + n);
    Columns columns;
    if (rings) columns.emplace_back(R);
    ranks_->refresh_halo(P_, columns);
    if (rings) mirror_->set_normaliser(R);
    if (!ranks_->any(neighbours_.stale(P_.x, P_.h, periodic_))) {
      if (mirror_) sums_ = &mirror_->mirror(P_, false, neighbours_.skin());
      return;
    }
    P_.resize(n), R.resize(rings ? n : 0);
    if (mirror_) M.assign(mirror_->mass().begin(), mirror_->mass().begin() + n), columns.emplace_back(M);
    if (halves_)  // within a step (at the start, before any, there is none)
      Particles<D>::for_each_rate([&](auto field, auto, auto kind) {
        if constexpr (kind != Advance::bounded)
          if (advanced(kind)) columns.emplace_back(half_.*field);
      });
    // Within reach of an owned particle i: r < (1 + skin) (h_i + h_j) support / 2 at the build;
    // two such reaches with summation density.
    const double h_max = ranks_->max(n > 0 ? *std::max_element(P_.h.begin(), P_.h.begin() + n) : 0.0);
    // (and with the quadratic gradient, whose forces read the neighbours' fits)
    const int layers =
        rates_.continuity == Continuity::summation || rates_.strength_gradient == StrengthGradient::quadratic ? 2 : 1;
    ranks_->redistribute(P_, columns, layers * (1.0 + neighbours_.skin()) * CubicSpline<D>::support * h_max);
    if (mirror_) {
      P_.m = M;
      mirror_.emplace(P_, planes_, rings_, scene_.sph.continuity);
      if (rings) mirror_->set_normaliser(R);
      sums_ = &mirror_->mirror(P_, true, neighbours_.skin());
    }
    neighbours_.build(sums_->x, sums_->h, P_.size(), periodic_);
  }
  // The rates; across ranks the owned particles' are kept and the halo is dropped.
  void evaluate_rates() {
    Particles<D>& S = *sums_;
    const bool summed = rates_.continuity == Continuity::summation;
    if (summed) {
      if (mirror_) mirror_->summation_density(P_, neighbours_.clusters(), periodic_, &in_support_);
      else summation_density(S, neighbours_.clusters(), periodic_, &in_support_, grad_h_ ? &*grad_h_ : nullptr);
    }
    update_pressure_and_sound_speed(S, scene_.materials);
    if (strength_) add_shear_to_sound_speed(S, scene_.materials);
    RingTerms* rings = mirror_ ? mirror_->ring_terms() : nullptr;
    if (total_lagrangian_) {
      total_lagrangian_->rates(S);
    } else {
      if (deconvolution_) {
        deconvolution_->apply(S, P_.size(), neighbours_.clusters(), periodic_);
        if (mirror_) mirror_->image_stress(P_.size());
      }
      compute_rates(S, neighbours_.clusters(), rates_, periodic_, summed ? &in_support_ : nullptr, rings);
      if (deconvolution_) deconvolution_->restore(S);
    }
    double pairs = 0.0;
    const std::size_t owned = ranks_ ? ranks_->owned() : P_.size();
#pragma omp parallel for schedule(static) reduction(+ : pairs)
    for (std::size_t i = 0; i < owned; ++i) pairs += S.neighbour_count[i];
    pair_evaluations_ += pairs;
    if (mirror_) {
      mirror_->take_pressure(P_);
      mirror_->take_rates(P_);
    }
    if (ranks_) P_.resize(owned);
  }
  // Whether this run advances fields of that kind (particles.hpp, for_each_rate).
  bool advanced(Advance kind) const { return kind != Advance::solid || strength_; }
  // Whether a fixed particle advances fields of that kind: with the quadratic gradient and with
  // total Lagrangian SPH it carries stress, its density and deviatoric stress advanced with the
  // strain rate it reads while it stays at rest (docs/equations.md "Strength").
  bool stressed_at_rest(Advance kind) const {
    return stressed_fixed_ && (kind == Advance::continuity || kind == Advance::solid);
  }
  // Particle i's field by dt with its rate (a solid field without a rate is left alone).
  template <class Field, class Rate, Advance A>
  void advance_field(Field field, Rate rate, std::integral_constant<Advance, A>, std::size_t i, double dt) {
    if constexpr (!std::is_null_pointer_v<Rate>) {
      if (A == Advance::solid && P_.damage[i] >= 1.0) return;  // failed: no deviatoric stress
      auto& f = (P_.*field)[i];
      if constexpr (A == Advance::bounded) f = std::clamp(f + dt * (P_.*rate)[i], rates_.alpha_min, rates_.alpha);
      else if (A == Advance::solid && P_.damage[i] > 0.0) f += (1.0 - P_.damage[i]) * dt * (P_.*rate)[i];  // damage.hpp
      else f += dt * (P_.*rate)[i];
    }
  }
  // Half a step of every state field with a rate; the fixed particles' rates are what the
  // moving ones push into them, summed into the boundary's momentum and work.
  void kick(double half_dt) {
    const std::size_t n = P_.size();
    const std::vector<double>& M = mass();
    double reaction[D] = {}, work = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : reaction[:D], work)
    for (std::size_t i = 0; i < n; ++i) {
      if (P_.fixed[i]) {
        for (int a = 0; a < D; ++a) reaction[a] += M[i] * P_.dv_dt[i][a];
        work += M[i] * P_.de_dt[i];
        if (stressed_fixed_)
          Particles<D>::for_each_rate([&](auto field, auto rate, auto kind) {
            if (advanced(kind) && stressed_at_rest(kind)) advance_field(field, rate, kind, i, half_dt);
          });
        continue;
      }
      Particles<D>::for_each_rate([&](auto field, auto rate, auto kind) {
        if (advanced(kind)) advance_field(field, rate, kind, i, half_dt);
      });
    }
    for (int a = 0; a < D; ++a) boundary_impulse_[a] += half_dt * reaction[a];
    boundary_work_ += half_dt * work;
    if (strength_) return_to_yield(P_, scene_.materials);
  }
  void drift(double dt) {
    const std::size_t n = P_.size();
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      if (P_.fixed[i]) continue;
      P_.x[i] += dt * P_.v[i];
      for (int a = 0; a < D; ++a)  // back into the period (floor: a vector instruction, fmod is a call)
        if (periodic_.length[a] > 0.0)
          P_.x[i][a] -= periodic_.length[a] * std::floor((P_.x[i][a] - periodic_.lower[a]) / periodic_.length[a]);
    }
    if (mirror_) mirror_->reflect(P_);
  }
  // One kick-drift-kick leapfrog step; forces at the new positions use the state predicted
  // with the old rates, then the second half kick uses the new rates.
  void step(double dt) {
    kick(0.5 * dt);
    drift(dt);
    predict(0.5 * dt);
    if (burning_) advance_burn(P_, scene_.materials, t_ + dt);
    if (scene_.sph.smoothing == Smoothing::eq7) update_smoothing_length(P_, scene_.sph.max_h_growth);
    if (scene_.sph.smoothing == Smoothing::density)
      update_smoothing_length_from_density(P_, scene_.sph.h_factor, scene_.sph.max_h_growth);
    find_neighbours();
    evaluate_rates();
    restore_half_step();
    kick(0.5 * dt);
    update_pressure_and_sound_speed(P_, scene_.materials);
    if (spalls_ && fail_in_tension(P_, scene_.materials) > 0) update_pressure_and_sound_speed(P_, scene_.materials);
    if (damages_ && grow_damage(P_, scene_.materials, scene_.sph.h_factor, dt) > 0)
      update_pressure_and_sound_speed(P_, scene_.materials);
    if (strength_) add_shear_to_sound_speed(P_, scene_.materials);
  }
  // The state half a step on with the old rates, for the new rates; the half-step state is
  // kept (in half_: never reallocated) for the second kick.
  void predict(double half_dt) {
    const std::size_t n = P_.size();
    Particles<D>::for_each_rate([&](auto field, auto, auto kind) {
      if constexpr (kind != Advance::bounded)
        if (advanced(kind)) (half_.*field).resize(n);
    });
    halves_ = true;
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < n; ++i)
      Particles<D>::for_each_rate([&](auto field, auto rate, auto kind) {
        if constexpr (kind != Advance::bounded) {
          if (!advanced(kind)) return;
          (half_.*field)[i] = (P_.*field)[i];
          if (!P_.fixed[i] || stressed_at_rest(kind)) advance_field(field, rate, kind, i, half_dt);
        }
      });
    if (strength_) return_to_yield(P_, scene_.materials);
  }
  void restore_half_step() {
    const bool summed = rates_.continuity == Continuity::summation;  // then rho is the new sum
#pragma omp parallel for schedule(static)
    for (std::size_t i = 0; i < P_.size(); ++i)
      Particles<D>::for_each_rate([&](auto field, auto, auto kind) {
        if constexpr (kind != Advance::bounded)
          if (advanced(kind) && !(kind == Advance::continuity && summed)) (P_.*field)[i] = (half_.*field)[i];
      });
  }
  Totals<D> totals() const {
    Totals<D> t;
    for (std::size_t i = 0; i < P_.size(); ++i) {
      if (P_.fixed[i]) continue;
      const double m = mass()[i];
      t.mass += m;
      t.momentum += m * P_.v[i];
      t.momentum_scale += m * P_.v[i].norm();
      t.energy += m * (0.5 * P_.v[i].squaredNorm() + P_.e[i]);
    }
    if (ranks_) {
      std::vector<double> sums{t.mass, t.energy, t.momentum_scale};
      sums.insert(sums.end(), t.momentum.data(), t.momentum.data() + D);
      ranks_->sum(sums);
      t.mass = sums[0], t.energy = sums[1], t.momentum_scale = sums[2];
      for (int a = 0; a < D; ++a) t.momentum[a] = sums[3 + a];
    }
    return t;
  }
  // The number of particles of each material (of those `only` marks, if given), over all ranks.
  std::vector<std::size_t> count_by_material(const std::vector<char>* only) const {
    std::vector<double> counts(scene_.materials.size(), 0.0);
    for (std::size_t i = 0; i < P_.size(); ++i)
      if (!only || (*only)[i]) counts[P_.material[i]] += 1.0;
    if (ranks_) ranks_->sum(counts);
    return {counts.begin(), counts.end()};
  }
  std::size_t particles() const { return ranks_ ? ranks_->total() : P_.size(); }
  // The snapshot fields (simulation.hpp) that this run has, each the Particles field of its name;
  // the masses are those the particles weigh (`mass`: rings in axisymmetric runs).
  static SnapshotView view(const Particles<D>& P, const std::vector<double>& mass, double time, bool strength, bool spalls) {
    SnapshotView s{};
    s.time = time, s.dimension = D, s.n = P.size();
    for_each_snapshot_field([&](const SnapshotField& f, auto& pointer) {
      using T = std::remove_const_t<std::remove_pointer_t<std::decay_t<decltype(pointer)>>>;
      pointer = nullptr;
      if ((f.presence == SnapshotPresence::strength && !strength) || (f.presence == SnapshotPresence::spall && !spalls)) return;
      Particles<D>::for_each_field(P, [&](const FieldInfo& p, const auto& field) {
        using V = typename std::decay_t<decltype(field)>::value_type;
        if (std::string_view(p.name) != f.name) return;
        if constexpr (std::is_same_v<V, T>) pointer = field.data();
        else if constexpr (!std::is_arithmetic_v<V>) {
          if constexpr (std::is_same_v<typename V::Scalar, T>)
            if (snapshot_components(f.shape, D) == V::RowsAtCompileTime) pointer = reinterpret_cast<const T*>(field.data());
        }
      });
      if (!pointer) throw std::logic_error(fmt::format("the snapshot field {} is no particle field of its type", f.name));
    }, s);
    s.mass = mass.data();
    return s;
  }
  // The snapshot to the observer; across ranks rank 0 gathers every rank's particles for it.
  void snapshot(RunObserver& observer, double time) {
    if (!ranks_) return observer.snapshot(view(P_, mass(), time, strength_, fails_));
    std::vector<std::size_t> every(P_.size());
    std::iota(every.begin(), every.end(), std::size_t{0});
    ranks_->gather(P_, mass(), every, gathered_, gathered_mass_);
    if (ranks_->rank() == 0) observer.snapshot(view(gathered_, gathered_mass_, time, strength_, fails_));
  }
  // Everything run() needs to go on from the end of this step (run_state.hpp).
  RunState save_state(const std::vector<GaugeTrace>& gauges, double wall_s) const {
    RunState s;
    s.numbers = {{"time", t_},
                 {"step", static_cast<double>(steps_)},
                 {"first_stable_dt", first_stable_},
                 {"fixed_dt_warned", warned_dt_ ? 1.0 : 0.0},
                 {"next_output", static_cast<double>(next_output_)},
                 {"pair_evaluations", pair_evaluations_},
                 {"neighbour_builds", static_cast<double>(neighbours_.builds())},
                 {"boundary_work", boundary_work_},
                 {"initial_mass", initial_.mass},
                 {"initial_energy", initial_.energy},
                 {"initial_momentum_scale", initial_.momentum_scale},
                 {"wall_s", wall_s}};
    for (int a = 0; a < D; ++a) {
      s.numbers[fmt::format("boundary_impulse_{}", a)] = boundary_impulse_[a];
      s.numbers[fmt::format("initial_momentum_{}", a)] = initial_.momentum[a];
    }
    Particles<D>::for_each_field(P_, [&](const FieldInfo& f, const auto& field) {
      s.arrays.push_back(to_array(std::string("particles/") + f.name, f.unit, field));
    });
    s.arrays.push_back(to_array("neighbours/position_at_build", "m", neighbours_.built_positions()));
    s.arrays.push_back(to_array("neighbours/smoothing_length_at_build", "m", neighbours_.built_smoothing_lengths()));
    if (mirror_ && !mirror_->normaliser().empty()) s.arrays.push_back(to_array("mirror/axis_normaliser", "m", mirror_->normaliser()));
    s.gauges = gauges;
    return s;
  }
  // The inverse of save_state, on a solver made from the same scene; returns the wall time
  // the run had taken.
  double load_state(const RunState& s, std::vector<GaugeTrace>& gauges) {
    const std::size_t n = P_.size();
    Particles<D>::for_each_field(P_, [&](const FieldInfo& f, auto& field) {
      from_array(s, std::string("particles/") + f.name, n, field);
    });
    t_ = number(s, "time");
    steps_ = static_cast<long>(number(s, "step"));
    first_stable_ = number(s, "first_stable_dt");
    warned_dt_ = number(s, "fixed_dt_warned") != 0.0;
    next_output_ = static_cast<std::size_t>(number(s, "next_output"));
    pair_evaluations_ = number(s, "pair_evaluations");
    boundary_work_ = number(s, "boundary_work");
    initial_.mass = number(s, "initial_mass");
    initial_.energy = number(s, "initial_energy");
    initial_.momentum_scale = number(s, "initial_momentum_scale");
    for (int a = 0; a < D; ++a) {
      boundary_impulse_[a] = number(s, fmt::format("boundary_impulse_{}", a));
      initial_.momentum[a] = number(s, fmt::format("initial_momentum_{}", a));
    }
    for (auto& g : gauges) {
      const auto it = std::find_if(s.gauges.begin(), s.gauges.end(), [&](const GaugeTrace& t) { return t.name == g.name; });
      if (it == s.gauges.end()) throw std::invalid_argument(fmt::format("it lacks the gauge {}", g.name));
      g.time = it->time, g.value = it->value;
    }
    if (mirror_ && !mirror_->normaliser().empty()) {  // R of the last evaluation, which the next one divides by
      std::vector<double> R;
      from_array(s, "mirror/axis_normaliser", n, R);
      mirror_->set_normaliser(R);
    }
    // The lists of the last build, made again on the positions and smoothing lengths of then
    // (the mirror chooses its ghosts on them too): the same clusters, so the same sums. The
    // mirror sets the planar masses for those positions: they are the checkpoint's again after.
    std::vector<Vec<D>> x;
    std::vector<double> h;
    from_array(s, "neighbours/position_at_build", n, x);
    from_array(s, "neighbours/smoothing_length_at_build", n, h);
    P_.x.swap(x), P_.h.swap(h);
    find_neighbours();  // a new cache is stale: it builds
    P_.x.swap(x), P_.h.swap(h);
    from_array(s, "particles/mass", n, P_.m);
    neighbours_.continue_count(static_cast<long>(number(s, "neighbour_builds")));
    return number(s, "wall_s");
  }
  // Across ranks rank 0 samples the particles within a support of some gauge, gathered from
  // every rank in the order of their ids: the order of the sums on one process.
  void record_gauges(double time, std::vector<GaugeTrace>& traces) {
    const Particles<D>* sampled = &P_;
    if (ranks_) {
      if (scene_.gauges.empty()) return;
      std::vector<std::size_t> near;
      for (std::size_t j = 0; j < P_.size(); ++j)
        for (const auto& g : scene_.gauges) {
          Vec<D> point;
          for (int a = 0; a < D; ++a) point[a] = g.position[a];
          if ((point - P_.x[j]).norm() < CubicSpline<D>::support * P_.h[j]) {  // (sample_gauge's test)
            near.push_back(j);
            break;
          }
        }
      ranks_->gather(P_, mass(), near, gathered_, gathered_mass_);
      if (ranks_->rank() != 0) return;
      sampled = &gathered_;
    }
    for (std::size_t g = 0; g < scene_.gauges.size(); ++g) {
      if (const auto value = sample_gauge(*sampled, scene_.gauges[g])) {
        traces[g].time.push_back(time);
        traces[g].value.push_back(*value);
      }
    }
  }

  const Scene& scene_;
  const bool burning_ = any_burn(scene_.materials);
  Particles<D> P_;
  Periodicity<D> periodic_;
  RateSettings rates_;
  NeighbourCache<D> neighbours_;
  ClustersInSupport in_support_;  // found by the density pass, for the force pass on the same state
  std::optional<GradH> grad_h_;  // with the grad-h scheme: h solved in the density pass
  Particles<D> half_;  // the half-step state of for_each_rate's fields while the predicted one is evaluated
  bool halves_ = false;  // half_ holds them (from the first step on)
  std::optional<StressDeconvolution<D>> deconvolution_;  // sph.deconvolve_stress
  bool strength_ = false;  // some material has strength: the deviatoric stress is advanced
  bool stressed_fixed_ = false;  // fixed particles carry stress (stressed_at_rest)
  std::optional<TotalLagrangian<D>> total_lagrangian_;  // its reference configuration, with that scheme
  // some material fails in tension (run.h5 has damage); by a spall strength, by Grady-Kipp damage
  const bool fails_ = std::any_of(scene_.materials.begin(), scene_.materials.end(), [](const Material& m) { return m.can_fail_in_tension(); });
  const bool spalls_ = std::any_of(scene_.materials.begin(), scene_.materials.end(), [](const Material& m) { return m.can_spall(); });
  const bool damages_ = std::any_of(scene_.materials.begin(), scene_.materials.end(), [](const Material& m) { return m.damage.has_value(); });
  double pair_evaluations_ = 0.0;
  std::optional<AxisMirror<D>> mirror_;  // the axis, or symmetry planes
  std::array<bool, D> planes_{};  // the mirror's planes, and whether they make rings (axisymmetric)
  bool rings_ = false;
  std::unique_ptr<Decomposition<D>> ranks_;  // across MPI ranks, else null
  Particles<D> gathered_;  // rank 0: every rank's particles for a snapshot, or those by the gauges
  std::vector<double> gathered_mass_;
  Particles<D>* sums_ = &P_;                 // the set the SPH sums run on
  Vec<D> boundary_impulse_ = Vec<D>::Zero();
  double boundary_work_ = 0.0;
  // Where the run is (members, so that a checkpoint can save them).
  double t_ = 0.0;
  long steps_ = 0;
  double first_stable_ = 0.0;  // the stable step of the first step, for sph.min_dt_fraction
  bool warned_dt_ = false;
  std::size_t next_output_ = 0;
  Totals<D> initial_;
};

template <int D>
RunResult Solver<D>::run(RunObserver& observer, const RunState* resume) {
  const auto start = Clock::now();
  RunResult result;
  result.threads = omp_get_max_threads();
  result.particles = particles();
  const std::vector<std::size_t> by_material = count_by_material(nullptr);
  for (std::size_t m = 0; m < by_material.size(); ++m) result.particles_by_material[scene_.materials[m].name] = by_material[m];
  for (const auto& g : scene_.gauges) result.gauges.push_back({g.name, g.quantity, gauge_unit(g.quantity), g.distance_m, {}, {}});

  std::vector<double> outputs = scene_.outputs;
  if (std::find(outputs.begin(), outputs.end(), scene_.t_end) == outputs.end()) outputs.push_back(scene_.t_end);
  std::sort(outputs.begin(), outputs.end());

  double wall_before = 0.0;  // of the runs this one resumes
  if (resume && ranks_) throw std::invalid_argument("a checkpoint resumes on one process, not across MPI ranks");
  if (resume) {
    wall_before = load_state(*resume, result.gauges);
    if (next_output_ > outputs.size()) throw std::invalid_argument("its output schedule is past the scene's");
  } else {
    if (burning_) advance_burn(P_, scene_.materials, t_);
    find_neighbours();
    evaluate_rates();
    if (mirror_ && mirror_->ring_terms()) {  // again, with the axis normaliser R of these positions
      pair_evaluations_ = 0.0;
      find_neighbours();
      evaluate_rates();
    }
    P_.n_initial = P_.neighbour_count;
    initial_ = totals();
    record_gauges(t_, result.gauges);
    while (next_output_ < outputs.size() && outputs[next_output_] <= 0.0) snapshot(observer, outputs[next_output_++]);
  }
  auto wall = [&] { return wall_before + seconds_since(start); };
  double last_progress = 0.0;

  while (next_output_ < outputs.size()) {
    double stable = stable_time_step(P_, scene_.sph.cfl, rates_.alpha, rates_.beta);
    if (burning_) stable = std::min(stable, burn_time_step(P_, scene_.materials, scene_.sph.cfl));
    const double own_stable = stable;  // (across ranks, this rank's)
    if (ranks_) stable = ranks_->min(stable);
    if (steps_ == 0) first_stable_ = stable;
    // A collapsing step (a particle squeezed or heated without bound) would never reach t_end.
    if (stable < scene_.sph.min_dt_fraction * first_stable_) {
      std::optional<std::string> why;  // from the rank whose particle sets the step
      if (own_stable == stable) {
        const std::size_t i = time_step_limiter(P_, rates_.alpha, rates_.beta);
        why = fmt::format(
            "step {}, t = {:.6g} s: the time step collapsed to {:.3g} s, below {:g} of the first step's {:.3g} s "
            "(sph.min_dt_fraction), set by particle {} ({}, h = {:.3g} m, c = {:.4g} m/s, |a| = {:.3g} m/s2, "
            "rho = {:.5g} kg/m3, |drho/dt| / rho = {:.3g} 1/s)",
            steps_, t_, stable, scene_.sph.min_dt_fraction, first_stable_, ranks_ ? ranks_->ids()[i] : i,
            scene_.materials[P_.material[i]].name,
            P_.h[i], P_.c[i], P_.dv_dt[i].norm(), P_.rho[i], std::abs(P_.drho_dt[i]) / P_.rho[i]);
      }
      if (ranks_) why = ranks_->first_failure(why);
      result.stable = false;
      result.failure = *why;
      break;
    }
    double dt = scene_.sph.fixed_dt.value_or(stable);
    if (scene_.sph.fixed_dt && *scene_.sph.fixed_dt > stable && !warned_dt_) {
      observer.warning(fmt::format("step {}: the fixed time step {:.3g} s exceeds the CFL bound {:.3g} s (cfl = {})",
                                   steps_, *scene_.sph.fixed_dt, stable, scene_.sph.cfl));
      warned_dt_ = true;
    }
    const double target = outputs[next_output_];
    const bool reaches_output = t_ + dt >= target * (1.0 - 1e-12) || t_ + 1.5 * dt > target;
    if (reaches_output) dt = target - t_;
    std::optional<std::string> failed;  // (across ranks, every rank stops at the first rank's failure)
    try {
      step(dt);
    } catch (const std::runtime_error& e) {  // the state left what the numerics can handle
      failed = fmt::format("step {}, t = {:.6g} s: {}", steps_ + 1, t_, e.what());
    }
    if (ranks_) {
      failed = ranks_->first_failure(failed);
      ranks_->count_step();
    }
    if (failed) {
      result.stable = false;
      result.failure = *failed;
      break;
    }
    ++steps_;
    t_ = reaches_output ? target : t_ + dt;
    record_gauges(t_, result.gauges);
    if (const auto problem = find_instability(P_, scene_.materials, scene_.sph.max_h_growth,
                                              ranks_ ? &ranks_->ids() : nullptr))
      failed = fmt::format("step {}, t = {:.6g} s: {}", steps_, t_, *problem);
    if (ranks_) failed = ranks_->first_failure(failed);
    if (failed) {
      result.stable = false;
      result.failure = *failed;
      break;
    }
    if (reaches_output) snapshot(observer, outputs[next_output_++]);
    const double now = wall();
    if (now - last_progress > 2.0 || next_output_ == outputs.size()) {
      last_progress = now;
      observer.progress({steps_, t_, dt, scene_.t_end, now, t_ > 0.0 ? now * (scene_.t_end - t_) / t_ : 0.0, particles()});
    }
    if (!ranks_ && next_output_ < outputs.size() && observer.checkpoint_due()) observer.checkpoint(save_state(result.gauges, now));
    bool stop = next_output_ < outputs.size() && observer.interrupted();
    if (ranks_) stop = ranks_->any(stop);  // (a signal may reach the ranks in different steps)
    if (stop) {
      result.interrupted = true;
      break;
    }
  }

  result.steps = steps_;
  result.t_end = t_;
  result.wall_s = wall();
  const Totals<D> final = totals();
  if (ranks_) {  // the boundary's impulse and work, and the pairs, over all ranks
    std::vector<double> sums(boundary_impulse_.data(), boundary_impulse_.data() + D);
    sums.push_back(boundary_work_), sums.push_back(pair_evaluations_);
    ranks_->sum(sums);
    for (int a = 0; a < D; ++a) boundary_impulse_[a] = sums[a];
    boundary_work_ = sums[D], pair_evaluations_ = sums[D + 1];
  }
  result.mass_error = std::abs(final.mass - initial_.mass) / initial_.mass;
  const double p_scale = std::max({final.momentum_scale, initial_.momentum_scale, 1e-300});
  Vec<D> imbalance = final.momentum - initial_.momentum + boundary_impulse_;
  for (int a = 0; a < D; ++a)  // the mirrored whole (rings, or the images) has no net momentum across a plane
    if (mirror_ && mirror_->mirrors(a)) imbalance[a] = 0.0;
  result.momentum_error = imbalance.norm() / p_scale;
  result.energy_error = std::abs(final.energy - initial_.energy + boundary_work_) / std::abs(initial_.energy);
  const double particle_steps = static_cast<double>(particles()) * static_cast<double>(steps_);
  result.particle_steps_per_s = result.wall_s > 0 ? particle_steps / result.wall_s : 0.0;
  result.neighbours_mean = pair_evaluations_ / (static_cast<double>(particles()) * static_cast<double>(steps_ + 1));
  result.pair_evaluations_per_s = result.wall_s > 0 ? pair_evaluations_ / result.wall_s : 0.0;
  result.neighbour_builds = neighbours_.builds();
  const std::vector<std::size_t> spalled = count_by_material(&P_.spalled);
  for (std::size_t m = 0; m < spalled.size(); ++m)
    if (scene_.materials[m].has_floor() || scene_.materials[m].can_fail_in_tension() || spalled[m] > 0)
      result.spalled_by_material[scene_.materials[m].name] = spalled[m];
  if (ranks_) {
    const DecompositionStats s = ranks_->stats();
    result.ranks = s.ranks, result.halo_per_owned = s.halo_per_owned, result.exchanged_bytes_per_step = s.bytes_per_step;
    result.migrated = s.migrated, result.rebalances = s.rebalances;
  }
  return result;
}

}  // namespace

RunResult run_simulation(const Scene& scene, RunObserver& observer, const RunState* resume, bool across_ranks) {
  if (scene.threads > 0) omp_set_num_threads(scene.threads);
  switch (scene.dimension) {
    case 1: return Solver<1>(scene, across_ranks).run(observer, resume);
    case 2: return Solver<2>(scene, across_ranks).run(observer, resume);
    default: return Solver<3>(scene, across_ranks).run(observer, resume);
  }
}

}  // namespace stresswave::sim
