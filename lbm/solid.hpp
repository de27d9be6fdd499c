#pragma once
// Immersed solids on the grid (DESIGN 4), as the hydrodynamics sees them: per cell the forcing
// weight B (1 in cells whose centre lies inside a body, 0 elsewhere) and the target velocity u_s
// (lattice units), filled by body/ each step, and the force density the direct forcing exerted on
// the fluid, written back by the kernel.
// Direct forcing (the K -> 0 limit of the paper's penalization (10)): with u* = j + a the
// velocity the collision would leave in the populations without the body (j the first moment,
// a the acceleration of all other forces), the body adds the acceleration
//   a_b = B (u_s - u*),
// so that a forced cell leaves the collision with exactly u_s. DESIGN 4's probe found that this
// choice, unlike the one that sets the half-step velocity to u_s (a_b = 2 B (u_s - u*)), does not
// drive a period-2 oscillation of a free body. The force density on the fluid is rho a_b; the body
// feels minus its sum (plus the internal-fluid terms, body/coupling.hpp).
// Where the surface passes: the solid cells within 2 cells of it are ghost cells (Tseng & Ferziger
// 2003, J. Comput. Phys. 192, 593): their target is the velocity that puts the body's velocity on
// the surface itself, by linear extrapolation from a probe in the fluid (SolidSurfaceCell), so the
// no-slip surface sits where the signed distance is 0 and not where the forcing stops. Measured
// before this (forcing weighted by the solid fraction 1/2 - psi over one cell, target u_s
// everywhere): the drag of a sphere at Re = 20 came out 17.8 % high at 8 cells per diameter, as
// for a sphere half a cell larger: in a steady flow any weight B > 0 applied every step drives the
// cell to u_s.
// The solid cells' pressure (one-fluid cases; body/coupling.hpp): before its collision, a
// ghost cell's p* (the zeroth moment) is set to the value extrapolated from its probe,
// P_probe - L rho_probe g . n / c_s^2 with P = p* rho (the hydrostatic normal gradient; viscous,
// curvature and acceleration terms left out), divided by the cell's rho; the deeper solid cells get
// the least-squares plane through the ghost cells' P. Adding (p_t - p*) w_i leaves a cell's first
// moment unchanged, so the load that the forcing measures stays the momentum the fluid received;
// p* inside a body is no physical mass. Why: the extrapolated velocity targets are not
// divergence-free (they reverse the tangential flow across the surface, then jump to the body's
// velocity at the band's inner edge), so with p* left free it rose in the band until the lattice's
// pressure diffusion balanced that divergence, to a steady p ~ rho c_s U: 29 / 14 / 9.5 times
// rho U^2 / 2 at lattice velocity 0.04 / 0.08 / 0.12 (Re 100, D = 8 cells, measured), and the band
// pushed the fluid out at the front stagnation point (first fluid cell at -0.13 U, D = 12). The
// sphere drag at Re 100 came out 12.6% low at D = 12 and 16 (lattice velocity 0.08), +0.3% with
// the extrapolated p* (docs/bodies.md). Not in two-phase cases: there a pressure push between solid
// cells of different density (wetting values, the inside content) is no longer internal to the
// body's load (the forcing weighs each cell's unit-density momentum by its own rho), and a sphere
// touching the water surface was pushed in at 2.73 m/s instead of 2.05 (measured, D = 12.7 cells).

#include <array>
#include <cstddef>
#include <vector>

namespace leap::lbm {

// A solid cell next to the fluid (signed distance -2 < psi < 0 cells), where the phase field takes
// the wetting value (freesurface/allen_cahn.hpp): the trilinear stencil of the probe point
// x + L n, L = 2 - psi cells out along the body's outward normal n (so that every stencil cell is
// fluid, psi > 2 - sqrt(3)), and the body's contact angle.
struct SolidSurfaceCell {
  std::size_t cell;
  std::array<std::size_t, 8> source;
  std::array<double, 8> weight;
  double distance;   // L, cells
  double cos_theta;  // contact angle through the water
  double depth;      // -psi, cells below the surface (negative for a forced cell outside it, body/coupling.hpp)
  std::array<double, 3> wall_velocity;  // the body's velocity at the surface point below the probe, lattice
  std::array<double, 3> normal;         // the body's outward unit normal there
};

struct SolidField {
  std::vector<double> fraction;   // forcing weight B per padded cell (0 or 1)
  std::vector<double> volume;     // solid volume fraction 1/2 - psi in [0, 1] (internal fluid, buoyancy)
  std::vector<double> velocity;   // u_s, component a at [a * cells + n]
  std::vector<double> force;      // rho a_b on the fluid, written by the kernel, [a * cells + n]
  // The p* targets (one-fluid cases only; allocated by resize only then, 16 B per cell less in
  // two-phase cases):
  std::vector<double> pressure;   // p* target of a solid cell where pressure_weight is 1, lattice units
  std::vector<double> pressure_weight;  // 1 where the kernel sets p* to that target, 0 elsewhere
  bool sets_pressure = false;     // whether the owner fills the two above (else they are empty: p* free)
  std::vector<std::size_t> cells;  // the padded indices with volume > 0, increasing (fixed-order sums)
  std::vector<SolidSurfaceCell> surface;

  void resize(std::size_t padded, bool with_pressure) {
    sets_pressure = with_pressure;
    fraction.assign(padded, 0.0);
    volume.assign(padded, 0.0);
    velocity.assign(3 * padded, 0.0);
    force.assign(3 * padded, 0.0);
    pressure.assign(with_pressure ? padded : 0, 0.0);
    pressure_weight.assign(with_pressure ? padded : 0, 0.0);
    cells.clear();
    surface.clear();
  }
  // Resets the cells of the last map (cheaper than clearing the whole block each step).
  void clear() {
    const std::size_t N = fraction.size();
    for (std::size_t n : cells) {
      fraction[n] = volume[n] = 0;
      if (sets_pressure) pressure[n] = pressure_weight[n] = 0;
      for (int a = 0; a < 3; ++a) velocity[a * N + n] = force[a * N + n] = 0;
    }
    cells.clear();
    surface.clear();
  }
};

// Kernel policies: NoSolid compiles to nothing; DirectForcing applies a_b, and with Pressure the
// solid cells' p* targets.
struct NoSolid {
  static constexpr bool active = false;
  static constexpr bool sets_pressure = false;
};

template <bool Pressure>
struct DirectForcing {
  static constexpr bool active = true;
  static constexpr bool sets_pressure = Pressure;
  const double* fraction;
  const double* velocity;
  double* force;
  std::size_t cells;
  const double* pressure = nullptr;  // p* targets of the solid cells, where pressure_weight is 1
  const double* pressure_weight = nullptr;
};

}  // namespace leap::lbm
