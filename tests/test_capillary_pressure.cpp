// The balancing pressure of capillary_pressure.hpp (grad p = F in the least-squares sense) and the
// balanced start of a two-phase run that uses it.
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>

#include "freesurface/capillary_pressure.hpp"
#include "freesurface/two_phase.hpp"

using namespace leap;

namespace {

// F = grad q for q = cos(k (x + 1/2)) cos(k (y + 1/2)) (cell centres), with k = pi / n on wall
// (zero-flux) faces, 2 pi / n on periodic ones. For that mode the discrete problem (7-point
// Laplacian, face means of F) has the exact solution p = (k/2) cot(k/2) q: the divergence of the
// face means of i k q is k sin(k) q per axis, the Laplacian -4 sin^2(k/2) per axis.
struct Mode {
  std::array<int, 3> n;
  std::array<bool, 3> periodic;
  double k;
  std::array<std::vector<double>, 3> F;
  std::vector<double> q;
};

Mode make_mode(int n, bool periodic) {
  Mode m{{n, n, 4}, {periodic, periodic, true}, (periodic ? 2 : 1) * M_PI / n, {}, {}};
  const std::size_t N = std::size_t(n) * n * 4;
  for (auto& f : m.F) f.assign(N, 0.0);
  m.q.assign(N, 0.0);
  for (int z = 0; z < 4; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::size_t i = (std::size_t(z) * n + y) * n + x;
        const double cx = std::cos(m.k * (x + 0.5)), cy = std::cos(m.k * (y + 0.5));
        m.q[i] = cx * cy;
        m.F[0][i] = -m.k * std::sin(m.k * (x + 0.5)) * cy;
        m.F[1][i] = -m.k * cx * std::sin(m.k * (y + 0.5));
      }
  return m;
}

void expect_discrete_solution(const Mode& m) {
  const auto r = freesurface::balancing_pressure(m.n, m.periodic, m.F);
  EXPECT_LT(r.relative_residual, 1e-10);
  const double factor = 0.5 * m.k / std::tan(0.5 * m.k);  // (k/2) cot(k/2), analytic
  double err = 0;
  for (std::size_t i = 0; i < m.q.size(); ++i) err = std::max(err, std::abs(r.p[i] - factor * m.q[i]));
  EXPECT_LT(err, 1e-8) << "max |p - (k/2) cot(k/2) q|, " << r.iterations << " CG iterations";
  EXPECT_NEAR(factor, 1.0, 0.005);  // and that is within 0.5 % of the continuum pressure q
}

}  // namespace

TEST(BalancingPressure, RecoversTheDiscretePressureOfAPeriodicMode) { expect_discrete_solution(make_mode(32, true)); }

TEST(BalancingPressure, RecoversTheDiscretePressureWithZeroFluxWalls) { expect_discrete_solution(make_mode(32, false)); }

// Dot products are summed in fixed blocks in a fixed order: one thread and two give the same bits.
TEST(BalancingPressure, ResultIsIndependentOfTheThreadCount) {
  const Mode m = make_mode(64, false);
  const int threads = omp_get_max_threads();
  omp_set_num_threads(1);
  const auto a = freesurface::balancing_pressure(m.n, m.periodic, m.F);
  omp_set_num_threads(2);
  const auto b = freesurface::balancing_pressure(m.n, m.periodic, m.F);
  omp_set_num_threads(threads);
  ASSERT_EQ(a.iterations, b.iterations);
  for (std::size_t i = 0; i < a.p.size(); ++i) ASSERT_EQ(a.p[i], b.p[i]) << "cell " << i;
}

