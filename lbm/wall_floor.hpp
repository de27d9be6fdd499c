#pragma once
// A floor on tau - 1/2 in the fluid cells next to a no-slip or moving wall (half-way bounce-back).
//
// Why: with the central-moment operator (central_moment.hpp) and tau - 1/2 below about 0.01, an
// edge where two bounce-back walls meet is unstable. An odd-even mode of the velocity component
// along the edge (its sign alternating from cell to cell along the edge) grows in the cells at the
// edge until the run blows up. A single wall is stable, and so is BGK or TRT on the same lattice.
// Measured on a closed box of water under air at rest, 20^3 cells (test
// TwoPhase.StillWaterStaysStillInABoxWithEdges; docs/collision.md, "Walls at small tau"): water
// tau - 1/2 = 2.5e-5, no LES, velocity doubling about every 70 steps from the start, blow-up at
// step 1170; with the floor at 0.01 it still grows
// (blow-up at step 10140); at 0.02 and 0.03 it stays at the interface's spurious 3.5e-6 (lattice)
// for 9000 steps. A floor on the edge cells alone (within 1, 2 or 3 cells of both walls) moved the
// blow-up to the neighbouring cells. Single-phase D3Q27 with a standing sound wave along the edge
// blew up at tau - 1/2 = 1.3e-3 and below and ran at 1.3e-2.
// This is where the sphere-entry runs blew up without the floor (the bottom corner at 64 ms, the
// no-slip top at 54 ms).
// What the floor does to the physics: the wall's boundary layer at these tau is far thinner than a
// cell (the solver warns about it), so the first cell is no resolved boundary layer either way; the
// floor raises the viscosity there to nu = 0.01 lattice units (tau - 1/2 = 0.03; 0.02 in the
// single-phase kernel, below), a wall friction the flow away from the wall does not see. Cases
// whose fluid has tau - 1/2 at or above the floor are unchanged.
#include <cstdint>
#include <vector>

#include "block.hpp"
#include "boundary.hpp"

namespace leap::lbm {

inline constexpr double kWallTauFloor = 0.03;  // two-phase kernel (velocity_based.hpp)

// The single-phase central-moment kernel's floor, lower. Measured (docs/collision.md, "Walls at
// small tau"): the linear analysis of the rest state (edge_stability.cpp, in the git history of
// docs/experiments/) at tau - 1/2 = 1e-5 finds a growing mode in a closed 4^3 box with the floor at 0.01 and none at
// 0.015, 0.02 or 0.03; a closed 20^3 box with a standing sound wave blew up at step 8316 with the
// floor at 0.01 and ran 22,400 steps at 0.02. 0.03 would raise the wall viscosity of cases that
// need little: the 64-cell lid-driven cavity (tau - 1/2 = 0.0192) left Ghia's profiles by 7.7%
// with it (6% allowed), and by 2.87% at 0.02 (2.84% without a floor).
inline constexpr double kSinglePhaseWallTauFloor = 0.02;

// A bounce-back wall: no-slip, or a moving wall sliding in its own plane (a velocity inlet or outlet,
// a moving wall with a normal velocity, is none here).
inline bool is_wall(const Face& f, int axis) {
  return f.type == FaceType::no_slip || (f.type == FaceType::moving_wall && f.velocity[std::size_t(axis)] == 0.0);
}

// Whether two walls meet at an edge (walls on two axes at least).
inline bool walls_meet(const Faces& faces) {
  int axes = 0;
  for (int a = 0; a < 3; ++a) axes += is_wall(faces[std::size_t(2 * a)], a) || is_wall(faces[std::size_t(2 * a + 1)], a);
  return axes >= 2;
}

// 1 for the interior cells whose face neighbour lies behind a wall, else 0 (padded layout of the
// block). Empty unless two walls meet: one wall, or two parallel ones, are stable without the floor.
inline std::vector<std::uint8_t> wall_cell_mask(const Block& b, const Faces& faces) {
  if (!walls_meet(faces)) return {};
  std::vector<std::uint8_t> mask(b.padded_cells(), 0);
  const int n[3] = {b.nx, b.ny, b.nz};
  for (int z = 0; z < b.nz; ++z)
    for (int y = 0; y < b.ny; ++y)
      for (int x = 0; x < b.nx; ++x) {
        const int q[3] = {x, y, z};
        bool next = false;
        for (int a = 0; a < 3; ++a)
          next = next || (q[a] == 0 && is_wall(faces[std::size_t(2 * a)], a)) ||
                 (q[a] == n[a] - 1 && is_wall(faces[std::size_t(2 * a + 1)], a));
        if (next) mask[b.index(x, y, z)] = 1;
      }
  return mask;
}

}  // namespace leap::lbm
