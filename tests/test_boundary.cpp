// Boundary conditions on the AA-pattern ghost layer: bounce-back conserves mass in a closed box,
// Couette flow between a fixed and a moving wall is linear (exact for half-way bounce-back,
// Ladd 1994), a free-slip plane is a mirror (half channel == lower half of the full channel),
// uniform flow along free-slip walls stays uniform, a stream passes from an inflow to an outflow,
// and periodic faces are translation invariant.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "lbm/single_phase.hpp"

using namespace leap::lbm;

namespace {

SinglePhaseConfig config(int nx, int ny, int nz, LatticeKind lat, CollisionKind col = CollisionKind::bgk) {
  SinglePhaseConfig c;
  c.block = {nx, ny, nz};
  c.lattice = lat;
  c.collision = col;
  c.omega = 1.0 / 0.8;
  return c;
}

double total_mass(const FlowField& f) {
  double m = 0;
  for (double r : f.rho) m += r;
  return m;
}

FlowField vortex_field(int nx, int ny, int nz, double amp) {
  FlowField f;
  f.resize(nx, ny, nz);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::size_t k = f.index(x, y, z);
        const double px = (x + 0.5) / nx, py = (y + 0.5) / ny, pz = (z + 0.5) / nz;
        f.ux[k] = amp * std::sin(std::numbers::pi * py) * std::cos(2 * std::numbers::pi * pz);
        f.uy[k] = amp * std::sin(std::numbers::pi * px);
        f.uz[k] = amp * std::sin(std::numbers::pi * py) * std::sin(std::numbers::pi * px);
      }
  return f;
}

}  // namespace

class BoundaryLattice : public ::testing::TestWithParam<LatticeKind> {};

TEST_P(BoundaryLattice, ClosedBoxOfWallsConservesMass) {
  for (auto col : {CollisionKind::bgk, CollisionKind::trt, CollisionKind::central_moment}) {
    SinglePhaseConfig c = config(9, 8, 7, GetParam(), col);
    for (auto& f : c.faces) f.type = FaceType::no_slip;
    c.faces[3] = {FaceType::moving_wall, {0.05, 0.0, 0.02}};  // y_max slides tangentially
    c.faces[0].type = FaceType::free_slip;
    auto s = make_single_phase(c);
    FlowField f = vortex_field(9, 8, 7, 0.02);
    s->initialize_equilibrium(f);
    s->macroscopic(f);
    const double m0 = total_mass(f);
    for (int n = 0; n < 101; ++n) s->step();  // odd count: ends on the post-even layout
    s->macroscopic(f);
    EXPECT_NEAR(total_mass(f), m0, 1e-12 * m0) << collision_name(col);
  }
}

TEST_P(BoundaryLattice, CouetteFlowIsLinearBetweenFixedAndMovingWall) {
  const int ny = 16;
  const double U = 0.01;
  SinglePhaseConfig c = config(1, ny, 1, GetParam());
  c.faces[2].type = FaceType::no_slip;
  c.faces[3] = {FaceType::moving_wall, {U, 0, 0}};
  auto s = make_single_phase(c);
  FlowField f;
  f.resize(1, ny, 1);
  s->initialize_equilibrium(f);
  for (int n = 0; n < 20000; ++n) s->step();
  s->macroscopic(f);
  for (int y = 0; y < ny; ++y) EXPECT_NEAR(f.ux[f.index(0, y, 0)], U * (y + 0.5) / ny, 1e-8 * U) << "y = " << y;
}

TEST_P(BoundaryLattice, FreeSlipPlaneMirrorsTheFullChannel) {
  const int ny = 16;
  SinglePhaseConfig full = config(3, ny, 2, GetParam(), CollisionKind::central_moment);
  full.faces[2].type = full.faces[3].type = FaceType::no_slip;
  full.force = {1e-6, 0, 0};
  SinglePhaseConfig half = full;
  half.block.ny = ny / 2;
  half.faces[3].type = FaceType::free_slip;
  auto a = make_single_phase(full), b = make_single_phase(half);
  FlowField fa, fb;
  fa.resize(3, ny, 2);
  fb.resize(3, ny / 2, 2);
  a->initialize_equilibrium(fa);
  b->initialize_equilibrium(fb);
  for (int n = 0; n < 301; ++n) a->step(), b->step();
  a->macroscopic(fa);
  b->macroscopic(fb);
  double umax = 0;
  for (int y = 0; y < ny / 2; ++y)
    for (int x = 0; x < 3; ++x) {
      umax = std::max(umax, fa.ux[fa.index(x, y, 1)]);
      EXPECT_NEAR(fb.ux[fb.index(x, y, 1)], fa.ux[fa.index(x, y, 1)], 1e-14);
      EXPECT_NEAR(fb.uy[fb.index(x, y, 1)], fa.uy[fa.index(x, y, 1)], 1e-15);
    }
  EXPECT_GT(umax, 1e-5);  // the flow did develop
}