// Gravity on a bubble: rho g is no gradient where the interface is not level, so no pressure
// balances it. The balance weighted with 1/rho (the incompressible start from rest) leaves the air
// with the acceleration of a rising bubble: a 2D cylinder of air in water starts at
// a = (rho_w - rho_a) g / (rho_a + C_a rho_w), C_a = 1 (potential flow), so about g, a little less
// between walls. The unweighted balance leaves its residual where it weighs least in force, in
// the air, as an acceleration of order (rho_w / rho_a) g: measured here (ratio 1000, R = 10 cells),
// the bubble's mean upward acceleration is 0.71 g weighted and 55 g unweighted.
TEST(BalancingPressure, WeightedBalanceOfGravityStartsABubbleAtItsPhysicalAcceleration) {
  const int n = 48;
  const std::array<int, 3> dims{n, n, 1};
  const std::array<bool, 3> periodic{false, false, true};
  const double rho_a = 1e-3, g = -1e-4, R = 10, W = 4;
  const std::size_t N = std::size_t(n) * n;
  std::vector<double> rho(N);
  std::array<std::vector<double>, 3> F{std::vector<double>(N, 0.0), std::vector<double>(N, 0.0), std::vector<double>(N, 0.0)};
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const std::size_t k = std::size_t(y) * n + x;
      const double d = std::hypot(x + 0.5 - n / 2.0, y + 0.5 - n / 2.0) - R;  // > 0 in the water
      const double phi = 0.5 + 0.5 * std::tanh(2 * d / W);
      rho[k] = rho_a + phi * (1 - rho_a);
      F[1][k] = rho[k] * g;
    }
  // Mean upward acceleration (F - grad p) / rho over the air's vertical faces, in units of |g|.
  auto bubble_acceleration = [&](const std::vector<double>& p) {
    double sum = 0, count = 0;
    for (int y = 0; y + 1 < n; ++y)
      for (int x = 0; x < n; ++x) {
        const std::size_t k = std::size_t(y) * n + x, m = k + std::size_t(n);
        if (rho[k] > 0.5 || rho[m] > 0.5) continue;
        const double rf = 0.5 * (rho[k] + rho[m]);
        sum += (0.5 * (F[1][k] + F[1][m]) - (p[m] - p[k])) / rf;
        count += 1;
      }
    return sum / count / std::abs(g);
  };
  const auto weighted = freesurface::balancing_pressure(dims, periodic, F, 1e-10, 20000, &rho);
  const auto plain = freesurface::balancing_pressure(dims, periodic, F);
  EXPECT_LT(weighted.relative_residual, 1e-10);
  const double a_w = bubble_acceleration(weighted.p), a_p = bubble_acceleration(plain.p);
  EXPECT_GT(a_w, 0.5) << "weighted: the bubble rises";
  EXPECT_LT(a_w, 1.0) << "weighted: at most the free-space potential-flow value g";
  EXPECT_GT(a_p, 20.0) << "unweighted: the residual lands in the air";

  // With a base pressure the result is the correction to it: the hydrostatic column of a level
  // interface balances gravity exactly (trapezoidal faces), so the correction is a constant.
  std::vector<double> level(N), base(N);
  std::array<std::vector<double>, 3> G{std::vector<double>(N, 0.0), std::vector<double>(N, 0.0), std::vector<double>(N, 0.0)};
  for (int x = 0; x < n; ++x) {
    double pc = 0;
    for (int y = n - 1; y >= 0; --y) {
      const std::size_t k = std::size_t(y) * n + x;
      level[k] = rho_a + (0.5 + 0.5 * std::tanh(2 * (n / 2.0 - (y + 0.5)) / W)) * (1 - rho_a);
      pc += std::abs(g) * (y == n - 1 ? 0.5 * level[k] : 0.5 * (level[k] + level[k + std::size_t(n)]));
      base[k] = pc;
      G[1][k] = level[k] * g;
    }
  }
  const auto corr = freesurface::balancing_pressure(dims, periodic, G, 1e-10, 20000, &level, &base);
  double worst = 0;
  for (double v : corr.p) worst = std::max(worst, std::abs(v));
  EXPECT_LT(worst, 1e-12) << "the correction to an exact hydrostatic column (zero mean)";
}

// A drop at density ratio 833 started balanced carries its Laplace pressure from step 0, and the
// bulk phi at its centre stays at 1. One octant (symmetry planes, the drop centred on the corner),
// as in validation/laplace: started from p* = 0, the start-up pressure wave focuses on the corner
// and compresses the conservatively transported phi there. Measured here (R = 16, 2 R box, 640
// steps): phi at the centre 0.99989 started balanced, 0.9903 from p* = 0.
TEST(BalancingPressure, ADropStartsAtItsLaplacePressureAndKeepsItsBulkPhi) {
  const int n = 32;
  const double R = 16;
  auto run = [&](bool balanced, double& dp0, double& phi_centre) {
    freesurface::TwoPhaseParams p;
    p.rho_heavy = 1.0;
    p.rho_light = 1.0 / 833;
    p.nu_heavy = 0.02;  // validation/laplace: tau = 0.56 in water, 1.44 in air
    p.nu_light = 0.31;
    p.sigma = 1e-3;
    p.phase = {0.05, 4.0};
    p.capillary_start = balanced;
    lbm::Faces faces{};
    for (auto& f : faces) f.type = lbm::FaceType::free_slip;
    freesurface::TwoPhase<lbm::D3Q15, lbm::D3Q27, double> s({n, n, n}, faces, p);
    std::vector<double> phi(std::size_t(n) * n * n);
    for (int z = 0; z < n; ++z)
      for (int y = 0; y < n; ++y)
        for (int x = 0; x < n; ++x) {
          const double r = std::sqrt((x + 0.5) * (x + 0.5) + (y + 0.5) * (y + 0.5) + (z + 0.5) * (z + 0.5));
          phi[(std::size_t(z) * n + y) * n + x] = 0.5 + 0.5 * std::tanh(2 * (R - r) / 4.0);
        }
    const std::vector<double> zero(phi.size(), 0.0);
    s.initialize(phi, zero, zero, zero, zero);
    const lbm::Block& b = s.block();
    const std::size_t centre = b.index(0, 0, 0), far = b.index(n - 1, n - 1, n - 1);
    const auto P0 = s.pressure();
    dp0 = (P0[centre] - P0[far]) / (2 * p.sigma / R);
    for (int k = 0; k < 640; ++k) s.step();
    phi_centre = s.phase().phi()[centre];
  };
  double dp_balanced, phi_balanced, dp_zero, phi_zero;
  run(true, dp_balanced, phi_balanced);
  run(false, dp_zero, phi_zero);
  RecordProperty("phi_centre_balanced", std::to_string(phi_balanced));
  RecordProperty("phi_centre_from_zero", std::to_string(phi_zero));
  EXPECT_NEAR(dp_balanced, 1.0, 0.02) << "Delta p / (2 sigma / R) at step 0";  // R = 16: 2 % covers the diffuse interface
  EXPECT_NEAR(dp_zero, 0.0, 1e-12);
  EXPECT_GT(phi_balanced, 0.999);
  EXPECT_LT(phi_zero, 0.995) << "from p* = 0 the centre should lose phi (the defect the balanced start removes)";
}
