// Linear stability of the rest state of the single-phase LBM in a small box, periodic or walled per
// axis: the Jacobian of two steps (one AA-pattern pair, even then odd) by central differences around
// f = 0 (rest, rho = 1), and its largest eigenvalue modulus. Above 1: a growing linear mode.
// Not built by CMake. Build and run (docs/collision.md, "Walls at small tau"):
//   g++ -std=c++20 -O2 -fopenmp -I. -I/usr/include/eigen3 docs/experiments/edge_stability.cpp -o /tmp/edge_stability
//   OMP_NUM_THREADS=1 /tmp/edge_stability TAU_MINUS_HALF OPERATOR NX NY NZ WALLS [FLOOR [v]]
// OPERATOR: cm (D3Q27 central moments), cm19 (D3Q19), bgk, trt (D3Q27). WALLS: the axes with no-slip
// walls on both faces (x, y, z), others periodic; with s the x_max and z_max faces are free-slip.
// FLOOR: the wall floor of lbm/wall_floor.hpp (central moments; 0: none). A fifth argument prints the
// worst mode's modulus per cell. A 4 x 6 x 4 box (2592 unknowns) takes about a minute on one core.
#include <Eigen/Dense>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>
#include "lbm/collision.hpp"
#include "lbm/populations.hpp"
#include "lbm/stream_collide.hpp"
#include "lbm/descriptors.hpp"
#include "lbm/single_phase_impl.hpp"
using namespace leap::lbm;

template <class D, class Op>
double radius(int nx, int ny, int nz, const Faces& faces, const Op& op, const std::vector<std::uint8_t>* mask, double omw,
              bool print_vec) {
  Block b{nx, ny, nz};
  auto links = make_boundary_links<D>(b, faces);
  std::vector<std::size_t> cells;
  for (int z = 0; z < nz; ++z) for (int y = 0; y < ny; ++y) for (int x = 0; x < nx; ++x) cells.push_back(b.index(x, y, z));
  const int n = int(cells.size()) * D::Q;
  Eigen::MatrixXd J(n, n);
  const double eps = 1e-5;
  for (int j = 0; j < n; ++j)
   for (int sg = -1; sg <= 1; sg += 2) {
    Populations<D, double> p(b);
    p.at(j % D::Q, cells[std::size_t(j / D::Q)]) = sg * eps;
    for (int s = 0; s < 2; ++s) {
      if constexpr (std::is_same_v<Op, CentralMoment<D, double, false>>) {
        if (mask) collide_stream<D, double>(p, links, CentralMomentWallFloor<D, double, false>{op, omw, mask->data()});
        else collide_stream<D, double>(p, links, op);
      } else collide_stream<D, double>(p, links, op);
    }
    for (int i = 0; i < n; ++i) J(i, j) = (sg < 0 ? 0.0 : J(i, j)) + sg * p.at(i % D::Q, cells[std::size_t(i / D::Q)]) / (2 * eps);
  }
  Eigen::EigenSolver<Eigen::MatrixXd> es(J, print_vec);
  double r = 0; int k = 0;
  for (int i = 0; i < n; ++i) if (std::abs(es.eigenvalues()[i]) > r) { r = std::abs(es.eigenvalues()[i]); k = i; }
  if (print_vec) {
    const Eigen::VectorXcd v = es.eigenvectors().col(k);
    std::printf("  eigenvalue %.6f%+.6fi\n", es.eigenvalues()[k].real(), es.eigenvalues()[k].imag());
    // |v| per cell (sum over populations), and the momentum per cell
    for (int y = 0; y < ny; ++y) {
      std::printf("  y=%d |v| per cell (x across, z down):\n", y);
      for (int z = 0; z < nz; ++z) { std::printf("   ");
        for (int x = 0; x < nx; ++x) { double s = 0; int c = (z * ny + y) * nx + x; for (int q = 0; q < D::Q; ++q) s += std::norm(v[c * D::Q + q]); std::printf(" %6.3f", std::sqrt(s)); }
        std::printf("\n"); }
    }
  }
  return r;
}

int main(int argc, char** argv) {
  const double taum = std::atof(argv[1]);
  const std::string what = argc > 2 ? argv[2] : "cm";
  const int nx = argc > 3 ? std::atoi(argv[3]) : 6, ny = argc > 4 ? std::atoi(argv[4]) : 2, nz = argc > 5 ? std::atoi(argv[5]) : 6;
  const std::string walls = argc > 6 ? argv[6] : "xz";
  const double floorv = argc > 7 ? std::atof(argv[7]) : 0.0;
  const bool vec = argc > 8;
  Faces f;
  for (auto& x : f) x.type = FaceType::periodic;
  if (walls.find('x') != std::string::npos) f[0].type = f[1].type = FaceType::no_slip;
  if (walls.find('z') != std::string::npos) f[4].type = f[5].type = FaceType::no_slip;
  if (walls.find('y') != std::string::npos) f[2].type = f[3].type = FaceType::no_slip;
  if (walls.find('s') != std::string::npos) { f[1].type = FaceType::free_slip; f[5].type = FaceType::free_slip; }  // one edge: x_min, z_min walls, x_max, z_max free slip
  const double om = 1.0 / (0.5 + taum);
  double r = 0;
  if (what == "cm" || what == "cm19") {
    std::vector<std::uint8_t> mask; const std::vector<std::uint8_t>* mp = nullptr;
    if (floorv > 0) { mask = wall_cell_mask(Block{nx, ny, nz}, f); mp = &mask; }
    if (what == "cm") { CentralMoment<D3Q27, double, false> op{}; op.omega = om; op.omega_bulk = 1; r = radius<D3Q27>(nx, ny, nz, f, op, mp, 1.0 / (0.5 + floorv), vec); }
    else { CentralMoment<D3Q19, double, false> op{}; op.omega = om; op.omega_bulk = 1; r = radius<D3Q19>(nx, ny, nz, f, op, mp, 1.0 / (0.5 + floorv), vec); }
  } else if (what == "bgk") { BGK<D3Q27, double, false> op{}; op.omega = om; r = radius<D3Q27>(nx, ny, nz, f, op, nullptr, 0, vec); }
  else if (what == "trt") { TRT<D3Q27, double, false> op{}; op.omega = om; op.omega_minus = TRT<D3Q27, double, false>::omega_minus_for(om, 3.0 / 16); r = radius<D3Q27>(nx, ny, nz, f, op, nullptr, 0, vec); }
  std::printf("%s tau-1/2=%g grid %dx%dx%d walls %s floor %g: spectral radius of two steps %.12f (per step %.12f)\n", what.c_str(), taum, nx, ny, nz,
              walls.c_str(), floorv, r, std::sqrt(r));
}
