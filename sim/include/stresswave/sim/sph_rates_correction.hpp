#pragma once
// The kernel-gradient correction of the velocity gradient (Randles and Libersky 1996; Bonet
// and Lok 1999; docs/equations.md "Strength"): with G = sum_j V_j (v_j - v_i) (x) grad W_ij and
// the moment M = sum_j V_j (x_j - x_i) (x) grad W_ij of the same pairs, grad v_i = G . M^-1,
// which is exact for a linear velocity field however incomplete the support (a free surface),
// where G alone takes only part of the gradient (M = I only within a full support).

#include <cmath>

#include <Eigen/Dense>

namespace stresswave::sim {

// The least det M / (tr M / D)^D that is inverted: M is a sum of V_j |dW/dr| / r x_ij (x) x_ij,
// positive semi-definite, and this ratio (1 for M = c I) falls to 0 only as the neighbours
// come to lie on a line (a plane in 3D) or there are too few of them; below it the moment
// cannot be trusted and the uncorrected sum is kept. A guard against that degeneracy, not a
// parameter of the scheme: a particle of a lattice, inside, at a free surface or at a corner,
// has a ratio near 1.
constexpr double least_moment_ratio = 1e-2;

// grad_v (dv_a / dx_b in its D x D block) replaced by grad_v . M^-1; false, and grad_v left as
// it was, where M fails the guard above.
template <int D>
bool correct_gradient(double (&grad_v)[3][3], const double (&M)[3][3]) {
  Eigen::Matrix<double, D, D> moment, gradient;
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) moment(a, b) = M[a][b], gradient(a, b) = grad_v[a][b];
  const double det = moment.determinant(), trace = moment.trace();
  if (!(trace > 0.0 && det > least_moment_ratio * std::pow(trace / D, D))) return false;
  const Eigen::Matrix<double, D, D> corrected = gradient * moment.inverse();
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) grad_v[a][b] = corrected(a, b);
  return true;
}

}  // namespace stresswave::sim
