#pragma once
// Conservative Allen-Cahn phase field, lattice-Boltzmann form (DESIGN 2; Fakhari, Mitchell,
// Leonardi & Bolster 2017, Phys. Rev. E 96, 053301):
//   d(phi)/dt + div(phi u) = div[ M ( grad(phi) - 4 phi (1 - phi) / W n ) ],  n = grad(phi)/|grad(phi)|
//   h_i^eq = phi Gamma_i(u),  F_i = w_i 4 phi (1 - phi) / W (c_i . n),  hbar^eq = h^eq - F/2,
//   M = c_s^2 (tau_phi - 1/2): the first moment relaxes at omega_phi = 1 / (1/2 + 3 M), all
//   other moments at 1 (set to hbar^eq).
// phi = 1 water, 0 air. Streams in place (AA pattern) with the lbm/ kernels; walls are
// bounce-back for h (no flux). Wetting (DESIGN 2; Fakhari & Bolster 2017, J. Comput. Phys. 334,
// 620): n_s . grad(phi) = -(4/W) cos(theta) phi (1 - phi) at a wall (n_s into the fluid, theta the
// contact angle measured through the water), imposed through the ghost phi behind the wall. For
// the equilibrium profile phi = 1 / (1 + exp(-4 psi / W)) the condition says n_s . grad(psi) =
// -cos(theta) for the signed distance psi = (W/4) ln(phi / (1 - phi)), so the ghost, one cell
// behind the fluid cell, takes psi_s = psi_f + cos(theta):
//   phi_s = phi_f / (phi_f + (1 - phi_f) exp(-4 cos(theta) / W)),
// exact for a flat interface meeting the wall at theta. (The finite-difference form of the same
// condition, phi_s - phi_f = (4/W) cos(theta) phi_w (1 - phi_w) at the half-way phi_w, is only
// first-order in the tails of a W = 4 profile: a drop set to 30 degrees spread to 26.2 and was
// still spreading, docs/two-phase.md.) Periodic ghosts are images, free-slip ghosts copies (zero
// gradient). The velocity is an input field on the padded block, owned by the hydrodynamics.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "lbm/boundary.hpp"
#include "lbm/descriptors.hpp"
#include "lbm/populations.hpp"
#include "lbm/solid.hpp"
#include "lbm/static_for.hpp"
#include "lbm/stream_collide.hpp"

namespace leap::freesurface {

struct PhaseFieldParams {
  double mobility = 0.05;  // M, lattice units
  double width = 4.0;      // W, cells
  // Contact angle (radians, through the water) per face, in lbm::Faces order (x_min, x_max, ...);
  // used on wall faces (no_slip, moving_wall) only.
  std::array<double, 6> contact_angle{M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2, M_PI / 2};
  // Per face: phi carried in or out by the face velocity (velocity faces); 0 on walls (no flux).
  std::array<double, 6> face_phase{0, 0, 0, 0, 0, 0};
};

// The ghost value that imposes the wetting condition, with E = exp(-4 s / W), s the sum of
// cos(theta) over the walls crossed (one for a face, two or three behind an edge or a corner).
// phi_f outside [0, 1] (round-off of the transport) keeps its excess: the ghost is continuous.
inline double wetting_ghost(double phi_f, double E) {
  const double f = std::min(std::max(phi_f, 0.0), 1.0);
  return f / (f + (1.0 - f) * E) + (phi_f - f);
}

template <class D, class T>
class AllenCahn {
 public:
  AllenCahn(const lbm::Block& b, const lbm::Faces& faces, const PhaseFieldParams& p)
      : block_(b), params_(p), h_(b), links_(make_links(b, faces, p)), ghosts_(make_ghost_map(b, faces, p)),
        off27_(lbm::neighbour_offsets<lbm::D3Q27>(b)), phi_(b.padded_cells(), 0.0) {}

  const lbm::Block& block() const { return block_; }
  // phi on the padded block (ghost values are boundary images).
  const std::vector<double>& phi() const { return phi_; }

