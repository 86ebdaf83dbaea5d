#pragma once
// The kernel-gradient correction of the velocity gradient (Randles and Libersky 1996; Bonet
// and Lok 1999; docs/equations.md "Strength"): with G = sum_j V_j (v_j - v_i) (x) grad W_ij and
// the moment M = sum_j V_j (x_j - x_i) (x) grad W_ij of the same pairs, grad v_i = G . M^-1,
// which is exact for a linear velocity field however incomplete the support (a free surface),
// where G alone takes only part of the gradient (M = I only within a full support).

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
  double inverse[3][3] = {};
  double det = 0.0, trace = 0.0;
  if constexpr (D == 1) {
    det = trace = M[0][0];
    inverse[0][0] = 1.0 / det;
  } else if constexpr (D == 2) {
    det = M[0][0] * M[1][1] - M[0][1] * M[1][0];
    trace = M[0][0] + M[1][1];
    inverse[0][0] = M[1][1] / det, inverse[0][1] = -M[0][1] / det;
    inverse[1][0] = -M[1][0] / det, inverse[1][1] = M[0][0] / det;
  } else {
    for (int a = 0; a < 3; ++a)
      for (int b = 0; b < 3; ++b)  // the cofactor of M[b][a]
        inverse[a][b] = M[(b + 1) % 3][(a + 1) % 3] * M[(b + 2) % 3][(a + 2) % 3] -
                        M[(b + 1) % 3][(a + 2) % 3] * M[(b + 2) % 3][(a + 1) % 3];
    det = M[0][0] * inverse[0][0] + M[0][1] * inverse[1][0] + M[0][2] * inverse[2][0];
    trace = M[0][0] + M[1][1] + M[2][2];
    for (auto& row : inverse)
      for (double& x : row) x /= det;
  }
  double scale = 1.0;
  for (int d = 0; d < D; ++d) scale *= trace / D;
  if (!(trace > 0.0 && det > least_moment_ratio * scale)) return false;
  double out[3][3] = {};
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b)
      for (int c = 0; c < D; ++c) out[a][b] += grad_v[a][c] * inverse[c][b];
  for (int a = 0; a < D; ++a)
    for (int b = 0; b < D; ++b) grad_v[a][b] = out[a][b];
  return true;
}

}  // namespace stresswave::sim
