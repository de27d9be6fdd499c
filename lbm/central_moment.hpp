#pragma once
// Central-moment collision with every non-hydrodynamic moment relaxed at rate 1.
//
// Why this operator (DESIGN 3): at the paper's Reynolds numbers tau - 1/2 is 1e-6..1e-4. BGK and
// TRT keep the ghost moments of the high-order populations alive at rates close to 2 and blow up;
// relaxing all moments of order >= 3 to their Maxwellian equilibrium in the frame moving with
// the fluid (Geier, Greiner & Korvink 2006, Phys. Rev. E 73, 066705; Premnath & Banerjee 2009,
// Phys. Rev. E 80, 036702) removes them and keeps Galilean invariance. Shear rate omega, bulk
// rate omega_bulk (default 1); Guo-type forcing through the first-order central moments
// (pre-collision -F/2, post-collision +F/2), which reproduces Guo's second-moment source exactly.
//
// Post-collision central moments kappa_abc = sum (c_x-u_x)^a (c_y-u_y)^b (c_z-u_z)^c f:
//   kappa_000 = rho, kappa_100 = F_x/2, second order relaxed, third order 0,
//   kappa_220 = rho c_s^4, kappa_222 = rho c_s^6 (D3Q27), all others 0.
// D3Q27: the back transform factorises into three 1-D passes (the "chimera" transform of Geier
//   et al. 2015, Comput. Math. Appl. 70, 507). D3Q19: the 19-moment basis of Premnath & Banerjee
//   is closed under the binomial shift to raw moments, which a constant 19x19 inverse maps to
//   populations.
#include <array>
#include <utility>

#include "descriptors.hpp"
#include "static_for.hpp"

namespace leap::lbm {

template <class T>
struct RelaxedCentral {
  T rho, ux, uy, uz;
  T kx, ky, kz;                      // first order: F/2
  T kxx, kyy, kzz, kxy, kxz, kyz;  // second order after relaxation
};

template <class D, class T, bool Forced>
[[gnu::always_inline]] inline RelaxedCentral<T> relax_central_moments(const T (&f)[D::Q], T omega, T omega_bulk,
                                                const std::array<T, 3>& F) {
  T drho, j[3], P[6];
  raw_moments<D>(f, drho, j, P);
  const T jx = j[0], jy = j[1], jz = j[2];
  const T pxx = P[0], pyy = P[1], pzz = P[2], pxy = P[3], pxz = P[4], pyz = P[5];
  RelaxedCentral<T> r;
  r.rho = T(1) + drho;
  const T inv = T(1) / r.rho;
  const T hx = Forced ? T(0.5) * F[0] : T(0), hy = Forced ? T(0.5) * F[1] : T(0),
          hz = Forced ? T(0.5) * F[2] : T(0);
  r.ux = (jx + hx) * inv;
  r.uy = (jy + hy) * inv;
  r.uz = (jz + hz) * inv;
  r.kx = hx;
  r.ky = hy;
  r.kz = hz;
  // Shifted storage: sum c_a c_b w_i = c_s^2 delta_ab is added back to the diagonal.
  const T cs2 = T(D::cs2);
  const T kxx = pxx + cs2 - T(2) * r.ux * jx + r.rho * r.ux * r.ux;
  const T kyy = pyy + cs2 - T(2) * r.uy * jy + r.rho * r.uy * r.uy;
  const T kzz = pzz + cs2 - T(2) * r.uz * jz + r.rho * r.uz * r.uz;
  const T s = T(1) - omega;
  r.kxy = s * (pxy - r.ux * jy - r.uy * jx + r.rho * r.ux * r.uy);
  r.kxz = s * (pxz - r.ux * jz - r.uz * jx + r.rho * r.ux * r.uz);
  r.kyz = s * (pyz - r.uy * jz - r.uz * jy + r.rho * r.uy * r.uz);
  const T d1 = s * (kxx - kyy), d2 = s * (kxx - kzz);
  const T tr_eq = T(3) * cs2 * r.rho;
  const T tr = kxx + kyy + kzz - omega_bulk * (kxx + kyy + kzz - tr_eq);
  const T third = T(1) / T(3);
  r.kxx = (tr + d1 + d2) * third;
  r.kyy = (tr - T(2) * d1 + d2) * third;
  r.kzz = (tr + d1 - T(2) * d2) * third;
  return r;
}

// Central moments (k0, k1, k2) about u of a three-velocity line -> populations at c = -1, 0, +1.
template <class T>
[[gnu::always_inline]] inline void central_to_populations(T k0, T k1, T k2, T u, T& fm, T& f0, T& fp) {
  const T m1 = k1 + u * k0;
  const T m2 = k2 + T(2) * u * k1 + u * u * k0;
  f0 = k0 - m2;
  fp = T(0.5) * (m2 + m1);
  fm = T(0.5) * (m2 - m1);
}

// K[a][b][c] = kappa_abc after collision (the table at the top); c_s^2 = 1/3 on D3Q19 and D3Q27.
template <class T>
[[gnu::always_inline]] inline void post_collision_central_moments(const RelaxedCentral<T>& r, T (&K)[3][3][3]) {
  const T cs2 = T(1) / T(3);
  for (auto& plane : K)
    for (auto& line : plane)
      for (T& k : line) k = T(0);
  K[0][0][0] = r.rho;
  K[1][0][0] = r.kx;
  K[0][1][0] = r.ky;
  K[0][0][1] = r.kz;
  K[2][0][0] = r.kxx;
  K[0][2][0] = r.kyy;
  K[0][0][2] = r.kzz;
  K[1][1][0] = r.kxy;
  K[1][0][1] = r.kxz;
  K[0][1][1] = r.kyz;
  K[2][2][0] = K[2][0][2] = K[0][2][2] = r.rho * cs2 * cs2;
  K[2][2][2] = r.rho * cs2 * cs2 * cs2;
}

template <class T>
[[gnu::always_inline]] inline void d3q27_back_transform(const RelaxedCentral<T>& r, T (&out)[3][3][3]) {
  T K[3][3][3];
  post_collision_central_moments(r, K);
  T G[3][3][3], H[3][3][3];
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b)
      central_to_populations(K[a][b][0], K[a][b][1], K[a][b][2], r.uz, G[a][b][0], G[a][b][1], G[a][b][2]);
  for (int a = 0; a < 3; ++a)
    for (int c = 0; c < 3; ++c)
      central_to_populations(G[a][0][c], G[a][1][c], G[a][2][c], r.uy, H[a][0][c], H[a][1][c], H[a][2][c]);
  for (int b = 0; b < 3; ++b)
    for (int c = 0; c < 3; ++c)
      central_to_populations(H[0][b][c], H[1][b][c], H[2][b][c], r.ux, out[0][b][c], out[1][b][c], out[2][b][c]);
}

