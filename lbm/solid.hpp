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
// The solid cells' pressure (body/coupling.hpp): before its collision, a ghost cell's p* (the
// zeroth moment) is set to the value extrapolated from its probe, P_probe - L rho_probe g . n / c_s^2
// with P = p* rho (the hydrostatic normal gradient; viscous, curvature and acceleration terms left
// out), divided by the cell's rho; the deeper solid cells get the least-squares plane through the
// ghost cells' P (one-fluid cases) or its harmonic extension (two-phase cases). The owner fills P,
// the fluid divides by its density of the step (freesurface/two_phase.hpp). Adding (p_t - p*) w_i
// leaves a cell's first moment unchanged, so the load that the forcing measures stays the
// momentum the fluid received; p* inside a body is no physical mass. Why: the extrapolated
// velocity targets are not divergence-free (they reverse the tangential flow across the surface,
// then jump to the body's velocity at the band's inner edge), so with p* left free it rose in the
// band until the lattice's pressure diffusion balanced that divergence, to a steady p ~ rho c_s U:
// 29 / 14 / 9.5 times rho U^2 / 2 at lattice velocity 0.04 / 0.08 / 0.12 (Re 100, D = 8 cells,
// measured), and the band pushed the fluid out at the front stagnation point (first fluid cell at
// -0.13 U, D = 12). The sphere drag at Re 100 came out 12.6% low at D = 12 and 16 (lattice
// velocity 0.08), +0.3% with the extrapolated p* (docs/bodies.md). In two-phase cases a free p*
// does worse: inside a body lying in the water surface the density varies (water below, air
// above), the forcing weighs each cell's unit-density momentum by its own rho, and the free p*
// there pushed a rigid dolphin out of the water at 11 m/s (rigid_exit, measured: p down to
// -770 kPa inside the body). The extrapolated P needs the inside's density to follow the fluid
// outside (two_phase.hpp), or p* = P / rho differs from cell to cell by the ratio of their
// densities: with the inside's own content a sphere touching the water surface was pushed in at
// 2.73 m/s instead of 2.05 (measured, D = 12.7 cells).

#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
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
  // The pressure targets (allocated by resize only with them):
  std::vector<double> pressure;   // P = p* rho target of a solid cell where pressure_weight is 1, lattice units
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

// The harmonic extension of a field into a body's forced cells: x = the 6-neighbour mean in every
// cell of `cells` (increasing padded indices, all with fraction > 0), the neighbours outside the
// map (fraction 0) fixed at outside(m). Successive over-relaxation (omega 1.6) in cell order, from
// the mean of the fixed values, until no value changes by more than rel_tol times the largest fixed
// |value|: serial and in a fixed order, so it does not depend on the thread count. A linear field
// outside is continued exactly. Writes x[n] for n in cells.
template <class Outside>
void harmonic_fill(const std::vector<std::size_t>& cells, const double* fraction, const std::array<std::ptrdiff_t, 3>& off,
                   Outside&& outside, double* x, double rel_tol = 1e-9) {
  const std::size_t m = cells.size();
  if (m == 0) return;
  std::vector<double> fixed(m, 0.0), v(m);
  std::vector<std::array<std::int64_t, 6>> nb(m);
  double scale = 0, total = 0, count = 0;
  for (std::size_t k = 0; k < m; ++k)
    for (int a = 0; a < 3; ++a)
      for (int d = 0; d < 2; ++d) {
        const std::size_t n = std::size_t(std::ptrdiff_t(cells[k]) + (d ? off[std::size_t(a)] : -off[std::size_t(a)]));
        std::int64_t& slot = nb[k][std::size_t(2 * a + d)];
        slot = -1;
        if (fraction[n] != 0) {
          const auto it = std::lower_bound(cells.begin(), cells.end(), n);
          if (it != cells.end() && *it == n) {
            slot = std::int64_t(it - cells.begin());
            continue;
          }
        }
        const double f = outside(n);
        fixed[k] += f;
        scale = std::max(scale, std::abs(f));
        total += f;
        count += 1;
      }
  const double start = count > 0 ? total / count : 0.0;
  for (double& y : v) y = start;
  const double tol = rel_tol * std::max(scale, 1e-300), omega = 1.6;
  for (int sweep = 0; sweep < 20000; ++sweep) {
    double change = 0;
    for (std::size_t k = 0; k < m; ++k) {
      double s = fixed[k];
      for (std::int64_t j : nb[k])
        if (j >= 0) s += v[std::size_t(j)];
      const double dv = omega * (s / 6.0 - v[k]);
      v[k] += dv;
      change = std::max(change, std::abs(dv));
    }
    if (change <= tol) break;
  }
  for (std::size_t k = 0; k < m; ++k) x[cells[k]] = v[k];
}

}  // namespace leap::lbm
