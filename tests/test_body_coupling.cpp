// The body coupling through the whole driver path (case file -> model -> steps): buoyancy of a
// fixed sphere in still water and in still air against Archimedes, and a free sphere launched
// through water: no period-2 oscillation of its velocity (DESIGN 4), and the momentum of fluid and
// body together conserved in a periodic box; a one-fluid case starting from its [initial] velocity;
// the ghost cells placing a plane wall at the body's surface (plane Poiseuille flow).
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <cstdio>
#include <cstdlib>

#include <fmt/format.h>

#include "case_files.hpp"
#include "drivers/case_spec.hpp"
#include "drivers/model.hpp"
#include "drivers/units.hpp"

using namespace leap::drivers;
namespace fs = std::filesystem;

namespace {

fs::path write_case(const std::string& name, const std::string& text) { return leap::tests::write_case("body_test", name, text); }

using leap::tests::json_vec;

// 20^3 cells of 1 mm, a sphere of radius 5 mm at the centre, water (or air) everywhere; dt = 1e-4 s
// (gravity 9.8e-5 in lattice units).
std::string still_case(const std::string& fluid_region, const std::string& body_extra) {
  return R"([case]
name = "b"
[domain]
cells = [20, 20, 20]
dx = 0.001
[fluids]
water = { density = 1000.0, dynamic_viscosity = 1e-3 }
air = { density = 1.2, dynamic_viscosity = 1.87e-5 }
surface_tension = 0.0
[time]
peak_speed = 0.001
dt = 1e-4
end_time = 1.0
[lattice]
velocity_set = "D3Q27"
[forcing]
acceleration = [0.0, -9.81, 0.0]
[boundary]
x_min = "no_slip"
x_max = "no_slip"
y_min = "no_slip"
y_max = "no_slip"
z_min = "no_slip"
z_max = "no_slip"
[initial.water]
shapes = [)" + fluid_region + R"(]
[body]
shape = "sphere"
radius = 0.005
density = 1140.0
position = [0.01, 0.01, 0.01]
)" + body_extra;
}

}  // namespace

// Both walls: the no-slip body's load (forcing and internal fluid) and the free-slip body's (the
// surface pressure alone, over the outermost surface cells with their common area from the
// divergence theorem, body/coupling.hpp). Measured (the mean load of steps 201 to 400, below): no slip
// +1.24% in water, +1.23% in air; free slip +1.27% and +1.25% (at step 40 free slip gave +0.58 and +0.65%);
// with one cell face per cell instead, a shell one cell deep, 4 pi (R^2 - R + 1/3), would give a
// 10-cell sphere 19% too little area.
TEST(BodyCoupling, FixedSphereFeelsArchimedesBuoyancy) {
  const double V = 4.0 / 3.0 * M_PI * std::pow(0.005, 3), g = 9.81;
  struct Fluid {
    const char* name;
    std::string region;
    double rho;
  };
  for (const std::string wall : {"no_slip", "free_slip"}) {
    const std::string fixed = "translation = [\"fixed\", \"fixed\", \"fixed\"]\nrotation = [\"fixed\", \"fixed\", \"fixed\"]\n"
                              "wall = \"" + wall + "\"\n";
    for (const Fluid& f : {Fluid{"water", "{ type = \"box\", min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }", 1000.0},
                           Fluid{"air", "{ type = \"box\", min = [-1.0, -2.0, -1.0], max = [1.0, -1.0, 1.0] }", 1.2}}) {
      const CaseSpec c = read_case(write_case("buoy_" + wall + "_" + f.name, still_case(f.region, fixed)));
      const Conversion v = derive_conversion(c);
      auto model = make_model(c, v);
      // The still fluid starts without its hydrostatic pressure in the closed box: sound waves swing
      // the load by about +-10% for hundreds of steps (measured, water, no slip: 1.11 at step 20, 0.96
      // at 60, 0.98 to 1.04 from 200 to 400). So the load is the mean over steps 201 to 400, not one
      // step's (at step 40 the load was 1.4% off without the wall floor of lbm/wall_floor.hpp and
      // 2.05% with it, which damps the waves at the walls differently; the means over 201 to 400 are
      // +1.10% without the floor and +1.24% with it).
      std::array<double, 3> F{0, 0, 0};
      for (int n = 1; n <= 400; ++n) {
        model->step();
        if (n <= 200) continue;
        const auto Fn = json_vec(model->body_summary(), "hydrodynamic_force_N");
        for (int a = 0; a < 3; ++a) F[std::size_t(a)] += Fn[std::size_t(a)] / 200;
      }
      // Archimedes: rho_fluid V g upward. The covered volume sum B dx^3 of a 10-cell sphere is within
      // 1% of 4/3 pi R^3 (the solid fraction is exact for a plane cut, the sphere's curvature is not).
      std::printf("%s, %s: F_y / (rho V g) = %.4f\n", wall.c_str(), f.name, F[1] / (f.rho * V * g));
      EXPECT_NEAR(F[1] / (f.rho * V * g), 1.0, 0.02) << wall << ", " << f.name << ": F_y / (rho V g) = " << F[1] / (f.rho * V * g);
      EXPECT_LT(std::abs(F[0]) + std::abs(F[2]), 1e-3 * f.rho * V * g) << wall << ", " << f.name;
    }
  }
}

