#pragma once
// The cubic spline kernel of the paper's Eq. 6, W(S, h) = sigma_D / h^D * w(S), S = r / h,
//   w(S) = 2/3 - S^2 + S^3/2 (0 <= S < 1),  (2 - S)^3 / 6 (1 <= S < 2),  0 (S >= 2),
// normalised so that its integral over R^D is 1: sigma_1 = 1, sigma_2 = 15/(7 pi) (the paper's
// two-dimensional constant), sigma_3 = 3/(2 pi). Support radius 2h.
#include <algorithm>
#include <cmath>
#include <numbers>

namespace stresswave::sim {

template <int D>
struct CubicSpline {
  static constexpr double support = 2.0;  // in units of h
  static constexpr double sigma = D == 1   ? 1.0
                                  : D == 2 ? 15.0 / (7.0 * std::numbers::pi)
                                           : 3.0 / (2.0 * std::numbers::pi);

  static double h_power(double h) {
    if constexpr (D == 1) return h;
    else if constexpr (D == 2) return h * h;
    else return h * h * h;
  }

  // W(r, h). Eq. 6 written with truncated powers, w(S) = [(2 - S)+^3 - 4 (1 - S)+^3] / 6 with
  // (a)+ = max(a, 0): the same polynomial pieces, without a branch on S, which a neighbour loop
  // would mispredict every other pair.
  static double value(double r, double h) {
    const double inv_h = 1.0 / h, s = r * inv_h;
    const double a = std::max(2.0 - s, 0.0), b = std::max(1.0 - s, 0.0);
    return sigma * h_power(inv_h) * (a * a * a - 4.0 * b * b * b) * (1.0 / 6.0);
  }

  // w(S) alone, W(r, h) / W(r', h) = w(r / h) / w(r' / h): the artificial stress's ratio f_ij
  // (docs/equations.md "Artificial stress")
  static double shape(double s) {
    const double a = std::max(2.0 - s, 0.0), b = std::max(1.0 - s, 0.0);
    return (a * a * a - 4.0 * b * b * b) * (1.0 / 6.0);
  }

  // dW/dr (r, h); the gradient is dW/dr * (x_i - x_j) / r. dw/dS = -[(2 - S)+^2 - 4 (1 - S)+^2] / 2.
  static double derivative(double r, double h) {
    const double inv_h = 1.0 / h, s = r * inv_h;
    const double a = std::max(2.0 - s, 0.0), b = std::max(1.0 - s, 0.0);
    return sigma * h_power(inv_h) * inv_h * (-0.5) * (a * a - 4.0 * b * b);
  }
};

}  // namespace stresswave::sim
