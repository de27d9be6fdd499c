#pragma once
// Lattice velocity sets as compile-time data (STYLE 3).
// Velocities are generated from {-1,0,1}^3 ordered by |c|^2, then lexicographically, so that
// every lattice lists the rest velocity first and the same vector always has the same shape.
// Weights: Qian, d'Humieres & Lallemand (1992) for D3Q15/D3Q19/D3Q27; D3Q7 with c_s^2 = 1/4.
#include <array>
#include <cstddef>

namespace leap::lbm {

using Vel = std::array<int, 3>;

namespace detail {
// All vectors of {-1,0,1}^3 whose squared length is allowed by `mask` (bit k set: |c|^2 = k allowed).
template <int Q>
constexpr std::array<Vel, Q> velocities(unsigned mask) {
  std::array<Vel, Q> c{};
  int n = 0;
  for (int len = 0; len <= 3; ++len) {
    if (!(mask & (1u << len))) continue;
    for (int x = -1; x <= 1; ++x)
      for (int y = -1; y <= 1; ++y)
        for (int z = -1; z <= 1; ++z)
          if (x * x + y * y + z * z == len) c[n++] = {x, y, z};
  }
  return c;
}

template <int Q>
constexpr std::array<int, Q> opposites(const std::array<Vel, Q>& c) {
  std::array<int, Q> o{};
  for (int i = 0; i < Q; ++i)
    for (int j = 0; j < Q; ++j)
      if (c[j][0] == -c[i][0] && c[j][1] == -c[i][1] && c[j][2] == -c[i][2]) o[i] = j;
  return o;
}

template <int Q>
constexpr std::array<double, Q> weights(const std::array<Vel, Q>& c, const double (&by_len)[4]) {
  std::array<double, Q> w{};
  for (int i = 0; i < Q; ++i) w[i] = by_len[c[i][0] * c[i][0] + c[i][1] * c[i][1] + c[i][2] * c[i][2]];
  return w;
}
}  // namespace detail

// c_s^2 = 1 / InvCs2 (an integer argument: clang before 18 takes no double template arguments).
template <int Q_, unsigned Mask, const double (&W)[4], int InvCs2>
struct Descriptor {
  static constexpr int Q = Q_;
  static constexpr std::array<Vel, Q> c = detail::velocities<Q>(Mask);
  static constexpr std::array<int, Q> opp = detail::opposites<Q>(c);
  static constexpr std::array<double, Q> w = detail::weights<Q>(c, W);
  static constexpr double cs2 = 1.0 / InvCs2;

  // Index of velocity (x,y,z), or -1 if the lattice lacks it.
  static constexpr int index_of(int x, int y, int z) {
    for (int i = 0; i < Q; ++i)
      if (c[i][0] == x && c[i][1] == y && c[i][2] == z) return i;
    return -1;
  }
};

inline constexpr double kW7[4] = {1.0 / 4, 1.0 / 8, 0, 0};
inline constexpr double kW15[4] = {2.0 / 9, 1.0 / 9, 0, 1.0 / 72};
inline constexpr double kW19[4] = {1.0 / 3, 1.0 / 18, 1.0 / 36, 0};
inline constexpr double kW27[4] = {8.0 / 27, 2.0 / 27, 1.0 / 54, 1.0 / 216};

struct D3Q7 : Descriptor<7, 0b0011, kW7, 4> { static constexpr const char* name = "D3Q7"; };
struct D3Q15 : Descriptor<15, 0b1011, kW15, 3> { static constexpr const char* name = "D3Q15"; };
struct D3Q19 : Descriptor<19, 0b0111, kW19, 3> { static constexpr const char* name = "D3Q19"; };
struct D3Q27 : Descriptor<27, 0b1111, kW27, 3> { static constexpr const char* name = "D3Q27"; };

}  // namespace leap::lbm
