#pragma once
// The pressure that balances a force field at rest: grad p = F in the least-squares sense, the
// Poisson problem lap p = div F (the irrotational part of F). Used for the start of a two-phase
// run: an initial drop carries its Laplace pressure from step 0 instead of building it up through
// the artificial compressibility of the velocity-based scheme, whose start-up wave (div u != 0)
// compresses the conservatively transported phi in the bulk (measured: phi = 0.979 at the centre
// of an octant drop at R = 16 after 640 steps when started from p = 0).
// With a density field the least squares are weighted with 1/rho: p minimises the initial
// acceleration's energy, sum (F - grad p)^2 / rho, and solves div((grad p - F) / rho) = 0, the
// pressure of an incompressible fluid that starts from rest. Where the density varies along a level
// of gravity (a bubble, a drop, a wavy surface), rho g is no gradient and the unweighted balance
// leaves its residual where it costs least in force, in the air, as an acceleration of about
// (rho_water / rho_air) g: it blew up a rising bubble at density ratio 1000 in two steps
// (docs/two-phase.md). A base pressure (the hydrostatic column) can be given; the solution is then
// the correction to it.
// Discretisation: 7-point Laplacian, face forces as the mean of the two cells, face density the
// mean of the two cells; a periodic direction wraps, any other face is a zero-flux (Neumann) face,
// so the problem is singular with the constants as null space and the right-hand side is projected
// onto zero mean. Conjugate gradients, preconditioned with the diagonal when weighted; the dot
// products are summed in fixed blocks in a fixed order, so the result does not depend on the
// thread count.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <vector>

#include "lbm/block.hpp"

namespace leap::freesurface {

struct PoissonResult {
  std::vector<double> p;  // interior cells, x fastest, zero mean
  int iterations = 0;
  double relative_residual = 0;
};

namespace detail {

// Sum of term(i) over i < n in blocks of 4096: block sums in parallel, their sum in order.
template <class Term>
inline double fixed_order_sum(std::size_t n, Term term) {
  constexpr std::size_t kBlock = 4096;
  const std::size_t blocks = (n + kBlock - 1) / kBlock;
  std::vector<double> part(blocks, 0.0);
#pragma omp parallel for schedule(static) if (blocks > 4)
  for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(blocks); ++k) {
    double s = 0;
    const std::size_t end = std::min(n, std::size_t(k + 1) * kBlock);
    for (std::size_t i = std::size_t(k) * kBlock; i < end; ++i) s += term(i);
    part[std::size_t(k)] = s;
  }
  double s = 0;
  for (double v : part) s += v;
  return s;
}
inline double fixed_order_dot(const std::vector<double>& a, const std::vector<double>& b) {
  return fixed_order_sum(a.size(), [&](std::size_t i) { return a[i] * b[i]; });
}
// The plain sum: the same numbers as the dot product with a vector of ones (x * 1 is exact).
inline double fixed_order_sum(const std::vector<double>& a) {
  return fixed_order_sum(a.size(), [&](std::size_t i) { return a[i]; });
}

}  // namespace detail

