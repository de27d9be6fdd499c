#include "coupling.hpp"

#include <algorithm>
#include <cmath>
#include <optional>

namespace leap::body {

namespace {

// The trilinear stencil of world point x (m): cell centres at integers in cell coordinates, clamped
// to the padded block.
void trilinear_stencil(const Grid& g, const Vec3& x, std::array<std::size_t, 8>& source, std::array<double, 8>& weight) {
  const lbm::Block& b = g.block;
  const Vec3 q = (x - g.origin) / g.units.dx - Vec3::Constant(0.5);
  const int n[3] = {b.nx, b.ny, b.nz};
  int i0[3];
  double f[3];
  for (int a = 0; a < 3; ++a) {
    const double fl = std::floor(q[a]);
    i0[a] = int(fl);
    f[a] = q[a] - fl;
    if (i0[a] < -1) i0[a] = -1, f[a] = 0;
    if (i0[a] > n[a] - 1) i0[a] = n[a] - 1, f[a] = 1;  // (n - 1, n): the ghost layer at most
  }
  for (int corner = 0; corner < 8; ++corner) {
    const int dx_ = corner & 1, dy_ = (corner >> 1) & 1, dz_ = (corner >> 2) & 1;
    source[std::size_t(corner)] = b.index(i0[0] + dx_, i0[1] + dy_, i0[2] + dz_);
    weight[std::size_t(corner)] = (dx_ ? f[0] : 1 - f[0]) * (dy_ ? f[1] : 1 - f[1]) * (dz_ ? f[2] : 1 - f[2]);
  }
}

// One cell of the map: B, V, u_s and, within 2 cells of the surface, its SolidSurfaceCell with the
// probe's trilinear stencil (lbm/solid.hpp). psi: the cell centre's signed distance
// in cells.
// Cells are written only by the brick that holds them (so bricks map in parallel); the new covered
// cells and surface cells go to `cells` and `surface`. normal: the outward unit normal from the
// distance query, or zero (then the body's surface_normal).
void map_cell(const ImmersedBody& body, const Grid& g, int x, int y, int z, double psi, const Vec3& normal, double outside,
              lbm::SolidField& field, std::vector<std::size_t>& cells, std::vector<lbm::SolidSurfaceCell>& surface) {
  const lbm::Block& b = g.block;
  const std::size_t N = b.padded_cells();
  const double dx = g.units.dx, to_lattice = g.units.velocity_scale();
  const double V = solid_fraction(psi, 1.0);
  if (V <= 0) return;
  const Vec3 c = g.cell_centre(x, y, z);
  const std::size_t k = b.index(x, y, z);
  if (field.volume[k] == 0) cells.push_back(k);
  field.volume[k] = std::max(field.volume[k], V);
  if (psi >= outside) return;
  field.fraction[k] = 1;
  const Vec3 us = body.velocity_at(c) * to_lattice;
  for (int a = 0; a < 3; ++a) field.velocity[a * N + k] = us[a];
  if (psi <= -2) return;
  // Outward normal: the signed distance's gradient (by default central differences over a quarter cell).
  Vec3 nrm = normal.squaredNorm() > 0 ? normal : body.surface_normal(c, 0.25 * dx);
  if (nrm.norm() == 0) return;
  nrm.normalize();
  lbm::SolidSurfaceCell s;
  s.cell = k;
  s.distance = 2.0 - psi;
  s.cos_theta = std::cos(body.contact_angle());
  s.depth = -psi;
  const Vec3 uw = body.velocity_at(c - psi * dx * nrm) * to_lattice;
  s.wall_velocity = {uw[0], uw[1], uw[2]};
  s.normal = {nrm[0], nrm[1], nrm[2]};
  trilinear_stencil(g, c + s.distance * dx * nrm, s.source, s.weight);
  surface.push_back(s);
}

}  // namespace

void map_body(const ImmersedBody& body, const Grid& g, lbm::SolidField& field, double forced_outside) {
  const lbm::Block& b = g.block;
  const std::size_t N = b.padded_cells();
  if (field.fraction.size() != N) field.resize(N, field.sets_pressure);
  const Aabb w = body.world_bounds();
  const double dx = g.units.dx;
  const int n[3] = {b.nx, b.ny, b.nz};
  int lo[3], hi[3];
  for (int a = 0; a < 3; ++a) {  // the box plus 3 cells (the surface band reaches 2 cells in)
    lo[a] = std::max(0, int(std::floor((w.lo[a] - g.origin[a]) / dx - 0.5)) - 3);
    hi[a] = std::min(n[a] - 1, int(std::ceil((w.hi[a] - g.origin[a]) / dx - 0.5)) + 3);
  }
  const std::size_t first_surface = field.surface.size();
  // Bricks of 4^3 cells: the signed distance is a distance (1-Lipschitz), so a brick whose centre
  // lies more than its half-diagonal plus a cell outside the body holds no covered or forced cell
  // (V > 0 needs psi < 1/2, the forcing psi < forced_outside < 1), and one that far inside the
  // surface band (psi <= -2) holds only cells with B = V = 1; only the bricks in between are queried
  // cell by cell.
  constexpr int kBrick = 4;
  // A cell lies within sqrt(3) (kBrick - 1) / 2 cells of its brick's centre; the exact distance is
  // needed within 2 cells (the surface band) and 1/2 (the volume fraction).
  const double far = std::sqrt(3.0) * (kBrick - 1) / 2 + 0.1;
  const double to_lattice = g.units.velocity_scale();
  std::vector<std::array<int, 3>> bricks;
  for (int z0 = lo[2]; z0 <= hi[2]; z0 += kBrick)
    for (int y0 = lo[1]; y0 <= hi[1]; y0 += kBrick)
      for (int x0 = lo[0]; x0 <= hi[0]; x0 += kBrick) bricks.push_back({x0, y0, z0});
  // Each thread collects its new cells; the lists are sorted below, so the map does not depend on
  // the number of threads.
#pragma omp parallel
  {
    std::vector<std::size_t> cells;
    std::vector<lbm::SolidSurfaceCell> surface;
#pragma omp for schedule(dynamic, 4)
    for (std::size_t i = 0; i < bricks.size(); ++i) {
      const int x0 = bricks[i][0], y0 = bricks[i][1], z0 = bricks[i][2];
      const int x1 = std::min(x0 + kBrick - 1, hi[0]), y1 = std::min(y0 + kBrick - 1, hi[1]), z1 = std::min(z0 + kBrick - 1, hi[2]);
      const Vec3 centre = g.origin + dx * Vec3(0.5 * (x0 + x1) + 0.5, 0.5 * (y0 + y1) + 0.5, 0.5 * (z0 + z1) + 0.5);
      const double reach = 0.5 * std::sqrt(double((x1 - x0) * (x1 - x0) + (y1 - y0) * (y1 - y0) + (z1 - z0) * (z1 - z0))) + 1.0;
      const double psi_c = body.signed_distance(centre) / dx;  // cells
      if (psi_c - reach >= std::max(0.5, forced_outside)) continue;
      const bool interior = psi_c + reach <= -2;
      auto fill = [&](int x, int y, int z) {  // a cell at least 2 cells inside: B = V = 1
        const std::size_t k = b.index(x, y, z);
        if (field.volume[k] == 0) cells.push_back(k);
        field.volume[k] = std::max(field.volume[k], 1.0);
        field.fraction[k] = 1;
        const Vec3 us = body.velocity_at(g.cell_centre(x, y, z)) * to_lattice;
        for (int a = 0; a < 3; ++a) field.velocity[a * N + k] = us[a];
      };
      if (interior) {
        for (int z = z0; z <= z1; ++z)
          for (int y = y0; y <= y1; ++y)
            for (int x = x0; x <= x1; ++x) fill(x, y, z);
        continue;
      }
      // Sub-bricks of 2^3 cells, whose cells lie within `half` of their centre: one whose centre lies
      // `outer` or farther outside holds no cell with psi < max(1/2, forced_outside); one `inner` or
      // farther inside only cells with psi <= -2. Beyond `bound` of the surface, where the bounded
      // query finds nothing, the sub-brick has the sign of the brick's centre (within `far` of it).
      const double half = std::sqrt(3.0) / 2, outer = std::max(0.5, forced_outside) + half, inner = 2 + half;
      const double bound = std::max(outer, inner) + 0.01;
      for (int sz = z0; sz <= z1; sz += 2)
        for (int sy = y0; sy <= y1; sy += 2)
          for (int sx = x0; sx <= x1; sx += 2) {
            const int ex = std::min(sx + 1, x1), ey = std::min(sy + 1, y1), ez = std::min(sz + 1, z1);
            const Vec3 sc = g.origin + dx * Vec3(0.5 * (sx + ex) + 0.5, 0.5 * (sy + ey) + 0.5, 0.5 * (sz + ez) + 0.5);
            const auto ds = body.signed_distance_within(sc, bound * dx);
            const double psi_s = ds ? *ds / dx : (psi_c > 0 ? bound : -bound);
            if (psi_s >= outer) continue;
            for (int z = sz; z <= ez; ++z)
              for (int y = sy; y <= ey; ++y)
                for (int x = sx; x <= ex; ++x) {
                  if (psi_s <= -inner) {
                    fill(x, y, z);
                    continue;
                  }
                  // Exact where the surface is within `far` of the cell; beyond, the cell has the sign of
                  // the brick's centre, which lies within `far` of it with no surface in between.
                  Vec3 normal;
                  const auto d = body.distance_and_normal_within(g.cell_centre(x, y, z), far * dx, normal);
                  if (d) {
                    map_cell(body, g, x, y, z, *d / dx, normal, forced_outside, field, cells, surface);
                    continue;
                  }
                  if (psi_c <= 0) fill(x, y, z);
                }
          }
    }
#pragma omp critical(leap_map_body)
    {
      field.cells.insert(field.cells.end(), cells.begin(), cells.end());
      field.surface.insert(field.surface.end(), surface.begin(), surface.end());
    }
  }
  std::sort(field.cells.begin(), field.cells.end());
  std::sort(field.surface.begin() + std::ptrdiff_t(first_surface), field.surface.end(),
            [](const lbm::SolidSurfaceCell& p, const lbm::SolidSurfaceCell& q) { return p.cell < q.cell; });
}

std::array<double, 3> probe_velocity(const lbm::SolidSurfaceCell& s, const std::vector<double>& u, std::size_t cells) {
  std::array<double, 3> up{0, 0, 0};
  for (int a = 0; a < 3; ++a)
    for (int i = 0; i < 8; ++i) up[std::size_t(a)] += s.weight[std::size_t(i)] * u[a * cells + s.source[std::size_t(i)]];
  return up;
}

std::array<double, 3> ghost_target(const lbm::SolidSurfaceCell& s, const std::array<double, 3>& up, bool free_slip) {
  std::array<double, 3> ug{0, 0, 0};
  double upn = 0, uwn = 0;
  for (int a = 0; a < 3; ++a) {
    const double uw = s.wall_velocity[std::size_t(a)];
    upn += up[std::size_t(a)] * s.normal[std::size_t(a)];
    uwn += uw * s.normal[std::size_t(a)];
    ug[std::size_t(a)] = uw - (up[std::size_t(a)] - uw) * 0.5 * s.depth;
  }
  if (free_slip) {  // the normal part extrapolated as above, the tangential part the probe's
    const double un = uwn - (upn - uwn) * 0.5 * s.depth;
    for (int a = 0; a < 3; ++a) {
      const double na = s.normal[std::size_t(a)];
      ug[std::size_t(a)] = up[std::size_t(a)] - upn * na + un * na;
    }
  }
  return ug;
}

namespace {
// The padded index n, or for a cell of the ghost layer the interior cell next to it (its mirror or
// copy at a free-slip or outflow face; p* is kept on interior cells only).
std::size_t interior(const lbm::Block& b, std::size_t n) {
  const std::array<long, 3> i = b.coordinates(n);
  return b.index(int(std::clamp(i[0], 0L, long(b.nx) - 1)), int(std::clamp(i[1], 0L, long(b.ny) - 1)),
                 int(std::clamp(i[2], 0L, long(b.nz) - 1)));
}
}  // namespace

ProbePressure probe_pressure(const lbm::SolidSurfaceCell& s, const FluidAccess& fluid, const lbm::Block& b,
                             const std::array<double, 3>& g_lat) {
  ProbePressure r;
  for (int a = 0; a < 3; ++a) r.gn += g_lat[std::size_t(a)] * s.normal[std::size_t(a)];
  for (int i = 0; i < 8; ++i) {
    const std::size_t k = interior(b, s.source[std::size_t(i)]);
    const double rk = fluid.density(k);
    r.P += s.weight[std::size_t(i)] * fluid.pstar(k) * rk;
    r.rho += s.weight[std::size_t(i)] * rk;
  }
  return r;
}

Coupling::Coupling(ImmersedBody& body, const Grid& grid, const CouplingOptions& options, FluidAccess& fluid)
    : body_(body), grid_(grid), options_(options) {
  for (int a = 0; a < 3; ++a)
    if (options_.mirror[std::size_t(a)]) mirror_factor_ *= 2;
  field_.resize(grid_.block.padded_cells(), options_.sets_pressure);
  body_.update();
  map(fluid);
  fluid.set_solid(&field_);
}

void Coupling::map(FluidAccess& fluid) {
  field_.clear();
  map_body(body_, grid_, field_, options_.forced_outside);
  fluid.set_solid_surface(field_.surface);
}

void Coupling::place(FluidAccess& fluid) {
  body_.update();
  map(fluid);
  ghost_targets(fluid);
  if (!have_previous_) {
    previous_ = inside_fluid(fluid);
    have_previous_ = true;
  }
}

// In one-fluid cases the ghost cells' pressure too (lbm/solid.hpp): P = p* rho from the same probe
// (p* of the interior cell next to a probe cell in the ghost layer), minus L rho g . n / c_s^2, as
// p* = P / rho of the ghost cell. The body's acceleration is left out of that gradient: with it (from
// the body's last two velocities) the free sphere of the FreeSphere test lost 2.6% of the system
// momentum in 200 steps (the test allows 2%). The deeper solid cells: P of the least-squares plane
// through the ghost cells' P, so that a cell that the moving surface turns into a ghost cell does not
// bring a pressure of its own.
void Coupling::ghost_targets(FluidAccess& fluid) {
  const std::size_t N = grid_.block.padded_cells();
  const auto& u = fluid.velocity();
  const bool pin = field_.sets_pressure;
  if (pin) fluid.prepare_read();
  const double inv_cs2 = 3.0;
  Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
  Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
  for (const lbm::SolidSurfaceCell& s : field_.surface) {
    const std::array<double, 3> ug = ghost_target(s, probe_velocity(s, u, N), options_.free_slip);
    for (int a = 0; a < 3; ++a) field_.velocity[a * N + s.cell] = ug[std::size_t(a)];
    if (!pin || options_.harmonic_pressure) continue;
    const ProbePressure pp = probe_pressure(s, fluid, grid_.block, options_.gravity_lattice);
    const double P = pp.P - s.distance * pp.gn * inv_cs2 * pp.rho;  // the hydrostatic gradient of the fluid at the probe
    field_.pressure[s.cell] = P;  // the fluid divides by its density (lbm/solid.hpp)
    field_.pressure_weight[s.cell] = 1;
    const Vec3 r = lattice_arm(s.cell);
    const Eigen::Vector4d e(1.0, r[0], r[1], r[2]);
    A += e * e.transpose();
    rhs += P * e;
  }
  if (!pin || field_.surface.empty()) return;
  if (options_.harmonic_pressure) {
    harmonic_inside_pressure(fluid);
    return;
  }
  const Eigen::Vector4d c = A.ldlt().solve(rhs);
  for (std::size_t n : field_.cells) {
    if (field_.fraction[n] == 0 || field_.pressure_weight[n] != 0) continue;
    const Vec3 r = lattice_arm(n);
    field_.pressure[n] = c[0] + c[1] * r[0] + c[2] * r[1] + c[3] * r[2];
    field_.pressure_weight[n] = 1;
  }
}

// Two-phase cases: every forced cell's P is the harmonic extension of the fluid's P = p* rho around
// the body (lbm::harmonic_fill), not the ghost cells' probe values and a plane through them. Why:
// across the water surface P is hydrostatic in the water and nearly constant in the air; a plane
// through both, or probe values that jump between neighbouring cells, put pressures on the air side
// of the inside that p* = P / rho turns into up to 833 times their size. A hydrostatic (linear) P is
// continued exactly.
void Coupling::harmonic_inside_pressure(FluidAccess& fluid) {
  std::vector<std::size_t> forced;
  for (std::size_t n : field_.cells)
    if (field_.fraction[n] != 0) forced.push_back(n);
  const lbm::Block& b = grid_.block;
  const std::array<std::ptrdiff_t, 3> o{1, b.offset({0, 1, 0}), b.offset({0, 0, 1})};
  lbm::harmonic_fill(forced, field_.fraction.data(), o, [&](std::size_t m) {
    const std::size_t k = interior(b, m);
    return fluid.pstar(k) * fluid.density(k);
  }, field_.pressure.data());
  for (std::size_t n : forced) field_.pressure_weight[n] = 1;
}

void Coupling::state(lbm::StateArchive& a, const std::vector<EventHit>& history) {
  a.array("inside_momentum", previous_.momentum.data(), 3);
  a.array("inside_angular", previous_.angular.data(), 3);
  a.array("inside_weight_moment_arm", previous_.weight_moment_arm.data(), 3);
  a.value("inside_mass", previous_.mass);
  std::vector<double> cells(previous_.cells.begin(), previous_.cells.end());  // exact below 2^53
  a.vector("inside_cells", cells);
  if (a.restoring()) previous_.cells.assign(cells.begin(), cells.end());
  a.vector("inside_forced_density", previous_.forced_density);
  a.vector("inside_j", previous_.j);
  a.vector("inside_arm_cross_j", previous_.arm_cross_j);
  a.flag("inside_known", have_previous_);
  a.array("applied_force", applied_.force.data(), 3);
  a.array("applied_torque", applied_.torque.data(), 3);
  body_.dynamics().state(a, history);
  body_.kinematics_state(a);
}

Vec3 Coupling::lattice_arm(std::size_t n) const {
  const auto [x, y, z] = grid_.block.coordinates(n);
  const Vec3 c = grid_.origin + grid_.units.dx * Vec3(x + 0.5, y + 0.5, z + 0.5);
  return (c - body_.dynamics().state().x) / grid_.units.dx;
}

InsideFluid Coupling::inside_fluid(FluidAccess& fluid) const {
  fluid.prepare_read();
  InsideFluid r;
  for (std::size_t n : field_.cells) {
    const double rho = fluid.density(n), forced = field_.fraction[n] * rho, m = field_.volume[n] * rho;
    const std::array<double, 3> j = fluid.population_momentum(n);
    const Vec3 un(j[0], j[1], j[2]), arm = lattice_arm(n), rj = arm.cross(un);
    r.momentum += forced * un;
    r.angular += forced * rj;
    r.weight_moment_arm += m * arm;
    r.mass += m;
    if (field_.fraction[n] == 0) continue;
    r.cells.push_back(n);
    r.forced_density.push_back(forced);
    for (int a = 0; a < 3; ++a) {
      r.j.push_back(un[a]);
      r.arm_cross_j.push_back(rj[a]);
    }
  }
  return r;
}

Vec3 Coupling::outside_fluid_momentum(FluidAccess& fluid) const {
  fluid.prepare_read();
  const lbm::Block& b = grid_.block;
  Vec3 P = Vec3::Zero();
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const std::size_t n = b.index(x, y, z);
        const std::array<double, 3> j = fluid.population_momentum(n);
        P += (1 - field_.fraction[n]) * fluid.density(n) * Vec3(j[0], j[1], j[2]);
      }
  return grid_.units.velocity_to_si(grid_.units.mass_to_si(1.0)) * P;
}

