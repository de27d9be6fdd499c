#pragma once
// A block of cells with one ghost layer on every side (DESIGN 7): the unit of domain
// decomposition. Fields are flat arrays over the padded block, x fastest (STYLE 4).
#include <array>
#include <cstddef>

#include "descriptors.hpp"

namespace leap::lbm {

// The x-fastest index of cell (x, y, z) in an nx x ny x nz array without ghost layer (the layout of
// FlowField and of the interior fields that initialise the solvers).
inline std::size_t linear_index(int x, int y, int z, int nx, int ny) {
  return (std::size_t(z) * std::size_t(ny) + std::size_t(y)) * std::size_t(nx) + std::size_t(x);
}

struct Block {
  int nx = 1, ny = 1, nz = 1;  // interior cells

  std::ptrdiff_t sx() const { return nx + 2; }
  std::ptrdiff_t sxy() const { return sx() * (ny + 2); }
  std::size_t padded_cells() const { return std::size_t(sxy()) * std::size_t(nz + 2); }
  std::size_t interior_cells() const { return std::size_t(nx) * std::size_t(ny) * std::size_t(nz); }
  // x, y, z may be -1 or n (ghost layer).
  std::size_t index(int x, int y, int z) const {
    return std::size_t((z + 1) * sxy() + (y + 1) * sx() + (x + 1));
  }
  // The index of interior cell (x, y, z) in an interior-only array (linear_index).
  std::size_t interior_index(int x, int y, int z) const { return linear_index(x, y, z, nx, ny); }
  // x, y, z of padded index n (-1 or n in the ghost layer): the inverse of index().
  std::array<long, 3> coordinates(std::size_t n) const {
    const long s1 = long(sx()), s2 = long(sxy());
    return {long(n) % s1 - 1, (long(n) % s2) / s1 - 1, long(n) / s2 - 1};
  }
  std::ptrdiff_t offset(const Vel& c) const { return c[0] + c[1] * sx() + c[2] * sxy(); }
  std::array<int, 3> extent() const { return {nx, ny, nz}; }
  bool inside(const std::array<int, 3>& p) const {
    return p[0] >= 0 && p[0] < nx && p[1] >= 0 && p[1] < ny && p[2] >= 0 && p[2] < nz;
  }
};

// Offsets on the padded block of the neighbours along the velocities of lattice D.
template <class D>
std::array<std::ptrdiff_t, D::Q> neighbour_offsets(const Block& b) {
  std::array<std::ptrdiff_t, D::Q> off{};
  for (int i = 0; i < D::Q; ++i) off[std::size_t(i)] = b.offset(D::c[std::size_t(i)]);
  return off;
}

// Calls f(x, y, z) for every ghost cell of the block (coordinates -1 or n on at least one axis),
// z slowest; interior runs of a row are skipped.
template <class F>
void for_each_ghost(const Block& b, F&& f) {
  for (int z = -1; z <= b.nz; ++z)
    for (int y = -1; y <= b.ny; ++y)
      for (int x = -1; x <= b.nx; ++x) {
        const bool interior = x >= 0 && x < b.nx && y >= 0 && y < b.ny && z >= 0 && z < b.nz;
        if (interior) {
          if (x == 0 && b.nx > 1) x = b.nx - 2;  // jump to the last interior cell of the row
          continue;
        }
        f(x, y, z);
      }
}

}  // namespace leap::lbm
