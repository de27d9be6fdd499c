#pragma once
// Water and air: the conservative Allen-Cahn phase field (allen_cahn.hpp) coupled to the
// velocity-based multiphase hydrodynamics (lbm/velocity_based.hpp). One time step, DESIGN 5:
//   1. phase field: h collide-stream with u^n -> phi^{n+1} (ghosts filled);
//   2. hydrodynamics: rho, mu_phi, grad(phi) from phi^{n+1}; forces with two iterations;
//      g collide-stream; u^{n+1} stored for the next phase-field step.
// Chemical potential (DESIGN 2): mu_phi = 4 beta phi (phi - 1)(phi - 1/2) - kappa lap(phi),
// beta = 12 sigma / W, kappa = 3 sigma W / 2; surface-tension force F_s = mu_phi grad(phi).
// phi is clamped to [0, 1] only where rho, nu and mu_phi are evaluated, never in transport.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <memory>
#include <utility>
#include <vector>

#include "allen_cahn.hpp"
#include "capillary_pressure.hpp"
#include "lbm/velocity_based.hpp"
#include "lbm/wall_floor.hpp"

namespace leap::freesurface {

// How the viscosity varies across the interface. harmonic_mu (1/mu = phi/mu+ + (1-phi)/mu-) keeps
// the shear stress of a layered flow continuous; linear_nu is the common LBM default; linear_mu
// interpolates the dynamic viscosity.
enum class ViscosityInterpolation { linear_nu, linear_mu, harmonic_mu };

// rho(phi) with phi clamped to [0, 1] (phi leaves [0, 1] by round-off of the transport only).
inline double mixture_density(double phi, double rho_heavy, double rho_light) {
  return rho_light + std::clamp(phi, 0.0, 1.0) * (rho_heavy - rho_light);
}

struct TwoPhaseParams {
  double rho_heavy = 1.0, rho_light = 1.0 / 833;  // lattice densities (phi = 1, phi = 0)
  double nu_heavy = 0.01, nu_light = 0.01;         // lattice kinematic viscosities
  double sigma = 0.0;                              // lattice surface tension
  PhaseFieldParams phase;
  std::array<double, 3> gravity{0, 0, 0};          // lattice acceleration
  std::array<double, 3> force_density{0, 0, 0};    // lattice uniform force per volume
  double omega_bulk = 1.0;
  ViscosityInterpolation viscosity = ViscosityInterpolation::harmonic_mu;
  lbm::LesModel les = lbm::LesModel::none;
  double les_constant = 0.07;  // Vreman c, or Smagorinsky C_s
  bool capillary_start = true;  // add the pressure that balances the initial surface-tension force
  bool transport_phase = true;  // false: phi stays as initialised (one fluid, phi = 1, with a body)
  // [body] inside = "outside": a body's forced cells take the harmonic extension of the fluid's phi
  // around it as their density's phase (TwoPhase::extend_density_into_body), not the phase their
  // populations carry.
  bool body_density_from_outside = false;
  // Least tau - 1/2 in the fluid cells next to a no-slip or moving wall (the floor of lbm/wall_floor.hpp).
  double wall_tau_floor = lbm::kWallTauFloor;

