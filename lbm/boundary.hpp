#pragma once
// Domain-face boundary conditions for in-place (AA-pattern) streaming.
//
// The kernels never branch on boundaries: every interior cell pulls from and pushes to its
// neighbours, ghost cells included. Two gather passes over precomputed links make the ghost
// layer behave like the boundary:
//  - before an odd step (which reads neighbours) the ghost slots a boundary cell will read are
//    filled (pre_odd);
//  - after an odd step (which wrote into ghosts) the populations that left through the boundary
//    are folded back into the interior slots the next even step reads (post_odd).
// Rules per link crossing faces: any no-slip or moving wall -> half-way bounce-back (Ladd 1994;
// moving wall adds 2 w_i rho0 c_i.u_w / c_s^2); otherwise periodic faces wrap and free-slip
// faces reflect the normal component (specular reflection, a symmetry plane: v = 0,
// du/dn = dw/dn = 0, the paper's top boundary). At edges where a wall meets another face the wall
// wins. An outflow face (zero normal gradient) gives each population that enters through it the
// value the same population has one cell further in: f_i(x_b) = f_i(x_b - n), the copy an
// outflow needs where the flow leaves with whatever profile it has (a prescribed velocity there
// reflects the wake and, at tau = 0.51, blew up within 1,400 steps: measured, sphere_drag Re 100).
// A link that crosses a moving wall takes its velocity even where it also crosses a fixed
// wall: then the moving-wall terms of every cell of the face sum to zero (a tangential wall
// velocity injects no mass), so a closed box conserves mass exactly, lid edges included.
// Later, MPI replaces the periodic links between blocks with messages; nothing else changes.
#include <array>
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

#include "block.hpp"

namespace leap::lbm {

enum class FaceType { periodic, no_slip, free_slip, moving_wall, outflow };

struct Face {
  FaceType type = FaceType::periodic;
  std::array<double, 3> velocity{0, 0, 0};  // lattice units, moving_wall only
};

// faces[2*axis + side], side 0 = min, 1 = max.
using Faces = std::array<Face, 6>;

const char* face_name(int face);  // "x_min", ...
std::string face_type_name(FaceType t);

// target <- source + add, on the flat population array (slot * padded_cells + cell).
struct Link {
  std::size_t target, source;
  double add;
};

// The links of one pass, stored compactly: 32-bit flat indices and the added term only where a
// link has one (moving walls). As 24-byte Links they took 37 B per cell of a walled 80 x 400 x 80
// box, a tenth of its float storage (measured).
struct LinkList {
  std::vector<std::uint32_t> target, source;
  std::vector<double> add;  // empty while every add is 0
  std::size_t size() const { return target.size(); }
  void push_back(const Link& l) {
    if (l.add != 0 && add.empty()) add.assign(target.size(), 0.0);
    target.push_back(std::uint32_t(l.target));
    source.push_back(std::uint32_t(l.source));
    if (!add.empty()) add.push_back(l.add);
  }
};

struct BoundaryLinks {
  LinkList pre_odd, post_odd;
};

template <class D>
BoundaryLinks make_boundary_links(const Block& b, const Faces& faces) {
  BoundaryLinks links;
  const std::size_t N = b.padded_cells();
  if (std::uint64_t(D::Q) * N > std::uint64_t(UINT32_MAX))
    throw std::length_error("a block of " + std::to_string(N) + " cells is too large for one " + std::string(D::name) +
                            " population array with 32-bit boundary links (at most " +
                            std::to_string(std::uint64_t(UINT32_MAX) / D::Q) + " cells per block)");
  const auto n = b.extent();
  auto flat = [&](int slot, const std::array<int, 3>& p) {
    return std::size_t(slot) * N + b.index(p[0], p[1], p[2]);
  };
  for (int z = 0; z < n[2]; ++z)
    for (int y = 0; y < n[1]; ++y)
      for (int x = 0; x < n[0]; ++x) {
        const std::array<int, 3> p{x, y, z};
        const bool shell = x == 0 || y == 0 || z == 0 || x == n[0] - 1 || y == n[1] - 1 || z == n[2] - 1;
        if (!shell) continue;
        for (int i = 1; i < D::Q; ++i) {
          const auto& c = D::c[i];
          std::array<int, 3> from{x - c[0], y - c[1], z - c[2]};  // where f_i comes from
          if (b.inside(from)) continue;
          bool wall = false, moving = false;
          std::array<double, 3> uw{0, 0, 0};
          std::array<bool, 3> crossed{}, periodic{}, mirror{}, outflow{};
          for (int a = 0; a < 3; ++a) {
            if (from[a] >= 0 && from[a] < n[a]) continue;
            crossed[a] = true;
            const Face& f = faces[2 * a + (from[a] < 0 ? 0 : 1)];
            if (f.type == FaceType::no_slip || f.type == FaceType::moving_wall) {
              if (f.type == FaceType::moving_wall && !moving) uw = f.velocity, moving = true;
              wall = true;
            } else if (f.type == FaceType::periodic) {
              periodic[a] = true;
            } else if (f.type == FaceType::outflow) {
              outflow[a] = true;
            } else {
              mirror[a] = true;
            }
          }
          const int o = D::opp[i];
          if (wall) {
            const double add = 2.0 * D::w[i] * (c[0] * uw[0] + c[1] * uw[1] + c[2] * uw[2]) / D::cs2;
            links.pre_odd.push_back({flat(o, from), flat(i, p), add});
            links.post_odd.push_back({flat(i, p), flat(o, from), add});
            continue;
          }
          // r: the direction that reflects into i across the mirror faces.
          Vel cr = c;
          for (int a = 0; a < 3; ++a)
            if (mirror[a]) cr[a] = -c[a];
          const int r = D::index_of(cr[0], cr[1], cr[2]);
          // y: the interior cell the population left from.
          std::array<int, 3> src{};
          std::array<int, 3> landed{};  // y + c_r, where the odd step stored it
          for (int a = 0; a < 3; ++a) {
            if (mirror[a]) {
              src[a] = p[a];
              landed[a] = p[a] - c[a];
            } else if (periodic[a]) {
              src[a] = (from[a] + n[a]) % n[a];
              landed[a] = src[a] + c[a];
            } else if (outflow[a]) {  // the boundary cell itself: the copy of what entered its neighbour
              src[a] = from[a] < 0 ? 0 : n[a] - 1;
              landed[a] = src[a] + c[a];
            } else {
              src[a] = from[a];
              landed[a] = p[a];
            }
          }
          links.pre_odd.push_back({flat(o, from), flat(D::opp[r], src), 0.0});
          links.post_odd.push_back({flat(i, p), flat(r, landed), 0.0});
        }
      }
  return links;
}

}  // namespace leap::lbm
