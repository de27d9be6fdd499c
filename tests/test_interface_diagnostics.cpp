// Connected components of the air phase (how a cavity pinch-off is detected, DESIGN 2) and the
// per-phase volume and centroid.
#include <gtest/gtest.h>

#include <cmath>

#include "freesurface/interface_diagnostics.hpp"

using namespace leap;

namespace {
// Water everywhere except air balls (phi = 0 inside radius r around each centre, periodic images).
std::vector<double> with_bubbles(int n, const std::vector<std::array<double, 4>>& balls) {
  std::vector<double> phi(std::size_t(n) * n * n, 1.0);
  for (int z = 0; z < n; ++z)
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x)
        for (const auto& b : balls) {
          double r2 = 0;
          const double p[3] = {x + 0.5, y + 0.5, z + 0.5};
          for (int a = 0; a < 3; ++a) {
            double d = std::abs(p[a] - b[a]);
            d = std::min(d, n - d);  // periodic distance
            r2 += d * d;
          }
          if (r2 < b[3] * b[3]) phi[(std::size_t(z) * n + y) * n + x] = 0.0;
        }
  return phi;
}
}  // namespace

TEST(InterfaceDiagnostics, CountsSeparateBubblesAsSeparateComponents) {
  const int n = 24;
  const auto phi = with_bubbles(n, {{{6, 6, 6, 3}}, {{17, 16, 12, 4}}});
  const std::vector<double> zero(phi.size(), 0.0);
  lbm::Faces faces{};
  const auto d = freesurface::diagnose_interface(n, n, n, faces, phi, zero, zero, zero);
  ASSERT_EQ(d.air_components.size(), 2u);
  EXPECT_NEAR(d.air_components[0].centroid[0], 17, 1e-9);  // the larger one first
  EXPECT_NEAR(d.air_components[1].centroid[1], 6, 1e-9);
  EXPECT_NEAR(d.air.volume, double(d.air_components[0].cells + d.air_components[1].cells), 1e-9);
  EXPECT_NEAR(d.water.volume + d.air.volume, double(n) * n * n, 1e-9);
}

TEST(InterfaceDiagnostics, ABubbleAcrossAPeriodicFaceIsOneComponent) {
  const int n = 20;
  const auto phi = with_bubbles(n, {{{0.0, 10, 10, 4}}});  // centred on the x faces
  const std::vector<double> zero(phi.size(), 0.0);
  lbm::Faces periodic{};
  const auto d = freesurface::diagnose_interface(n, n, n, periodic, phi, zero, zero, zero);
  ASSERT_EQ(d.air_components.size(), 1u);
  const double cx = d.air_components[0].centroid[0];
  EXPECT_NEAR(std::min(cx, n - cx), 0.0, 1e-9);  // centroid on the face, not mid-box
  lbm::Faces walls{};
  walls[0].type = walls[1].type = lbm::FaceType::no_slip;
  EXPECT_EQ(freesurface::diagnose_interface(n, n, n, walls, phi, zero, zero, zero).air_components.size(), 2u);
}
