// The body-fluid coupling of body/coupling.hpp in lattice units, on fluids with known fields (no
// solver): the ghost-cell extrapolation is exact for a linear velocity profile, the map's bricks
// give the cell-by-cell map, the fluid inside a body at rest weighs what Archimedes says, and the
// free-slip pressure load of a hydrostatic fluid is the buoyancy rho V g.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>
#include <string>

#include "body/coupling.hpp"

namespace lb = leap::body;
using lb::Vec3;

namespace {

// A fluid of uniform density with the hydrostatic pressure of gravity g_lat, p = p0 + rho g . x (x in
// cells), a uniform velocity and a uniform population momentum.
class KnownFluid final : public lb::FluidAccess {
 public:
  KnownFluid(const leap::lbm::Block& b, double rho, double p0, const Vec3& g, const Vec3& u)
      : b_(b), rho_(rho), p0_(p0), g_(g), u_(3 * b.padded_cells()) {
    for (int a = 0; a < 3; ++a)
      for (std::size_t n = 0; n < b.padded_cells(); ++n) u_[a * b.padded_cells() + n] = u[a];
    j_ = {u[0], u[1], u[2]};
  }
  const std::vector<double>& velocity() const override { return u_; }
  void prepare_read() override {}
  double density(std::size_t) const override { return rho_; }
  double pstar(std::size_t n) const override {
    const auto c = b_.coordinates(n);
    const Vec3 x(c[0] + 0.5, c[1] + 0.5, c[2] + 0.5);
    return 3.0 * (p0_ + rho_ * g_.dot(x)) / rho_;  // p* = p / (rho c_s^2)
  }
  std::array<double, 3> population_momentum(std::size_t) const override { return j_; }
  void set_solid_surface(const std::vector<leap::lbm::SolidSurfaceCell>&) override {}
  void set_solid(leap::lbm::SolidField*) override {}

 private:
  leap::lbm::Block b_;
  double rho_, p0_;
  Vec3 g_;
  std::vector<double> u_;
  std::array<double, 3> j_;
};

// A body at rest on a 40^3 grid in lattice units (dx = dt = rho0 = 1, so SI = lattice).
struct BodyAtRest {
  lb::Grid grid;
  std::unique_ptr<lb::ImmersedBody> body;
  BodyAtRest(std::shared_ptr<const lb::Shape> shape, const Vec3& centre, const Eigen::Quaterniond& q = Eigen::Quaterniond::Identity(),
        const Vec3& omega = Vec3::Zero()) {
    grid.block = {40, 40, 40};
    lb::RigidBodyState s;
    s.x = centre;
    s.q = q;
    body = std::make_unique<lb::ImmersedBody>(std::make_shared<lb::RigidKinematics>(shape), 1.0, M_PI / 2, s, 0.0, Vec3::Zero());
    for (int a = 0; a < 3; ++a) {
      const double w = omega[a];
      body->dynamics().set_translation(a, lb::Dof::fixed);
      body->dynamics().set_rotation(a, lb::Dof::prescribed, [w](double) { return w; });
    }
  }
};

}  // namespace

// The ghost target u_g = u_w - (u_p - u_w) d / 2 is the linear profile through the wall velocity at
// the surface and the probe's velocity 2 cells out, evaluated d below the surface: exact for a
// linear profile u(r) = u_w + s r (r the distance out along the normal).
TEST(Coupling, GhostTargetIsTheLinearProfileThroughWallAndProbe) {
  leap::lbm::SolidSurfaceCell c{};
  c.depth = 0.7;
  c.normal = {0.0, 1.0, 0.0};
  c.wall_velocity = {0.01, 0.002, 0.0};
  const double shear = 0.004;  // per cell, in the tangential x component
  const std::array<double, 3> probe{0.01 + 2 * shear, 0.002, 0.0};
  const auto no_slip = lb::ghost_target(c, probe, false);
  EXPECT_NEAR(no_slip[0], 0.01 - 0.7 * shear, 1e-15);
  EXPECT_NEAR(no_slip[1], 0.002, 1e-15);
  // Free slip: the normal component as above, the tangential one the probe's.
  const std::array<double, 3> probe2{0.03, 0.002 + 2 * 0.001, -0.004};
  const auto slip = lb::ghost_target(c, probe2, true);
  EXPECT_NEAR(slip[0], 0.03, 1e-15);
  EXPECT_NEAR(slip[1], 0.002 - 0.7 * 0.001, 1e-15);
  EXPECT_NEAR(slip[2], -0.004, 1e-15);
}