TEST_P(BoundaryLattice, UniformFlowAlongFreeSlipWallsStaysUniform) {
  SinglePhaseConfig c = config(4, 6, 5, GetParam(), CollisionKind::trt);
  c.faces[2].type = c.faces[3].type = FaceType::free_slip;
  auto s = make_single_phase(c);
  FlowField f;
  f.resize(4, 6, 5);
  std::fill(f.ux.begin(), f.ux.end(), 0.03);
  std::fill(f.uz.begin(), f.uz.end(), -0.02);
  s->initialize_equilibrium(f);
  for (int n = 0; n < 50; ++n) s->step();
  s->macroscopic(f);
  for (std::size_t k = 0; k < f.ux.size(); ++k) {
    EXPECT_NEAR(f.ux[k], 0.03, 1e-14);
    EXPECT_NEAR(f.uy[k], 0.0, 1e-14);
    EXPECT_NEAR(f.uz[k], -0.02, 1e-14);
    EXPECT_NEAR(f.rho[k], 1.0, 1e-14);
  }
}

// An inflow (a bounce-back face with a normal velocity, Ladd 1994) and a zero-gradient outflow:
// a uniform stream passes through unchanged, and a disturbance leaves through the outflow.
TEST_P(BoundaryLattice, UniformStreamPassesFromInflowToOutflow) {
  const int nx = 24, ny = 4, nz = 3;
  SinglePhaseConfig c = config(nx, ny, nz, GetParam(), CollisionKind::central_moment);
  c.faces[0].type = FaceType::moving_wall;
  c.faces[0].velocity = {0.04, 0, 0};
  c.faces[1].type = FaceType::outflow;
  auto s = make_single_phase(c);
  FlowField f;
  f.resize(nx, ny, nz);
  std::fill(f.ux.begin(), f.ux.end(), 0.04);
  s->initialize_equilibrium(f);
  for (int n = 0; n < 200; ++n) s->step();
  s->macroscopic(f);
  for (std::size_t k = 0; k < f.ux.size(); ++k) {
    EXPECT_NEAR(f.ux[k], 0.04, 1e-12);
    EXPECT_NEAR(f.uy[k], 0.0, 1e-12);
    EXPECT_NEAR(f.rho[k], 1.0, 1e-12);
  }
  // A slower slab in the middle is carried out: after 5 flow-throughs the stream is uniform again.
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 8; x < 12; ++x) f.ux[f.index(x, y, z)] = 0.02;
  s->initialize_equilibrium(f);
  for (int n = 0; n < 3000; ++n) s->step();
  s->macroscopic(f);
  double worst = 0;
  for (std::size_t k = 0; k < f.ux.size(); ++k) worst = std::max(worst, std::abs(f.ux[k] - 0.04));
  EXPECT_LT(worst, 1e-4) << "the disturbance did not leave (max |u - U| = " << worst << ")";
}

TEST_P(BoundaryLattice, PeriodicFacesAreTranslationInvariant) {
  const int n = 8, shift = 3;
  SinglePhaseConfig c = config(n, n, n, GetParam(), CollisionKind::central_moment);
  auto a = make_single_phase(c), b = make_single_phase(c);
  FlowField fa = vortex_field(n, n, n, 0.03), fb = fa;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::size_t src = fa.index(x, y, z), dst = fb.index((x + shift) % n, (y + 2 * shift) % n, z);
        fb.ux[dst] = fa.ux[src], fb.uy[dst] = fa.uy[src], fb.uz[dst] = fa.uz[src];
      }
  a->initialize_equilibrium(fa);
  b->initialize_equilibrium(fb);
  for (int k = 0; k < 40; ++k) a->step(), b->step();
  a->macroscopic(fa);
  b->macroscopic(fb);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::size_t src = fa.index(x, y, z), dst = fb.index((x + shift) % n, (y + 2 * shift) % n, z);
        EXPECT_EQ(fa.ux[src], fb.ux[dst]);
        EXPECT_EQ(fa.rho[src], fb.rho[dst]);
      }
}

INSTANTIATE_TEST_SUITE_P(Lattices, BoundaryLattice, ::testing::Values(LatticeKind::d3q19, LatticeKind::d3q27),
                         [](const auto& info) { return lattice_name(info.param); });

// Fields read after an odd step (post-collision layout) belong to the current time level: a
// decaying shear wave loses amplitude by the same factor every step, odd or even.
TEST(Macroscopic, OddAndEvenStepsGiveTheCurrentTimeLevel) {
  const int ny = 32;
  SinglePhaseConfig c = config(1, ny, 1, LatticeKind::d3q19);
  std::vector<double> amp;
  for (int steps = 10; steps <= 13; ++steps) {
    auto s = make_single_phase(c);
    FlowField f;
    f.resize(1, ny, 1);
    for (int y = 0; y < ny; ++y) f.ux[f.index(0, y, 0)] = 1e-3 * std::sin(2 * std::numbers::pi * (y + 0.5) / ny);
    s->initialize_equilibrium(f);
    for (int n = 0; n < steps; ++n) s->step();
    s->macroscopic(f);
    double a = 0;
    for (int y = 0; y < ny; ++y) a += f.ux[f.index(0, y, 0)] * std::sin(2 * std::numbers::pi * (y + 0.5) / ny);
    amp.push_back(a);
  }
  for (std::size_t k = 0; k + 2 < amp.size(); ++k) EXPECT_NEAR(amp[k + 1] / amp[k], amp[k + 2] / amp[k + 1], 1e-6);
  EXPECT_LT(amp[1], amp[0]);
}