// M^{n+1} - M^n without the change of the inside's content (coupling.hpp): one merge of the two
// sorted cell lists, in cell order.
std::pair<Vec3, Vec3> inside_change(const InsideFluid& before, const InsideFluid& after) {
  const auto vec = [](const std::vector<double>& v, std::size_t k) { return Vec3(v[3 * k], v[3 * k + 1], v[3 * k + 2]); };
  Vec3 dP = Vec3::Zero(), dL = Vec3::Zero(), jP = Vec3::Zero(), jL = Vec3::Zero();
  double exchanged_density = 0, exchanged = 0;
  std::size_t a = 0, b = 0;
  const std::size_t na = after.cells.size(), nb = before.cells.size();
  while (a < na || b < nb) {
    if (b == nb || (a < na && after.cells[a] < before.cells[b])) {  // joins the map
      const double B = after.forced_density[a] > 0 ? 1.0 : 0.0;
      jP += B * vec(after.j, a);
      jL += B * vec(after.arm_cross_j, a);
      exchanged_density += after.forced_density[a];
      exchanged += B;
      ++a;
    } else if (a == na || before.cells[b] < after.cells[a]) {  // leaves it
      const double B = before.forced_density[b] > 0 ? 1.0 : 0.0;
      jP -= B * vec(before.j, b);
      jL -= B * vec(before.arm_cross_j, b);
      exchanged_density += before.forced_density[b];
      exchanged += B;
      ++b;
    } else {  // in both
      const double m = after.forced_density[a];
      dP += m * (vec(after.j, a) - vec(before.j, b));
      dL += m * (vec(after.arm_cross_j, a) - vec(before.arm_cross_j, b));
      ++a;
      ++b;
    }
  }
  const double rho_x = exchanged > 0 ? exchanged_density / exchanged : 0.0;
  return {dP + rho_x * jP, dL + rho_x * jL};
}

