#pragma once
// Velocity-based (pressure-evolution) multiphase hydrodynamics (DESIGN 3; Fakhari, Mitchell,
// Leonardi & Bolster 2017, Phys. Rev. E 96, 053301, "improved locality"):
//   g_i^eq = p* w_i + (Gamma_i(u) - w_i),  p* = sum g_i,  u = sum c_i g_i + a / 2 (a: below),
//   F = F_interface + F_p + F_mu + rho g,  F_p = -p* c_s^2 grad(rho),
//   F_mu = -((tau - 1/2)/tau) [sum c_i c_i (g_i - g_i^eq)] . grad(rho)   (local viscous force),
// u and F_mu depend on each other: two fixed-point iterations from the last step's u.
// The acceleration is (F_interface + F_p + rho g) / rho + (F_mu + F_drive) / rho_flux. Why rho_flux:
// in a steady flow the collision's momentum flux through a cell face carries half of the cell's
// acceleration besides its stress (1D, exactly: flux = sigma_j -/+ a_j / 2, as the third-order
// moments absorb the forcing). Weighting each face flux with the face density (rho_j + rho_k) / 2,
// so that the viscous stress is conserved as div(mu S) is, gives rho_flux a_j = F_mu + F_drive with
// rho_flux the mean of the two face densities, rho + lap(rho) / 4, and F_mu = sigma . grad(rho) by
// central differences. Dividing by rho instead leaves F_drive / rho (833 times larger in air than
// in water) unsmoothed where the collision smooths it over [1, 2, 1] / 4: layered Poiseuille flow
// at density ratio 833 then stayed 3.8% from the exact diffuse-interface profile at 64 and 128
// cells; with rho_flux it is within 0.1% of it (0.87% from the sharp profile at 128 cells, M = 53).
// The forces that a static pressure balances (surface tension, F_p, gravity) keep rho. In a 1D
// model of the steady discrete balance across a flat W = 4 interface at ratio 833 (the face flux
// above, exact in 1D), rho there gives the jump of p = p* rho c_s^2 equal to the integral of the
// surface-tension force within 0.08%, rho_flux for F_p gives +4.2%. Measured: F_p / rho_flux put
// the Laplace drop at +1.3 / +1.0 / +2.4% (R = 8 / 16 / 32 cells, rising towards that limit), the
// ratio-829 capillary wave at 5.4% (lambda = 128, against 1.5%) and made the quick Rayleigh-Taylor
// case leave the phi bounds at t* = 1.2; rho_flux for all forces did the same to the
// Rayleigh-Taylor case and put the capillary wave 2.5 points further off at lambda = 64.
// Collision: g - p* w_i is a population of unit density moving with u, so the central-moment
// operator of central_moment.hpp collides it with the acceleration F / rho and p* w_i is added
// back; the pressure then obeys d(p*)/dt + div(u) = 0 (artificial compressibility).
// The interface (density, its gradient, surface-tension force, viscosity per cell) comes from a
// policy supplied by the owner of the phase field, so lbm/ stays free of phase-field physics; the
// eddy viscosity (les.hpp) from a second policy that reads the last step's velocity u_in. The new
// velocity goes to u_out, a separate field, so that no cell reads a neighbour's already updated u
// (results independent of the thread count and sweep order).
// Immersed bodies (solid.hpp): a solid cell's p* is first set to its target; after the two
// iterations, the direct forcing a_b = B (u_s - u*), u* = j + a, joins the acceleration, and
// rho a_b is stored as the force density on the fluid.
// Walls (wall_floor.hpp): where two bounce-back walls meet, the cells next to the walls take
// nu >= wall_nu (tau - 1/2 >= 0.03); the owner lists the cells (none: no floor).
#include <algorithm>
#include <array>
#include <cstddef>
#include <cstdint>

#include "central_moment.hpp"
#include "descriptors.hpp"
#include "les.hpp"
#include "solid.hpp"
#include "static_for.hpp"

namespace leap::lbm {

struct InterfaceCell {
  double rho;           // local density (lattice units)
  double rho_flux;      // density that divides the viscous and driving forces (header comment)
  double grad_rho[3];   // in the pressure and viscous forces, with the same stencil as the interface force
  double force[3];      // interface force density (surface tension), lattice units
  double nu;            // local kinematic viscosity (lattice units)
};

template <class D, class T, class Interface, class Turbulence = EddyViscosity<LesModel::none>, class Solid = NoSolid>
struct VelocityBasedCollision {
  Interface interface;
  Turbulence turbulence;
  Solid solid;
  const double* u_in;  // last step's velocity on the padded block, component a at [a * cells + n]
  double* u_out;       // this step's velocity (same layout)
  std::size_t cells;
  std::array<double, 3> gravity{0, 0, 0};     // acceleration, lattice units (force rho g)
  std::array<double, 3> force_density{0, 0, 0};  // uniform force per volume (a driving pressure gradient)
  double omega_bulk = 1.0;
  // The wall floor (wall_floor.hpp): nu >= wall_nu in the wall_count cells wall_cells (padded
  // indices, increasing), applied after the prepare loop (finish_prepare): a byte mask read in the
  // loop made GCC vectorize it 64 cells wide, its double temporaries spilled to the stack (1.6 kB of
  // stack loads per cell, counted in the disassembly).
  const std::size_t* wall_cells = nullptr;
  std::size_t wall_count = 0;
  double wall_nu = 0.0;

