// Conservative Allen-Cahn phase field (Fakhari et al. 2017): total phase is conserved to
// round-off in periodic and closed boxes, the equilibrium profile phi = 1/2 + 1/2 tanh(2 z / W)
// is steady, and a drop carried by a uniform flow around a periodic box comes back.
#include <gtest/gtest.h>

#include <cmath>

#include "freesurface/allen_cahn.hpp"

using namespace leap;
using leap::freesurface::AllenCahn;

namespace {
std::vector<double> drop(const lbm::Block& b, double cx, double cy, double cz, double R, double W) {
  std::vector<double> phi(b.interior_cells());
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const double r = std::sqrt(std::pow(x + 0.5 - cx, 2) + std::pow(y + 0.5 - cy, 2) + std::pow(z + 0.5 - cz, 2));
        phi[b.interior_index(x, y, z)] = 0.5 + 0.5 * std::tanh(2 * (R - r) / W);
      }
  return phi;
}

std::vector<double> uniform_velocity(const lbm::Block& b, double ux, double uy, double uz) {
  const std::size_t n = b.padded_cells();
  std::vector<double> u(3 * n);
  for (std::size_t k = 0; k < n; ++k) u[k] = ux, u[n + k] = uy, u[2 * n + k] = uz;
  return u;
}
}  // namespace

TEST(AllenCahn, PhaseIsConservedInPeriodicAndClosedBoxes) {
  const lbm::Block b{20, 18, 16};
  for (bool closed : {false, true}) {
    lbm::Faces faces{};
    if (closed)
      for (auto& f : faces) f.type = lbm::FaceType::no_slip;
    AllenCahn<lbm::D3Q15, double> pf(b, faces, {0.05, 4.0});
    pf.initialize(drop(b, 8.3, 9.1, 7.7, 5.0, 4.0));
    const double m0 = pf.total();
    const auto u = uniform_velocity(b, closed ? 0.0 : 0.03, closed ? 0.0 : -0.02, 0.01 * !closed);
    for (int n = 0; n < 201; ++n) pf.step(u);
    EXPECT_NEAR(pf.total(), m0, 1e-12 * m0) << (closed ? "closed" : "periodic");
  }
}

TEST(AllenCahn, EquilibriumProfileIsSteady) {
  const lbm::Block b{2, 2, 40};
  const double W = 4.0;
  std::vector<double> phi(b.interior_cells());
  for (int z = 0; z < b.nz; ++z)
    for (int k = 0; k < 4; ++k) phi[std::size_t(z) * 4 + k] = 0.5 + 0.5 * std::tanh(2 * (20.0 - (z + 0.5)) / W);
  lbm::Faces faces{};
  faces[4].type = faces[5].type = lbm::FaceType::no_slip;
  AllenCahn<lbm::D3Q15, double> pf(b, faces, {0.05, W});
  pf.initialize(phi);
  const auto u = uniform_velocity(b, 0, 0, 0);
  for (int n = 0; n < 1000; ++n) pf.step(u);
  const std::vector<double> settled = pf.phi();
  for (int n = 0; n < 1000; ++n) pf.step(u);
  double err = 0, drift = 0;
  for (int z = 0; z < b.nz; ++z) {
    const std::size_t k = b.index(0, 0, z);
    err = std::max(err, std::abs(pf.phi()[k] - phi[std::size_t(z) * 4]));
    drift = std::max(drift, std::abs(pf.phi()[k] - settled[k]));
  }
  // The scheme's discrete equilibrium lies within 1% of the continuous tanh (measured 0.53% at
  // W = 4, M = 0.05) and, once reached, does not move.
  EXPECT_LT(err, 0.01);
  EXPECT_LT(drift, 1e-6);  // measured 6e-9 between steps 1000 and 2000
}

TEST(AllenCahn, DropReturnsAfterOneLapOfAPeriodicBox) {
  const lbm::Block b{32, 16, 16};
  const double W = 4.0, R = 5.0, U = 0.04;
  const auto phi0 = drop(b, 16, 8, 8, R, W);
  AllenCahn<lbm::D3Q15, double> pf(b, lbm::Faces{}, {0.02, W});
  pf.initialize(phi0);
  const auto u = uniform_velocity(b, U, 0, 0);
  const int steps = int(std::lround(b.nx / U));  // 800 steps: one lap
  for (int n = 0; n < steps; ++n) pf.step(u);
  double err2 = 0, norm2 = 0, mx = 0, mass = 0, lo = 1, hi = 0;
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const double p = pf.phi()[b.index(x, y, z)], q = phi0[b.interior_index(x, y, z)];
        err2 += (p - q) * (p - q);
        norm2 += q * q;
        mx += p * (x + 0.5);
        mass += p;
        lo = std::min(lo, p);
        hi = std::max(hi, p);
      }
  EXPECT_LT(std::sqrt(err2 / norm2), 0.05);  // shape after one lap
  EXPECT_NEAR(mx / mass, 16.0, 0.1);        // centroid back in place
  EXPECT_GT(lo, -0.01);                      // boundedness (DESIGN 2: [-0.05, 1.05] guard)
  EXPECT_LT(hi, 1.01);
}
