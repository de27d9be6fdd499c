#pragma once
// Compile-time loops over lattice directions: the body sees the direction as a constant, so
// zero velocity components vanish from the arithmetic (IEEE rules forbid the compiler from
// dropping 0 * x on its own).
#include <type_traits>
#include <utility>

#include "descriptors.hpp"

namespace leap::lbm {

template <class F, int... I>
[[gnu::always_inline]] inline void static_for_impl(F& f, std::integer_sequence<int, I...>) {
  (f(std::integral_constant<int, I>{}), ...);
}

template <int N, class F>
[[gnu::always_inline]] inline void static_for(F&& f) {
  static_for_impl(f, std::make_integer_sequence<int, N>{});
}

template <int C, class T>
[[gnu::always_inline]] inline T times(T x) {
  if constexpr (C == 1) return x;
  else if constexpr (C == -1) return -x;
  else return T(C) * x;
}

// c_i . (x, y, z) with only the non-zero components of c_i.
template <class D, int I, class T>
[[gnu::always_inline]] inline T cdot(T x, T y, T z) {
  constexpr int a = D::c[I][0], b = D::c[I][1], d = D::c[I][2];
  if constexpr (a == 0 && b == 0 && d == 0) return T(0);
  else if constexpr (a == 0 && b == 0) return times<d>(z);
  else if constexpr (a == 0 && d == 0) return times<b>(y);
  else if constexpr (b == 0 && d == 0) return times<a>(x);
  else if constexpr (a == 0) return times<b>(y) + times<d>(z);
  else if constexpr (b == 0) return times<a>(x) + times<d>(z);
  else if constexpr (d == 0) return times<a>(x) + times<b>(y);
  else return times<a>(x) + times<b>(y) + times<d>(z);
}

// acc += C * x, skipped at compile time when C == 0.
template <int C, class T>
[[gnu::always_inline]] inline void accumulate(T& acc, T x) {
  if constexpr (C != 0) acc += times<C>(x);
}

// Adds the term of direction i to the isotropic gradient g = 3 sum_i w_i c_i v_i of lattice S.
template <class S, int i, class A>
[[gnu::always_inline]] inline void accumulate_gradient(A (&g)[3], A v) {
  const A s = A(3.0 * S::w[i]) * v;
  accumulate<S::c[i][0]>(g[0], s);
  accumulate<S::c[i][1]>(g[1], s);
  accumulate<S::c[i][2]>(g[2], s);
}

// Moments of order 0, 1 and 2 of Q populations, accumulated in A: m0 = sum f, j = sum c f,
// P = sum c c f as (xx, yy, zz, xy, xz, yz).
template <class D, class A, class T>
[[gnu::always_inline]] inline void raw_moments(const T (&f)[D::Q], A& m0, A (&j)[3], A (&P)[6]) {
  m0 = 0;
  for (int a = 0; a < 3; ++a) j[a] = 0;
  for (int a = 0; a < 6; ++a) P[a] = 0;
  static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
    constexpr int i = I, cx = D::c[i][0], cy = D::c[i][1], cz = D::c[i][2];
    const A fi = A(f[i]);
    m0 += fi;
    accumulate<cx>(j[0], fi);
    accumulate<cy>(j[1], fi);
    accumulate<cz>(j[2], fi);
    accumulate<cx * cx>(P[0], fi);
    accumulate<cy * cy>(P[1], fi);
    accumulate<cz * cz>(P[2], fi);
    accumulate<cx * cy>(P[3], fi);
    accumulate<cx * cz>(P[4], fi);
    accumulate<cy * cz>(P[5], fi);
  });
}

}  // namespace leap::lbm