// The map visits bricks of cells and fills those wholly inside or outside without a distance query
// per cell: the forcing weight, the volume fraction and the target velocity must be those of the
// definitions (lbm/solid.hpp: B = 1 where psi < b, b = forced_outside (0 or 0.5 cells), V = 1/2 - psi
// clamped, u_s the rigid motion) in every cell, here for a rotating, tilted ellipsoid.
TEST(Coupling, BrickMapEqualsTheCellByCellDefinition) {
  const Eigen::Quaterniond q(Eigen::AngleAxisd(0.4, Vec3(1, 2, 3).normalized()));
  BodyAtRest s(std::make_shared<lb::Ellipsoid>(Vec3(11.0, 6.5, 4.2)), Vec3(19.3, 20.1, 20.7), q, Vec3(0.001, -0.002, 0.003));
  s.body->update();
  for (const double outside : {0.0, 0.5}) {
    leap::lbm::SolidField f;
    lb::map_body(*s.body, s.grid, f, outside);
    const std::size_t N = s.grid.block.padded_cells();
    long covered = 0, surface = 0;
    for (int z = 0; z < 40; ++z)
      for (int y = 0; y < 40; ++y)
        for (int x = 0; x < 40; ++x) {
          const Vec3 c = s.grid.cell_centre(x, y, z);
          const double psi = s.body->signed_distance(c);
          const std::size_t k = s.grid.block.index(x, y, z);
          ASSERT_EQ(f.volume[k], lb::solid_fraction(psi, 1.0)) << x << " " << y << " " << z;
          ASSERT_EQ(f.fraction[k], psi < outside ? 1.0 : 0.0) << x << " " << y << " " << z << " " << outside;
          if (psi < 0) {
            const Vec3 u = s.body->velocity_at(c);
            for (int a = 0; a < 3; ++a) ASSERT_EQ(f.velocity[a * N + k], u[a]);
          }
          covered += f.volume[k] > 0;
          surface += psi < outside && psi > -2;
        }
    EXPECT_EQ(long(f.cells.size()), covered);
    EXPECT_EQ(long(f.surface.size()), surface);
    for (std::size_t i = 1; i < f.surface.size(); ++i) EXPECT_LT(f.surface[i - 1].cell, f.surface[i].cell);
  }
}