  double density(double phi) const { return mixture_density(phi, rho_heavy, rho_light); }
};

// Interface policy for lbm::VelocityBasedCollision: everything the hydrodynamics needs from phi.
// rho_flux = rho + lap(rho) / 4 (velocity_based.hpp) with the isotropic Laplacian of phi, floored
// at the light density (a lone heavy cell could give a negative value on D3Q27). The gradient of rho
// is the central one of the pressure and surface-tension forces. (An earlier version took
// rho grad(ln rho) in F_mu to offset the missing rho_flux; with rho_flux the plain difference is the
// consistent one.) The pressure force keeps (rho+ - rho-) grad(phi), the stencil of the
// surface-tension force, so that a static drop stays balanced.
// The viscosity interpolation is a run-time choice made by 0/1 weights, not a branch: one kernel per
// choice would triple the instantiations, and a three-way select in the kernel cost 2.9x in speed
// (it kept GCC from vectorising); all three are a few operations per cell next to the collision.
// With an immersed body (SeparateDensity) the density, its gradient and Laplacian and the viscosity
// come from phi_rho: phi, except that no surface cell of the body is denser than its probe's fluid
// (allen_cahn.hpp, phi_for_density); the chemical potential and the surface-tension force keep the
// wetting values (the contact angle acts through them). Why: p = p* rho c_s^2, and p* is continuous
// from the fluid into the forced solid cells, so the wetting value gives those cells a density of
// its own, and its gradient a pressure force on the fluid, 833 times stronger on air than on water.
// Next to a hydrophilic sphere (30 degrees) in air the wetting value reached phi = 0.13 (130 kg/m^3)
// beside air of 1.2 kg/m^3, and that force drove the air at the sphere's surface past the
// lattice-velocity guard (0.36) within 7 steps of touching the water (D = 25.4 cells, measured).
// The neutral value (the probe's phi) in every surface cell was tried too: the hydrophobic sphere
// then lost more speed in the impact and stalled in an open cavity (no pinch-off by 79 ms at
// D = 12.7 and 19.05 cells, where the wetting value gives 66.5 and 62.6 ms), so a hydrophobic body
// keeps its wetting values (measured; docs/bodies.md). Without a body, and in every step where no
// surface cell's wetting value exceeds its probe's phi (a hydrophobic or neutral body, a one-fluid
// case, a hydrophilic body in air), phi_rho is phi and the kernel is the one without the second
// stencil: the same numbers for a fifth less work in a body case (leap bench --models body).
template <bool SeparateDensity>
struct PhaseFieldInterfaceT {
  const double* phi;
  const double* phi_rho;  // SeparateDensity: the density's phase field; else unused (= phi)
  std::array<std::ptrdiff_t, 27> off;  // D3Q27 neighbour offsets on the padded block
  double rho_h, rho_l, nu_h, nu_l, beta, kappa;
  double w_lin, w_mu, w_harm;  // 1 for the chosen interpolation, 0 for the others (no branch in the kernel)

  // Gradient and isotropic Laplacian (2 / c_s^2 sum w_i (a_i - a)) of field a at cell n.
  [[gnu::always_inline]] inline void stencil(const double* a, std::size_t n, double (&g)[3], double& lap) const {
    using S = lbm::D3Q27;
    const double ac = a[n];
    g[0] = g[1] = g[2] = 0;
    lap = 0;
    lbm::static_for<27>([&](auto I) __attribute__((always_inline)) {
      constexpr int i = I;
      if constexpr (i > 0) {
        const double v = a[std::size_t(std::ptrdiff_t(n) + off[i])];
        lbm::accumulate_gradient<S, i>(g, v);
        lap += 6.0 * S::w[i] * (v - ac);
      }
    });
  }

  [[gnu::always_inline]] inline lbm::InterfaceCell operator()(std::size_t n) const {
    const double pc = phi[n];
    double g[3], lap;
    stencil(phi, n, g, lap);
    double pr = pc, gr[3] = {g[0], g[1], g[2]}, lapr = lap;
    if constexpr (SeparateDensity) {
      pr = phi_rho[n];
      stencil(phi_rho, n, gr, lapr);
    }
    const double p = 0.5 * (std::abs(pc) - std::abs(pc - 1.0) + 1.0);  // clamp to [0, 1] without branches (SIMD)
    const double q = SeparateDensity ? 0.5 * (std::abs(pr) - std::abs(pr - 1.0) + 1.0) : p;
    const double mu = 4.0 * beta * p * (p - 1.0) * (p - 0.5) - kappa * lap;
    lbm::InterfaceCell c;
    c.rho = rho_l + q * (rho_h - rho_l);
    c.rho_flux = std::max(c.rho + 0.25 * (rho_h - rho_l) * lapr, rho_l);
    const double nu_lin = nu_l + q * (nu_h - nu_l);
    const double nu_mu = (nu_l * rho_l + q * (nu_h * rho_h - nu_l * rho_l)) / c.rho;
    const double nu_harm = 1.0 / (c.rho * (q / (nu_h * rho_h) + (1.0 - q) / (nu_l * rho_l)));
    c.nu = w_lin * nu_lin + w_mu * nu_mu + w_harm * nu_harm;
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a) {
      c.grad_rho[a] = (rho_h - rho_l) * gr[a];
      c.force[a] = mu * g[a];
    }
    return c;
  }
};
using PhaseFieldInterface = PhaseFieldInterfaceT<false>;

