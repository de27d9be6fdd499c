#pragma once
// One immersed body coupled to the two-phase solver (DESIGN 4 and 5):
//   stage 1 (before the fluid step): map the body at t^n onto the grid (forcing weight, target
//     velocity with the ghost-cell extrapolation, the wetting cells of the phase field);
//   stage 3: the hydrodynamic step forces the fluid towards u_s and stores rho a_b per cell;
//   stage 4: the fluid momentum inside the body, M = sum B rho j over the forced cells (B = 1), j the
//     first moment of the populations (what the next collision starts from), and the hydrodynamic
//     load on the body, with the internal-fluid terms of Kempe & Froehlich
//     (2012, J. Comput. Phys. 231, 3663, eq. 18-19),
//       F_h = -sum rho a_b + (M^{n+1} - M^n) / dt - (sum V rho) g,
//     V the solid volume fraction (lbm/solid.hpp: 1/2 - psi, so that the buoyancy is that of the
//     body's own volume, not of its staircase),
//     the sum of the forcing's reaction, the rate of change of the momentum of the fluid inside
//     the body, and minus the weight of that fluid (gravity acts on it in the fluid step, the
//     body's own weight is added by the rigid-body equations); the torque about x_G likewise with
//     r x. M^{n+1} is over this step's map and M^n over the last step's (the map before the body
//     moved), so that the difference also holds the momentum of the cells the moving body swept
//     (the surface term of the Reynolds transport theorem for the moving volume): the sum over
//     steps telescopes, and body plus outside fluid conserve momentum. (With both over the same
//     map, a free sphere in a periodic box gained 3 % momentum in 200 steps: measured.) The sums run
//     in increasing cell order (thread-independent). Then CVODE advances the body over the step
//     with the load held constant.
// With j (not the half-force velocity u = j + a / 2) in M, the momentum of the fluid outside the
// body plus the body's is conserved exactly where the fluid density is uniform: streaming conserves
// momentum, so sum over all cells of rho (j^{n+1} - j^n) = sum rho a_b, of which the inside takes
// M^{n+1} - M^n. Measured with u in M instead: a sphere of density 1.14 launched through still water
// lost 49 % of its speed in the first step (half the internal fluid's momentum went missing).
// M takes the forcing's own weights (B, not V): a cell the moving body newly covers receives the
// forcing rho (u_s - u) once, and M^{n+1} - M^n must count all of it. Measured with V in M: a
// sphere entering water at 2.17 m/s was braked about four times too hard (each newly covered cell
// left half its forcing impulse uncounted, a drag of order rho U^2 A).
// A free-slip body ([body] wall = "free_slip"; docs/bodies.md, "A free-slip body"): the ghost cells
// take the body's velocity only for the normal component (extrapolated as above) and their probe's
// tangential velocity, so the fluid slides along the surface (the no-slip ghost cells would make a
// boundary layer of one to two cells where the physical one is thinner than a cell). Its load is
// then the surface pressure alone, F_h = -sum p n dA over the outermost layer of surface cells
// (0 < depth <= 1 cell, each with the same area dA, set so that sum (r . n) dA = 3 V), p the pressure at the cell's probe less the hydrostatic head from the probe
// to the surface: no friction, as the free-slip surface takes none, and no internal-fluid terms
// (the buoyancy is in the pressure). Why not the forcing's reaction: with the slip targets the
// fluid in the surface band moves with the outside flow, and the band's exchange with the rigid
// interior came into the load; a sphere entering water at 2.17 m/s then slowed to 0.62 m/s within
// 6 ms, 0.46 m/s with the internal fluid taken as rigid (measured, D = 12.7 cells).
// A body centred on symmetry planes (free-slip faces) gets the load of its mirror images too.
// Outputs: body.csv (position, quaternion, Tait-Bryan angles, velocity, angular velocity,
// and the hydrodynamic force and torque averaged over the steps since the last row, at each series
// output) and events.csv (each root-function event
// with its time and state, flushed when it happens).
#include <algorithm>
#include <array>
#include <cmath>
#include <fstream>
#include <memory>
#include <string>
#include <vector>

#include <fmt/format.h>

