#include "stresswave/sim/sph_rates.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "pair_scatter.hpp"

#include "stresswave/sim/kernel.hpp"

namespace stresswave::sim {

namespace {

// Each pair (i, j > i) of a half list is evaluated once and gives both particles their rates.
// The pressure terms are written with per-particle weights, so that a pair needs no division
// for them: w = p / rho with Eq. 9, (p_i + p_j) / (rho_i rho_j) = w_i / rho_j + w_j / rho_i (the
// paper's form: it weights by volume, so the 1000:1 density jump at PMMA/air does not blow up
// the air side), and w = p / rho^2 with Eq. 8, p_i / rho_i^2 + p_j / rho_j^2 = w_i + w_j.
// The energy equation's pressure part for particle i: Eq. 10 shares the pair's pressure term
// half and half; the compatible form gives i only its own pressure, w_i / rho_j (Eq. 9) or w_i
// (Eq. 8), i.e. de_i = p_i / rho_i^2 drho_i of the volume-weighted continuity equation. Both
// conserve total energy exactly with the momentum equation; only the compatible one keeps
// e_i > 0 where neighbours' pressures differ by orders of magnitude.
template <int D, PressureGradient Form, Continuity Cont, EnergyEquation Energy>
void rates(Particles<D>& P, const NeighbourList& nl, double alpha, double beta,
           const Periodicity<D>& periodic) {
  if (nl.kind != ListKind::half) throw std::logic_error("compute_rates needs a half neighbour list");
  using Kernel = CubicSpline<D>;
  constexpr int DE = D, DRHO = D + 1, MU = D + 2, COUNT = D + 3, FIELDS = D + 4;  // a scatter row
  const std::size_t n = P.size();
  // Work arrays kept between calls; bound to references here because inside the parallel
  // region a thread_local name would mean each worker's own (empty) copy.
  thread_local PairScatter scatter_kept;
  thread_local std::vector<double> inv_rho_kept, weight_kept;
  PairScatter& scatter = scatter_kept;
  std::vector<double>&inv_rho = inv_rho_kept, &weight = weight_kept;
  scatter.prepare(n, FIELDS);
  inv_rho.resize(n);
  weight.resize(n);
  const double* x = P.x.data()->data();
  const double* v = P.v.data()->data();
  const double *h = P.h.data(), *m = P.m.data(), *rho = P.rho.data(), *c = P.c.data();
  const int* material = P.material.data();
  const std::uint32_t* index = nl.index.data();
  double length[D];
  for (int a = 0; a < D; ++a) length[a] = periodic.length[a];
#pragma omp parallel num_threads(scatter.threads())
  {
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      inv_rho[i] = 1.0 / rho[i];
      weight[i] = Form == PressureGradient::eq9 ? P.p[i] * inv_rho[i] : P.p[i] * inv_rho[i] * inv_rho[i];
    }
    double* theirs = scatter.mine();
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      double x_i[D], v_i[D], dv[D] = {};
      for (int a = 0; a < D; ++a) x_i[a] = x[D * i + a], v_i[a] = v[D * i + a];
      const double rho_i = rho[i], inv_rho_i = inv_rho[i], w_i = weight[i], c_i = c[i], h_i = h[i], m_i = m[i];
      const int material_i = material[i];
      double drho = 0.0, de = 0.0, max_mu = 0.0, count = 0.0;
      for (std::size_t s = nl.offset[i]; s < nl.offset[i + 1]; ++s) {
        const std::size_t j = index[s];
        double dx[D], r2 = 0.0;
        for (int a = 0; a < D; ++a) {
          dx[a] = Periodicity<D>::wrap_component(x_i[a] - x[D * j + a], length[a]);
          r2 += dx[a] * dx[a];
        }
        const double h_ij = 0.5 * (h_i + h[j]);
        // Pairs in the list's skin, beyond the support, are skipped (cheaper than evaluating
        // them to zero); coincident particles exert no pair force.
        if (!(r2 < Kernel::support * Kernel::support * h_ij * h_ij && r2 > 0.0)) continue;
        const double r = std::sqrt(r2);
        const double f_w = Kernel::derivative(r, h_ij) / r;  // grad W = f_w dx
        double vr = 0.0, v_dot_grad = 0.0;
        for (int a = 0; a < D; ++a) {
          const double v_ij = v_i[a] - v[D * j + a];
          vr += v_ij * dx[a];
          v_dot_grad += v_ij * f_w * dx[a];
        }
        // Monaghan's Pi_ij: acts only between approaching particles (vr < 0).
        const double mu = h_ij * std::min(vr, 0.0) / (r2 + 0.01 * h_ij * h_ij);
        const double rho_j = rho[j], inv_rho_j = inv_rho[j], m_j = m[j];
        const double pi_ij = (-alpha * 0.5 * (c_i + c[j]) * mu + beta * mu * mu) / (0.5 * (rho_i + rho_j));
        // Between two materials only compression is passed on: a solid in tension does not
        // pull the air after it (the interface would open), it lets go.
        const bool interface = material[j] != material_i;
        const double wi = interface ? std::max(w_i, 0.0) : w_i;
        const double wj = interface ? std::max(weight[j], 0.0) : weight[j];
        const double p_term = Form == PressureGradient::eq9 ? wi * inv_rho_j + wj * inv_rho_i : wi + wj;
        const double force = (p_term + pi_ij) * f_w;
        double* row = theirs + j * FIELDS;
        for (int a = 0; a < D; ++a) {  // Eq. 10, momentum
          dv[a] -= m_j * force * dx[a];
          row[a] += m_i * force * dx[a];
        }
        if constexpr (Energy == EnergyEquation::eq10) {  // Eq. 10, energy
          de += m_j * 0.5 * (p_term + pi_ij) * v_dot_grad;
          row[DE] += m_i * 0.5 * (p_term + pi_ij) * v_dot_grad;
        } else {  // its compatible form
          const double own_i = Form == PressureGradient::eq9 ? wi * inv_rho_j : wi;
          const double own_j = Form == PressureGradient::eq9 ? wj * inv_rho_i : wj;
          de += m_j * (own_i + 0.5 * pi_ij) * v_dot_grad;
          row[DE] += m_i * (own_j + 0.5 * pi_ij) * v_dot_grad;
        }
        if constexpr (Cont == Continuity::eq10) {  // Eq. 10, continuity
          drho += m_j * v_dot_grad;
          row[DRHO] += m_i * v_dot_grad;
        } else if constexpr (Cont == Continuity::volume) {
          // The volume-weighted form reads a neighbour of another material only if that one
          // is the denser: the gas or air beside a moving solid expands or compresses with
          // it, but a stiff solid must not read the air's motion as its own strain.
          if (!interface || rho_j > rho_i) drho += rho_i * m_j * inv_rho_j * v_dot_grad;
          if (!interface || rho_i > rho_j) row[DRHO] += rho_j * m_i * inv_rho_i * v_dot_grad;
        }
        max_mu = std::max(max_mu, -mu);
        row[MU] = std::max(row[MU], -mu);
        count += 1.0;
        row[COUNT] += 1.0;
      }
      for (int a = 0; a < D; ++a) P.dv_dt[i][a] = dv[a];
      P.de_dt[i] = de;
      P.drho_dt[i] = drho;
      P.max_mu[i] = max_mu;
      P.neighbour_count[i] = static_cast<int>(count);
    }
    // (the loop's implied barrier: every thread's share is in before it is added)
#pragma omp for schedule(static)
    for (std::size_t i = 0; i < n; ++i) {
      for (int a = 0; a < D; ++a) P.dv_dt[i][a] += scatter.sum(i, a);
      P.de_dt[i] += scatter.sum(i, DE);
      P.drho_dt[i] += scatter.sum(i, DRHO);
      P.max_mu[i] = std::max(P.max_mu[i], scatter.max(i, MU));
      P.neighbour_count[i] += static_cast<int>(scatter.sum(i, COUNT));
    }
  }
}