// A plate 0.3 cells thick between two planes of cell centres (z = 20.1 to 20.4; centres at 19.5 and
// 20.5) holds no cell centre: with forced_outside = 0 nothing is forced and the fluid's populations
// stream through it. With 0.5 every column across it has a forced cell, the one 0.1 cells above it,
// whose target lies on the linear profile between the wall velocity and the probe 2 cells from the
// wall: exact for a linear profile, here the fluid at rest against a plate turning about its normal
// (the cell 0.1 cells out takes 0.95 of the wall's velocity).
TEST(Coupling, ForcedOutsideGivesAPlateThinnerThanACellAForcedCellAcrossIt) {
  BodyAtRest s(std::make_shared<lb::Box>(Vec3(10.0, 10.0, 0.15)), Vec3(20.0, 20.0, 20.25), Eigen::Quaterniond::Identity(),
               Vec3(0, 0, 0.001));
  s.body->update();
  leap::lbm::SolidField none, band;
  lb::map_body(*s.body, s.grid, none, 0.0);
  lb::map_body(*s.body, s.grid, band, 0.5);
  long forced_none = 0;
  for (double b : none.fraction) forced_none += b > 0;
  EXPECT_EQ(forced_none, 0);
  for (int y = 12; y < 28; ++y)
    for (int x = 12; x < 28; ++x) {
      int column = 0;
      for (int z = 0; z < 40; ++z) column += band.fraction[s.grid.block.index(x, y, z)] > 0;
      ASSERT_EQ(column, 1) << x << " " << y;
      ASSERT_GT(band.fraction[s.grid.block.index(x, y, 20)], 0) << x << " " << y;
    }
  const KnownFluid still(s.grid.block, 1.0, 0.0, Vec3::Zero(), Vec3::Zero());
  const std::size_t N = s.grid.block.padded_cells();
  int checked = 0;
  for (const auto& c : band.surface) {
    const auto [x, y, z] = s.grid.block.coordinates(c.cell);
    if (x < 12 || x >= 28 || y < 12 || y >= 28) continue;
    ASSERT_NEAR(c.depth, -0.1, 1e-12);
    const Vec3 wall = s.body->velocity_at(s.grid.cell_centre(int(x), int(y), int(z)) - Vec3(0, 0, 0.1));
    ASSERT_GT(wall.norm(), 1e-4);
    const auto ug = lb::ghost_target(c, lb::probe_velocity(c, still.velocity(), N), false);
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(c.wall_velocity[std::size_t(a)], wall[a], 1e-15);
      EXPECT_NEAR(ug[std::size_t(a)], (1 - 0.1 / 2) * wall[a], 1e-15);
    }
    ++checked;
  }
  EXPECT_EQ(checked, 16 * 16);
}

// A sphere of radius 8 cells at rest in a fluid at rest, with no forcing: the load of a no-slip body is
// then minus the weight of the fluid inside it (the internal-fluid term), -rho V_grid g, and V_grid,
// the sum of the volume fractions, is the sphere's 4/3 pi R^3 (Archimedes). Measured: +0.38% at
// R = 8 cells (the linear fraction 1/2 - psi over a curved surface; +1.24% at R = 5 in the driver test
// of test_body_coupling.cpp); 1% allowed.
TEST(Coupling, FluidInsideABodyAtRestWeighsItsVolume) {
  const double R = 8.0, rho = 1.0;
  BodyAtRest s(std::make_shared<lb::Sphere>(R), Vec3(20.3, 19.8, 20.1));
  const Vec3 g(0, -1e-5, 0);
  lb::CouplingOptions o;
  o.gravity_lattice = {g[0], g[1], g[2]};
  KnownFluid fluid(s.grid.block, rho, 1.0 / 3.0, g, Vec3(0, 0, 0));
  lb::Coupling c(*s.body, s.grid, o, fluid);
  c.place(fluid);
  const lb::InsideFluid in = c.inside_fluid(fluid);
  const double V = 4.0 / 3.0 * M_PI * R * R * R;
  if (getenv("LEAP_PRINT")) std::printf("inside volume %.6f against %.6f (%+.4f%%)\n", in.mass, V, 100 * (in.mass / V - 1));
  EXPECT_NEAR(in.mass / (rho * V), 1.0, 0.01);
  const lb::Loads L = c.load(fluid);
  EXPECT_NEAR(L.force[1] / (-rho * V * g[1]), 1.0, 0.01);
  EXPECT_NEAR(L.force[0], 0.0, 1e-12);
  EXPECT_NEAR(L.force[2], 0.0, 1e-12);
}