LatticeLoad Coupling::forcing_load(const InsideFluid& before, const InsideFluid& after) const {
  const std::size_t N = grid_.block.padded_cells();
  LatticeLoad L;
  for (std::size_t n : field_.cells) {
    const Vec3 f(field_.force[n], field_.force[N + n], field_.force[2 * N + n]);
    L.force -= f;
    L.torque -= lattice_arm(n).cross(f);
  }
  const auto& gl = options_.gravity_lattice;
  const Vec3 g(gl[0], gl[1], gl[2]);
  const auto [dP, dL] = options_.content_free ? inside_change(before, after)
                                              : std::pair<Vec3, Vec3>(after.momentum - before.momentum, after.angular - before.angular);
  L.force += dP - after.mass * g;
  L.torque += dL - after.weight_moment_arm.cross(g);
  return L;
}

// -sum p n dA over the outermost surface cells, p = p* rho c_s^2 at the probe less the hydrostatic
// head over the L - d cells to the surface; the torque about x_G with the arm to the surface point
// below the cell. The area per cell a is the same for all outer cells, from the divergence theorem,
// a sum (r . n) = 3 V over the surface (r from x_G; a symmetry plane through x_G adds nothing), V the
// body's volume on the grid (sum of the volume fractions). One cell face per cell would take a shell
// of one cell inside the surface for its area: 4 pi (R^2 - R + 1/3) against 4 pi R^2, 15% short for
// a sphere of 12.7 cells.
LatticeLoad Coupling::pressure_load(FluidAccess& fluid) const {
  fluid.prepare_read();
  double rn = 0, vol = 0;
  for (std::size_t n : field_.cells) vol += field_.volume[n];
  for (const lbm::SolidSurfaceCell& sc : field_.surface) {
    if (sc.depth > 1.0) continue;
    const Vec3 nrm(sc.normal[0], sc.normal[1], sc.normal[2]);
    rn += (lattice_arm(sc.cell) + sc.depth * nrm).dot(nrm);
  }
  const double area = rn > 0 ? 3.0 * vol / rn : 1.0;
  // The pressures less their mean over the outer cells: a uniform level adds nothing on a closed
  // surface, but the staircase's sum n dA is not zero (1.3% of the area for a sphere of R = 8
  // cells), and p* is the deviation from the hydrostatic start (zero at the top), so a deep body
  // carries a level of rho g depth. Measured before: a 1e-4 level (lattice) gave +3.7% of the
  // buoyancy, and the dolphin 4.5 m below the surface (44 kPa; 2 kN on 1.3% of its 3.9 m^2 against
  // its weight of 3.1 kN) slowed from 4 to 1.5 m/s within 0.6 s, where without gravity and surface
  // it kept 2.75 m/s.
  std::vector<double> pressure;
  double mean = 0;
  for (const lbm::SolidSurfaceCell& sc : field_.surface) {
    if (sc.depth > 1.0) continue;
    const ProbePressure pp = probe_pressure(sc, fluid, grid_.block, options_.gravity_lattice);
    pressure.push_back(pp.P / 3.0 - (sc.distance - sc.depth) * pp.gn * pp.rho);
    mean += pressure.back();
  }
  if (!pressure.empty()) mean /= double(pressure.size());
  LatticeLoad L;
  std::size_t k = 0;
  for (const lbm::SolidSurfaceCell& sc : field_.surface) {
    if (sc.depth > 1.0) continue;
    const double p = area * (pressure[k++] - mean);
    const Vec3 nrm(sc.normal[0], sc.normal[1], sc.normal[2]);
    L.force -= p * nrm;
    L.torque -= (lattice_arm(sc.cell) + sc.depth * nrm).cross(p * nrm);
  }
  return L;
}