// Each combination of forms is its own compiled loop: no flags are tested per pair.
template <int D, PressureGradient Form, Continuity Cont>
void rates_for_continuity(Particles<D>& P, const NeighbourList& nl, const RateSettings& s,
                          const Periodicity<D>& periodic) {
  if (s.energy == EnergyEquation::eq10) rates<D, Form, Cont, EnergyEquation::eq10>(P, nl, s.alpha, s.beta, periodic);
  else rates<D, Form, Cont, EnergyEquation::compatible>(P, nl, s.alpha, s.beta, periodic);
}

template <int D, PressureGradient Form>
void rates_for_form(Particles<D>& P, const NeighbourList& nl, const RateSettings& s,
                    const Periodicity<D>& periodic) {
  switch (s.continuity) {
    case Continuity::eq10: return rates_for_continuity<D, Form, Continuity::eq10>(P, nl, s, periodic);
    case Continuity::volume: return rates_for_continuity<D, Form, Continuity::volume>(P, nl, s, periodic);
    case Continuity::summation: return rates_for_continuity<D, Form, Continuity::summation>(P, nl, s, periodic);
  }
}

}  // namespace

template <int D>
void compute_rates(Particles<D>& particles, const NeighbourList& neighbours,
                   const RateSettings& settings, const Periodicity<D>& periodic) {
  if (settings.pressure_gradient == PressureGradient::eq9)
    rates_for_form<D, PressureGradient::eq9>(particles, neighbours, settings, periodic);
  else
    rates_for_form<D, PressureGradient::eq8>(particles, neighbours, settings, periodic);
}

template void compute_rates<1>(Particles<1>&, const NeighbourList&, const RateSettings&, const Periodicity<1>&);
template void compute_rates<2>(Particles<2>&, const NeighbourList&, const RateSettings&, const Periodicity<2>&);
template void compute_rates<3>(Particles<3>&, const NeighbourList&, const RateSettings&, const Periodicity<3>&);

}  // namespace stresswave::sim