// The inside momentum M = sum B rho j of a uniform flow is the number of forced cells times rho j.
TEST(Coupling, InsideMomentumOfAUniformFlow) {
  BodyAtRest s(std::make_shared<lb::Sphere>(7.0), Vec3(20.0, 20.0, 20.0));
  const Vec3 j(0.01, -0.02, 0.005);
  KnownFluid fluid(s.grid.block, 1.5, 0.5, Vec3::Zero(), j);
  lb::Coupling c(*s.body, s.grid, {}, fluid);
  const lb::InsideFluid in = c.inside_fluid(fluid);
  double forced = 0;
  for (std::size_t n : c.field().cells) forced += c.field().fraction[n];
  for (int a = 0; a < 3; ++a) EXPECT_NEAR(in.momentum[a], 1.5 * forced * j[a], 1e-12) << a;
  // About the centre, a uniform flow through a symmetric body carries no angular momentum.
  EXPECT_LT(in.angular.norm(), 1e-10);
}

// The free-slip load is the surface pressure alone, -sum (p - p_mean) n dA over the outer surface
// cells with the common area of the divergence theorem; in a hydrostatic fluid that is the buoyancy,
// -rho V g (Archimedes), whatever the pressure level. (The normals' sum n dA over those cells is
// not zero, about 1.3% of the area here: with the pressure itself, a level of 1e-4 in lattice units
// gave +3.7% of the buoyancy, measured.)
TEST(Coupling, FreeSlipPressureLoadOfAHydrostaticFluidIsTheBuoyancy) {
  const double R = 8.0, rho = 1.0;
  for (const double level : {0.0, 1e-4, 1e-2}) {
    BodyAtRest s(std::make_shared<lb::Sphere>(R), Vec3(20.3, 19.8, 20.1));
    const Vec3 g(0, -1e-5, 0);
    lb::CouplingOptions o;
    o.free_slip = true;
    o.gravity_lattice = {g[0], g[1], g[2]};
    KnownFluid fluid(s.grid.block, rho, level - rho * g.dot(Vec3(20.3, 19.8, 20.1)), g, Vec3::Zero());  // p = level at the centre
    lb::Coupling c(*s.body, s.grid, o, fluid);
    c.place(fluid);
    const lb::Loads L = c.load(fluid);
    const double buoyancy = -rho * 4.0 / 3.0 * M_PI * R * R * R * g[1];
    if (getenv("LEAP_PRINT"))
      std::printf("level %g: free-slip load (%.4e, %.4e, %.4e) against %.4e (%+.3f%%)\n", level, L.force[0], L.force[1],
                  L.force[2], buoyancy, 100 * (L.force[1] / buoyancy - 1));
    EXPECT_NEAR(L.force[1] / buoyancy, 1.0, 0.01) << level;
    EXPECT_LT(std::abs(L.force[0]), 0.01 * buoyancy) << level;
    EXPECT_LT(std::abs(L.force[2]), 0.01 * buoyancy) << level;
  }
}

// A closed box mesh of the given size centred at the origin, each face cut into cells x cells
// squares of two triangles, the vertices shared.
std::shared_ptr<const lb::Shape> box_mesh(const Vec3& size, int cells) {
  lb::TriangleMesh m;
  std::map<std::array<int, 3>, int> index;
  const auto vertex = [&](std::array<int, 3> i) {
    const auto [it, added] = index.emplace(i, int(m.vertices.size()));
    if (added) m.vertices.push_back(Vec3(size[0] * (double(i[0]) / cells - 0.5), size[1] * (double(i[1]) / cells - 0.5),
                                         size[2] * (double(i[2]) / cells - 0.5)));
    return it->second;
  };
  for (int a = 0; a < 3; ++a)
    for (int side = 0; side <= 1; ++side) {
      const int u = (a + 1) % 3, v = (a + 2) % 3;
      for (int i = 0; i < cells; ++i)
        for (int j = 0; j < cells; ++j) {
          std::array<int, 3> c00{}, c10{}, c01{}, c11{};
          for (auto* c : {&c00, &c10, &c01, &c11}) (*c)[std::size_t(a)] = side * cells;
          c00[std::size_t(u)] = i, c00[std::size_t(v)] = j;
          c10 = c00, c10[std::size_t(u)] = i + 1;
          c01 = c00, c01[std::size_t(v)] = j + 1;
          c11 = c10, c11[std::size_t(v)] = j + 1;
          const int p00 = vertex(c00), p10 = vertex(c10), p01 = vertex(c01), p11 = vertex(c11);
          if (side == 1) m.faces.push_back({p00, p10, p11}), m.faces.push_back({p00, p11, p01});
          else m.faces.push_back({p00, p11, p10}), m.faces.push_back({p00, p01, p11});
        }
    }
  lb::require_closed(m, "box");
  return std::make_shared<lb::MeshShape>(m, "box");
}