// -sum (p - p_mean) n A over the body's own surface mesh (world frame), p at a probe 2 cells out
// along each triangle's normal at its centroid (trilinear) less the hydrostatic head to the
// centroid: exact for a linear pressure. Why the mesh and not the surface cells: the cells' common
// area samples a fin thinner than two cells unevenly on its two sides once it lies oblique to the
// grid; the dolphin held still in still water 4.5 m down at theta_z = 60 degrees felt (-1050, -917) N
// and -1594 N m from the cells (its weight 3095 N; at 0 degrees (-35, +60) N), and (1, 14) N and
// -2 N m from its mesh (dx = 0.1 m). The mesh's sum n A is zero, its areas and normals are exact,
// and each side of a fin has its own probes. On a symmetry plane through x_G the triangles are
// clipped to the grid's side, and a probe beyond the plane is mirrored back.
LatticeLoad Coupling::mesh_pressure_load(const TriangleMesh& surface, FluidAccess& fluid) const {
  fluid.prepare_read();
  const double dx = grid_.units.dx;
  const Vec3 xg = body_.dynamics().state().x;
  constexpr double probe_cells = 2.0;
  struct Element {
    Vec3 arm, normal, probe;
    double area, p;
  };
  std::vector<Element> elements;
  elements.reserve(surface.faces.size());
  const auto add = [&](const Vec3& a, const Vec3& bv, const Vec3& c) {
    const Vec3 cross = (bv - a).cross(c - a);
    const double twice = cross.norm();
    if (twice == 0) return;
    const Vec3 centroid = (a + bv + c) / 3.0, n = cross / twice;
    Vec3 probe = centroid + probe_cells * dx * n;
    for (int k = 0; k < 3; ++k)
      if (options_.mirror[std::size_t(k)] && probe[k] < xg[k]) probe[k] = 2 * xg[k] - probe[k];
    elements.push_back({(centroid - xg) / dx, n, probe, 0.5 * twice / (dx * dx), 0.0});
  };
  std::vector<Vec3> poly, next;
  for (const auto& f : surface.faces) {
    poly = {surface.vertices[std::size_t(f[0])], surface.vertices[std::size_t(f[1])], surface.vertices[std::size_t(f[2])]};
    for (int k = 0; k < 3 && !poly.empty(); ++k) {  // keep the part with x_k >= x_G,k (Sutherland-Hodgman)
      if (!options_.mirror[std::size_t(k)]) continue;
      next.clear();
      for (std::size_t i = 0; i < poly.size(); ++i) {
        const Vec3 &p0 = poly[i], &p1 = poly[(i + 1) % poly.size()];
        const double d0 = p0[k] - xg[k], d1 = p1[k] - xg[k];
        if (d0 >= 0) next.push_back(p0);
        if ((d0 >= 0) != (d1 >= 0)) next.push_back(p0 + (d0 / (d0 - d1)) * (p1 - p0));
      }
      poly.swap(next);
    }
    for (std::size_t i = 1; i + 1 < poly.size(); ++i) add(poly[0], poly[i], poly[i + 1]);
  }
  // Each element's probe on its own (reads only): in parallel; the sums below in element order.
  const long count = long(elements.size());
#pragma omp parallel for schedule(static) if (count > 2000)
  for (long t = 0; t < count; ++t) {
    Element& e = elements[std::size_t(t)];
    lbm::SolidSurfaceCell probe{};
    probe.normal = {e.normal[0], e.normal[1], e.normal[2]};
    trilinear_stencil(grid_, e.probe, probe.source, probe.weight);
    const ProbePressure pp = probe_pressure(probe, fluid, grid_.block, options_.gravity_lattice);
    e.p = pp.P / 3.0 - probe_cells * pp.gn * pp.rho;
  }
  double mean = 0, total = 0;
  for (const Element& e : elements) mean += e.area * e.p, total += e.area;
  if (total > 0) mean /= total;
  LatticeLoad L;
  for (const Element& e : elements) {
    const Vec3 f = -e.area * (e.p - mean) * e.normal;
    L.force += f;
    L.torque += e.arm.cross(f);
  }
  return L;
}

