// Water and air at density ratio 833 (DESIGN 2-3): the coupled phase-field / velocity-based LBM
// conserves phase mass to round-off, holds a static drop at the Laplace pressure, and drives a
// two-layer channel towards the analytic layered Poiseuille profile.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "drivers/model.hpp"
#include "freesurface/two_phase.hpp"

using namespace leap;
using freesurface::TwoPhase;
using freesurface::TwoPhaseParams;

namespace {
using Solver = TwoPhase<lbm::D3Q15, lbm::D3Q27, double>;

std::vector<double> drop_phi(int n, double R, double W) {
  std::vector<double> phi(std::size_t(n) * n * n);
  const double c = n / 2.0;
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const double r = std::sqrt(std::pow(x + 0.5 - c, 2) + std::pow(y + 0.5 - c, 2) + std::pow(z + 0.5 - c, 2));
        phi[(std::size_t(z) * n + y) * n + x] = 0.5 + 0.5 * std::tanh(2 * (R - r) / W);
      }
  return phi;
}

TwoPhaseParams water_air() {
  TwoPhaseParams p;
  p.rho_heavy = 1.0;
  p.rho_light = 1.0 / 833;  // water/air, DESIGN 1
  p.nu_heavy = p.nu_light = 0.1;
  p.sigma = 1e-3;
  p.phase = {0.05, 4.0};
  return p;
}
}  // namespace

// A drop of radius R in a closed box with gravity: 201 steps change the phase mass by round-off only.
template <class Dh>
void expect_phase_mass_conserved(const TwoPhaseParams& p, double R) {
  const int n = 20;
  lbm::Faces faces{};
  for (auto& f : faces) f.type = lbm::FaceType::no_slip;
  TwoPhase<Dh, lbm::D3Q27, double> s({n, n, n}, faces, p);
  const auto phi = drop_phi(n, R, 4);
  const std::vector<double> zero(phi.size(), 0.0);
  s.initialize(phi, zero, zero, zero, zero);
  const double m0 = s.phase().total();
  for (int k = 0; k < 201; ++k) s.step();
  EXPECT_NEAR(s.phase().total(), m0, 1e-12 * m0);
}

TEST(TwoPhase, PhaseMassIsConservedToRoundOffInAClosedBox) {
  TwoPhaseParams p = water_air();
  p.gravity = {0, -1e-5, 0};
  expect_phase_mass_conserved<lbm::D3Q15>(p, 5);
}

// The same with the D3Q27 phase field ([interface] lattice = "D3Q27") and Vreman LES, walls with
// contact angles of 60 and 120 degrees: wetting ghosts do not change the conservation.
TEST(TwoPhase, PhaseMassIsConservedWithTheD3Q27PhaseFieldLesAndWetting) {
  TwoPhaseParams p = water_air();
  p.gravity = {0, -1e-5, 0};
  p.les = lbm::LesModel::vreman;
  p.phase.contact_angle[2] = M_PI / 3;
  p.phase.contact_angle[3] = 2 * M_PI / 3;
  expect_phase_mass_conserved<lbm::D3Q27>(p, 6);
}

// Laplace law in 3D, Delta p = 2 sigma / R. At R = 8 cells (W = 4) the diffuse interface costs a
// few percent (measured +3.5% with the lattice surface-tension factor and the balanced start,
// +3.0% started from p* = 0, -3.5% without the factor); the 2% requirement applies at
// R = 32 (validation/laplace).
TEST(LaplacePressure, SmallDropMatchesTwoSigmaOverRadiusWithinFivePercent) {
  const int n = 32;
  const double R = 8;
  TwoPhaseParams p = water_air();
  Solver s({n, n, n}, lbm::Faces{}, p);
  const auto phi = drop_phi(n, R, 4);
  const std::vector<double> zero(phi.size(), 0.0);
  s.initialize(phi, zero, zero, zero, zero);
  for (int k = 0; k < 1500; ++k) s.step();
  const auto P = s.pressure();
  const lbm::Block& b = s.block();
  const double dp = P[b.index(n / 2, n / 2, n / 2)] - P[b.index(1, 1, 1)];
  RecordProperty("laplace_ratio", std::to_string(dp / (2 * p.sigma / R)));
  EXPECT_NEAR(dp / (2 * p.sigma / R), 1.0, 0.05) << "measured Delta p / (2 sigma / R) = " << dp / (2 * p.sigma / R);
}

