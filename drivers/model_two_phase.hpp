#pragma once
// Water and air behind drivers::Model; instantiated per lattice and precision in
// model_two_phase_<lattice>_<real>.cpp.
#include <algorithm>
#include <cmath>

#include <fmt/format.h>

#include "body/coupling.hpp"
#include "body_case.hpp"
#include "freesurface/two_phase.hpp"
#include "model.hpp"

namespace leap::drivers {

// The two-phase solver as the body coupling reads it (body/coupling.hpp).
template <class Solver>
class SolverAccess final : public body::FluidAccess {
 public:
  explicit SolverAccess(Solver& s) : s_(s) {}
  const std::vector<double>& velocity() const override { return s_.velocity(); }
  void prepare_read() override { s_.prepare_read(); }
  double density(std::size_t n) const override { return s_.density_at(n); }
  double pstar(std::size_t n) const override { return s_.pstar_at(n); }
  std::array<double, 3> population_momentum(std::size_t n) const override { return s_.population_momentum(n); }
  void set_solid_surface(const std::vector<lbm::SolidSurfaceCell>& cells) override { s_.phase().set_solid_ghosts(cells); }
  void set_solid(lbm::SolidField* field) override { s_.set_solid(field); }

 private:
  Solver& s_;
};

template <class Dh, class Dg, class T>
class TwoPhaseModel final : public Model {
 public:
  using Solver = freesurface::TwoPhase<Dh, Dg, T>;

  TwoPhaseModel(const CaseSpec& c, const Conversion& v)
      : solver_(block(c), lattice_faces(c, v.units), params(c, v)), fluid_(solver_) {
    const TwoPhaseSpec& tp = *c.two_phase;
    const Units& u = v.units;
    if (c.body) body_ = make_body(c);
    {  // the initial fields, freed before the body's solid field is allocated (peak memory)
      const int nx = c.cells[0], ny = c.cells[1], nz = c.cells[2];
      const std::size_t cells = std::size_t(nx) * ny * nz;
      std::vector<double> phi(cells), pstar(cells, 0.0), ux(cells), uy(cells), uz(cells);
      for (int z = 0; z < nz; ++z)
        for (int y = 0; y < ny; ++y)
          for (int x = 0; x < nx; ++x) {
            const std::size_t k = lbm::linear_index(x, y, z, nx, ny);
            const std::array<double, 3> pos{c.origin[0] + (x + 0.5) * c.dx, c.origin[1] + (y + 0.5) * c.dx,
                                            c.origin[2] + (z + 0.5) * c.dx};
            // Equilibrium profile phi = 1/2 + 1/2 tanh(2 d / W), d in cells (DESIGN 2).
            const double ph = 0.5 + 0.5 * std::tanh(2.0 * water_distance(tp, pos) / c.dx / tp.width);
            phi[k] = ph;
            ux[k] = u.velocity_to_lattice(ph * tp.velocity_heavy[0] + (1 - ph) * tp.velocity_light[0]);
            uy[k] = u.velocity_to_lattice(ph * tp.velocity_heavy[1] + (1 - ph) * tp.velocity_light[1]);
            uz[k] = u.velocity_to_lattice(ph * tp.velocity_heavy[2] + (1 - ph) * tp.velocity_light[2]);
          }
      hydrostatic_pressure(c, v, phi, pstar);
      if (c.body) body_initial_velocity(c, u, *body_, ux, uy, uz);
      solver_.initialize(phi, ux, uy, uz, pstar);
    }
    if (c.body) {
      coupling_ = std::make_unique<body::Coupling>(*body_, body_grid(c, u), coupling_options(c, u), fluid_);
      output_ = std::make_unique<BodyOutput>(*c.body, std::hypot(c.acceleration[0], c.acceleration[1], c.acceleration[2]));
    }
    one_fluid_ = tp.one_fluid;
    periodic_ = std::all_of(c.faces.begin(), c.faces.end(), [](const auto& f) { return f.type == lbm::FaceType::periodic; });
    for (std::size_t a = 0; a < 3; ++a) periodic_axes_[a] = c.faces[2 * a].type == lbm::FaceType::periodic;
    const bool gravity = c.acceleration[0] != 0 || c.acceleration[1] != 0 || c.acceleration[2] != 0;
    const bool capillary = tp.capillary_start && tp.surface_tension > 0;
    balanced_forces_ = capillary && gravity ? "F_s + rho g" : capillary ? "F_s (surface tension)" : "rho g (gravity)";
  }