Loads Coupling::load(FluidAccess& fluid) {
  LatticeLoad L;
  if (options_.free_slip) {
    const std::optional<TriangleMesh> mesh = body_.world_surface();
    L = mesh ? mesh_pressure_load(*mesh, fluid) : pressure_load(fluid);
  } else {
    const InsideFluid after = inside_fluid(fluid);
    L = forcing_load(previous_, after);
    previous_ = after;
  }
  // Symmetry: a body whose centre lies on a free-slip face is one half of a symmetric body (one
  // quarter on an edge of two such faces), but its mass and inertia are the whole body's. The load
  // from the part on the grid is then mirrored: doubled per plane, with the components that the
  // mirror image cancels (the force normal to the plane, the torque in it) set to zero.
  Loads out;
  out.force = grid_.units.force_to_si(L.force) * mirror_factor_;
  out.torque = grid_.units.torque_to_si(L.torque) * mirror_factor_;
  for (int a = 0; a < 3; ++a)
    if (options_.mirror[std::size_t(a)]) {
      out.force[a] = 0;
      for (int o = 0; o < 3; ++o)
        if (o != a) out.torque[o] = 0;
    }
  return out;
}

std::vector<EventHit> Coupling::advance(const Loads& loads) {
  Loads applied = loads;
  if (options_.virtual_mass > 0) {
    const double c = options_.virtual_mass;
    applied.force = (loads.force + c * applied_.force) / (1 + c);
    applied.torque = (loads.torque + c * applied_.torque) / (1 + c);
  }
  applied_ = applied;
  return body_.dynamics().advance(grid_.units.dt, [&](double, const RigidBodyState&) { return applied; });
}

}  // namespace leap::body