// The surface tension an equilibrium interface carries on the lattice. Across a flat interface
// with the profile phi = 1/2 + 1/2 tanh(2 x / W), the Laplace jump of a drop is (D - 1)/R times
// kappa sum_j g_j^2, g the central difference of phi; in the continuum kappa int phi'^2 = sigma,
// on the lattice the sum falls short: 0.939 sigma at W = 4, 0.960 at W = 5, 0.972 at W = 6
// (independent of where the interface sits within a cell to 1e-6). Measured with the force
// mu_phi grad(phi) of an initial drop at R = 32, W = 4: Delta p 6.0% below 2 sigma / R, and a
// static drop at density ratio 1 settled 6.4% below. Dividing beta and kappa by this factor gives
// the equilibrium interface its physical sigma; the profile (beta / kappa) is unchanged.
inline double lattice_surface_tension_factor(double width) {
  double s = 0;
  for (int j = -200; j <= 200; ++j) {
    const double g = 0.25 * (std::tanh(2.0 * (j + 1) / width) - std::tanh(2.0 * (j - 1) / width));
    s += g * g;
  }
  return 1.5 * width * s;
}

template <class Dh, class Dg, class T>
class TwoPhase {
 public:
  TwoPhase(const lbm::Block& b, const lbm::Faces& faces, const TwoPhaseParams& p)
      : block_(b), params_(p), phase_(b, faces, p.phase), g_(b),
        links_(lbm::make_boundary_links<Dg>(b, faces)), u_(3 * b.padded_cells(), 0.0),
        u_next_(3 * b.padded_cells(), 0.0),
        velocity_ghosts_(make_velocity_ghosts(b, faces)), off27_(lbm::neighbour_offsets<lbm::D3Q27>(b)),
        sigma_factor_(lattice_surface_tension_factor(p.phase.width)) {
    for (int a = 0; a < 3; ++a) periodic_[std::size_t(a)] = faces[std::size_t(2 * a)].type == lbm::FaceType::periodic;
    const std::vector<std::uint8_t> mask = lbm::wall_cell_mask(b, faces);
    for (std::size_t n = 0; n < mask.size(); ++n)
      if (mask[n]) wall_cells_.push_back(n);
  }

  const lbm::Block& block() const { return block_; }
  const AllenCahn<Dh, T>& phase() const { return phase_; }
  const TwoPhaseParams& params() const { return params_; }
  const std::vector<double>& velocity() const { return u_; }  // padded, [a * cells + n]

