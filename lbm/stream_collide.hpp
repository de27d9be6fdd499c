#pragma once
// The fused collide-stream kernel: one pass over memory per time step, in place (AA pattern,
// see populations.hpp), with boundary links applied around odd steps (boundary.hpp).
// Cells are independent within a step (the only slots a cell writes are the ones it read), so
// the cell loop is a SIMD loop and results do not depend on the thread count.
#include <algorithm>
#include <array>
#include <cstddef>
#include <type_traits>

#include "boundary.hpp"
#include "populations.hpp"
#include "static_for.hpp"

namespace leap::lbm {

// Below this many cells (or links) a loop runs on one thread: fork/join costs more than it saves.
inline constexpr std::ptrdiff_t kParallelMinimum = 4096;
// Rows per work unit of the collide-stream sweep (below).
inline constexpr int kRowsPerRun = 16;
// Cells per chunk of a kernel with prepared per-cell data (a multiple of the SIMD width).
inline constexpr std::size_t kChunk = 128;

template <class T>
inline void apply_links(T* a, const LinkList& links) {
  const std::ptrdiff_t n = std::ptrdiff_t(links.size());
  const std::uint32_t* const t = links.target.data();
  const std::uint32_t* const s = links.source.data();
  const double* const add = links.add.empty() ? nullptr : links.add.data();
  // + 0 where no link adds anything: the same numbers as with the add stored (-0 becomes +0).
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::ptrdiff_t k = 0; k < n; ++k) a[t[k]] = a[s[k]] + T(add ? add[k] : 0.0);
}

// The population f_i arriving at cell n at the current time level. After an odd step it is in
// place; after an even step it still sits, post-collision, in slot opp(i) of the upstream cell
// n - c_i, whose ghost slots prepare_incoming() fills (the next odd step refills them unchanged).
template <class D, class T>
inline T incoming(const Populations<D, T>& p, int i, std::size_t n) {
  if (!p.odd_next()) return p.at(i, n);
  return p.at(D::opp[i], std::size_t(std::ptrdiff_t(n) - p.block().offset(D::c[i])));
}

template <class D, class T>
inline void prepare_incoming(Populations<D, T>& p, const BoundaryLinks& links) {
  if (p.odd_next()) apply_links(p.data(), links.pre_odd);
}