// A mesh body's free-slip load is the pressure over its own triangles: in a hydrostatic fluid it is
// the buoyancy -rho V g (Archimedes) at any tilt and pressure level, with no side force and no
// torque, also for a plate 1.2 cells thick lying oblique to the grid, and on a symmetry plane
// through its centre (the half on the grid, clipped, mirrored). The force is exact for a linear
// pressure: the centroid's value times the area is a triangle's integral, and the probe's trilinear
// value and its hydrostatic head back to the centroid are exact too. The torque's integrand r p is
// quadratic, so the centroid rule leaves an error of the triangles' size squared; the whole body's
// cancels by symmetry, the clipped half's does not: with one square per face it was 0.16 B L at 60
// degrees; with 15 (the plane cutting the middle row of triangles) 4.8e-5 B L, 1e-3 B L allowed. (The surface cells' common area,
// which an analytic shape keeps, gave the dolphin tilted by 60 degrees a side force of a third of its
// weight: docs/bodies.md.)
TEST(Coupling, FreeSlipPressureLoadOfAMeshBodyIsTheBuoyancyAtAnyTilt) {
  const Vec3 size(16.0, 1.2, 10.0);
  const double rho = 1.0, V = size[0] * size[1] * size[2];
  const Vec3 g(0, -1e-5, 0);
  const double buoyancy = -rho * V * g[1];
  for (const double tilt_deg : {0.0, 30.0, 60.0})
    for (const double level : {0.0, 1e-2})
      for (const bool mirror : {false, true}) {
        const Vec3 centre(20.3, 19.8, mirror ? 0.0 : 20.1);
        const Eigen::Quaterniond q(Eigen::AngleAxisd(tilt_deg * M_PI / 180, Vec3::UnitZ()));
        BodyAtRest s(box_mesh(size, 15), centre, q);
        lb::CouplingOptions o;
        o.free_slip = true;
        o.gravity_lattice = {g[0], g[1], g[2]};
        o.mirror = {false, false, mirror};
        KnownFluid fluid(s.grid.block, rho, level - rho * g.dot(centre), g, Vec3::Zero());
        lb::Coupling c(*s.body, s.grid, o, fluid);
        c.place(fluid);
        const lb::Loads L = c.load(fluid);
        if (getenv("LEAP_PRINT"))
          std::printf("tilt %g, level %g, mirror %d: (%.6e, %.6e, %.6e) against %.6e, torque (%.3e, %.3e, %.3e)\n", tilt_deg,
                      level, int(mirror), L.force[0], L.force[1], L.force[2], buoyancy, L.torque[0], L.torque[1], L.torque[2]);
        const std::string what = "tilt " + std::to_string(tilt_deg) + (mirror ? ", mirrored" : "");
        EXPECT_NEAR(L.force[1] / buoyancy, 1.0, 1e-9) << what;
        EXPECT_LT(std::abs(L.force[0]), 1e-9 * buoyancy) << what;
        EXPECT_LT(std::abs(L.force[2]), 1e-9 * buoyancy) << what;
        EXPECT_LT(L.torque.norm(), (mirror ? 1e-3 : 1e-9) * buoyancy * size[0]) << what;
      }
}