// Momentum of the fluid outside the body (cells whose centre is outside; fields are in lattice
// units) plus the body's.
double system_momentum(Model& model, const Conversion& v, double body_mass) {
  leap::lbm::FlowField f;
  model.fields(f);
  const auto x = json_vec(model.body_summary(), "position_m");
  double P = body_mass * json_vec(model.body_summary(), "velocity_m_s")[0];
  for (int z = 0; z < f.nz; ++z)
    for (int y = 0; y < f.ny; ++y)
      for (int xx = 0; xx < f.nx; ++xx) {
        const double dxp = (xx + 0.5) * 0.001 - x[0], dyp = (y + 0.5) * 0.001 - x[1], dzp = (z + 0.5) * 0.001 - x[2];
        const double psi = (std::sqrt(dxp * dxp + dyp * dyp + dzp * dzp) - 0.005) / 0.001;
        const double B = psi < 0 ? 1.0 : 0.0;  // the forced cells (lbm/solid.hpp)
        const std::size_t k = f.index(xx, y, z);
        P += (1 - B) * v.units.density_to_si(f.rho[k]) * v.units.velocity_to_si(f.ux[k]) * 1e-9;
      }
  return P;
}

// The sphere of still_case launched at 0.01 m/s (lattice 0.02) along x through water in a periodic
// box, no gravity; body_extra: more [body] keys.
static std::string moving_in_periodic_water(const std::string& body_extra) {
  std::string text = still_case("{ type = \"box\", min = [-1.0, -1.0, -1.0], max = [1.0, 1.0, 1.0] }",
                                "velocity = [0.01, 0.0, 0.0]\n" + body_extra);
  for (const char* axis : {"x", "y", "z"}) {
    const std::string face = std::string(axis) + "_min = \"no_slip\"\n" + axis + "_max = \"no_slip\"\n";
    text.replace(text.find(face), face.size(), std::string(axis) + "_min = \"periodic\"\n" + axis + "_max = \"periodic\"\n");
  }
  text.replace(text.find("acceleration = [0.0, -9.81, 0.0]"), 32, "acceleration = [0.0, 0.0, 0.0]");
  text.replace(text.find("peak_speed = 0.001\ndt = 1e-4"), 28, "peak_speed = 0.01\nlattice_velocity = 0.02");
  return text;
}

