// Collision operators: mass is conserved and momentum changes by exactly the force (Guo et al.
// 2002); the equilibrium is a fixed point; the D3Q27 central-moment fast path equals the generic
// raw-moment path; all operators share the shear viscosity at second order (same Pi relaxation).
#include <gtest/gtest.h>

#include <random>

#include "lbm/collision.hpp"

using namespace leap::lbm;

namespace {

template <class D>
void random_state(double (&f)[D::Q], std::mt19937& g) {
  std::uniform_real_distribution<double> u(-0.02, 0.02);
  const double ux = u(g), uy = u(g), uz = u(g), drho = u(g);
  for (int i = 0; i < D::Q; ++i) {
    const double cu = D::c[i][0] * ux + D::c[i][1] * uy + D::c[i][2] * uz;
    f[i] = D::w[i] * (drho + (1 + drho) * (3 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy + uz * uz)));
    f[i] += D::w[i] * u(g);  // non-equilibrium part
  }
}

template <class D>
std::array<double, 4> mass_momentum(const double (&f)[D::Q]) {
  std::array<double, 4> m{0, 0, 0, 0};
  for (int i = 0; i < D::Q; ++i) {
    m[0] += f[i];
    for (int a = 0; a < 3; ++a) m[a + 1] += D::c[i][a] * f[i];
  }
  return m;
}

template <class D, class Op>
void expect_conserves(const Op& op, const std::array<double, 3>& F) {
  std::mt19937 g(42);
  for (int trial = 0; trial < 50; ++trial) {
    double f[D::Q];
    random_state<D>(f, g);
    const auto before = mass_momentum<D>(f);
    op(f);
    const auto after = mass_momentum<D>(f);
    EXPECT_NEAR(after[0], before[0], 1e-15);
    for (int a = 0; a < 3; ++a) EXPECT_NEAR(after[a + 1], before[a + 1] + F[a], 1e-15);
  }
}

template <class D>
void all_operators_conserve() {
  const std::array<double, 3> F{1e-4, -2e-4, 3e-5}, Z{0, 0, 0};
  const double omega = 1.0 / 0.56;
  expect_conserves<D>(BGK<D, double, false>{omega}, Z);
  expect_conserves<D>(BGK<D, double, true>{omega, F}, F);
  const double om = TRT<D, double, true>::omega_minus_for(omega, 3.0 / 16);
  expect_conserves<D>(TRT<D, double, false>{omega, om}, Z);
  expect_conserves<D>(TRT<D, double, true>{omega, om, F}, F);
  expect_conserves<D>(CentralMoment<D, double, false>{omega, 1.0}, Z);
  expect_conserves<D>(CentralMoment<D, double, true>{omega, 1.0, F}, F);
  expect_conserves<D>(CentralMoment<D, double, true>{1.99, 1.3, F}, F);
}

}  // namespace

TEST(Collision, D3Q19ConservesMassAndMomentumWithGuoForce) { all_operators_conserve<D3Q19>(); }
TEST(Collision, D3Q27ConservesMassAndMomentumWithGuoForce) { all_operators_conserve<D3Q27>(); }

TEST(Collision, EquilibriumIsFixedPointOfBgkAndTrt) {
  double f[19], g0[19];
  const double ux = 0.03, uy = -0.01, uz = 0.02, drho = 0.01;
  for (int i = 0; i < 19; ++i) {
    const double cu = D3Q19::c[i][0] * ux + D3Q19::c[i][1] * uy + D3Q19::c[i][2] * uz;
    f[i] = g0[i] = D3Q19::w[i] * (drho + (1 + drho) * (3 * cu + 4.5 * cu * cu - 1.5 * (ux * ux + uy * uy + uz * uz)));
  }
  BGK<D3Q19, double, false>{1.7}(f);
  for (int i = 0; i < 19; ++i) EXPECT_NEAR(f[i], g0[i], 1e-16);
  TRT<D3Q19, double, false>{1.7, 1.2}(f);
  for (int i = 0; i < 19; ++i) EXPECT_NEAR(f[i], g0[i], 1e-16);
}

TEST(Collision, CentralMomentD3Q27FastPathMatchesGenericRawMomentPath) {
  std::mt19937 g(7);
  const std::array<double, 3> F{2e-4, 1e-4, -3e-4};
  for (int trial = 0; trial < 20; ++trial) {
    double a[27], b[27];
    random_state<D3Q27>(a, g);
    for (int i = 0; i < 27; ++i) b[i] = a[i];
    central_moment_collide<D3Q27, double, true>(a, 1.8, 1.0, F);
    const auto r = relax_central_moments<D3Q27, double, true>(b, 1.8, 1.0, F);
    generic_back_transform<D3Q27, double>(r, b);
    for (int i = 0; i < 27; ++i) EXPECT_NEAR(a[i], b[i], 1e-15);
  }
}

// With omega_bulk = omega and no force, the second-order moments after a central-moment
// collision equal those after BGK: both relax Pi_neq by (1 - omega).
TEST(Collision, CentralMomentRelaxesStressLikeBgk) {
  std::mt19937 g(3);
  double a[19], b[19];
  random_state<D3Q19>(a, g);
  for (int i = 0; i < 19; ++i) b[i] = a[i];
  const double omega = 1.6;
  BGK<D3Q19, double, false>{omega}(a);
  CentralMoment<D3Q19, double, false>{omega, omega}(b);
  for (int p = 0; p < 3; ++p)
    for (int q = 0; q < 3; ++q) {
      double pa = 0, pb = 0;
      for (int i = 0; i < 19; ++i) {
        pa += D3Q19::c[i][p] * D3Q19::c[i][q] * a[i];
        pb += D3Q19::c[i][p] * D3Q19::c[i][q] * b[i];
      }
      EXPECT_NEAR(pa, pb, 1e-15);
    }
}
