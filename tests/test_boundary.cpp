// Boundary conditions on the AA-pattern ghost layer: bounce-back conserves mass in a closed box,
// Couette flow between a fixed and a moving wall is linear (exact for half-way bounce-back,
// Ladd 1994), a free-slip plane is a mirror (half channel == lower half of the full channel),
// uniform flow along free-slip walls stays uniform, a stream passes from an inflow to an outflow,
// and periodic faces are translation invariant.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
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

namespace {

// A closed box of nearly inviscid fluid under a body force, started at rest and uniform: D3Q27,
// central moments, tau - 1/2 = 1.3e-5 (the air of a 20-cell box of 0.5 m at a lattice velocity of
// 0.05 for 7 m/s). Gives the largest speed over the run (infinity once it is not finite) and the
// last fields.
struct BoxRun {
  double peak = 0;
  FlowField f;
};

BoxRun box_run(double wall_tau_floor, int steps, std::array<FaceType, 6> types) {
  const int n = 20;
  SinglePhaseConfig c = config(n, n, n, LatticeKind::d3q27, CollisionKind::central_moment);
  c.omega = 1.0 / (0.5 + 1.3e-5);
  c.force = {0.0, -1.26e-5, 0.0};
  c.wall_tau_floor = wall_tau_floor;
  for (int k = 0; k < 6; ++k) c.faces[std::size_t(k)].type = types[std::size_t(k)];
  auto s = make_single_phase(c);
  BoxRun r;
  FlowField& f = r.f;
  f.resize(n, n, n);
  s->initialize_equilibrium(f);
  for (int step = 1; step <= steps; ++step) {
    s->step();
    if (step % 50) continue;
    s->macroscopic(f);
    for (std::size_t k = 0; k < f.ux.size(); ++k) {
      const double v = std::sqrt(f.ux[k] * f.ux[k] + f.uy[k] * f.uy[k] + f.uz[k] * f.uz[k]);
      if (!std::isfinite(v)) {
        r.peak = std::numeric_limits<double>::infinity();
        return r;
      }
      r.peak = std::max(r.peak, v);
    }
  }
  return r;
}

}  // namespace

// The wall floor of lbm/wall_floor.hpp in the single-phase central-moment kernel: where two no-slip
// walls meet at an edge, this box blew up at step 1428 without the floor (the CLI on the same case,
// docs/collision.md, "Walls at small tau"). The bound: the body force g started on a uniform fluid
// sets off sound waves of about g L / c_s (4.4e-4 here) that a nearly inviscid fluid keeps; the run
// must stay within ten times that.
TEST(WallFloor, CentralMomentBoxWithEdgesStaysStillAtSmallTau) {
  const double bound = 10 * 1.26e-5 * 20 / std::sqrt(1.0 / 3.0);
  const BoxRun r = box_run(kSinglePhaseWallTauFloor, 4000, {FaceType::no_slip, FaceType::no_slip, FaceType::no_slip,
                                                 FaceType::no_slip, FaceType::no_slip, FaceType::no_slip});
  EXPECT_LT(r.peak, bound);
}

// Where walls lie on one axis only (no edge), the floor leaves the kernel as it is: bitwise the same
// fields with and without it.
TEST(WallFloor, NoEdgeNoFloor) {
  const std::array<FaceType, 6> channel{FaceType::periodic, FaceType::periodic, FaceType::no_slip,
                                        FaceType::no_slip,  FaceType::periodic, FaceType::periodic};
  const BoxRun with = box_run(kSinglePhaseWallTauFloor, 200, channel), without = box_run(0.0, 200, channel);
  ASSERT_GT(with.peak, 0.0);
  for (std::size_t k = 0; k < with.f.ux.size(); ++k) {
    ASSERT_EQ(with.f.ux[k], without.f.ux[k]);
    ASSERT_EQ(with.f.uy[k], without.f.uy[k]);
    ASSERT_EQ(with.f.rho[k], without.f.rho[k]);
  }
}
