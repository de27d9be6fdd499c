// Results must not depend on the number of OpenMP threads: a short run on 1 and on 2 threads
// gives bitwise-identical populations (each cell is computed independently in the same order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "freesurface/two_phase.hpp"
#include "lbm/single_phase.hpp"

using namespace leap::lbm;

namespace {
// 12 x 10 x 9 = 1080 cells: below lbm::kParallelMinimum, so the kernels run on one thread; the
// two-phase test below is large enough to split.
std::vector<unsigned char> run_on(int threads, LatticeKind lat, CollisionKind col, Precision p) {
  omp_set_num_threads(threads);
  SinglePhaseConfig c;
  c.block = {12, 10, 9};
  c.lattice = lat;
  c.collision = col;
  c.precision = p;
  c.omega = 1.0 / 0.52;
  c.force = {1e-5, 0, 2e-6};
  c.faces[2].type = FaceType::no_slip;
  c.faces[3] = {FaceType::moving_wall, {0.05, 0, 0}};
  c.faces[4].type = c.faces[5].type = FaceType::free_slip;
  auto s = make_single_phase(c);
  FlowField f;
  f.resize(12, 10, 9);
  for (std::size_t k = 0; k < f.ux.size(); ++k) f.uy[k] = 0.01 * std::sin(0.37 * double(k));
  s->initialize_equilibrium(f);
  for (int n = 0; n < 25; ++n) s->step();
  std::size_t bytes = 0;
  const auto* d = static_cast<const unsigned char*>(s->raw_data(bytes));
  return std::vector<unsigned char>(d, d + bytes);
}
}  // namespace

TEST(Determinism, OneAndTwoThreadsGiveBitwiseIdenticalPopulations) {
  for (auto lat : {LatticeKind::d3q19, LatticeKind::d3q27})
    for (auto col : {CollisionKind::bgk, CollisionKind::trt, CollisionKind::central_moment})
      for (auto p : {Precision::float64, Precision::float32}) {
        const auto one = run_on(1, lat, col, p), two = run_on(2, lat, col, p);
        ASSERT_EQ(one.size(), two.size());
        EXPECT_EQ(std::memcmp(one.data(), two.data(), one.size()), 0)
            << lattice_name(lat) << " " << collision_name(col) << " " << precision_name(p);
      }
  omp_set_num_threads(omp_get_num_procs());
}

namespace {
// Water drop in air, walls on two sides, Vreman LES: phi and u after 12 steps (an even number, so
// the populations are in natural order), on the given thread count.
template <class T>
std::vector<double> two_phase_run_on(int threads) {
  omp_set_num_threads(threads);
  const int nx = 21, ny = 26, nz = 14;  // 7644 cells: above lbm::kParallelMinimum
  FaceType wall = FaceType::no_slip;
  Faces faces{};
  faces[2].type = wall;
  faces[3] = {FaceType::moving_wall, {0.02, 0, 0}};
  leap::freesurface::TwoPhaseParams p;
  p.rho_light = 1.0 / 833;
  p.nu_heavy = 0.01;
  p.nu_light = 0.01 * 15;
  p.sigma = 1e-3;
  p.gravity = {0, -1e-5, 0};
  p.les = LesModel::vreman;
  leap::freesurface::TwoPhase<D3Q15, D3Q27, T> s({nx, ny, nz}, faces, p);
  const std::size_t N = std::size_t(nx) * ny * nz;
  std::vector<double> phi(N), u(N, 0.0), v(N), w(N, 0.0), pstar(N, 0.0);
  for (int z = 0; z < nz; ++z)
    for (int y = 0; y < ny; ++y)
      for (int x = 0; x < nx; ++x) {
        const std::size_t k = (std::size_t(z) * ny + y) * nx + x;
        const double r = std::hypot(x - 10.3, y - 12.1, z - 6.7);
        phi[k] = 0.5 + 0.5 * std::tanh(2 * (5.5 - r) / 4.0);
        v[k] = 0.01 * std::sin(0.3 * x + 0.2 * z);
      }
  s.initialize(phi, u, v, w, pstar);
  for (int n = 0; n < 12; ++n) s.step();
  std::vector<double> out = s.phase().phi();
  out.insert(out.end(), s.velocity().begin(), s.velocity().end());
  return out;
}
}  // namespace

TEST(Determinism, TwoPhaseStepIsBitwiseTheSameOnOneAndTwoThreads) {
  const auto d1 = two_phase_run_on<double>(1), d2 = two_phase_run_on<double>(2);
  ASSERT_EQ(d1.size(), d2.size());
  EXPECT_EQ(std::memcmp(d1.data(), d2.data(), d1.size() * sizeof(double)), 0) << "double storage";
  const auto f1 = two_phase_run_on<float>(1), f2 = two_phase_run_on<float>(2);
  ASSERT_EQ(f1.size(), f2.size());
  EXPECT_EQ(std::memcmp(f1.data(), f2.data(), f1.size() * sizeof(double)), 0) << "float storage";
  omp_set_num_threads(omp_get_num_procs());
}
