#pragma once
// Large-eddy simulation: eddy viscosity from the resolved velocity gradient (DESIGN 3).
// alpha_ij = d u_j / d x_i by central differences of the stored velocity (last time step) on the
// padded block, filter width Delta = dx = 1 (lattice units); nu_t is added to the molecular nu,
// so the total tau enters the shear relaxation and the viscous force F_mu alike.
//   Vreman (2004, Phys. Fluids 16, 3670, eq. 5-8): beta_ij = Delta^2 alpha_mi alpha_mj,
//     B = b11 b22 - b12^2 + b11 b33 - b13^2 + b22 b33 - b23^2, nu_t = c sqrt(B / (alpha_ij alpha_ij)),
//     c ~ 2.5 C_s^2 (0.07 for C_s = 0.17); nu_t = 0 in uniform flow and in pure (plane) shear.
//   Smagorinsky (1963): nu_t = (C_s Delta)^2 |S|, |S| = sqrt(2 S_ij S_ij), S = (alpha + alpha^T) / 2.
#include <algorithm>
#include <cmath>
#include <cstddef>

namespace leap::lbm {

enum class LesModel { none, vreman, smagorinsky };

// Vreman's eddy viscosity for the gradient a[i][j] = d u_j / d x_i, Delta = 1.
[[gnu::always_inline]] inline double vreman_viscosity(const double (&a)[3][3], double c) {
  double b[3][3], aa = 0;
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      b[i][j] = a[0][i] * a[0][j] + a[1][i] * a[1][j] + a[2][i] * a[2][j];
      aa += a[i][j] * a[i][j];
    }
  const double B = b[0][0] * b[1][1] - b[0][1] * b[0][1] + b[0][0] * b[2][2] - b[0][2] * b[0][2] +
                   b[1][1] * b[2][2] - b[1][2] * b[1][2];
  // B >= 0 analytically (sum of squared 2x2 minors); max() absorbs round-off, the guard a zero
  // gradient. Computed on both sides and selected, so that the cell loop stays vectorized (a
  // division under a branch is not if-converted).
  const double nu_t = c * std::sqrt(std::max(B, 0.0) / std::max(aa, 1e-30));
  return aa > 1e-30 ? nu_t : 0.0;
}

[[gnu::always_inline]] inline double smagorinsky_viscosity(const double (&a)[3][3], double cs) {
  double ss = 0;
#pragma GCC unroll 3
  for (int i = 0; i < 3; ++i)
#pragma GCC unroll 3
    for (int j = 0; j < 3; ++j) {
      const double s = 0.5 * (a[i][j] + a[j][i]);
      ss += s * s;
    }
  return cs * cs * std::sqrt(2.0 * ss);
}

// The eddy viscosity at cell n from the velocity field u (component a at [a * cells + n]) whose
// ghost layer holds boundary images; off[2 i] / off[2 i + 1] are the offsets of the -x_i / +x_i
// neighbours. Model M is a compile-time choice so that runs without LES pay nothing.
template <LesModel M>
struct EddyViscosity {
  const double* u = nullptr;
  std::size_t cells = 0;
  std::ptrdiff_t off[6] = {0, 0, 0, 0, 0, 0};
  double constant = 0;  // Vreman c or Smagorinsky C_s

  [[gnu::always_inline]] inline double operator()(std::size_t n) const {
    if constexpr (M == LesModel::none) {
      return 0.0;
    } else {
      double a[3][3];
#pragma GCC unroll 3
      for (int i = 0; i < 3; ++i) {
        const std::size_t lo = std::size_t(std::ptrdiff_t(n) + off[2 * i]), hi = std::size_t(std::ptrdiff_t(n) + off[2 * i + 1]);
#pragma GCC unroll 3
        for (int j = 0; j < 3; ++j) a[i][j] = 0.5 * (u[j * cells + hi] - u[j * cells + lo]);
      }
      if constexpr (M == LesModel::vreman) return vreman_viscosity(a, constant);
      else return smagorinsky_viscosity(a, constant);
    }
  }
};

}  // namespace leap::lbm