// The moment basis of the generic (raw-moment inverse) path, as exponent triples.
template <class D>
struct CentralMomentBasis;

template <>
struct CentralMomentBasis<D3Q19> {
  static constexpr std::array<std::array<int, 3>, 19> e = {{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1},
      {2, 0, 0}, {0, 2, 0}, {0, 0, 2}, {1, 1, 0}, {1, 0, 1}, {0, 1, 1}, {1, 2, 0}, {1, 0, 2}, {2, 1, 0},
      {2, 0, 1}, {0, 2, 1}, {0, 1, 2}, {2, 2, 0}, {2, 0, 2}, {0, 2, 2}}};
};

template <>
struct CentralMomentBasis<D3Q27> {
  static constexpr std::array<std::array<int, 3>, 27> e = [] {
    std::array<std::array<int, 3>, 27> b{};
    int n = 0;
    for (int a = 0; a < 3; ++a)
      for (int q = 0; q < 3; ++q)
        for (int c = 0; c < 3; ++c) b[n++] = {a, q, c};
    return b;
  }();
};

// Inverse of M_ki = prod_a c_ia^e_ka, by Gauss-Jordan elimination at compile time, so that
// its many zero entries vanish from the kernel.
template <class D>
constexpr std::array<std::array<double, D::Q>, D::Q> raw_moment_inverse() {
  constexpr int Q = D::Q;
  constexpr auto& E = CentralMomentBasis<D>::e;
  std::array<std::array<double, 2 * Q>, Q> a{};
  for (int k = 0; k < Q; ++k) {
    for (int i = 0; i < Q; ++i) {
      double v = 1;
      for (int ax = 0; ax < 3; ++ax)
        for (int p = 0; p < E[k][ax]; ++p) v *= D::c[i][ax];
      a[k][i] = v;
    }
    a[k][Q + k] = 1;
  }
  for (int col = 0; col < Q; ++col) {
    int piv = col;
    for (int r = col + 1; r < Q; ++r)
      if ((a[r][col] < 0 ? -a[r][col] : a[r][col]) > (a[piv][col] < 0 ? -a[piv][col] : a[piv][col])) piv = r;
    if (a[piv][col] == 0) throw "central-moment basis is singular on this lattice";
    std::swap(a[piv], a[col]);
    const double d = a[col][col];
    for (int j = 0; j < 2 * Q; ++j) a[col][j] /= d;
    for (int r = 0; r < Q; ++r)
      if (r != col && a[r][col] != 0) {
        const double m = a[r][col];
        for (int j = 0; j < 2 * Q; ++j) a[r][j] -= m * a[col][j];
      }
  }
  std::array<std::array<double, Q>, Q> inv{};
  for (int i = 0; i < Q; ++i)
    for (int k = 0; k < Q; ++k) {
      const double v = a[i][Q + k];
      inv[i][k] = (v < 1e-14 && v > -1e-14) ? 0.0 : v;  // exact zeros for the compiler
    }
  return inv;
}