// A free sphere (density 1.14 times the fluid's) launched at 0.01 m/s (lattice 0.02) through a
// still fluid in a periodic box, no gravity. DESIGN 4: the forcing that leaves u_s in the
// populations must not drive a period-2 oscillation of a free body; fluid plus body momentum is
// conserved by the internal-fluid term (drift 2% of the initial momentum in the 2D probe).
TEST(BodyCoupling, FreeSphereDeceleratesSmoothlyAndConservesMomentum) {
  const std::string text = moving_in_periodic_water("");
  // mu = 0.05 Pa s: tau = 0.8. At mu = 1e-3 (tau = 0.506) the impulsive start leaves a weakly damped
  // period-2 ripple in the fluid force even for a prescribed motion (measured); it decays, and the
  // second run checks that it has gone after 100 steps.
  for (const char* mu : {"0.05", "1e-3"}) {
    std::string t = text;
    t.replace(t.find("dynamic_viscosity = 1e-3"), 24, std::string("dynamic_viscosity = ") + mu);
    const CaseSpec c = read_case(write_case(std::string("free_") + mu, t));
    const Conversion v = derive_conversion(c);
    auto model = make_model(c, v);
    const double m = 1140.0 * 4.0 / 3.0 * M_PI * std::pow(0.005, 3);
    const double P0 = system_momentum(*model, v, m);
    std::vector<double> vel;
    for (int n = 0; n < 200; ++n) {
      model->step();
      vel.push_back(json_vec(model->body_summary(), "velocity_m_s")[0]);
    }
    // Period 2 (DESIGN 4's failure: the force alternating in sign every step and growing): the
    // alternating part of the acceleration, |sum (-1)^k a_k| / N over 50 steps, must fall tenfold
    // from the first 50 steps to the last 50, and (tau = 0.8) end below a tenth of the mean
    // deceleration. Measured: 7.8e-6 -> 7.8e-10 at tau = 0.8, 1.5e-4 -> 3.5e-6 at tau = 0.506. (The
    // acceleration does change sign now and then: the box's acoustic modes, and the cells the
    // moving sphere sweeps, which enter the map one at a time.) Caution: those one-step kicks
    // decide the late window. The 7.8e-10 is two kicks cancelling there; over 600 steps the
    // 50-step windows of the same run range from 4.8e-8 to 1.0e-6 (measured; docs/bodies.md).
    auto alternating = [&](std::size_t from) {
      double s = 0;
      for (std::size_t k = from; k < from + 50; ++k) s += (k % 2 ? -1.0 : 1.0) * (vel[k] - vel[k - 1]);
      return std::abs(s) / 50;
    };
    const double early = alternating(1), late = alternating(vel.size() - 50);
    const double mean_decel = std::abs(vel.back() - vel[vel.size() - 51]) / 50;
    if (getenv("LEAP_PRINT")) std::printf("mu %s: alternating %.3e -> %.3e, mean deceleration %.3e\n", mu, early, late, mean_decel);
    EXPECT_LT(late, 0.1 * early) << "mu " << mu << ": the period-2 part of the body's acceleration did not decay";
    if (std::string(mu) == "0.05") {
      EXPECT_LT(late, 0.1 * mean_decel) << "mu " << mu;
    }
    EXPECT_LT(vel.back(), 0.01) << mu;
    EXPECT_GT(vel.back(), 0.0) << mu;
    EXPECT_NEAR(system_momentum(*model, v, m) / P0, 1.0, 0.02) << "mu " << mu << ": fluid + body momentum";
  }
}