// F: three components on the interior cells (x fastest), lattice units (dx = 1). density (optional):
// rho per cell, weights 1 / rho; base (optional): a pressure already given, whose face differences
// are taken off F (the result is the correction to it).
inline PoissonResult balancing_pressure(const std::array<int, 3>& n, const std::array<bool, 3>& periodic,
                                        std::array<std::vector<double>, 3> F, double tolerance = 1e-10,
                                        int max_iterations = 5000, const std::vector<double>* density = nullptr,
                                        const std::vector<double>* base = nullptr) {
  const std::size_t N = std::size_t(n[0]) * n[1] * n[2];
  const std::ptrdiff_t stride[3] = {1, n[0], std::ptrdiff_t(n[0]) * n[1]};
  // Neighbour of cell k with coordinate q along axis a, step s = +-1; -1 where the face is a wall.
  auto neighbour = [&](std::size_t k, int a, int q, int s) -> std::ptrdiff_t {
    const int r = q + s;
    if (r >= 0 && r < n[a]) return std::ptrdiff_t(k) + s * stride[a];
    if (!periodic[a]) return -1;
    return std::ptrdiff_t(k) + (r < 0 ? (n[a] - 1) : -(n[a] - 1)) * stride[a];
  };
  // out[k] = sum over the open faces of cell k of term(k, m, a, d), m the neighbour across the
  // face along axis a in direction d = +-1 (wall faces carry nothing).
  auto face_sum = [&](std::vector<double>& out, auto&& term) {
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < n[2]; ++z)
      for (int yy = 0; yy < n[1]; ++yy)
        for (int xx = 0; xx < n[0]; ++xx) {
          const std::size_t k = lbm::linear_index(xx, yy, z, n[0], n[1]);
          const int q[3] = {xx, yy, z};
          double s = 0;
          for (int a = 0; a < 3; ++a)
            for (int d = -1; d <= 1; d += 2) {
              const std::ptrdiff_t m = neighbour(k, a, q[a], d);
              if (m >= 0) s += term(k, std::size_t(m), a, d);
            }
          out[k] = s;
        }
  };
  // Face weight: 1, or 1 / rho with the face density the mean of the two cells.
  const auto beta = [&](std::size_t k, std::size_t m) { return density ? 2.0 / ((*density)[k] + (*density)[m]) : 1.0; };
  auto apply = [&](const std::vector<double>& x, std::vector<double>& y) {  // y = -div(beta grad x)
    face_sum(y, [&](std::size_t k, std::size_t m, int, int) { return beta(k, m) * (x[k] - x[m]); });
  };
  // b = -div(beta (F - grad base)) with face values (F_k + F_m) / 2; zero flux through walls.
  std::vector<double> b(N, 0.0);
  face_sum(b, [&](std::size_t k, std::size_t m, int a, int d) {
    double f = 0.5 * (F[std::size_t(a)][k] + F[std::size_t(a)][m]);
    if (base) f -= d * ((*base)[m] - (*base)[k]);
    return -d * beta(k, m) * f;
  });
  for (auto& c : F) std::vector<double>().swap(c);  // not needed any more (peak memory of the set-up)
  const double mean_b = detail::fixed_order_sum(b) / double(N);
  for (double& v : b) v -= mean_b;
  // Jacobi preconditioner (weighted only): the inverse of the diagonal, sum of the face weights.
  std::vector<double> inv_diag;
  if (density) {
    inv_diag.assign(N, 0.0);
    face_sum(inv_diag, [&](std::size_t k, std::size_t m, int, int) { return beta(k, m); });
    for (double& v : inv_diag) v = v > 0 ? 1.0 / v : 0.0;
  }
  auto precondition = [&](const std::vector<double>& r, std::vector<double>& z) {
    if (!density) return;  // z is r
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(N); ++k) z[std::size_t(k)] = inv_diag[std::size_t(k)] * r[std::size_t(k)];
  };

  PoissonResult res;
  res.p.assign(N, 0.0);
  const double bb = detail::fixed_order_dot(b, b);
  if (bb == 0) return res;
  std::vector<double> r = std::move(b), Ad(N, 0.0), z;  // the residual starts as b (peak memory: b is not kept)
  if (density) z.assign(N, 0.0);
  std::vector<double>& zr = density ? z : r;  // the preconditioned residual
  precondition(r, zr);
  std::vector<double> d = zr;
  double rz = density ? detail::fixed_order_dot(r, zr) : bb;
  for (int it = 0; it < max_iterations; ++it) {
    apply(d, Ad);
    const double alpha = rz / detail::fixed_order_dot(d, Ad);
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(N); ++k) {
      res.p[std::size_t(k)] += alpha * d[std::size_t(k)];
      r[std::size_t(k)] -= alpha * Ad[std::size_t(k)];
    }
    const double rr_new = detail::fixed_order_dot(r, r);
    res.iterations = it + 1;
    res.relative_residual = std::sqrt(rr_new / bb);
    if (res.relative_residual < tolerance) break;
    precondition(r, zr);
    const double rz_new = density ? detail::fixed_order_dot(r, zr) : rr_new;
    const double beta_cg = rz_new / rz;
    rz = rz_new;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t k = 0; k < std::ptrdiff_t(N); ++k) d[std::size_t(k)] = zr[std::size_t(k)] + beta_cg * d[std::size_t(k)];
  }
  const double mean_p = detail::fixed_order_sum(res.p) / double(N);
  for (double& v : res.p) v -= mean_p;
  return res;
}

}  // namespace leap::freesurface
