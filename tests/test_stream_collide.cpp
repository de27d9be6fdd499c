// The collide-stream sweep (lbm/stream_collide.hpp) against a plain reference: one scalar loop over
// the interior cells only, with the AA addressing written out. The sweep also collides the x ghost
// cells between the rows of a run, and must leave every interior population as the reference does.
// The test collision mixes each population with its opposite by powers of two, so both paths round
// alike and agree bitwise.
#include <gtest/gtest.h>

#include <cstdint>
#include <random>
#include <vector>

#include "lbm/boundary.hpp"
#include "lbm/descriptors.hpp"
#include "lbm/populations.hpp"
#include "lbm/stream_collide.hpp"

using namespace leap::lbm;

namespace {

template <class D>
struct Mix {
  [[gnu::always_inline]] inline void operator()(double (&f)[D::Q]) const {
    double g[D::Q];
    for (int i = 0; i < D::Q; ++i) g[i] = 0.5 * f[i] + 0.25 * f[D::opp[i]];
    for (int i = 0; i < D::Q; ++i) f[i] = g[i];
  }
};

template <class D>
void reference_step(std::vector<double>& a, bool odd, const Block& b, const BoundaryLinks& links) {
  const std::size_t N = b.padded_cells();
  auto apply = [&](const LinkList& l) {
    for (std::size_t k = 0; k < l.size(); ++k) a[l.target[k]] = a[l.source[k]] + (l.add.empty() ? 0.0 : l.add[k]);
  };
  if (odd) apply(links.pre_odd);
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const std::ptrdiff_t n = std::ptrdiff_t(b.index(x, y, z));
        double f[D::Q];
        for (int i = 0; i < D::Q; ++i)
          f[i] = odd ? a[std::size_t(D::opp[i]) * N + std::size_t(n - b.offset(D::c[i]))] : a[std::size_t(i) * N + std::size_t(n)];
        Mix<D>{}(f);
        for (int i = 0; i < D::Q; ++i) {
          if (odd) a[std::size_t(i) * N + std::size_t(n + b.offset(D::c[i]))] = f[i];
          else a[std::size_t(D::opp[i]) * N + std::size_t(n)] = f[i];
        }
      }
  if (odd) apply(links.post_odd);
}

// The populations arriving at interior cell n at the current time level (after an even step they
// sit in the upstream cells, whose ghost slots the pre-odd links fill).
template <class D>
double arriving(const std::vector<double>& a, bool odd_next, const Block& b, int i, std::size_t n) {
  const std::size_t N = b.padded_cells();
  if (!odd_next) return a[std::size_t(i) * N + n];
  return a[std::size_t(D::opp[i]) * N + std::size_t(std::ptrdiff_t(n) - b.offset(D::c[i]))];
}

template <class D>
void compare_with_reference(const Faces& faces) {
  const Block b{13, 37, 5};  // rows not a multiple of the SIMD width; more rows than one run
  const BoundaryLinks links = make_boundary_links<D>(b, faces);
  Populations<D, double> pop(b);
  const std::size_t N = b.padded_cells();
  std::vector<double> ref(std::size_t(D::Q) * N, 0.0);
  std::mt19937 gen(7);
  std::uniform_real_distribution<double> u(0.5, 1.5);
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x)
        for (int i = 0; i < D::Q; ++i) {
          const std::size_t n = b.index(x, y, z);
          ref[std::size_t(i) * N + n] = pop.at(i, n) = u(gen);
        }
  bool odd = false;
  for (int step = 0; step < 6; ++step) {
    collide_stream<D, double>(pop, links, Mix<D>{});
    reference_step<D>(ref, odd, b, links);
    odd = !odd;
    ASSERT_EQ(pop.odd_next(), odd);
    prepare_incoming(pop, links);
    if (odd)
      for (std::size_t k = 0; k < links.pre_odd.size(); ++k)
        ref[links.pre_odd.target[k]] = ref[links.pre_odd.source[k]] + (links.pre_odd.add.empty() ? 0.0 : links.pre_odd.add[k]);
    long mismatches = 0;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x)
          for (int i = 0; i < D::Q; ++i) {
            const std::size_t n = b.index(x, y, z);
            if (incoming(pop, i, n) != arriving<D>(ref, odd, b, i, n)) ++mismatches;
          }
    ASSERT_EQ(mismatches, 0) << "step " << step;
  }
}

Faces walled_faces() {
  Faces f;
  f[0].type = FaceType::no_slip;
  f[1].type = FaceType::moving_wall;
  f[1].velocity = {0, 0.05, 0.02};
  f[2].type = FaceType::free_slip;
  f[3].type = FaceType::outflow;
  // z stays periodic
  return f;
}

}  // namespace

TEST(CollideStreamSweep, MatchesInteriorReferenceD3Q27Periodic) { compare_with_reference<D3Q27>(Faces{}); }
TEST(CollideStreamSweep, MatchesInteriorReferenceD3Q27Walls) { compare_with_reference<D3Q27>(walled_faces()); }
TEST(CollideStreamSweep, MatchesInteriorReferenceD3Q15Walls) { compare_with_reference<D3Q15>(walled_faces()); }

TEST(BoundaryLinkList, StoresAddsOnlyOnceOneIsNonZero) {
  LinkList l;
  l.push_back({5, 3, 0.0});
  l.push_back({7, 2, 0.0});
  EXPECT_TRUE(l.add.empty());
  l.push_back({9, 1, 0.25});
  l.push_back({4, 6, 0.0});
  ASSERT_EQ(l.size(), 4u);
  ASSERT_EQ(l.add.size(), 4u);
  EXPECT_EQ(l.add[0], 0.0);
  EXPECT_EQ(l.add[2], 0.25);
  EXPECT_EQ(l.target[2], 9u);
  EXPECT_EQ(l.source[3], 6u);
}