  // Sets h to equilibrium for phi (interior, x fastest) at rest.
  void initialize(const std::vector<double>& phi_interior) {
    const lbm::Block& b = block_;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t n = b.index(x, y, z);
          const double ph = phi_interior[b.interior_index(x, y, z)];
          phi_[n] = ph;
          for (int i = 0; i < D::Q; ++i) h_.at(i, n) = T(ph * D::w[i]);
        }
    fill_ghosts();
  }

  // One step with the velocity (lattice units) on the padded block, component a at [a * cells + n]:
  // the collide-stream, then phi from the streamed populations.
  void step(const std::vector<double>& velocity) {
    collide_stream(velocity);
    update_phi();
  }
  void collide_stream(const std::vector<double>& velocity) {
    const double omega = 1.0 / (0.5 + 3.0 * params_.mobility);
    const Collide op{phi_.data(), velocity.data(), block_.padded_cells(), off27_, omega, 4.0 / params_.width};
    lbm::collide_stream<D, T>(h_, links_, op);
  }
  // phi = sum of the incoming h (interior), ghosts, wetting values.
  void update_phi() {
    const lbm::Block& b = block_;
    lbm::prepare_incoming(h_, links_);
    // Per direction the slot and offset that incoming() reads, so the loop has no branch.
    std::array<const T*, D::Q> src;
    for (int i = 0; i < D::Q; ++i)
      src[std::size_t(i)] = h_.odd_next() ? h_.data() + std::size_t(D::opp[i]) * h_.stride() - b.offset(D::c[i])
                                          : h_.data() + std::size_t(i) * h_.stride();
    double* const phi = phi_.data();
    // Whole planes as one index range (x ghost cells included, refilled by fill_ghosts below).
#pragma omp parallel for schedule(static)
    for (int z = 0; z < b.nz; ++z) {
      const std::array<const T*, D::Q> r = src;
      const std::ptrdiff_t first = std::ptrdiff_t(b.index(0, 0, z)), last = std::ptrdiff_t(b.index(b.nx - 1, b.ny - 1, z)) + 1;
#pragma omp simd
      for (std::ptrdiff_t n = first; n < last; ++n) {
        double s = 0;
        lbm::static_for<D::Q>([&](auto I) __attribute__((always_inline)) { s += double(r[I][n]); });
        phi[n] = s;
      }
    }
    fill_ghosts();
    apply_solid_ghosts();
  }

