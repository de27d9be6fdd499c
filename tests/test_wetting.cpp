// Wetting condition (DESIGN 2; Fakhari & Bolster 2017, J. Comput. Phys. 334): the ghost value
// behind a wall is the equilibrium profile of a flat interface that meets the wall at the contact
// angle, so it satisfies n_s . grad(phi) = -(4/W) cos(theta) phi (1 - phi) for that interface.
#include <gtest/gtest.h>

#include <cmath>

#include "freesurface/allen_cahn.hpp"

using namespace leap;

namespace {
double profile(double d, double W) { return 0.5 + 0.5 * std::tanh(2 * d / W); }  // d: distance into the water
}  // namespace

// A flat interface through the wall y = 0 at angle theta (through the water, water on the x < 0
// side): the water lies where d = -x sin(theta) - y cos(theta) > 0 (d: signed distance to the interface,
// in cells). The ghost cell centre y = -1/2 behind the fluid cell y = +1/2 must get phi at its own position.
TEST(Wetting, GhostIsTheEquilibriumProfileOfAnInterfaceAtTheContactAngle) {
  const double W = 4.0;
  for (double deg : {10.0, 30.0, 60.0, 120.0, 150.0, 170.0})
    for (double x : {-6.0, -2.5, -0.7, 0.0, 0.4, 1.9, 5.0}) {
      const double t = deg * M_PI / 180, E = std::exp(-4 * std::cos(t) / W);
      auto d = [&](double y) { return -x * std::sin(t) - y * std::cos(t); };
      const double phi_f = profile(d(0.5), W), want = profile(d(-0.5), W);
      EXPECT_NEAR(freesurface::wetting_ghost(phi_f, E), want, 1e-13) << deg << " deg, x " << x;
    }
}

// The continuum condition holds for that profile: -d(phi)/dy = (4/W) cos(theta) phi (1 - phi) at the wall
// (n_s = +y into the fluid); checked with the ghost and fluid values by a central difference at y = 0,
// whose error is second order in 1/W: within 5% of the largest slope for W = 4.
TEST(Wetting, GhostAndFluidValuesApproximateTheContinuumCondition) {
  const double W = 4.0;
  for (double deg : {30.0, 60.0, 120.0, 150.0}) {
    const double t = deg * M_PI / 180, E = std::exp(-4 * std::cos(t) / W);
    const double phi_f = profile(-0.5 * std::cos(t), W);  // the interface crosses the wall at x = 0
    const double phi_s = freesurface::wetting_ghost(phi_f, E), pw = 0.5 * (phi_s + phi_f);
    const double want = (4 / W) * std::cos(t) * pw * (1 - pw);
    EXPECT_NEAR(phi_s - phi_f, want, 0.05 * (4 / W) * 0.25) << deg << " deg";
  }
}

// Swapping the phases turns theta into 180 - theta: phi_s(1 - phi_f, 180 - theta) = 1 - phi_s(phi_f, theta).
TEST(Wetting, PhaseSwapMirrorsTheAngle) {
  const double W = 4.0;
  for (double deg : {20.0, 45.0, 80.0})
    for (double phi_f : {0.1, 0.4, 0.9}) {
      const double a = std::exp(-4 * std::cos(deg * M_PI / 180) / W);
      const double b = std::exp(-4 * std::cos((180 - deg) * M_PI / 180) / W);
      EXPECT_NEAR(freesurface::wetting_ghost(1 - phi_f, b), 1 - freesurface::wetting_ghost(phi_f, a), 1e-14);
    }
}

// Bulk values stay bulk values, and a value just outside [0, 1] keeps its excess.
TEST(Wetting, BulkValuesAreFixedPoints) {
  const double E = std::exp(-4 * std::cos(M_PI / 6) / 4.0);
  EXPECT_EQ(freesurface::wetting_ghost(0.0, E), 0.0);
  EXPECT_EQ(freesurface::wetting_ghost(1.0, E), 1.0);
  EXPECT_NEAR(freesurface::wetting_ghost(1.0 + 1e-6, E), 1.0 + 1e-6, 1e-15);
}
