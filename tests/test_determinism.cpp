// Results must not depend on the number of OpenMP threads: a short run on 1 and on 2 threads
// gives bitwise-identical populations (each cell is computed independently in the same order).
#include <gtest/gtest.h>
#include <omp.h>

#include <cmath>
#include <cstring>
#include <numbers>

#include "lbm/single_phase.hpp"

using namespace leap::lbm;

namespace {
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
