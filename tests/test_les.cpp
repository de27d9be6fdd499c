// LES (DESIGN 3): the Vreman and Smagorinsky eddy viscosities against their closed forms, and a
// Smagorinsky channel against the steady solution of the mixing-length momentum balance.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "freesurface/two_phase.hpp"
#include "lbm/les.hpp"

using namespace leap;

// Vreman 2004, eq. (5)-(8), for a diagonal gradient diag(a, b, -a - b) (a pure strain):
// beta = diag(a^2, b^2, (a + b)^2), B = a^2 b^2 + a^2 (a + b)^2 + b^2 (a + b)^2.
TEST(Les, VremanMatchesItsClosedFormForAPureStrain) {
  const double a = 0.3, b = -0.1, c = -a - b, C = 0.07;
  const double alpha[3][3] = {{a, 0, 0}, {0, b, 0}, {0, 0, c}};
  const double B = a * a * b * b + a * a * c * c + b * b * c * c, aa = a * a + b * b + c * c;
  EXPECT_NEAR(lbm::vreman_viscosity(alpha, C), C * std::sqrt(B / aa), 1e-15);
}

// Vreman's model is built to vanish in plane shear (one non-zero alpha_ij), where the flow can be laminar.
TEST(Les, VremanVanishesInPlaneShearAndUniformFlow) {
  const double shear[3][3] = {{0, 0, 0}, {0.2, 0, 0}, {0, 0, 0}};  // du/dy = 0.2
  EXPECT_EQ(lbm::vreman_viscosity(shear, 0.07), 0.0);
  const double none[3][3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};
  EXPECT_EQ(lbm::vreman_viscosity(none, 0.07), 0.0);
}

// Smagorinsky: |S| = sqrt(2 S_ij S_ij) = |du/dy| in plane shear, so nu_t = C_s^2 |du/dy|.
TEST(Les, SmagorinskyInPlaneShearIsCsSquaredTimesTheShearRate) {
  const double shear[3][3] = {{0, 0, 0}, {-0.05, 0, 0}, {0, 0, 0}};
  EXPECT_NEAR(lbm::smagorinsky_viscosity(shear, 0.17), 0.17 * 0.17 * 0.05, 1e-16);
}

namespace {
// A single-fluid channel (phi = 1 everywhere) between no-slip walls at y = 0 and y = 2h, driven by
// the force density G along x; returns u_x(y) at the cell centres after `steps` steps.
std::vector<double> channel(lbm::LesModel les, double constant, int ny, double nu, double G, int steps) {
  lbm::Faces faces{};
  faces[2].type = faces[3].type = lbm::FaceType::no_slip;
  freesurface::TwoPhaseParams p;
  p.rho_heavy = p.rho_light = 1.0;
  p.nu_heavy = p.nu_light = nu;
  p.force_density = {G, 0, 0};
  p.les = les;
  p.les_constant = constant;
  freesurface::TwoPhase<lbm::D3Q15, lbm::D3Q27, double> s({1, ny, 1}, faces, p);
  const std::vector<double> one(std::size_t(ny), 1.0), zero(std::size_t(ny), 0.0);
  s.initialize(one, zero, zero, zero, zero);
  for (int k = 0; k < steps; ++k) s.step();
  std::vector<double> u(static_cast<std::size_t>(ny));
  for (int y = 0; y < ny; ++y) u[std::size_t(y)] = s.velocity()[s.block().index(0, y, 0)];
  return u;
}
}  // namespace

// Steady Smagorinsky channel: (nu + C_s^2 |u'|) u' = G (h - y), so u'(y) is the positive root of
// C_s^2 s^2 + nu s - G (h - y) = 0 and u(y) its integral from the wall (integrated here with the
// trapezoidal rule on a fine grid, independently of the LBM). The eddy viscosity reaches 10 % of nu at the
// wall, so the profile differs from the laminar one by several percent: the test tells them apart.
TEST(Les, SmagorinskyChannelMatchesTheMixingLengthBalance) {
  const int ny = 32;
  const double h = ny / 2.0, nu = 0.002, G = 1e-6, Cs = 0.17;
  // 400,000 steps: the slowest mode, exp(-nu (pi / 2h)^2 t), decays to 4e-4 (a laminar start from rest)
  const std::vector<double> u = channel(lbm::LesModel::smagorinsky, Cs, ny, nu, G, 400000);
  auto slope = [&](double y) {
    const double r = G * std::abs(h - y), c2 = Cs * Cs;
    return (std::sqrt(nu * nu + 4 * c2 * r) - nu) / (2 * c2);
  };
  double e2 = 0, r2 = 0, l2 = 0;
  for (int j = 0; j < ny / 2; ++j) {
    const double y = j + 0.5;
    const int m = 2000;
    double ue = 0;  // integral of slope from 0 to y
    for (int k = 0; k < m; ++k) ue += 0.5 * (slope(y * k / m) + slope(y * (k + 1) / m)) * y / m;
    const double ul = G / (2 * nu) * y * (2 * h - y);  // laminar profile
    e2 += std::pow(u[std::size_t(j)] - ue, 2);
    l2 += std::pow(ul - ue, 2);
    r2 += ue * ue;
  }
  const double err = std::sqrt(e2 / r2), laminar_gap = std::sqrt(l2 / r2);
  EXPECT_GT(laminar_gap, 0.04);  // the eddy viscosity matters at these parameters
  EXPECT_LT(err, 0.01) << "laminar profile differs by " << laminar_gap;
}

// Vreman in a plane channel: alpha has the one component du/dy, so nu_t = 0 and the run is
// bitwise identical to the run without LES (walls' ghost velocities included).
TEST(Les, VremanLeavesAPlaneChannelLaminar) {
  const auto a = channel(lbm::LesModel::vreman, 0.07, 16, 0.01, 1e-6, 2000);
  const auto b = channel(lbm::LesModel::none, 0.07, 16, 0.01, 1e-6, 2000);
  for (std::size_t j = 0; j < a.size(); ++j) EXPECT_EQ(a[j], b[j]) << "cell " << j;
  EXPECT_GT(a[8], 0.0);
}