  // One time step of water and air with an immersed body (DESIGN 5); the diagnostics (stage 6)
  // run on their own schedules in the run loop (run.cpp).
  void step() override {
    if (!coupling_) return solver_.step();
    coupling_->place(fluid_);                          // 1. body placement: shape at t^n, map, ghost targets, wetting cells
    solver_.phase_field_step();                        // 2. phase field: h collide-stream with u^n -> phi^{n+1}
    solver_.hydrodynamics_step();                      // 3. hydrodynamics with the body forcing: g collide-stream
    const body::Loads loads = coupling_->load(fluid_);  // 4. load: forcing reaction and internal fluid (or surface pressure)
    const auto hits = coupling_->advance(loads);       // 5. Newton-Euler over [t^n, t^n+1] (CVODE; events and their actions)
    output_->record(loads, hits, body_->dynamics().mass());
    output_->track(body_->dynamics().time(), coupling_->grid().units.dt, *coupling_, loads, hits);
    if (failure_.empty()) failure_ = body_outside_domain(*body_, coupling_->grid(), periodic_axes_);
  }
  void open_outputs(const std::filesystem::path& dir, std::optional<long> after) override {
    if (output_) output_->open(dir, after);
  }
  void write_series(long step, double time) override {
    if (!output_) return;
    body_->update();  // the shape at the dynamics' time, for the kinematics' columns (the next placement reuses it)
    output_->write_series(step, time, *coupling_);
    // In a periodic box, where it is conserved (without gravity): a pass over every cell.
    if (periodic_)
      if (const auto P = system_momentum()) output_->system_momentum(body::Vec3((*P)[0], (*P)[1], (*P)[2]));
  }
  std::string body_summary() const override { return output_ ? output_->summary(*coupling_) : ""; }
  std::string jump_summary() const override { return output_ ? output_->jump_summary() : ""; }
  std::optional<body::TriangleMesh> body_surface() override {
    if (!body_) return std::nullopt;
    body_->update();  // the shape at the dynamics' time (the next placement reuses it)
    return body_->world_surface();
  }
  std::optional<std::array<double, 3>> system_momentum() override {
    if (!coupling_) return std::nullopt;
    const body::Vec3 P = coupling_->outside_fluid_momentum(fluid_) + body_->dynamics().state().P + coupling_->held_impulse();
    return std::array<double, 3>{P[0], P[1], P[2]};
  }
  std::optional<BodyReference> body_reference() const override {
    if (!coupling_) return std::nullopt;
    BodyReference r;
    const auto x = body_->dynamics().state().x;
    r.position = {x[0], x[1], x[2]};
    for (std::size_t n : coupling_->field().cells) r.volume_cells += coupling_->field().volume[n];
    if (const auto* e = output_->first_event()) {
      r.event = true;
      r.event_time = e->time;
      r.event_level = output_->first_event_spec().level;
      r.event_axis = output_->first_event_spec().axis;
    }
    return r;
  }
  std::string failure() const override { return failure_; }

  void fields(lbm::FlowField& out) override {
    const lbm::Block& b = solver_.block();
    out.resize(b.nx, b.ny, b.nz);
    out.phi.assign(out.rho.size(), 0.0);
    const auto& phi = solver_.phase().phi();
    const auto& u = solver_.velocity();
    solver_.prepare_read();  // the pressure cell by cell (no field-sized copy)
    const std::size_t cells = b.padded_cells();
    const auto& prm = solver_.params();
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t n = b.index(x, y, z), k = out.index(x, y, z);
          out.phi[k] = phi[n];
          out.rho[k] = prm.density(phi[n]);
          out.ux[k] = u[n];
          out.uy[k] = u[cells + n];
          out.uz[k] = u[2 * cells + n];
          out.p[k] = solver_.pressure_at(n);
        }
    if (coupling_) {
      out.solid.assign(out.rho.size(), 0.0);
      const auto& vol = coupling_->field().volume;
      for (int z = 0; z < b.nz; ++z)
        for (int y = 0; y < b.ny; ++y)
          for (int x = 0; x < b.nx; ++x) out.solid[out.index(x, y, z)] = vol[b.index(x, y, z)];
    }
  }

  std::size_t cells() const override { return solver_.block().interior_cells(); }
  // With a body also its dynamics, the inside fluid and its outputs' sums and events (the events
  // first: a restore runs their actions again).
  void state(lbm::StateArchive& a) override {
    solver_.state(a);
    if (!coupling_) return;
    output_->state(a);
    coupling_->state(a, output_->events());
    a.text("failure", failure_);
  }
  void enable_pass_times() override { solver_.enable_pass_times(); }
  std::vector<std::pair<std::string, double>> pass_seconds_per_step() const override {
    const auto* t = solver_.pass_times();
    if (!t || t->steps == 0) return {};
    const double n = double(t->steps);
    return {{"phase field collide-stream", t->phase_collide / n},
            {"phi update", t->phase_update / n},
            {"hydrodynamics collide-stream", t->hydrodynamics / n}};
  }
  std::string description() const override { return one_fluid_ ? "one-fluid (two-phase kernel, phi = 1)" : "two-phase"; }
  std::string start_note() const override {
    const auto& r = solver_.capillary_start();
    if (r.iterations == 0) return "";
    return fmt::format("pressure    start: grad p = {} in the least-squares sense weighted with 1/rho, "
                       "{} CG iterations, relative residual {:.1e}\n", balanced_forces_, r.iterations, r.relative_residual);
  }

