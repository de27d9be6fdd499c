// The deforming swimmer in the fluid, through the whole driver path (case file -> model -> steps):
// a free eel swimming in a periodic box of water without gravity conserves the momentum of fluid
// and body, and a body bent but still stays at rest.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "case_files.hpp"
#include "drivers/case_spec.hpp"
#include "drivers/model.hpp"
#include "drivers/toml_reader.hpp"
#include "drivers/units.hpp"

using namespace leap::drivers;

namespace {

// The Kern & Koumoutsakos eel, L = 1 m = 24 cells, T = 1 s, at Re = L^2 / (T nu) = 500, in a periodic
// box of 2 x 1 x 0.667 m (48 x 24 x 16 cells); lattice velocity 0.08 at 1 m/s (T = 300 steps, tau = 0.52).
// virtual_mass = 2: with the swimmer's forced_outside = 0.5 the forced cells around this eel (under a
// cell thick behind its middle) outweigh it more than at 0; at 1 CVODE ran out of steps in the second beat.
std::string eel_in_periodic_water(const std::string& swimming, const std::string& velocity) {
  return R"([case]
name = "eel_box"
[domain]
cells = [48, 24, 16]
dx = 0.041666666666666667
[fluid]
density = 1000.0
kinematic_viscosity = 2.0e-3
[time]
peak_speed = 1.0
lattice_velocity = 0.08
end_time = 10.0
)" + leap::tests::kPeriodicD3Q27 + R"([body]
shape = "eel"
length = 1.0
density = 1000.0
position = [1.0, 0.5, 0.33333333333333333]
velocity = )" + velocity + R"(
virtual_mass = 2.0
[body.swimming]
samples = 4000
)" + swimming;
}

using leap::tests::json_vec;

}  // namespace

// Launched head first at 0.3 L/T and swimming: the momentum of the fluid outside the body plus the
// body's, with the impulse the virtual mass holds back, over 5 beats (the internal-fluid terms of
// the load, body/coupling.hpp, over a map that changes every step). The swimmer's acceptance asks
// for 2%; in uniform density the bookkeeping is exact, and 1.4e-13 of |P0| was measured, so the
// test holds it to 1e-9. (Without the held impulse it moved by up to 2.4%.)
TEST(SwimmerFluid, FreeEelConservesTheMomentumOfFluidAndBody) {
  const CaseSpec c = read_case(leap::tests::write_case("swimmer_fluid", "free_eel",
                                                       eel_in_periodic_water("law = \"anguilliform\"\nperiod = 1.0\n", "[-0.3, 0.0, 0.0]")));
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  // P0: the body's M U0 and the fluid that the start gives the body's velocity (body_initial_velocity)
  // in covered cells that are not forced (none with the swimmer's forced_outside = 0.5).
  const auto P0 = *model->system_momentum();
  const double M = 1000.0 * c.body->kinematics->mass_properties().volume, scale = std::abs(P0[0]);
  ASSERT_GT(scale, M * 0.3 * (1 - 1e-9));
  const int steps_per_beat = int(std::lround(1.0 / v.units.dt));
  double worst = 0;
  for (int beat = 1; beat <= 5; ++beat) {
    for (int n = 0; n < steps_per_beat; ++n) {
      model->step();
      if (getenv("LEAP_PRINT_STEPS")) std::printf("%d %s\n", n, model->body_summary().c_str());
    }
    ASSERT_EQ(model->failure(), "");
    const auto P = *model->system_momentum();
    const double drift = std::hypot(P[0] - P0[0], P[1] - P0[1], P[2] - P0[2]) / scale;
    worst = std::max(worst, drift);
    if (getenv("LEAP_PRINT"))
      std::printf("beat %d: P = (%.5g, %.5g, %.5g) kg m/s, drift %.3e of |P0|, body velocity %.4f m/s\n", beat, P[0], P[1], P[2],
                  drift, json_vec(model->body_summary(), "velocity_m_s")[0]);
  }
  EXPECT_LT(worst, 1e-9);
}

