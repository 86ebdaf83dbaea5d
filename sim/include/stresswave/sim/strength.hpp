#pragma once
// Elastic-perfectly-plastic strength (docs/equations.md "Strength"): the deviatoric stress S
// follows Hooke's law with the Jaumann rate, and a von Mises yield with Wilkins' radial return
// holds it on the yield surface.
#include <cmath>
#include <vector>

#include "stresswave/sim/eos.hpp"
#include "stresswave/sim/particles.hpp"

namespace stresswave::sim {

// dS/dt = 2 G (eps_dot - tr(eps_dot) / 3 I) + Omega S - S Omega (= S Omega^T + Omega S), with
// eps_dot and Omega the symmetric and antisymmetric parts of the velocity gradient
// grad_v[a][b] = dv_a / dx_b (Libersky and Petschek 1991; Gray, Monaghan and Swift 2001, Eq. 2.4).
inline Vec<6> deviatoric_stress_rate(const double (&grad_v)[3][3], const Vec<6>& stress, double shear_modulus) {
  using namespace Stress;
  const double S[3][3] = {{stress[xx], stress[xy], stress[xz]},
                          {stress[xy], stress[yy], stress[yz]},
                          {stress[xz], stress[yz], stress[zz]}};
  double strain[3][3], spin[3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) {
      strain[a][b] = 0.5 * (grad_v[a][b] + grad_v[b][a]);
      spin[a][b] = 0.5 * (grad_v[a][b] - grad_v[b][a]);
    }
  const double third_trace = (strain[0][0] + strain[1][1] + strain[2][2]) / 3.0;
  const auto rate = [&](int a, int b) {
    double rotation = 0.0;
    for (int c = 0; c < 3; ++c) rotation += spin[a][c] * S[c][b] - S[a][c] * spin[c][b];
    return 2.0 * shear_modulus * (strain[a][b] - (a == b ? third_trace : 0.0)) + rotation;
  };
  Vec<6> out;
  out[xx] = rate(0, 0), out[xy] = rate(0, 1), out[xz] = rate(0, 2);
  out[yy] = rate(1, 1), out[yz] = rate(1, 2), out[zz] = rate(2, 2);
  return out;
}

// The von Mises equivalent stress sqrt(3 J2), J2 = S:S / 2.
inline double von_mises(const Vec<6>& S) {
  using namespace Stress;
  const double j2 = 0.5 * (S[xx] * S[xx] + S[yy] * S[yy] + S[zz] * S[zz]) + S[xy] * S[xy] + S[xz] * S[xz] +
                    S[yz] * S[yz];
  return std::sqrt(3.0 * j2);
}

// The longitudinal signal speed sqrt(c^2 + 4 G / (3 rho)) in place of the EOS's c, for the
// time step and the viscosity, of the particles of a material with strength.
template <int D>
void add_shear_to_sound_speed(Particles<D>& P, const std::vector<Material>& materials);

// The artificial stress of Gray, Monaghan and Swift (2001) against the tensile instability
// (docs/equations.md "Artificial stress"): R = -epsilon sigma'_k / rho^2 along each principal
// direction k of sigma = -p I + S where that principal stress sigma'_k is a tension, 0 where it
// is a compression, turned back to x, y, z. The principal frame is that of the axes the pairs
// have: sigma_xx in 1D, the planar block in 2D (plane strain and rings alike: no pair has a z
// separation), all of sigma in 3D; the other components of R are 0.
template <int D>
Vec<6> artificial_stress(const Vec<6>& deviator, double pressure, double density, double epsilon);

// Wilkins' radial return: S scaled by Y / sqrt(3 J2) where the trial state is past the yield,
// and the plastic strain grown by (sqrt(3 J2) - Y) / (3 G).
template <int D>
void return_to_yield(Particles<D>& P, const std::vector<Material>& materials);

}  // namespace stresswave::sim