// The load's inside change without the content's (coupling.hpp): over two maps with cells in both,
// joining and leaving, the cells in both count (B rho)^{n+1} (j^{n+1} - j^n), the exchanged ones one
// density, the mean of theirs. Uniform density: exactly the plain difference of the sums.
TEST(Coupling, InsideChangeLeavesOutTheContent) {
  const auto fluid_at = [](std::vector<std::size_t> cells, std::vector<double> rho, std::vector<double> jx) {
    lb::InsideFluid f;
    f.cells = cells;
    for (std::size_t k = 0; k < cells.size(); ++k) {
      f.forced_density.push_back(rho[k]);
      f.j.insert(f.j.end(), {jx[k], 0.0, 0.0});
      f.arm_cross_j.insert(f.arm_cross_j.end(), {0.0, 0.0, jx[k]});
      f.momentum[0] += rho[k] * jx[k];
      f.angular[2] += rho[k] * jx[k];
    }
    return f;
  };
  // Uniform density 2: cells 1, 2 in both, 0 leaves, 3 joins.
  const lb::InsideFluid a = fluid_at({0, 1, 2}, {2, 2, 2}, {0.1, 0.2, 0.3});
  const lb::InsideFluid b = fluid_at({1, 2, 3}, {2, 2, 2}, {0.25, 0.3, 0.4});
  const auto [dP, dL] = lb::inside_change(a, b);
  EXPECT_NEAR(dP[0], (b.momentum - a.momentum)[0], 1e-15);
  EXPECT_NEAR(dL[2], (b.angular - a.angular)[2], 1e-15);
  // A body leaving water for air at a steady velocity: the inside's density falls from 1 to 0.001
  // in the cells it keeps, water leaves at the back, air joins at the front; j is the body's 0.05.
  const lb::InsideFluid w = fluid_at({0, 1, 2}, {1, 1, 1}, {0.05, 0.05, 0.05});
  const lb::InsideFluid o = fluid_at({1, 2, 3}, {0.001, 0.001, 0.001}, {0.05, 0.05, 0.05});
  const auto [dP2, dL2] = lb::inside_change(w, o);
  EXPECT_NEAR(dP2[0], 0.0, 1e-15);  // the velocity did not change: no force
  EXPECT_NEAR((o.momentum - w.momentum)[0], 0.001 * 0.15 - 0.15, 1e-15);  // the plain difference: -0.14985
  // A change of velocity in the kept cells counts with their new density: 0.001 * 2 * 0.01.
  const lb::InsideFluid o2 = fluid_at({1, 2, 3}, {0.001, 0.001, 0.001}, {0.06, 0.06, 0.05});
  EXPECT_NEAR(lb::inside_change(w, o2).first[0], 2e-5, 1e-18);
}

// The harmonic extension into a body's forced cells (two-phase [body] inside = "outside") continues
// a linear field exactly: a 5^3 block of forced cells inside a 9^3 box with f = 3 + 2x - y + 0.5z
// around it. (What the pressure and the density inside follow: a hydrostatic P is linear.)
TEST(Coupling, HarmonicFillContinuesALinearField) {
  const int n = 9;
  std::vector<double> fraction(n * n * n, 0.0), x(n * n * n, -7.0);
  std::vector<std::size_t> cells;
  const auto idx = [&](int i, int j, int k) { return std::size_t(i + n * (j + n * k)); };
  const auto f = [&](std::size_t m) {
    const double i = double(m % n), j = double((m / n) % n), k = double(m / (n * n));
    return 3 + 2 * i - j + 0.5 * k;
  };
  for (int k = 2; k < 7; ++k)
    for (int j = 2; j < 7; ++j)
      for (int i = 2; i < 7; ++i) {
        fraction[idx(i, j, k)] = 1;
        cells.push_back(idx(i, j, k));
      }
  leap::lbm::harmonic_fill(cells, fraction.data(), {1, n, n * n}, f, x.data(), 1e-12);
  double worst = 0;
  for (std::size_t m : cells) worst = std::max(worst, std::abs(x[m] - f(m)));
  EXPECT_LT(worst, 1e-9);
  EXPECT_EQ(x[idx(0, 0, 0)], -7.0);  // outside the cells: untouched
}