  // sum of phi over the interior: conserved to round-off in closed and periodic boxes. Solid cells
  // count with their transported phi (sum h), not the wetting value their stencils see.
  double total() const {
    double s = 0;
    const lbm::Block& b = block_;
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) s += phi_[b.index(x, y, z)];
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k) s += transported_[k] - phi_[solid_ghosts_[k].cell];
    return s;
  }

  // phi for the hydrodynamic density near a body (two_phase.hpp, PhaseFieldInterfaceT): in the solid
  // cells that carry a wetting value, the smaller of it and their probe's phi, so that no surface
  // cell is denser than the fluid outside it (a hydrophilic body: the probe's phi, a zero gradient
  // along the normal; a hydrophobic one: the wetting value, as everywhere else).
  // Whether that differs from phi anywhere: some surface cell's wetting value above its probe's phi
  // (a hydrophilic body touching the heavy phase). Otherwise the hydrodynamic step takes phi itself.
  bool density_phase_differs() const {
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k)
      if (probe_[k] < phi_[solid_ghosts_[k].cell]) return true;
    return false;
  }
  void phi_for_density(std::vector<double>& out) const {
    out = phi_;
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k) {
      double& v = out[solid_ghosts_[k].cell];
      v = std::min(v, probe_[k]);
    }
  }

  // Wetting on immersed bodies (DESIGN 2, 4): a solid cell next to the fluid takes, for the
  // stencils of its fluid neighbours, the phi of the equilibrium profile meeting the body at its
  // contact angle: from phi_p interpolated at a probe point a distance L out along the body
  // normal, phi_s = wetting_ghost(phi_p, exp(-4 L cos(theta) / W)) (the wall rule of the header
  // with the true normal distance). The populations of solid cells keep transporting their own
  // phi, so the phase mass stays conserved. Applied after every phi update until replaced.
  // Cells must be interior cells; the probe stencils may reach into the ghost layer.
  void set_solid_ghosts(const std::vector<lbm::SolidSurfaceCell>& cells) {
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k) phi_[solid_ghosts_[k].cell] = transported_[k];
    solid_ghosts_ = cells;
    E_.resize(cells.size());
    for (std::size_t k = 0; k < cells.size(); ++k) E_[k] = std::exp(-4.0 * cells[k].distance * cells[k].cos_theta / params_.width);
    apply_solid_ghosts();
  }

  // Checkpoints (lbm/state.hpp): the populations and phi with its ghosts, phi as the populations
  // carry it: in a body's wetting cells the transported value, which the next placement puts back
  // before it sets the new wetting values (set_solid_ghosts), so a restore starts with no wetting
  // cells of its own.
  void state(lbm::StateArchive& a) {
    h_.state(a, "h");
    std::vector<double> wetting(solid_ghosts_.size());
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k) {
      wetting[k] = phi_[solid_ghosts_[k].cell];
      phi_[solid_ghosts_[k].cell] = transported_[k];
    }
    a.array("phi", phi_.data(), phi_.size());
    if (a.restoring()) {
      solid_ghosts_.clear();
      E_.clear();
      transported_.clear();
      probe_.clear();
      return;
    }
    for (std::size_t k = 0; k < solid_ghosts_.size(); ++k) phi_[solid_ghosts_[k].cell] = wetting[k];
  }

 private:
  struct Collide {
    const double *phi, *u;
    std::size_t cells;
    std::array<std::ptrdiff_t, 27> off;  // D3Q27 neighbour offsets of the normal's stencil
    double omega, four_over_w;

    // n = grad(phi)/|grad(phi)| with the isotropic D3Q27 stencil grad = 3 sum w_i c_i phi(x + c_i),
    // computed here rather than stored by a pass of its own (phi's planes are in cache).
    [[gnu::always_inline]] inline void normal(std::size_t c, double& nx, double& ny, double& nz) const {
      using S = lbm::D3Q27;
      double g[3] = {0, 0, 0};
      lbm::static_for<S::Q>([&](auto I) __attribute__((always_inline)) {
        constexpr int i = I;
        lbm::accumulate_gradient<S, i>(g, phi[std::size_t(std::ptrdiff_t(c) + off[i])]);
      });
      const double mag = std::sqrt(g[0] * g[0] + g[1] * g[1] + g[2] * g[2]);
      // DESIGN 2: guard |grad phi| < 1e-8; both sides computed and selected (vectorizes).
      const double inv = mag > 1e-8 ? 1.0 / std::max(mag, 1e-8) : 0.0;
      nx = g[0] * inv;
      ny = g[1] * inv;
      nz = g[2] * inv;
    }

    [[gnu::always_inline, gnu::flatten]] inline void operator()(T (&h)[D::Q], std::size_t n) const {
      // phi = sum h of this cell, the same sum in the same order as update_phi(), so bitwise the
      // stored phi except in solid cells, whose stored phi is the wetting value (set_solid_ghosts).
      double ph = 0;
      lbm::static_for<D::Q>([&](auto I) __attribute__((always_inline)) { ph += double(h[I]); });
      const double ux = u[n], uy = u[cells + n], uz = u[2 * cells + n];
      double nx, ny, nz;
      normal(n, nx, ny, nz);
      const double src = four_over_w * ph * (1.0 - ph);
      const double usq = 1.5 * (ux * ux + uy * uy + uz * uz);
      double heq[D::Q], F[D::Q], jx = 0, jy = 0, jz = 0;
      lbm::static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
        constexpr int i = I;
        const double cu = lbm::cdot<D, i>(ux, uy, uz);
        F[i] = D::w[i] * src * lbm::cdot<D, i>(nx, ny, nz);
        heq[i] = ph * D::w[i] * (1.0 + 3.0 * cu + 4.5 * cu * cu - usq) - 0.5 * F[i];
        const double neq = double(h[i]) - heq[i];
        lbm::accumulate<D::c[i][0]>(jx, neq);
        lbm::accumulate<D::c[i][1]>(jy, neq);
        lbm::accumulate<D::c[i][2]>(jz, neq);
      });
      const double keep = (1.0 - omega) / D::cs2;
      lbm::static_for<D::Q>([&](auto I) __attribute__((always_inline)) {
        constexpr int i = I;
        h[i] = T(heq[i] + keep * D::w[i] * lbm::cdot<D, i>(jx, jy, jz) + F[i]);
      });
    }
  };

  // No flux of phi through a wall; through a face with a normal velocity (inflow or outflow) the
  // flux phi_face u.n, by the same bounce-back with the velocity times face_phase.
  static lbm::BoundaryLinks make_links(const lbm::Block& b, lbm::Faces faces, const PhaseFieldParams& p) {
    for (int k = 0; k < 6; ++k)
      for (double& v : faces[std::size_t(k)].velocity) v *= p.face_phase[std::size_t(k)];
    return lbm::make_boundary_links<D>(b, faces);
  }

  void apply_solid_ghosts() {
    const std::size_t m = solid_ghosts_.size();
    transported_.resize(m);
    probe_.resize(m);
    for (std::size_t k = 0; k < m; ++k) {  // all probes before any write: no order dependence
      const lbm::SolidSurfaceCell& g = solid_ghosts_[k];
      double v = 0;
      for (int i = 0; i < 8; ++i) v += g.weight[std::size_t(i)] * phi_[g.source[std::size_t(i)]];
      probe_[k] = v;
      transported_[k] = phi_[g.cell];
    }
    for (std::size_t k = 0; k < m; ++k) phi_[solid_ghosts_[k].cell] = wetting_ghost(probe_[k], E_[k]);
  }

  // Ghost phi: periodic image, or from the adjacent interior cell: a copy (zero normal gradient)
  // or, behind a wall with a contact angle other than 90 degrees, the wetting value. A ghost
  // beyond an edge or a corner of two walls sums the walls' coefficients. Built once.
  struct Ghost {
    std::size_t ghost, source;
    double E;  // wetting factor exp(-4 s / W); exactly 1: a copy
  };
  static std::vector<Ghost> make_ghost_map(const lbm::Block& b, const lbm::Faces& faces, const PhaseFieldParams& prm) {
    std::vector<Ghost> map;
    const int n[3] = {b.nx, b.ny, b.nz};
    lbm::for_each_ghost(b, [&](int x, int y, int z) {
      int p[3] = {x, y, z};
      double shift = 0;
      for (int a = 0; a < 3; ++a) {
        if (p[a] >= 0 && p[a] < n[a]) continue;
        const int face = 2 * a + (p[a] < 0 ? 0 : 1);
        const lbm::FaceType t = faces[std::size_t(face)].type;
        if (t == lbm::FaceType::no_slip || t == lbm::FaceType::moving_wall) {
          const double c = std::cos(prm.contact_angle[std::size_t(face)]);
          if (std::abs(c) > 1e-12) shift += c;  // 90 degrees: exactly a copy
        }
        p[a] = t == lbm::FaceType::periodic ? (p[a] + n[a]) % n[a] : (p[a] < 0 ? 0 : n[a] - 1);
      }
      map.push_back({b.index(x, y, z), b.index(p[0], p[1], p[2]), shift == 0 ? 1.0 : std::exp(-4.0 * shift / prm.width)});
    });
    return map;
  }

  void fill_ghosts() {
    const std::ptrdiff_t n = std::ptrdiff_t(ghosts_.size());
#pragma omp parallel for schedule(static) if (n > lbm::kParallelMinimum)
    for (std::ptrdiff_t k = 0; k < n; ++k) {
      const Ghost& g = ghosts_[std::size_t(k)];
      phi_[g.ghost] = g.E == 1.0 ? phi_[g.source] : wetting_ghost(phi_[g.source], g.E);
    }
  }

  lbm::Block block_;
  PhaseFieldParams params_;
  lbm::Populations<D, T> h_;
  lbm::BoundaryLinks links_;
  std::vector<Ghost> ghosts_;
  std::array<std::ptrdiff_t, 27> off27_;
  std::vector<double> phi_;
  std::vector<lbm::SolidSurfaceCell> solid_ghosts_;
  std::vector<double> E_, transported_, probe_;  // per solid ghost: wetting factor, its sum h, the probe's phi
};

}  // namespace leap::freesurface
