#pragma once
// Collision operators for single-phase LBM on shifted populations (f~_i = f_i - w_i, so that
// float storage keeps its precision; rho = 1 + sum f~_i). Each operator collides the Q
// populations of one cell in place and applies Guo forcing (Guo, Zheng & Shi 2002, Phys. Rev. E
// 65, 046308) for a force density F in lattice units; `Forced = false` compiles the force out.
// Velocity u = (j + F/2) / rho throughout, so every operator is second-order in time.
#include <array>

#include "central_moment.hpp"
#include "descriptors.hpp"
#include "static_for.hpp"

namespace leap::lbm {

template <class T>
struct CellMoments {
  T drho, rho, jx, jy, jz;
};

template <class D, class T>
[[gnu::always_inline]] inline CellMoments<T> density_momentum(const T (&f)[D::Q]) {
  CellMoments<T> m{0, 0, 0, 0, 0};
  static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
    constexpr int i = I;
    m.drho += f[i];
    accumulate<D::c[i][0]>(m.jx, f[i]);
    accumulate<D::c[i][1]>(m.jy, f[i]);
    accumulate<D::c[i][2]>(m.jz, f[i]);
  });
  m.rho = T(1) + m.drho;
  return m;
}

template <bool Forced, class T>
[[gnu::always_inline]] inline std::array<T, 3> forced_velocity(const CellMoments<T>& m, const std::array<T, 3>& F) {
  const T inv = T(1) / m.rho;
  if constexpr (Forced)
    return {(m.jx + T(0.5) * F[0]) * inv, (m.jy + T(0.5) * F[1]) * inv, (m.jz + T(0.5) * F[2]) * inv};
  else
    return {m.jx * inv, m.jy * inv, m.jz * inv};
}

// Single relaxation time (Bhatnagar-Gross-Krook), omega = 1/tau.
template <class D, class T, bool Forced>
struct BGK {
  T omega;
  std::array<T, 3> F{0, 0, 0};

  [[gnu::always_inline, gnu::flatten]] inline void operator()(T (&f)[D::Q]) const {
    const auto m = density_momentum<D, T>(f);
    const auto [ux, uy, uz] = forced_velocity<Forced>(m, F);
    const T usq = T(1.5) * (ux * ux + uy * uy + uz * uz);
    const T uF = ux * F[0] + uy * F[1] + uz * F[2];
    const T cf = T(1) - T(0.5) * omega;
    static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
      constexpr int i = I;
      const T w = T(D::w[i]);
      const T cu = cdot<D, i>(ux, uy, uz);
      const T feq = w * (m.drho + m.rho * (T(3) * cu + T(4.5) * cu * cu - usq));
      T fi = f[i] - omega * (f[i] - feq);
      if constexpr (Forced) {
        const T cF = cdot<D, i>(F[0], F[1], F[2]);
        fi += cf * w * (T(3) * (cF - uF) + T(9) * cu * cF);
      }
      f[i] = fi;
    });
  }
};

// Two relaxation times (Ginzburg, Verhaeghe & d'Humieres 2008, Commun. Comput. Phys. 3, 427):
// the symmetric part relaxes with omega (shear viscosity), the antisymmetric part with
// omega_minus from the magic parameter Lambda = (1/omega - 1/2)(1/omega_minus - 1/2);
// Lambda = 3/16 puts the half-way bounce-back wall exactly mid-link for Poiseuille flow.
template <class D, class T, bool Forced>
struct TRT {
  T omega, omega_minus;
  std::array<T, 3> F{0, 0, 0};

  static T omega_minus_for(T omega, T magic) {
    return T(1) / (magic / (T(1) / omega - T(0.5)) + T(0.5));
  }

  [[gnu::always_inline, gnu::flatten]] inline void operator()(T (&f)[D::Q]) const {
    const auto m = density_momentum<D, T>(f);
    const auto [ux, uy, uz] = forced_velocity<Forced>(m, F);
    const T usq = T(1.5) * (ux * ux + uy * uy + uz * uz);
    const T uF = ux * F[0] + uy * F[1] + uz * F[2];
    const T cp = T(1) - T(0.5) * omega, cm = T(1) - T(0.5) * omega_minus;
    T out[D::Q];
    static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
      constexpr int i = I, o = D::opp[i];
      const T w = T(D::w[i]);
      const T cu = cdot<D, i>(ux, uy, uz);
      const T eq_p = w * (m.drho + m.rho * (T(4.5) * cu * cu - usq));
      const T eq_m = w * m.rho * T(3) * cu;
      const T fp = T(0.5) * (f[i] + f[o]), fm = T(0.5) * (f[i] - f[o]);
      T fi = f[i] - omega * (fp - eq_p) - omega_minus * (fm - eq_m);
      if constexpr (Forced) {
        const T cF = cdot<D, i>(F[0], F[1], F[2]);
        fi += cp * w * (T(9) * cu * cF - T(3) * uF) + cm * w * T(3) * cF;
      }
      out[i] = fi;
    });
    static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = out[I]; });
  }
};

// Central-moment operator, the high-Reynolds-number choice (see central_moment.hpp).
template <class D, class T, bool Forced>
struct CentralMoment {
  T omega, omega_bulk = T(1);
  std::array<T, 3> F{0, 0, 0};

  [[gnu::always_inline, gnu::flatten]] inline void operator()(T (&f)[D::Q]) const {
    central_moment_collide<D, T, Forced>(f, omega, omega_bulk, F);
  }
};

}  // namespace leap::lbm
