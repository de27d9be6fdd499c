// Lattice descriptors: the moment identities every velocity set must satisfy
// (Qian, d'Humieres & Lallemand 1992; Kruger et al. 2017, "The Lattice Boltzmann Method", sec. 3.4).
#include <gtest/gtest.h>

#include "lbm/descriptors.hpp"

using namespace leap::lbm;

template <class D>
void expect_isotropic(int max_order) {
  double m0 = 0, m1[3] = {0, 0, 0}, m2[3][3] = {}, m3[3][3][3] = {}, m4[3][3][3][3] = {};
  for (int i = 0; i < D::Q; ++i) {
    const auto& c = D::c[i];
    const double w = D::w[i];
    m0 += w;
    for (int a = 0; a < 3; ++a) {
      m1[a] += w * c[a];
      for (int b = 0; b < 3; ++b) {
        m2[a][b] += w * c[a] * c[b];
        for (int g = 0; g < 3; ++g) {
          m3[a][b][g] += w * c[a] * c[b] * c[g];
          for (int d = 0; d < 3; ++d) m4[a][b][g][d] += w * c[a] * c[b] * c[g] * c[d];
        }
      }
    }
  }
  const double cs2 = D::cs2;
  EXPECT_NEAR(m0, 1.0, 1e-15);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(m1[a], 0.0, 1e-15);
    for (int b = 0; b < 3; ++b) {
      EXPECT_NEAR(m2[a][b], a == b ? cs2 : 0.0, 1e-15);
      for (int g = 0; g < 3; ++g) {
        EXPECT_NEAR(m3[a][b][g], 0.0, 1e-15);
        if (max_order < 4) continue;
        for (int d = 0; d < 3; ++d) {
          const double iso = cs2 * cs2 * ((a == b) * (g == d) + (a == g) * (b == d) + (a == d) * (b == g));
          EXPECT_NEAR(m4[a][b][g][d], iso, 1e-15) << a << b << g << d;
        }
      }
    }
  }
}

template <class D>
void expect_opposites() {
  EXPECT_EQ(D::c[0], (Vel{0, 0, 0}));
  for (int i = 0; i < D::Q; ++i) {
    const int o = D::opp[i];
    for (int a = 0; a < 3; ++a) EXPECT_EQ(D::c[o][a], -D::c[i][a]);
    EXPECT_EQ(D::opp[o], i);
    EXPECT_EQ(D::w[o], D::w[i]);
    EXPECT_EQ(D::index_of(D::c[i][0], D::c[i][1], D::c[i][2]), i);
  }
}

TEST(Descriptors, D3Q7MomentsUpToSecondOrder) {
  expect_isotropic<D3Q7>(2);
  expect_opposites<D3Q7>();
}
TEST(Descriptors, D3Q15FourthOrderIsotropy) {
  expect_isotropic<D3Q15>(4);
  expect_opposites<D3Q15>();
}
TEST(Descriptors, D3Q19FourthOrderIsotropy) {
  expect_isotropic<D3Q19>(4);
  expect_opposites<D3Q19>();
}
TEST(Descriptors, D3Q27FourthOrderIsotropy) {
  expect_isotropic<D3Q27>(4);
  expect_opposites<D3Q27>();
}