// p = 0, q = 1: a constant curvature of 1.5 / L, so the body is bent and does not deform; started
// at rest in still water, it stays there (no deformation velocity, no load beyond the start's).
TEST(SwimmerFluid, BentStillBodyStaysAtRest) {
  const CaseSpec c = read_case(leap::tests::write_case(
      "swimmer_fluid", "bent_still",
      eel_in_periodic_water("law = \"wave\"\namplitude = 0.2\nfrequency = 1.0\np = 0.0\nq = 1.0\ncurvature = 1.5\n", "[0.0, 0.0, 0.0]")));
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  for (int n = 0; n < 200; ++n) model->step();
  ASSERT_EQ(model->failure(), "");
  const auto P = *model->system_momentum();
  // The scale of a swimming body's momentum, M 0.3 L/T, and of its speed: a still body stays far below.
  const double M = 1000.0 * c.body->kinematics->mass_properties().volume;
  EXPECT_LT(std::hypot(P[0], P[1], P[2]), 1e-9 * M * 0.3);
  const auto U = json_vec(model->body_summary(), "velocity_m_s");
  EXPECT_LT(std::hypot(U[0], U[1], U[2]), 1e-9 * 0.3);
}

// A user's mesh swims in the frame its case gives: the box [1, 3] x [-0.5, 0.5] x [0, 0.5] m with its
// head at (1, 0, 0.25) and its midline along +x, bending towards +y, is moved so that the head sits at
// the origin (p = 0: the shape stays the reference); its length defaults to its extent along the axis.
// A bending direction that is not normal to the axis is refused with the file, the line and the key.
TEST(SwimmerFluid, UserMeshSwimsInTheFrameItsCaseGives) {
  const std::string mesh = std::string(LEAP_TEST_DATA) + "/meshes/box_2x1x0.5.stl";
  auto text = [&](const std::string& bending) {
    return eel_in_periodic_water("law = \"wave\"\namplitude = 0.1\nfrequency = 1.0\np = 0.0\nhead = [1.0, 0.0, 0.25]\naxis = [1.0, 0.0, 0.0]\n"
                                 "bending = " + bending + "\n",
                                 "[0.0, 0.0, 0.0]");
  };
  auto with_mesh = [&](std::string t) {
    t.replace(t.find("shape = \"eel\"\nlength = 1.0"), 26, "shape = \"mesh\"\nfile = \"" + mesh + "\"");
    return t;
  };
  const CaseSpec c = read_case(leap::tests::write_case("swimmer_fluid", "user_mesh", with_mesh(text("[0.0, 1.0, 0.0]"))));
  const auto& k = *c.body->kinematics;
  ASSERT_TRUE(k.deforms());
  const leap::body::Aabb b = k.bounds();
  const leap::body::Vec3 lo(0.0, -0.5, -0.25), hi(2.0, 0.5, 0.25);
  for (int a = 0; a < 3; ++a) {
    EXPECT_NEAR(b.lo[a], lo[a], 1e-12) << a;
    EXPECT_NEAR(b.hi[a], hi[a], 1e-12) << a;
  }
  EXPECT_NEAR(k.mass_properties().volume, 1.0, 1e-12);
  EXPECT_NE(k.describe().find("length 2 m"), std::string::npos) << k.describe();
  try {
    read_case(leap::tests::write_case("swimmer_fluid", "user_mesh_bad", with_mesh(text("[1.0, 1.0, 0.0]"))));
    ADD_FAILURE() << "a bending direction along the axis was accepted";
  } catch (const CaseError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("case.toml:"), std::string::npos) << m;
    EXPECT_NE(m.find("bending"), std::string::npos) << m;
    EXPECT_NE(m.find("normal to axis"), std::string::npos) << m;
  }
}