// body.csv's force is the mean over the steps since the row before, not the last step's load: a
// moving body's load takes one-step kicks as cells join or leave its map, and a row every k steps
// would sample only some phases of them (drivers/body_case.hpp: a drag coefficient of 2.87
// from such rows against 1.36 over all steps, measured). A sphere moving at a prescribed 0.01 m/s
// through still water in a periodic box; the reference is the per-step load of the body summary.
TEST(BodyCoupling, SeriesRowsCarryTheMeanLoadSinceTheRowBefore) {
  const std::string text =
      moving_in_periodic_water("translation = [\"prescribed\", \"fixed\", \"fixed\"]\nrotation = [\"fixed\", \"fixed\", \"fixed\"]\n");
  const fs::path dir = write_case("series_mean", text);
  const CaseSpec c = read_case(dir);
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  const fs::path out = dir / "out";
  fs::create_directories(out);
  model->open_outputs(out, std::nullopt);
  model->write_series(0, 0.0);
  const int every = 10, rows = 12;
  std::vector<double> mean, last;
  double sum = 0;
  for (int n = 1; n <= every * rows; ++n) {
    model->step();
    const double fx = json_vec(model->body_summary(), "hydrodynamic_force_N")[0];
    sum += fx;
    if (n % every == 0) {
      model->write_series(n, n * v.units.dt);
      mean.push_back(sum / every);
      last.push_back(fx);
      sum = 0;
    }
  }
  std::ifstream csv(out / "body.csv");
  std::string line;
  std::getline(csv, line);  // header
  const std::size_t col = [&] {  // index of fx_N
    std::size_t k = 0, p = 0;
    while (line.compare(p, 5, "fx_N,") != 0) p = line.find(',', p) + 1, ++k;
    return k;
  }();
  std::vector<double> written;
  while (std::getline(csv, line)) {
    std::size_t p = 0;
    for (std::size_t k = 0; k < col; ++k) p = line.find(',', p) + 1;
    written.push_back(std::strtod(line.c_str() + p, nullptr));
  }
  ASSERT_EQ(written.size(), std::size_t(rows + 1));  // the row at step 0 and one per interval
  double spread = 0, scale = 0;
  for (int r = 0; r < rows; ++r) {
    EXPECT_NEAR(written[std::size_t(r + 1)], mean[std::size_t(r)], 1e-7 * std::abs(mean[std::size_t(r)]) + 1e-15) << "row " << r + 1;
    spread = std::max(spread, std::abs(last[std::size_t(r)] - mean[std::size_t(r)]));
    scale = std::max(scale, std::abs(mean[std::size_t(r)]));
  }
  // The test tells the mean from the last step's load only if they differ somewhere: the kicks.
  EXPECT_GT(spread, 0.01 * scale) << "no row's last-step load differs from its mean";
}

// The [initial] and [body] tables of a one-fluid case: a fixed sphere (R = 5 mm) at position in a
// stream of 0.01 m/s along x.
static std::string fixed_sphere_in_stream(const std::string& position) {
  return "[initial]\nvelocity = [0.01, 0.0, 0.0]\n[body]\nshape = \"sphere\"\nradius = 0.005\ndensity = 1140.0\n"
         "position = " + position + "\ntranslation = [\"fixed\", \"fixed\", \"fixed\"]\n"
         "rotation = [\"fixed\", \"fixed\", \"fixed\"]\n";
}

// A one-fluid case with a body starts from its [initial] velocity (the stream the body sits in),
// not from rest; inside the fixed body the fluid starts at the body's velocity (zero).
TEST(BodyCoupling, OneFluidCaseStartsFromTheInitialVelocity) {
  const std::string text = R"([case]
name = "b"
[domain]
cells = [20, 20, 20]
dx = 0.001
[fluid]
density = 1000.0
kinematic_viscosity = 1e-6
[time]
peak_speed = 0.01
dt = 1e-3
end_time = 1.0
)" + leap::tests::kPeriodicD3Q27 + fixed_sphere_in_stream("[0.01, 0.01, 0.01]");
  const CaseSpec c = read_case(write_case("one_fluid_initial", text));
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  leap::lbm::FlowField f;
  model->fields(f);
  const std::size_t corner = f.index(1, 1, 1), centre = f.index(10, 10, 10);
  EXPECT_NEAR(v.units.velocity_to_si(f.ux[corner]), 0.01, 1e-12);
  EXPECT_NEAR(v.units.velocity_to_si(f.uy[corner]), 0.0, 1e-12);
  EXPECT_NEAR(v.units.velocity_to_si(f.ux[centre]), 0.0, 1e-12);
}