#include "body/immersed_body.hpp"
#include "case_spec.hpp"
#include "output.hpp"
#include "units.hpp"

namespace leap::drivers {

template <class Solver>
class BodyCoupling {
 public:
  BodyCoupling(const CaseSpec& c, const Conversion& v, Solver& solver)
      : solver_(solver), units_(v.units) {
    const BodySpec& b = *c.body;
    grid_.block = solver.block();
    grid_.origin = body::Vec3(c.origin[0], c.origin[1], c.origin[2]);
    grid_.dx = v.units.dx;
    grid_.dt = v.units.dt;
    gravity_si_ = body::Vec3(c.acceleration[0], c.acceleration[1], c.acceleration[2]);
    for (int a = 0; a < 3; ++a) g_lat_[a] = v.units.acceleration_to_lattice(c.acceleration[a]);
    body::RigidBodyState s;
    s.x = body::Vec3(b.position[0], b.position[1], b.position[2]);
    s.q = Eigen::Quaterniond(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]).normalized();
    const body::MassProperties mp = b.shape->mass_properties();
    const double m = b.density * mp.volume;
    const Eigen::Matrix3d R = s.q.toRotationMatrix();
    s.P = m * body::Vec3(b.velocity[0], b.velocity[1], b.velocity[2]);
    s.L = R * (b.density * mp.inertia) * R.transpose() * body::Vec3(b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]);
    body_ = std::make_unique<body::ImmersedBody>(b.shape, b.density, b.contact_angle * M_PI / 180.0, s, 0.0, gravity_si_);
    auto dof = [](const std::string& d) {
      return d == "fixed" ? body::Dof::fixed : d == "prescribed" ? body::Dof::prescribed : body::Dof::free;
    };
    for (int a = 0; a < 3; ++a) {
      const double vel = b.velocity[a], om = b.angular_velocity[a];
      body_->dynamics().set_translation(a, dof(b.translation[a]), [vel](double) { return vel; });
      body_->dynamics().set_rotation(a, dof(b.rotation[a]), [om](double) { return om; });
    }
    for (const BodyEventSpec& e : b.events) body_->dynamics().add_event({e.name, e.axis, e.level, e.direction});
    if (!b.events.empty()) first_event_ = b.events.front();
    // Symmetry: a body whose centre lies on a free-slip face is one half of a symmetric body (one
    // quarter on an edge of two such faces), but its mass and inertia are the whole body's. The load
    // from the part on the grid is then mirrored: doubled per plane, with the components that the
    // mirror image cancels (the force normal to the plane, the torque in it) set to zero.
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        const double plane = c.origin[a] + side * c.cells[a] * c.dx;
        if (c.faces[2 * a + side].type == lbm::FaceType::free_slip && std::abs(b.position[a] - plane) < 1e-9 * c.dx) {
          mirror_factor_ *= 2;
          mirror_[a] = true;
        }
      }
    const std::size_t N = grid_.block.padded_cells();
    field_.resize(N);
    field_.sets_pressure = c.two_phase && c.two_phase->one_fluid;  // lbm/solid.hpp: one-fluid cases only
    free_slip_ = b.wall == "free_slip";
    map();
    solver_.set_solid(&field_);
  }

  // The initial fluid velocity inside the body is the body's (blended by B over the surface cells),
  // so that the internal fluid does not start as extra mass to be accelerated. ux, uy, uz: interior
  // cells, x fastest, lattice units.
  static void initial_velocity(const CaseSpec& c, const Units& u, std::vector<double>& ux, std::vector<double>& uy,
                               std::vector<double>& uz) {
    const BodySpec& b = *c.body;
    const body::MassProperties mp = b.shape->mass_properties();
    const Eigen::Quaterniond q = Eigen::Quaterniond(b.orientation[0], b.orientation[1], b.orientation[2], b.orientation[3]).normalized();
    const body::Vec3 xg(b.position[0], b.position[1], b.position[2]), V(b.velocity[0], b.velocity[1], b.velocity[2]);
    const body::Vec3 W(b.angular_velocity[0], b.angular_velocity[1], b.angular_velocity[2]);
    for (int z = 0; z < c.cells[2]; ++z)
      for (int y = 0; y < c.cells[1]; ++y)
        for (int x = 0; x < c.cells[0]; ++x) {
          const body::Vec3 p(c.origin[0] + (x + 0.5) * c.dx, c.origin[1] + (y + 0.5) * c.dx, c.origin[2] + (z + 0.5) * c.dx);
          const double B = body::solid_fraction(b.shape->signed_distance(q.conjugate() * (p - xg) + mp.centroid), c.dx);
          if (B <= 0) continue;
          const body::Vec3 us = V + W.cross(p - xg);
          const std::size_t k = (std::size_t(z) * std::size_t(c.cells[1]) + std::size_t(y)) * std::size_t(c.cells[0]) + std::size_t(x);
          ux[k] = (1 - B) * ux[k] + B * u.velocity_to_lattice(us[0]);
          uy[k] = (1 - B) * uy[k] + B * u.velocity_to_lattice(us[1]);
          uz[k] = (1 - B) * uz[k] + B * u.velocity_to_lattice(us[2]);
        }
  }

  const body::ImmersedBody& body() const { return *body_; }
  const lbm::SolidField& field() const { return field_; }

  // Stage 1: the body at t^n on the grid (and, before the first step, the fluid momentum inside it).
  void before_step() {
    map();
    ghost_targets();
    if (!have_previous_) {
      previous_ = inside_momentum();
      have_previous_ = true;
    }
  }

  // Stage 4: the load from the step just taken, then the body over [t^n, t^n + dt].
  void after_step() {
    body::Vec3 F = body::Vec3::Zero(), T = body::Vec3::Zero();
    if (free_slip_) {
      pressure_load(F, T);
    } else {
      const std::size_t N = grid_.block.padded_cells();
      const Inside after = inside_momentum();
      for (std::size_t n : field_.cells) {
        const body::Vec3 f(field_.force[n], field_.force[N + n], field_.force[2 * N + n]);
        F -= f;
        T -= lattice_arm(n).cross(f);
      }
      const body::Vec3 g(g_lat_[0], g_lat_[1], g_lat_[2]);
      F += after.momentum - previous_.momentum - after.mass * g;
      T += after.angular - previous_.angular - after.weight_moment_arm.cross(g);
      previous_ = after;
    }
    const double fs = units_.rho0 * std::pow(units_.dx, 4) / (units_.dt * units_.dt);
    force_ = F * fs * mirror_factor_;
    torque_ = T * fs * units_.dx * mirror_factor_;
    for (int a = 0; a < 3; ++a)
      if (mirror_[a]) {
        force_[a] = 0;
        for (int o = 0; o < 3; ++o)
          if (o != a) torque_[o] = 0;
      }
    force_sum_ += force_;
    torque_sum_ += torque_;
    ++load_steps_;
    const body::Loads loads{force_, torque_};
    const auto hits = body_->dynamics().advance(units_.dt, [&](double, const body::RigidBodyState&) { return loads; });
    for (const auto& h : hits) {
      events_.push_back(h);
      if (events_file_) {
        events_file_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n", h.name, h.time, h.state.x[0],
                                    h.state.x[1], h.state.x[2], h.state.P[0] / body_->dynamics().mass(),
                                    h.state.P[1] / body_->dynamics().mass(), h.state.P[2] / body_->dynamics().mass());
        events_file_.flush();
      }
    }
    check_inside_domain();
  }

  void open_outputs(const std::filesystem::path& dir) {
    series_.open(dir / "body.csv");
    series_ << "step,time_s,x_m,y_m,z_m,qw,qx,qy,qz,roll_deg,pitch_deg,yaw_deg,vx_m_s,vy_m_s,vz_m_s,wx_rad_s,wy_rad_s,"
               "wz_rad_s,fx_N,fy_N,fz_N,tx_N_m,ty_N_m,tz_N_m\n";
    events_file_.open(dir / "events.csv");
    events_file_ << "event,time_s,x_m,y_m,z_m,vx_m_s,vy_m_s,vz_m_s\n";
    events_file_.flush();
  }

  void write_series(long step, double t) {
    if (!series_) return;
    const auto& d = body_->dynamics();
    const auto& s = d.state();
    const body::Vec3 v = d.velocity(), w = d.angular_velocity();
    // Tait-Bryan angles x-y'-z'' (roll, pitch, yaw) of the body-to-world rotation.
    const body::Vec3 e = s.q.toRotationMatrix().eulerAngles(2, 1, 0) * (180.0 / M_PI);
    // The load of each row: its mean over the steps since the last row (none before the first step).
    const body::Vec3 F = load_steps_ ? body::Vec3(force_sum_ / double(load_steps_)) : force_;
    const body::Vec3 T = load_steps_ ? body::Vec3(torque_sum_ / double(load_steps_)) : torque_;
    force_sum_.setZero();
    torque_sum_.setZero();
    load_steps_ = 0;
    series_ << fmt::format("{},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.6g},{:.6g},{:.6g},{:.9g},{:.9g},{:.9g},"
                           "{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g},{:.9g}\n",
                           step, t, s.x[0], s.x[1], s.x[2], s.q.w(), s.q.x(), s.q.y(), s.q.z(), e[2], e[1], e[0], v[0], v[1],
                           v[2], w[0], w[1], w[2], F[0], F[1], F[2], T[0], T[1], T[2]);
    series_.flush();
  }

  std::string summary() const {
    const auto& d = body_->dynamics();
    const auto& s = d.state();
    const body::Vec3 v = d.velocity();
    JsonObject j;
    j.add("shape", body_->shape().describe())
        .add("mass_kg", d.mass())
        .add("volume_m3", body_->volume())
        .add("position_m", std::array<double, 3>{s.x[0], s.x[1], s.x[2]})
        .add("velocity_m_s", std::array<double, 3>{v[0], v[1], v[2]})
        .add("hydrodynamic_force_N", std::array<double, 3>{force_[0], force_[1], force_[2]})
        .add("covered_cells", long(field_.cells.size()))
        .add("symmetry_factor", mirror_factor_)
        .add("events", long(events_.size()));
    return j.str(2);
  }

  const std::string& failure() const { return failure_; }
  // The first event that happened (nullptr before), and the first event of the case file.
  const body::EventHit* first_event() const {
    for (const auto& e : events_)
      if (e.name == first_event_.name) return &e;
    return nullptr;
  }
  const BodyEventSpec& first_event_spec() const { return first_event_; }

 private:
  struct Inside {
    body::Vec3 momentum = body::Vec3::Zero(), angular = body::Vec3::Zero(), weight_moment_arm = body::Vec3::Zero();
    double mass = 0;
  };

  void map() {
    field_.clear();
    body_->map(grid_, field_);
    solver_.phase().set_solid_ghosts(field_.surface);
  }

  // Ghost cells (lbm/solid.hpp): u_g = u_w - (u_p - u_w) d / 2, linear through the wall velocity
  // u_w at the surface and the fluid velocity u_p at the probe 2 cells out (last step's u), d the
  // cell's depth below the surface.
  // In one-fluid cases, their pressure too (lbm/solid.hpp): P = p* rho from the same probe (p* of
  // the interior cell next to a probe cell in the ghost layer), minus L rho g . n / c_s^2, as
  // p* = P / rho of the ghost cell. The body's acceleration is left out of that gradient: with it
  // (from the body's last two velocities) the free sphere of the FreeSphere test lost 2.6% of the
  // system momentum in 200 steps (the test allows 2%; measured while the pressure was set in
  // two-phase cases too).
  void ghost_targets() {
    const std::size_t N = grid_.block.padded_cells();
    const auto& u = solver_.velocity();
    const bool pin = field_.sets_pressure;
    if (pin) solver_.prepare_read();
    const double inv_cs2 = 3.0;
    Eigen::Matrix4d A = Eigen::Matrix4d::Zero();
    Eigen::Vector4d rhs = Eigen::Vector4d::Zero();
    for (const lbm::SolidSurfaceCell& s : field_.surface) {
      double up[3], upn = 0, uwn = 0;
      for (int a = 0; a < 3; ++a) {
        up[a] = 0;
        for (int i = 0; i < 8; ++i) up[a] += s.weight[std::size_t(i)] * u[a * N + s.source[std::size_t(i)]];
        const double uw = s.wall_velocity[std::size_t(a)];
        upn += up[a] * s.normal[std::size_t(a)];
        uwn += uw * s.normal[std::size_t(a)];
        if (!free_slip_) field_.velocity[a * N + s.cell] = uw - (up[a] - uw) * 0.5 * s.depth;
      }
      if (free_slip_) {  // the normal part extrapolated as above, the tangential part the probe's
        const double un = uwn - (upn - uwn) * 0.5 * s.depth;
        for (int a = 0; a < 3; ++a) {
          const double na = s.normal[std::size_t(a)];
          field_.velocity[a * N + s.cell] = up[a] - upn * na + un * na;
        }
      }
      if (!pin) continue;
      const auto [gn, Pp, rho_p] = probe_pressure(s);
      const double P = Pp - s.distance * gn * inv_cs2 * rho_p;  // the hydrostatic gradient of the fluid at the probe
      field_.pressure[s.cell] = P / solver_.density_at(s.cell);
      field_.pressure_weight[s.cell] = 1;
      const body::Vec3 r = lattice_arm(s.cell);
      const Eigen::Vector4d e(1.0, r[0], r[1], r[2]);
      A += e * e.transpose();
      rhs += P * e;
    }
    // The deeper solid cells: P of the least-squares plane through the ghost cells' P, so that a
    // cell that the moving surface turns into a ghost cell does not bring a pressure of its own.
    if (!pin || field_.surface.empty()) return;
    const Eigen::Vector4d c = A.ldlt().solve(rhs);
    for (std::size_t n : field_.cells) {
      if (field_.fraction[n] == 0 || field_.pressure_weight[n] != 0) continue;
      const body::Vec3 r = lattice_arm(n);
      field_.pressure[n] = (c[0] + c[1] * r[0] + c[2] * r[1] + c[3] * r[2]) / solver_.density_at(n);
      field_.pressure_weight[n] = 1;
    }
  }

  // At a surface cell's probe (trilinear, p* of the interior cell next to a probe cell in the ghost
  // layer): g . n (lattice), P = p* rho (= p / c_s^2) and rho.
  std::array<double, 3> probe_pressure(const lbm::SolidSurfaceCell& s) const {
    double gn = 0, P = 0, rho_p = 0;
    for (int a = 0; a < 3; ++a) gn += g_lat_[a] * s.normal[std::size_t(a)];
    for (int i = 0; i < 8; ++i) {
      const std::size_t k = interior(s.source[std::size_t(i)]);
      const double rk = solver_.density_at(k);
      P += s.weight[std::size_t(i)] * solver_.pstar_at(k) * rk;
      rho_p += s.weight[std::size_t(i)] * rk;
    }
    return {gn, P, rho_p};
  }

  // The load on a free-slip body (see the header), added to F and T (zero on entry): -sum p n dA
  // over the outermost surface cells, p = p* rho c_s^2 at the probe less the hydrostatic head over the L - d cells to the surface; the
  // torque about x_G with the arm to the surface point below the cell. Lattice units.
  void pressure_load(body::Vec3& F, body::Vec3& T) {
    solver_.prepare_read();
    // The area per cell: a, the same for all outer cells, from the divergence theorem,
    // a sum (r . n) = 3 V over the surface (r from x_G; a symmetry plane through x_G adds nothing),
    // V the body's volume on the grid (sum of the volume fractions). One cell face per cell would
    // take a shell of one cell inside the surface for its area: 4 pi (R^2 - R + 1/3) against
    // 4 pi R^2, 15% short for a sphere of 12.7 cells.
    double rn = 0, vol = 0;
    for (std::size_t n : field_.cells) vol += field_.volume[n];
    for (const lbm::SolidSurfaceCell& sc : field_.surface) {
      if (sc.depth > 1.0) continue;
      const body::Vec3 nrm(sc.normal[0], sc.normal[1], sc.normal[2]);
      rn += (lattice_arm(sc.cell) + sc.depth * nrm).dot(nrm);
    }
    const double area = rn > 0 ? 3.0 * vol / rn : 1.0;
    for (const lbm::SolidSurfaceCell& sc : field_.surface) {
      if (sc.depth > 1.0) continue;
      const auto [gn, P, rho_p] = probe_pressure(sc);
      const double p = area * (P / 3.0 - (sc.distance - sc.depth) * gn * rho_p);
      const body::Vec3 nrm(sc.normal[0], sc.normal[1], sc.normal[2]);
      F -= p * nrm;
      T -= (lattice_arm(sc.cell) + sc.depth * nrm).cross(p * nrm);
    }
  }

  // The padded index n, or for a cell of the ghost layer the interior cell next to it (its mirror
  // or copy at a free-slip or outflow face; p* is kept on interior cells only).
  std::size_t interior(std::size_t n) const {
    const lbm::Block& b = grid_.block;
    const std::array<long, 3> i = coordinates(n);
    return b.index(int(std::clamp(i[0], 0L, long(b.nx) - 1)), int(std::clamp(i[1], 0L, long(b.ny) - 1)),
                   int(std::clamp(i[2], 0L, long(b.nz) - 1)));
  }

  std::array<long, 3> coordinates(std::size_t n) const {  // x, y, z of padded index n (-1 in the ghost layer)
    const long sx = long(grid_.block.sx()), sxy = long(grid_.block.sxy());
    return {long(n) % sx - 1, (long(n) % sxy) / sx - 1, long(n) / sxy - 1};
  }

  body::Vec3 lattice_arm(std::size_t n) const {  // r = x_cell - x_G in cells
    const auto [x, y, z] = coordinates(n);
    const body::Vec3 c = grid_.origin + grid_.dx * body::Vec3(x + 0.5, y + 0.5, z + 0.5);
    return (c - body_->dynamics().state().x) / grid_.dx;
  }

  Inside inside_momentum() {
    solver_.prepare_read();
    Inside r;
    for (std::size_t n : field_.cells) {
      const double rho = solver_.density_at(n), forced = field_.fraction[n] * rho, m = field_.volume[n] * rho;
      const std::array<double, 3> j = solver_.population_momentum(n);
      const body::Vec3 un(j[0], j[1], j[2]), arm = lattice_arm(n);
      r.momentum += forced * un;
      r.angular += forced * arm.cross(un);
      r.weight_moment_arm += m * arm;
      r.mass += m;
    }
    return r;
  }

  void check_inside_domain() {
    const body::Vec3 x = body_->dynamics().state().x;
    const lbm::Block& b = grid_.block;
    const int n[3] = {b.nx, b.ny, b.nz};
    for (int a = 0; a < 3; ++a)
      if (!std::isfinite(x[a]) || x[a] < grid_.origin[a] || x[a] > grid_.origin[a] + n[a] * grid_.dx)
        failure_ = fmt::format("the body's centre of mass left the domain at ({:.4g}, {:.4g}, {:.4g}) m", x[0], x[1], x[2]);
  }

  Solver& solver_;
  Units units_;
  body::Grid grid_;
  body::Vec3 gravity_si_;
  double g_lat_[3] = {0, 0, 0};
  std::unique_ptr<body::ImmersedBody> body_;
  lbm::SolidField field_;
  Inside previous_;  // M at the end of the last step, over that step's map
  bool have_previous_ = false;
  body::Vec3 force_ = body::Vec3::Zero(), torque_ = body::Vec3::Zero();  // SI, last step
  // Sums of the load over the steps since the last body.csv row. Why the mean and not the last
  // step's load: a moving body's load takes one-step kicks as cells join or leave its map, at the
  // period of one cell's travel, and a row every k steps samples only some phases of it. Measured
  // (sphere at Re 100, D = 8 cells, moving at lattice velocity 0.04 through fluid at rest, a row
  // every 10 steps): the rows' mean drag coefficient came out 2.87 (step-to-step spread 3.3),
  // while the mean over all steps was 1.36 (the same sphere fixed in a stream: 1.30).
  body::Vec3 force_sum_ = body::Vec3::Zero(), torque_sum_ = body::Vec3::Zero();
  long load_steps_ = 0;
  std::vector<body::EventHit> events_;
  std::ofstream series_, events_file_;
  std::string failure_;
  BodyEventSpec first_event_{};
  bool free_slip_ = false;  // [body] wall = "free_slip"
  double mirror_factor_ = 1;
  std::array<bool, 3> mirror_{false, false, false};
};

}  // namespace leap::drivers