// Two layers between no-slip walls, heavy on top, viscosity ratio 53 and density ratio 833, flat
// interface mid-channel, uniform driving force G. Analytic profile: Fakhari, Mitchell, Leonardi &
// Bolster 2017, Phys. Rev. E 96, 053301 (layered_poiseuille_analytic.csv). Measured L2 error at
// 64 cells after 2.2 viscous times: 2.5% (3.1% before the mean face density divided F_mu and the
// driving force); the exact diffuse-interface profile is itself 2.3% off at 64 cells, and issue
// 3's 2% applies at 128 cells (validation/layered_poiseuille), so 4% guards this state.
TEST(LayeredPoiseuille, ViscosityRatio53AtDensityRatio833) {
  const int ny = 64;
  const double h = ny / 2.0, G = 1e-8, ratio = 833, M = 53, nu_l = 0.3;
  lbm::Faces faces{};
  faces[2].type = faces[3].type = lbm::FaceType::no_slip;
  TwoPhaseParams p = water_air();
  p.rho_light = 1 / ratio;
  p.nu_light = nu_l;
  const double mu_l = nu_l / ratio, mu_h = M * mu_l;
  p.nu_heavy = mu_h;  // rho_heavy = 1
  p.sigma = 1e-4;
  p.force_density = {G, 0, 0};
  Solver s({1, ny, 1}, faces, p);
  std::vector<double> phi(ny);
  for (int y = 0; y < ny; ++y) phi[std::size_t(y)] = 0.5 + 0.5 * std::tanh(2 * ((y + 0.5) - h) / 4.0);
  const std::vector<double> zero(phi.size(), 0.0);
  s.initialize(phi, zero, zero, zero, zero);
  for (int k = 0; k < 120000; ++k) s.step();  // 2.2 viscous times h^2 / nu_heavy
  const auto& u = s.velocity();
  double e2 = 0, r2 = 0;
  const double muA = mu_h, muB = mu_l, q = (muA - muB) / (muA + muB);
  for (int y = 0; y < ny; ++y) {
    const double Y = ((y + 0.5) - h) / h;
    const double ua = Y > 0 ? G * h * h / (2 * muA) * (-Y * Y - Y * q + 2 * muA / (muA + muB))
                            : G * h * h / (2 * muB) * (-Y * Y - Y * q + 2 * muB / (muA + muB));
    const double un = u[s.block().index(0, y, 0)];
    e2 += (un - ua) * (un - ua);
    r2 += ua * ua;
  }
  RecordProperty("l2_error", std::to_string(std::sqrt(e2 / r2)));
  EXPECT_LT(std::sqrt(e2 / r2), 0.04);
}

// The largest speed in a field (lattice units).
static double max_speed(const lbm::FlowField& f) {
  double umax = 0;
  for (std::size_t k = 0; k < f.ux.size(); ++k)
    umax = std::max(umax, std::sqrt(f.ux[k] * f.ux[k] + f.uy[k] * f.uy[k] + f.uz[k] * f.uz[k]));
  return umax;
}

// Hydrostatic start: a column of water under air at rest with gravity begins with p = integral
// of rho g, so it stays at rest; measured 0.0059 m/s after 0.1 s against 0.128 m/s from p* = 0.
// The start's constant makes the air's mean pressure zero, so the test compares the difference
// between the bottom and the top cell.
TEST(TwoPhase, HydrostaticStartKeepsAStillColumnStill) {
  using namespace leap::drivers;
  const CaseSpec c = read_case(std::string(LEAP_TEST_DATA) + "/hydrostatic_column");
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  lbm::FlowField f;
  model->fields(f);
  // Bottom and top cell centres: water from y = 0.005 to 0.16 m, air from 0.16 to 0.315 m.
  const double expected = 1000 * 9.81 * (0.16 - 0.005) + 1.2 * 9.81 * (0.315 - 0.16);
  EXPECT_NEAR(v.units.pressure_to_si(f.p[f.index(0, 0, 0)] - f.p[f.index(0, c.cells[1] - 1, 0)]), expected, 1e-3 * expected);
  for (int n = 0; n < 200; ++n) model->step();
  model->fields(f);
  EXPECT_LT(v.units.velocity_to_si(max_speed(f)), 0.02);
}

// Still water under air in a closed box with no-slip walls on all sides (twelve edges of two walls),
// water tau - 1/2 = 2.5e-5, no LES. Without the wall floor (lbm/wall_floor.hpp) an odd-even mode of
// the velocity along the edges grew from the first step (about x3.3 every 120 steps, measured with
// this case: max |u| 0.0026 m/s at step 360, 3.9 m/s at step 1080, phi out of bounds at step 1170).
// With it the water stays still: the largest velocity over 1500 steps (50 ms) is the interface's
// spurious current, about 2e-4 m/s (measured). The bound, 0.01 m/s, is about what 1 ms of free fall
// gives (g t = 0.0098 m/s); without the floor the box passed it by step 480 (0.0102 m/s, measured).
TEST(TwoPhase, StillWaterStaysStillInABoxWithEdges) {
  using namespace leap::drivers;
  const CaseSpec c = read_case(std::string(LEAP_TEST_DATA) + "/still_box");
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  lbm::FlowField f;
  double umax = 0;
  for (int n = 0; n < 1500; ++n) {
    model->step();
    if (n % 100 != 99) continue;
    model->fields(f);
    umax = std::max(umax, max_speed(f));
  }
  EXPECT_LT(v.units.velocity_to_si(umax), 0.01);
}