namespace {

// A column of water in lattice-like units (dx = 1 mm, dt = 0.05 s, nu = 1e-6 m^2/s: tau = 0.65)
// driven along x by `acceleration` (m/s^2), periodic in x, with the y and z faces `y_faces` and `z_faces` and the
// [body] table `body`.
std::string driven_column(const std::string& cells, double end_time, double acceleration, const std::string& y_faces,
                          const std::string& z_faces, const std::string& body) {
  return fmt::format(R"([case]
name = "column"
[domain]
cells = {}
dx = 0.001
[fluid]
density = 1000.0
kinematic_viscosity = 1e-6
[time]
peak_speed = 0.001
dt = 0.05
end_time = {}
[lattice]
velocity_set = "D3Q27"
[forcing]
acceleration = [{}, 0.0, 0.0]
[boundary]
x_min = "periodic"
x_max = "periodic"
{}
{}
[body]
{})",
                     cells, end_time, acceleration, y_faces, z_faces, body);
}

}  // namespace

// Ghost cells put a plane wall where the body's surface is: force-driven flow between a fixed box
// body (its face at y = h, a fraction of a cell between centres) and a free-slip plane at y = H
// has u_max = g (H - h)^2 / (2 nu) (plane Poiseuille, half channel). The wall position recovered
// from the computed u_max must lie within 0.15 cells of h (measured in a 40-cell column at the same
// tau = 0.65 while writing this test: 0.08 to 0.11 cells inside the body for offsets 0.15 to 0.9 of
// a cell; at smaller tau the offset grows, docs/bodies.md).
TEST(BodyCoupling, GhostCellsPutAPlaneWallAtTheSurface) {
  for (const double h_cells : {6.15, 6.4, 6.75, 6.9}) {
    const std::string text = driven_column("[4, 24, 4]", 1200.0, 4e-6, "y_min = \"no_slip\"\ny_max = \"free_slip\"",
                                           "z_min = \"periodic\"\nz_max = \"periodic\"",
                                           R"(shape = "box"
size = [1.0, )" + std::to_string(2e-3 * h_cells) + R"(, 1.0]
density = 1000.0
position = [0.002, 0.0, 0.002]
translation = ["fixed", "fixed", "fixed"]
rotation = ["fixed", "fixed", "fixed"]
)");
    const CaseSpec c = read_case(write_case("ghost_wall", text));
    const Conversion v = derive_conversion(c);
    auto model = make_model(c, v);
    // T = (H - h)^2 / nu = 3.1e2 s; the slowest mode decays as exp(-pi^2 t / (4 T)): 24,000 steps
    // (1200 s) leave 6e-5 of the start.
    for (int n = 0; n < 24000; ++n) model->step();
    leap::lbm::FlowField f;
    model->fields(f);
    const double umax = v.units.velocity_to_si(f.ux[f.index(1, 23, 1)]);
    const double g = 4e-6, nu = 1e-6, H = 0.024;
    // u at the top cell centre (H - dx/2): g/(2 nu) (y - h)(2H - h - y), solved for h.
    const double y = H - 0.5e-3;
    // (y - h)(2H - h - y) = 2 nu u / g  ->  h^2 - 2H h + y (2H - y) - 2 nu u / g = 0
    const double q = y * (2 * H - y) - 2 * nu * umax / g;
    const double h_eff = H - std::sqrt(H * H - q);
    EXPECT_NEAR(h_eff / 1e-3, h_cells, 0.15) << "wall at " << h_cells << " cells";
  }
}