 private:
  // Hydrostatic start: with gravity along one axis, p = 0 at the face gravity points away
  // from, and dp = g (rho_j + rho_{j+1}) / 2 per cell going down each column (trapezoidal rule);
  // p* = p / (rho c_s^2). Columns are independent, so it is exact for layered water and air.
  static void hydrostatic_pressure(const CaseSpec& c, const Conversion& v, const std::vector<double>& phi,
                                   std::vector<double>& pstar) {
    int axis = -1;
    for (int a = 0; a < 3; ++a)
      if (c.acceleration[a] != 0) axis = axis < 0 ? a : 3;
    if (axis < 0 || axis == 3) return;  // no gravity, or not along one axis: start from p* = 0
    const double g = v.units.acceleration_to_lattice(c.acceleration[axis]);
    const int n[3] = {c.cells[0], c.cells[1], c.cells[2]};
    const int len = n[axis], step = g < 0 ? -1 : 1, first = g < 0 ? len - 1 : 0;
    auto rho = [&](std::size_t k) { return freesurface::mixture_density(phi[k], 1.0, v.rho_light_lattice); };
    const int u0 = (axis + 1) % 3, u1 = (axis + 2) % 3;
    for (int i = 0; i < n[u0]; ++i)
      for (int j = 0; j < n[u1]; ++j) {
        double p = 0, prev_rho = 0;
        for (int s = 0; s < len; ++s) {
          int q[3];
          q[axis] = first + step * s;  // from the top face down, along gravity
          q[u0] = i;
          q[u1] = j;
          const std::size_t k = lbm::linear_index(q[0], q[1], q[2], n[0], n[1]);
          const double r = rho(k);
          p += std::abs(g) * (s == 0 ? 0.5 * r : 0.5 * (r + prev_rho));  // half a cell below the top face
          prev_rho = r;
          pstar[k] = p / (r * lbm::D3Q27::cs2);
        }
      }
  }

  static lbm::Block block(const CaseSpec& c) { return {c.cells[0], c.cells[1], c.cells[2]}; }
  static freesurface::TwoPhaseParams params(const CaseSpec& c, const Conversion& v) {
    const TwoPhaseSpec& tp = *c.two_phase;
    freesurface::TwoPhaseParams p;
    p.rho_heavy = 1.0;
    p.rho_light = v.rho_light_lattice;
    p.nu_heavy = v.nu_lattice;
    p.nu_light = v.nu_light_lattice;
    p.sigma = v.sigma_lattice;
    p.phase.mobility = tp.mobility;
    p.phase.width = tp.width;
    for (int k = 0; k < 6; ++k) {
      p.phase.contact_angle[std::size_t(k)] = Units::degrees_to_radians(c.faces[k].contact_angle);
      p.phase.face_phase[std::size_t(k)] = c.faces[k].inflow_outflow ? c.faces[k].phase : 0.0;
    }
    p.les = tp.les_model == "vreman"        ? lbm::LesModel::vreman
            : tp.les_model == "smagorinsky" ? lbm::LesModel::smagorinsky
                                            : lbm::LesModel::none;
    p.les_constant = tp.les_constant;
    p.capillary_start = tp.capillary_start;
    p.transport_phase = !tp.one_fluid;
    p.body_density_from_outside = c.body && c.body->inside == "outside";
    p.omega_bulk = c.bulk_rate;
    for (int a = 0; a < 3; ++a) {
      p.gravity[a] = v.units.acceleration_to_lattice(c.acceleration[a]);
      p.force_density[a] = v.force_density_lattice[a];
    }
    p.viscosity = tp.viscosity_interpolation == "linear_nu"   ? freesurface::ViscosityInterpolation::linear_nu
                  : tp.viscosity_interpolation == "linear_mu" ? freesurface::ViscosityInterpolation::linear_mu
                                                              : freesurface::ViscosityInterpolation::harmonic_mu;
    return p;
  }

  Solver solver_;
  SolverAccess<Solver> fluid_;
  std::unique_ptr<body::ImmersedBody> body_;
  std::unique_ptr<body::Coupling> coupling_;
  bool periodic_ = false;  // every face periodic
  std::array<bool, 3> periodic_axes_{false, false, false};
  std::unique_ptr<BodyOutput> output_;
  std::string failure_;
  bool one_fluid_ = false;
  std::string balanced_forces_;  // what the start pressure balances (start_note)
};

}  // namespace leap::drivers