template <class D>
inline constexpr auto kRawMomentInverse = raw_moment_inverse<D>();

// Which post-collision central moments can be non-zero (see the table at the top).
constexpr bool central_moment_nonzero(int a, int b, int c) {
  const int order = a + b + c;
  if (order <= 2) return true;
  return (a == 0 || a == 2) && (b == 0 || b == 2) && (c == 0 || c == 2);
}

template <class D, class T>
[[gnu::always_inline]] inline void generic_back_transform(const RelaxedCentral<T>& r, T (&f)[D::Q]) {
  static_assert(D::cs2 == 1.0 / 3.0, "post_collision_central_moments assumes c_s^2 = 1/3");
  T K[3][3][3];
  post_collision_central_moments(r, K);
  const T up[3][3] = {{T(1), r.ux, r.ux * r.ux}, {T(1), r.uy, r.uy * r.uy}, {T(1), r.uz, r.uz * r.uz}};
  constexpr int binom[3][3] = {{1, 0, 0}, {1, 1, 0}, {1, 2, 1}};
  constexpr auto& E = CentralMomentBasis<D>::e;
  // Binomial shift from central to raw moments, m_abc = sum C u^(a-p).. kappa_pqt.
  T m[D::Q];
  static_for<D::Q>([&](auto Kk) __attribute__((always_inline)) {
    constexpr int k = Kk, a = E[k][0], b = E[k][1], c = E[k][2];
    T s = 0;
    static_for<(a + 1) * (b + 1) * (c + 1)>([&](auto J) __attribute__((always_inline)) {
      constexpr int p = J / ((b + 1) * (c + 1)), q = (J / (c + 1)) % (b + 1), t = J % (c + 1);
      if constexpr (central_moment_nonzero(p, q, t)) {
        constexpr int coeff = binom[a][p] * binom[b][q] * binom[c][t];
        s += T(coeff) * up[0][a - p] * up[1][b - q] * up[2][c - t] * K[p][q][t];
      }
    });
    m[k] = s;
  });
  constexpr auto& Minv = kRawMomentInverse<D>;
  static_for<D::Q>([&](auto Ii) __attribute__((always_inline)) {
    constexpr int i = Ii;
    T s = -T(D::w[i]);
    static_for<D::Q>([&](auto Kk) __attribute__((always_inline)) {
      constexpr int k = Kk;
      if constexpr (Minv[i][k] != 0.0) s += T(Minv[i][k]) * m[k];
    });
    f[i] = s;
  });
}

template <class D, class T, bool Forced>
[[gnu::always_inline]] inline void central_moment_collide(T (&f)[D::Q], T omega, T omega_bulk, const std::array<T, 3>& F) {
  const RelaxedCentral<T> r = relax_central_moments<D, T, Forced>(f, omega, omega_bulk, F);
  if constexpr (D::Q == 27) {
    T out[3][3][3];
    d3q27_back_transform(r, out);
    static_for<27>([&](auto I) __attribute__((always_inline)) {
      constexpr int i = I;
      f[i] = out[D::c[i][0] + 1][D::c[i][1] + 1][D::c[i][2] + 1] - T(D::w[i]);
    });
  } else {
    generic_back_transform<D, T>(r, f);
  }
}

}  // namespace leap::lbm