  // phi, u (3 components) and p* on the interior cells, x fastest; g at equilibrium.
  // The start pressure (add_balancing_pressure): p* becomes the pressure that balances gravity
  // (with two densities) and, with capillary_start, the surface-tension force.
  void initialize(const std::vector<double>& phi, const std::vector<double>& ux, const std::vector<double>& uy,
                  const std::vector<double>& uz, const std::vector<double>& pstar_in) {
    phase_.initialize(phi);
    std::vector<double> pstar = pstar_in;
    const bool gravity = params_.rho_light != params_.rho_heavy &&
                         (params_.gravity[0] != 0 || params_.gravity[1] != 0 || params_.gravity[2] != 0);
    const bool capillary = params_.capillary_start && params_.sigma > 0;
    if (gravity || capillary) add_balancing_pressure(phi, pstar, capillary);
    const lbm::Block& b = block_;
    const std::size_t cells = b.padded_cells();
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t k = b.interior_index(x, y, z), n = b.index(x, y, z);
          const double v[3] = {ux[k], uy[k], uz[k]};
          const double usq = v[0] * v[0] + v[1] * v[1] + v[2] * v[2];
          for (int a = 0; a < 3; ++a) u_[a * cells + n] = v[a];
          for (int i = 0; i < Dg::Q; ++i) {
            const double cu = Dg::c[i][0] * v[0] + Dg::c[i][1] * v[1] + Dg::c[i][2] * v[2];
            g_.at(i, n) = T(pstar[k] * Dg::w[i] + Dg::w[i] * (3 * cu + 4.5 * cu * cu - 1.5 * usq));
          }
        }
    fill_velocity_ghosts();
  }

  void step() {
    phase_field_step();
    hydrodynamics_step();
  }
  // Stage 2 of DESIGN 5: h collide-stream with u^n -> phi^{n+1} (ghosts filled).
  void phase_field_step() {
    if (!params_.transport_phase) return;
    const auto t0 = Clock::now();
    phase_.collide_stream(u_);
    const auto t1 = Clock::now();
    phase_.update_phi();
    if (times_) {
      times_->phase_collide += seconds(t0, t1);
      times_->phase_update += seconds(t1, Clock::now());
    }
  }
  // Stage 3: rho, mu_phi, grad(phi) from phi^{n+1}; forces (with the body forcing); g collide-stream;
  // u^{n+1} for the next phase-field step.
  void hydrodynamics_step() {
    const auto t0 = Clock::now();
    switch (params_.les) {
      case lbm::LesModel::none: hydrodynamics<lbm::LesModel::none>(); break;
      case lbm::LesModel::vreman: hydrodynamics<lbm::LesModel::vreman>(); break;
      case lbm::LesModel::smagorinsky: hydrodynamics<lbm::LesModel::smagorinsky>(); break;
    }
    u_.swap(u_next_);
    // The ghost velocities feed the LES gradients and the probes of a body's ghost cells (a body on
    // a symmetry plane reads them; without this its probes there read 0). Always refilled: the
    // collide-stream sweep also collides x ghost cells and leaves their velocity meaningless.
    fill_velocity_ghosts();
    if (times_) {
      times_->hydrodynamics += seconds(t0, Clock::now());
      ++times_->steps;
    }
    ++steps_;
  }

  // Checkpoints (lbm/state.hpp): both lattices, phi, u^n and the kernel's second velocity array
  // (its ghost entries are read before they are written again), the step count, and with a body
  // the density's phase field.
  void state(lbm::StateArchive& a) {
    phase_.state(a);
    g_.state(a, "g");
    a.array("u", u_.data(), u_.size());
    a.array("u_next", u_next_.data(), u_next_.size());
    a.value("steps", steps_);
    if (!solid_) return;
    a.vector("phi_rho", phi_rho_);  // the density's phase field near a wetting body (read by the next placement)
    a.flag("separate_density", separate_density_);
  }

  // Wall time per pass, summed over the steps since enable_pass_times() (leap bench).
  struct PassTimes {
    double phase_collide = 0;  // h collide-stream (with the interface normal)
    double phase_update = 0;   // phi = sum h, its ghosts and wetting values
    double hydrodynamics = 0;  // g collide-stream (interface, LES, forces, body forcing), velocity ghosts
    long steps = 0;
  };
  void enable_pass_times() { times_ = std::make_unique<PassTimes>(); }
  const PassTimes* pass_times() const { return times_.get(); }

  // p* = sum g at the current time level on the padded block (interior cells set).
  std::vector<double> pressure_star() {
    lbm::prepare_incoming(g_, links_);
    std::vector<double> out(block_.padded_cells(), 0.0);
    const lbm::Block& b = block_;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t n = b.index(x, y, z);
          out[n] = pstar_at(n);
        }
    return out;
  }

  // The first moment j = sum c_i g_i of the populations at the current time level (the momentum
  // per unit density the next collision starts from, without its half force) at padded cell n.
  // Call prepare_read() once before a batch of reads.
  void prepare_read() {
    lbm::prepare_incoming(g_, links_);
    // density_at: after a step, that step's phi_rho (phi has not changed since); before the first, now.
    if (solid_ && steps_ == 0) update_density_phase();
  }
  // p* = sum g at padded cell n (after prepare_read()).
  double pstar_at(std::size_t n) const {
    double s = 0;
    for (int i = 0; i < Dg::Q; ++i) s += double(lbm::incoming(g_, i, n));
    return s;
  }
  std::array<double, 3> population_momentum(std::size_t n) const {
    std::array<double, 3> j{0, 0, 0};
    for (int i = 1; i < Dg::Q; ++i) {
      const double f = double(lbm::incoming(g_, i, n));
      for (int a = 0; a < 3; ++a) j[std::size_t(a)] += Dg::c[i][a] * f;
    }
    return j;
  }

  // Pressure p = p* rho c_s^2 (lattice units) on the padded block.
  std::vector<double> pressure() {
    std::vector<double> p = pressure_star();
    const auto& phi = phase_.phi();
    for (std::size_t n = 0; n < p.size(); ++n) p[n] = pressure_from(p[n], phi[n]);
    return p;
  }
  // p = p* rho(phi) c_s^2 at padded cell n (after prepare_read()).
  double pressure_at(std::size_t n) const { return pressure_from(pstar_at(n), phase_.phi()[n]); }

  long steps_done() const { return steps_; }

  // Immersed bodies: the solid field the next steps force towards (nullptr: none). The owner fills
  // it before each step and reads the force density the step wrote into it.
  void set_solid(lbm::SolidField* s) { solid_ = s; }
  AllenCahn<Dh, T>& phase() { return phase_; }
  // Density of the mixture at padded cell n (phi clamped); with a body, that of the last
  // hydrodynamic step (phi_for_density, PhaseFieldInterfaceT).
  double density_at(std::size_t n) const {
    return params_.density(separate_density_ ? phi_rho_[n] : phase_.phi()[n]);
  }
  // The capillary start's solve (iterations 0 when there was none; its pressure field is not kept).
  const PoissonResult& capillary_start() const { return capillary_start_; }

 private:
  double pressure_from(double pstar, double phi) const { return pstar * (params_.density(phi) * Dg::cs2); }
  template <bool SeparateDensity = false>
  PhaseFieldInterfaceT<SeparateDensity> interface_policy() const {
    const TwoPhaseParams& p = params_;
    const double sigma = p.sigma / sigma_factor_;
    const double* phi = phase_.phi().data();
    return PhaseFieldInterfaceT<SeparateDensity>{phi, SeparateDensity ? phi_rho_.data() : phi, off27_,
                               p.rho_heavy, p.rho_light, p.nu_heavy, p.nu_light, 12.0 * sigma / p.phase.width, 1.5 * sigma * p.phase.width,
                               p.viscosity == ViscosityInterpolation::linear_nu ? 1.0 : 0.0,
                               p.viscosity == ViscosityInterpolation::linear_mu ? 1.0 : 0.0,
                               p.viscosity == ViscosityInterpolation::harmonic_mu ? 1.0 : 0.0};
  }

  // The start pressure: p = p_h + p_c with p_h the given (hydrostatic column) pressure and p_c the
  // correction that balances gravity, rho g, and with `capillary` the surface-tension force, in the
  // least squares weighted with 1/rho (capillary_pressure.hpp): where rho g is no gradient (a
  // bubble, a drop, a wavy surface) the residual acceleration is that of an incompressible start
  // from rest, not (rho_water / rho_air) g in the air as the column alone leaves it. The constant
  // makes the mean pressure over the light phase (phi < 1/2) zero (over all cells when there is
  // none): p* = p / (rho c_s^2) then stays small in the air (docs/two-phase.md).
  void add_balancing_pressure(const std::vector<double>& phi, std::vector<double>& pstar, bool capillary) {
    const lbm::Block& b = block_;
    const PhaseFieldInterface iface = interface_policy();
    const std::size_t N = b.interior_cells();
    std::array<std::vector<double>, 3> F{std::vector<double>(N), std::vector<double>(N), std::vector<double>(N)};
    std::vector<double> rho(N), p_h(N);
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t k = b.interior_index(x, y, z);
          const lbm::InterfaceCell c = iface(b.index(x, y, z));
          rho[k] = params_.density(phi[k]);
          p_h[k] = pstar[k] * rho[k] * Dg::cs2;
          for (int a = 0; a < 3; ++a) F[std::size_t(a)][k] = (capillary ? c.force[a] : 0.0) + rho[k] * params_.gravity[std::size_t(a)];
        }
    capillary_start_ = balancing_pressure({b.nx, b.ny, b.nz}, periodic_, std::move(F), 1e-10, 20000, &rho, &p_h);
    const std::vector<double>& pc = capillary_start_.p;
    double light = 0, count = 0, all = 0;
    for (std::size_t k = 0; k < N; ++k) {
      all += p_h[k] + pc[k];
      if (phi[k] < 0.5) {
        light += p_h[k] + pc[k];
        count += 1;
      }
    }
    const double shift = count > 0 ? light / count : all / double(N);
    for (std::size_t k = 0; k < N; ++k) pstar[k] = (p_h[k] + pc[k] - shift) / (rho[k] * Dg::cs2);
    std::vector<double>().swap(capillary_start_.p);  // only its iterations and residual are kept (8 B/cell less)
  }

  template <lbm::LesModel M>
  void hydrodynamics() {
    const TwoPhaseParams& p = params_;
    const PhaseFieldInterface iface = interface_policy();
    lbm::EddyViscosity<M> les{u_.data(), block_.padded_cells(), {}, p.les_constant};
    for (int a = 0; a < 3; ++a) {
      lbm::Vel e{0, 0, 0};
      e[a] = -1;
      les.off[2 * a] = block_.offset(e);
      e[a] = 1;
      les.off[2 * a + 1] = block_.offset(e);
    }
    if (solid_) {
      // The forcing kernel on the planes that hold the map's cells, the kernel without it elsewhere
      // (B = 0 there: the same numbers without the reads of the targets and the writes of the force).
      int z_lo = 0, z_hi = -1;
      if (!solid_->cells.empty()) {
        z_lo = int(block_.coordinates(solid_->cells.front())[2]);
        z_hi = int(block_.coordinates(solid_->cells.back())[2]);
      }
      const auto run = [&]<class I, class S>(const I& ifc, const S& df) {
        const lbm::VelocityBasedCollision<Dg, T, I, lbm::EddyViscosity<M>, S> op{
            ifc, les, df, u_.data(), u_next_.data(), block_.padded_cells(), p.gravity, p.force_density, p.omega_bulk,
            wall_cells_.data(), wall_cells_.size(), p.wall_tau_floor / 3.0};
        const lbm::VelocityBasedCollision<Dg, T, I, lbm::EddyViscosity<M>> away{
            ifc, les, {}, u_.data(), u_next_.data(), block_.padded_cells(), p.gravity, p.force_density, p.omega_bulk,
            wall_cells_.data(), wall_cells_.size(), p.wall_tau_floor / 3.0};
        lbm::collide_stream<Dg, T>(g_, links_, op, away, z_lo, z_hi);
      };
      const std::size_t N = block_.padded_cells();
      update_density_phase();
      if (solid_->sets_pressure) {  // lbm/solid.hpp: the targets are P = p* rho; the kernel sets p*
        for (std::size_t n : solid_->cells)
          if (solid_->pressure_weight[n] != 0) solid_->pressure[n] /= density_at(n);
        const lbm::DirectForcing<true> df{solid_->fraction.data(), solid_->velocity.data(), solid_->force.data(), N,
                                          solid_->pressure.data(), solid_->pressure_weight.data()};
        if (separate_density_) run(interface_policy<true>(), df);
        else run(iface, df);
      } else {
        const lbm::DirectForcing<false> df{solid_->fraction.data(), solid_->velocity.data(), solid_->force.data(), N};
        if (separate_density_) run(interface_policy<true>(), df);
        else run(iface, df);  // phi_rho would equal phi: the kernel without the second stencil (the same numbers)
      }
    } else {
      const lbm::VelocityBasedCollision<Dg, T, PhaseFieldInterface, lbm::EddyViscosity<M>> op{
          iface, les, {}, u_.data(), u_next_.data(), block_.padded_cells(), p.gravity, p.force_density, p.omega_bulk,
          wall_cells_.data(), wall_cells_.size(), p.wall_tau_floor / 3.0};
      lbm::collide_stream<Dg, T>(g_, links_, op);
    }
  }

  // phi_rho for the next hydrodynamic step and density_at: filled only where it differs from phi.
  // With a transported phase and a body, the body's forced cells take the harmonic extension of the
  // fluid's phi around them (extend_density_into_body): the density inside a body follows the fluid
  // outside it, smoothly, not the phase its populations carry through the body.
  void update_density_phase() {
    forced_.clear();
    if (solid_ && params_.transport_phase && params_.body_density_from_outside)
      for (std::size_t n : solid_->cells)
        if (solid_->fraction[n] != 0) forced_.push_back(n);
    separate_density_ = !forced_.empty() || phase_.density_phase_differs();
    if (!separate_density_) return;
    phase_.phi_for_density(phi_rho_);
    extend_density_into_body();
  }

  // Why: p = p* rho c_s^2 with p* continuous into the body, so the density of the cells inside sets
  // the pressure the load feels there. The phase the populations carry through a body stays with it:
  // a dolphin leaving the water carries its water into the air. And the probes' phi (allen_cahn.hpp,
  // phi_for_density) jumps from water to air between neighbouring cells of a body lying in the
  // surface, where p* = P / rho then jumps by up to the density ratio and the forcing's reaction,
  // each cell's unit-density momentum weighed by its own rho, stops being internal: a rigid dolphin
  // lying in the surface was thrown out of the water at 11 m/s (rigid_exit, measured). The harmonic
  // extension is as smooth as the body allows. A hydrophobic body's surface cells keep the smaller of
  // that and their wetting value (the lighter-than-water surface cells the sphere entry's
  // pinch-off rests on, docs/bodies.md).
  void extend_density_into_body() {
    if (forced_.empty()) return;
    hydrophobic_.clear();
    for (const lbm::SolidSurfaceCell& c : solid_->surface)
      if (c.cos_theta < 0 && solid_->fraction[c.cell] != 0) hydrophobic_.emplace_back(c.cell, phi_rho_[c.cell]);
    const std::array<std::ptrdiff_t, 3> o{1, block_.offset({0, 1, 0}), block_.offset({0, 0, 1})};
    const double* phi = phase_.phi().data();
    lbm::harmonic_fill(forced_, solid_->fraction.data(), o, [&](std::size_t m) { return phi[m]; }, phi_rho_.data());
    for (const auto& [n, w] : hydrophobic_) phi_rho_[n] = std::min(phi_rho_[n], w);
  }

  // Ghost velocities for the LES gradient: u_g = m u_src + o per component. Periodic: the image;
  // wall (half-way, at distance 1/2): the linear extrapolation through the wall velocity,
  // 2 u_wall - u_src; free-slip: the mirror (normal component negated); outflow: a copy. Across an edge or a
  // corner the rules of the crossed faces compose.
  struct VelocityGhost {
    std::size_t ghost, source;
    double m[3], o[3];
  };
  static std::vector<VelocityGhost> make_velocity_ghosts(const lbm::Block& b, const lbm::Faces& faces) {
    std::vector<VelocityGhost> map;
    const int n[3] = {b.nx, b.ny, b.nz};
    lbm::for_each_ghost(b, [&](int x, int y, int z) {
      int q[3] = {x, y, z};
      VelocityGhost g{b.index(x, y, z), 0, {1, 1, 1}, {0, 0, 0}};
      for (int a = 0; a < 3; ++a) {
        if (q[a] >= 0 && q[a] < n[a]) continue;
        const lbm::Face& f = faces[std::size_t(2 * a + (q[a] < 0 ? 0 : 1))];
        if (f.type == lbm::FaceType::periodic) {
          q[a] = (q[a] + n[a]) % n[a];
          continue;
        }
        q[a] = q[a] < 0 ? 0 : n[a] - 1;
        if (f.type == lbm::FaceType::outflow) continue;  // zero gradient: a copy
        for (int c = 0; c < 3; ++c) {  // compose u -> m' u + o' after the faces already crossed
          const bool mirror = f.type == lbm::FaceType::free_slip;
          const double mc = mirror ? (c == a ? -1.0 : 1.0) : -1.0, oc = mirror ? 0.0 : 2 * f.velocity[std::size_t(c)];
          g.m[c] *= mc;
          g.o[c] = mc * g.o[c] + oc;
        }
      }
      g.source = b.index(q[0], q[1], q[2]);
      map.push_back(g);
    });
    return map;
  }

  void fill_velocity_ghosts() {
    const std::size_t cells = block_.padded_cells();
    for (const VelocityGhost& g : velocity_ghosts_)
      for (int a = 0; a < 3; ++a) u_[a * cells + g.ghost] = g.m[a] * u_[a * cells + g.source] + g.o[a];
  }

  lbm::Block block_;
  TwoPhaseParams params_;
  AllenCahn<Dh, T> phase_;
  lbm::Populations<Dg, T> g_;
  lbm::BoundaryLinks links_;
  std::vector<double> u_, u_next_;
  std::vector<std::size_t> wall_cells_;  // lbm/wall_floor.hpp: the cells next to a wall, increasing; none unless two walls meet
  std::vector<double> phi_rho_;  // with a body: phi_for_density (PhaseFieldInterfaceT), if separate_density_
  bool separate_density_ = false;  // phi_rho_ differs from phi (update_density_phase)
  std::vector<std::size_t> forced_;  // a body's forced cells (update_density_phase)
  std::vector<std::pair<std::size_t, double>> hydrophobic_;  // a hydrophobic body's surface cells and their phi_rho
  std::vector<VelocityGhost> velocity_ghosts_;
  std::array<std::ptrdiff_t, 27> off27_;  // D3Q27 neighbour offsets of the interface stencils
  double sigma_factor_;
  std::array<bool, 3> periodic_{};
  PoissonResult capillary_start_;
  lbm::SolidField* solid_ = nullptr;
  long steps_ = 0;
  std::unique_ptr<PassTimes> times_;
  using Clock = std::chrono::steady_clock;
  static double seconds(Clock::time_point a, Clock::time_point b) { return std::chrono::duration<double>(b - a).count(); }
};

}  // namespace leap::freesurface