// collide_stream below with `outside` instead of `collide` on the planes z < z_lo and z > z_hi
// (interior coordinates): for a collision whose extra work gives the same numbers as a cheaper one's
// away from a region (a body's direct forcing, B = 0 outside the planes its map touches, and the
// kernel without it).
template <class D, class T, class Collision, class Outside>
void collide_stream(Populations<D, T>& pop, const BoundaryLinks& links, const Collision& collide, const Outside& outside, int z_lo,
                    int z_hi) {
  const Block& b = pop.block();
  const std::size_t N = pop.stride();
  T* const a = pop.data();
  const bool odd = pop.odd_next();
  if (odd) apply_links(a, links.pre_odd);
  // Per-direction base pointers: read slot and offset, write slot and offset.
  std::array<T*, D::Q> rd, wr;
  for (int i = 0; i < D::Q; ++i) {
    const std::ptrdiff_t off = b.offset(D::c[i]);
    if (odd) {
      rd[i] = a + std::size_t(D::opp[i]) * N - off;
      wr[i] = a + std::size_t(i) * N + off;
    } else {
      rd[i] = a + std::size_t(i) * N;
      wr[i] = a + std::size_t(D::opp[i]) * N;
    }
  }
  const int nx = b.nx, ny = b.ny, nz = b.nz;
  const bool parallel = std::ptrdiff_t(b.interior_cells()) > kParallelMinimum;
  // Work units: runs of kRowsPerRun rows of one plane, each swept as one contiguous index range
  // from (0, y0) to (nx - 1, y1 - 1). The x ghost cells between the rows of a run are collided too
  // (harmless, below), so that the SIMD loop is long: per row, the loop's alignment peel and its
  // remainder run scalar, and for 128-cell rows those few cells took a third of the D3Q27
  // two-phase kernel's time (measured). Why a ghost cell's collision changes nothing: in an even
  // step it rewrites only its own slots; in an odd step it reads slots only it reads and writes
  // slots of its neighbours that only it writes, and those of interior cells are exactly the ones
  // the post-odd links overwrite (every population entering the interior from a ghost cell has a
  // link). Its per-cell outputs (velocity, force density) land in ghost entries that their owners
  // refill or never read. The first and last cell of the block are never ghosts of a run, so every
  // read and write stays inside the padded arrays.
  const int runs_per_plane = (ny + kRowsPerRun - 1) / kRowsPerRun;
  const int units = nz * runs_per_plane;
#pragma omp parallel if (parallel)
  {
    // Thread-local copies indexed by constants only, so they live in registers.
    const std::array<T*, D::Q> r = rd, w = wr;
    const Collision op_in = collide;
    const Outside op_out = outside;
    const auto sweep = [&](const auto& op, std::ptrdiff_t first, std::ptrdiff_t last) __attribute__((always_inline)) {
      using Op = std::decay_t<decltype(op)>;
      if constexpr (requires { Op::kPrepared; }) {
        // Two loops per chunk: the population-independent per-cell data into an L1-resident
        // buffer (Collision::prepare), then the collision reading it back. Cell x0 + i has its
        // entry k at buf[k * kChunk + i].
        constexpr std::size_t M = std::size_t(Op::kPrepared);
        alignas(64) double buf[M * kChunk];
        // Float storage: the populations pass through a double staging buffer (one conversion
        // loop per direction each way), so that the collision loop holds doubles only. With float
        // loads and stores in it, GCC vectorized it 16 cells wide (the float vector's width), each
        // double value in two registers, and spilled (345 stack loads per 8 cells, against 74 in
        // double). The values are the same: float -> double is exact, and the double result is
        // rounded to float once either way.
        constexpr bool staged = !std::is_same_v<T, double>;
        alignas(64) double stage[staged ? std::size_t(D::Q) * kChunk : 1];
        for (std::ptrdiff_t x0 = first; x0 < last; x0 += std::ptrdiff_t(kChunk)) {
          const std::ptrdiff_t x1 = std::min(last, x0 + std::ptrdiff_t(kChunk)), len = x1 - x0;
#pragma omp simd
          for (std::ptrdiff_t x = x0; x < x1; ++x) op.prepare(std::size_t(x), buf + (x - x0), kChunk);
          op.finish_prepare(std::size_t(x0), std::size_t(x1), buf, kChunk);
          if constexpr (staged) {
            static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
              const T* const src = r[I] + x0;
              double* const s = stage + std::size_t(I) * kChunk;
#pragma omp simd
              for (std::ptrdiff_t i = 0; i < len; ++i) s[i] = double(src[i]);
            });
#pragma omp simd
            for (std::ptrdiff_t x = x0; x < x1; ++x) {
              double f[D::Q];
              const std::ptrdiff_t i = x - x0;
              static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = stage[std::size_t(I) * kChunk + i]; });
              op(f, std::size_t(x), buf + i, kChunk);
              static_for<D::Q>([&](auto I) __attribute__((always_inline)) { stage[std::size_t(I) * kChunk + i] = f[I]; });
            }
            static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
              T* const dst = w[I] + x0;
              const double* const s = stage + std::size_t(I) * kChunk;
#pragma omp simd
              for (std::ptrdiff_t i = 0; i < len; ++i) dst[i] = T(s[i]);
            });
          } else {
#pragma omp simd
            for (std::ptrdiff_t x = x0; x < x1; ++x) {
              T f[D::Q];
              static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = r[I][x]; });
              op(f, std::size_t(x), buf + (x - x0), kChunk);
              static_for<D::Q>([&](auto I) __attribute__((always_inline)) { w[I][x] = f[I]; });
            }
          }
        }
      } else {
#pragma omp simd
        for (std::ptrdiff_t x = first; x < last; ++x) {
          T f[D::Q];
          static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = r[I][x]; });
          if constexpr (requires { op(f, std::size_t(x)); }) op(f, std::size_t(x));  // per-cell data
          else op(f);
          static_for<D::Q>([&](auto I) __attribute__((always_inline)) { w[I][x] = f[I]; });
        }
      }
    };
#pragma omp for schedule(static)
    for (int u = 0; u < units; ++u) {
      const int z = u / runs_per_plane, y0 = (u % runs_per_plane) * kRowsPerRun, y1 = std::min(ny, y0 + kRowsPerRun);
      const std::ptrdiff_t first = std::ptrdiff_t(b.index(0, y0, z)), last = std::ptrdiff_t(b.index(nx - 1, y1 - 1, z)) + 1;
      if (z >= z_lo && z <= z_hi) sweep(op_in, first, last);
      else sweep(op_out, first, last);
    }
  }
  if (odd) apply_links(a, links.post_odd);
  pop.flip();
}

template <class D, class T, class Collision>
void collide_stream(Populations<D, T>& pop, const BoundaryLinks& links, const Collision& collide) {
  collide_stream<D, T>(pop, links, collide, collide, 0, -1);
}

}  // namespace leap::lbm