// A fixed plate 0.3 cells thick across a periodic column driven along x (free-slip sides, so
// nothing else holds the fluid back), between two planes of cell centres (x = 8.1 to 8.4 cells,
// centres at 7.5 and 8.5). With forced_outside = 0 no cell is forced and the fluid accelerates
// freely through it, u = g t; with the default of a swimmer, 0.5, the cell 0.1 cells outside it is
// forced to the wall profile and the plate holds the column back: below 1% of g t after 2,000 steps
// (measured while writing this test: the column's mean velocity is 0.37% of g t).
TEST(BodyCoupling, ForcedOutsideMakesAPlateThinnerThanACellStopTheFlow) {
  for (const double outside : {0.0, 0.5}) {
    const std::string text = driven_column("[16, 4, 4]", 100.0, 1e-7, "y_min = \"free_slip\"\ny_max = \"free_slip\"",
                                           "z_min = \"free_slip\"\nz_max = \"free_slip\"",
                                           R"(shape = "box"
size = [0.0003, 0.006, 0.006]
density = 1000.0
position = [0.00825, 0.002, 0.002]
translation = ["fixed", "fixed", "fixed"]
rotation = ["fixed", "fixed", "fixed"]
forced_outside = )" + std::to_string(outside) + "\n");
    const CaseSpec c = read_case(write_case("thin_plate", text));
    const Conversion v = derive_conversion(c);
    auto model = make_model(c, v);
    const int steps = 2000;
    for (int n = 0; n < steps; ++n) model->step();
    leap::lbm::FlowField f;
    model->fields(f);
    double mean = 0;
    for (int z = 0; z < 4; ++z)
      for (int y = 0; y < 4; ++y)
        for (int x = 0; x < 16; ++x) mean += v.units.velocity_to_si(f.ux[f.index(x, y, z)]) / (16 * 4 * 4);
    const double free = 1e-7 * steps * 0.05;
    std::printf("forced_outside %.1f: mean u %.4e m/s, g t %.4e m/s\n", outside, mean, free);
    if (outside == 0) EXPECT_NEAR(mean / free, 1.0, 0.01);
    else EXPECT_LT(std::abs(mean) / free, 0.01);
  }
}

// The front stagnation point of a fixed sphere is no source: in a steady stream the fluid next to
// an impermeable no-slip surface approaches it there (Homann's stagnation flow: the normal velocity
// grows with the square of the distance, towards the wall). One-fluid quarter domain, Re = 100,
// D = 8 cells, lattice velocity 0.08, 5 D / U after an impulsive start. With the solid cells' p*
// left free (lbm/solid.hpp) the band's pressure pushed that fluid upstream: the cell next to the
// axis, half a cell in front of the surface, held -0.076 U here and -0.075 U in the settled
// 30 D / U run of the drag validation (measured); with the extrapolated p*, +0.130 U here and
// +0.13 U there.
TEST(BodyCoupling, FrontStagnationPointOfAFixedSphereIsNoSource) {
  const std::string text = R"([case]
name = "stagnation"
[domain]
size = [0.1, 0.03, 0.03]
dx = 0.00125
origin = [-0.04, 0.0, 0.0]
[fluid]
density = 1000.0
kinematic_viscosity = 1e-6
[time]
peak_speed = 0.01
lattice_velocity = 0.08
end_time = 5.0
[lattice]
velocity_set = "D3Q27"
[boundary]
x_min = { type = "velocity", velocity = [0.01, 0.0, 0.0] }
x_max = "outflow"
y_min = "free_slip"
y_max = "free_slip"
z_min = "free_slip"
z_max = "free_slip"
)" + fixed_sphere_in_stream("[0.0, 0.0, 0.0]");
  const CaseSpec c = read_case(write_case("stagnation", text));
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  const long steps = std::lround(5.0 / v.units.dt);  // dt = 0.08 dx / U = 0.01 s: 500 steps
  for (long n = 0; n < steps; ++n) model->step();
  leap::lbm::FlowField f;
  model->fields(f);
  // Cell centres at x = -0.04 + (i + 1/2) dx: i = 27 sits at -5.625 mm, 0.5 cells in front of the
  // surface at -5 mm (the cell next to the axis is 0.71 cells off it: 0.10 cells further out).
  const double u = v.units.velocity_to_si(f.ux[f.index(27, 0, 0)]) / 0.01;
  if (getenv("LEAP_PRINT")) std::printf("u_x / U half a cell in front of the sphere: %.4f\n", u);
  EXPECT_GT(u, 0.0) << "the fluid in front of the stagnation point flows away from the sphere";
}
