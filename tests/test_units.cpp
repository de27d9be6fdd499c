// Unit conversion: tau = 1/2 + 3 nu dt / dx^2 (c_s^2 = 1/3), and the three ways to fix dt.
#include <gtest/gtest.h>

#include <cmath>

#include "drivers/units.hpp"

using namespace leap::drivers;

namespace {
CaseSpec spec() {
  CaseSpec c;
  c.dx = 1e-3;
  c.kinematic_viscosity = 1e-6;
  c.density = 1000;
  c.peak_speed = 0.1;
  c.end_time = 1;
  return c;
}
}  // namespace

TEST(Units, LatticeVelocityRuleFixesDt) {
  CaseSpec c = spec();
  c.dt_rule = TimeStepRule::lattice_velocity;
  c.dt_value = 0.05;
  const Conversion v = derive_conversion(c);
  EXPECT_DOUBLE_EQ(v.units.dt, 0.05 * 1e-3 / 0.1);
  EXPECT_NEAR(v.peak_lattice_velocity, 0.05, 1e-15);
  EXPECT_NEAR(v.mach, 0.05 * std::sqrt(3.0), 1e-15);
  EXPECT_NEAR(v.tau, 0.5 + 3 * 1e-6 * 5e-4 / 1e-6, 1e-12);
}

TEST(Units, TauRuleIsDiffusiveScaling) {
  CaseSpec c = spec();
  c.dt_rule = TimeStepRule::tau;
  c.dt_value = 0.8;
  c.peak_speed = 1e-3;
  const Conversion v = derive_conversion(c);
  EXPECT_NEAR(v.tau, 0.8, 1e-14);
  EXPECT_NEAR(v.units.dt, 0.1 * 1e-6 / 1e-6, 1e-15);  // (tau - 1/2)/3 dx^2/nu
}

TEST(Units, ConversionsRoundTrip) {
  Units u{2e-3, 1e-4, 998.0};
  EXPECT_NEAR(u.velocity_to_si(u.velocity_to_lattice(1.7)), 1.7, 1e-15);
  EXPECT_NEAR(u.acceleration_to_lattice(9.81), 9.81 * 1e-8 / 2e-3, 1e-18);
  EXPECT_NEAR(u.pressure_to_si(0.001), 0.001 * 998.0 * 400.0, 1e-9);
}

TEST(Units, WarnsNearStabilityBounds) {
  CaseSpec c = spec();
  c.collision = leap::lbm::CollisionKind::bgk;
  c.dt_rule = TimeStepRule::lattice_velocity;
  c.dt_value = 0.15;
  const Conversion v = derive_conversion(c);
  bool mach = false, tau = false;
  for (const auto& w : v.warnings) {
    mach = mach || w.find("Mach") != std::string::npos;
    tau = tau || w.find("stability bound") != std::string::npos;
  }
  EXPECT_TRUE(mach);
  EXPECT_TRUE(tau);  // tau - 1/2 = 4.5e-3 with BGK
}
