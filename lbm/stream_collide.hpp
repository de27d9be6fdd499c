#pragma once
// The fused collide-stream kernel: one pass over memory per time step, in place (AA pattern,
// see populations.hpp), with boundary links applied around odd steps (boundary.hpp).
// Cells are independent within a step (the only slots a cell writes are the ones it read), so
// the x loop is a SIMD loop and results do not depend on the thread count.
#include <array>
#include <cstddef>

#include "boundary.hpp"
#include "populations.hpp"
#include "static_for.hpp"

namespace leap::lbm {

// Below this many cells (or links) a loop runs on one thread: fork/join costs more than it saves.
inline constexpr std::ptrdiff_t kParallelMinimum = 4096;

template <class T>
inline void apply_links(T* a, const std::vector<Link>& links) {
  const std::ptrdiff_t n = std::ptrdiff_t(links.size());
#pragma omp parallel for schedule(static) if (n > kParallelMinimum)
  for (std::ptrdiff_t k = 0; k < n; ++k) a[links[k].target] = a[links[k].source] + T(links[k].add);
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

template <class D, class T, class Collision>
void collide_stream(Populations<D, T>& pop, const BoundaryLinks& links, const Collision& collide) {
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
#pragma omp parallel if (parallel)
  {
    // Thread-local copies indexed by constants only, so they live in registers.
    const std::array<T*, D::Q> r = rd, w = wr;
    const Collision op = collide;
#pragma omp for collapse(2) schedule(static)
    for (int z = 0; z < nz; ++z)
      for (int y = 0; y < ny; ++y) {
        const std::ptrdiff_t row = std::ptrdiff_t(b.index(0, y, z));
#pragma omp simd
        for (std::ptrdiff_t x = row; x < row + nx; ++x) {
          T f[D::Q];
          static_for<D::Q>([&](auto I) __attribute__((always_inline)) { f[I] = r[I][x]; });
          if constexpr (requires { op(f, std::size_t(x)); }) op(f, std::size_t(x));  // per-cell data
          else op(f);
          static_for<D::Q>([&](auto I) __attribute__((always_inline)) { w[I][x] = f[I]; });
        }
      }
  }
  if (odd) apply_links(a, links.post_odd);
  pop.flip();
}

}  // namespace leap::lbm