  // The per-cell quantities that do not depend on the populations (interface, eddy viscosity,
  // relaxation rates), computed by a loop of their own over a chunk of cells into a small buffer
  // (stream_collide.hpp): in one loop with the collision, their registers and the 27 populations'
  // spilled to the stack (two thirds of the kernel's vector instructions were stack moves).
  // kNu is the viscosity before the wall floor; kVisc = (tau - 1/2) / tau and kOmega = 1 / tau after it.
  enum : int { kRho, kInvRho, kInvRhoFlux, kGradRho, kForce = kGradRho + 3, kNu = kForce + 3, kVisc, kOmega, kCount };
  static constexpr int kPrepared = kCount;  // doubles per cell
  [[gnu::always_inline, gnu::flatten]] inline void prepare(std::size_t n, double* out, std::size_t stride) const {
    const InterfaceCell ic = interface(n);
    const double nu = ic.nu + turbulence(n);
    const double tau = 0.5 + 3.0 * nu;
    out[kNu * stride] = nu;
    out[kRho * stride] = ic.rho;
    out[kInvRho * stride] = 1.0 / ic.rho;
    out[kInvRhoFlux * stride] = 1.0 / ic.rho_flux;
#pragma GCC unroll 3
    for (int a = 0; a < 3; ++a) {
      out[(kGradRho + a) * stride] = ic.grad_rho[a];
      out[(kForce + a) * stride] = ic.force[a];
    }
    out[kVisc * stride] = (tau - 0.5) / tau;
    out[kOmega * stride] = 1.0 / tau;
  }

  // The wall floor on the prepared cells [x0, x1) (buffer entry of cell n at buf[n - x0]).
  void finish_prepare(std::size_t x0, std::size_t x1, double* buf, std::size_t stride) const {
    const std::size_t* k = std::lower_bound(wall_cells, wall_cells + wall_count, x0);
    for (; k != wall_cells + wall_count && *k < x1; ++k) {
      double* out = buf + (*k - x0);
      const double nu = std::max(out[kNu * stride], wall_nu);
      const double tau = 0.5 + 3.0 * nu;
      out[kNu * stride] = nu;
      out[kVisc * stride] = (tau - 0.5) / tau;
      out[kOmega * stride] = 1.0 / tau;
    }
  }

  // G: the storage type T, or double where the sweep stages float populations (stream_collide.hpp).
  template <class G>
  [[gnu::always_inline, gnu::flatten]] inline void operator()(G (&g)[D::Q], std::size_t n, const double* in,
                                                              std::size_t stride) const {
    double p, j[3], m2[6];
    raw_moments<D>(g, p, j, m2);
    const double p_in = p;  // f = g - p* w_i below takes the populations' own p*
    if constexpr (Solid::sets_pressure) {
      // A solid cell's pressure (solid.hpp): g_i + (p_t - p*) w_i, which changes p* and the
      // diagonal of the second moment, not j, nor f = g - p* w_i that the operator collides.
      // Without a branch (weight 0 where the owner sets no pressure: dp = +-0, the same numbers),
      // so that the omp simd loop stays vectorized.
      const double dp = solid.pressure_weight[n] * (solid.pressure[n] - p);
      p += dp;
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) m2[a] += dp * D::cs2;
    }
    const double P[3][3] = {{m2[0], m2[3], m2[4]}, {m2[3], m2[1], m2[5]}, {m2[4], m2[5], m2[2]}};
    const double visc = in[kVisc * stride], cs2 = D::cs2;
    const double grad_rho[3] = {in[kGradRho * stride], in[(kGradRho + 1) * stride], in[(kGradRho + 2) * stride]};
    const double force[3] = {in[kForce * stride], in[(kForce + 1) * stride], in[(kForce + 2) * stride]};
    double v[3] = {u_in[n], u_in[cells + n], u_in[2 * cells + n]};
    const double inv_rho = in[kInvRho * stride], inv_rho_flux = in[kInvRhoFlux * stride];
    double acc_[3];
#pragma GCC unroll 2
    for (int it = 0; it < 2; ++it) {
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) {
        double fmu = 0;
#pragma GCC unroll 3
        for (int b = 0; b < 3; ++b) fmu -= (P[a][b] - (a == b ? p * cs2 : 0.0) - v[a] * v[b]) * grad_rho[b];
        acc_[a] = (force[a] - p * cs2 * grad_rho[a]) * inv_rho + gravity[a] +
                  (visc * fmu + force_density[a]) * inv_rho_flux;
      }
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) v[a] = j[a] + 0.5 * acc_[a];
    }
    if constexpr (Solid::active) {
      const double b = solid.fraction[n];
#pragma GCC unroll 3
      for (int a = 0; a < 3; ++a) {
        const double ab = b * (solid.velocity[a * solid.cells + n] - (j[a] + acc_[a]));
        acc_[a] += ab;
        v[a] = j[a] + 0.5 * acc_[a];
        solid.force[a * solid.cells + n] = in[kRho * stride] * ab;
      }
    }
    double f[D::Q];
    static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = double(g[I]) - p_in * D::w[I]; });
    const std::array<double, 3> acc{acc_[0], acc_[1], acc_[2]};
    central_moment_collide<D, double, true>(f, in[kOmega * stride], omega_bulk, acc);
    static_for<D::Q>([&](auto I) __attribute__((always_inline)) { g[I] = G(f[I] + p * D::w[I]); });
    u_out[n] = v[0];
    u_out[cells + n] = v[1];
    u_out[2 * cells + n] = v[2];
  }
};

}  // namespace leap::lbm
