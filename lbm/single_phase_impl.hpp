#pragma once
// The typed solver behind SinglePhase; instantiated in single_phase_<lattice>_<real>.cpp.
#include <cstdint>
#include <stdexcept>
#include <type_traits>
#include <vector>

#include "collision.hpp"
#include "single_phase.hpp"
#include "stream_collide.hpp"
#include "wall_floor.hpp"

namespace leap::lbm {

// The central-moment collision with the wall floor of wall_floor.hpp: the cells marked in wall take
// omega_wall (a larger tau) instead of omega.
template <class D, class T, bool Forced>
struct CentralMomentWallFloor {
  CentralMoment<D, T, Forced> op;
  T omega_wall;
  const std::uint8_t* wall;

  [[gnu::always_inline, gnu::flatten]] inline void operator()(T (&f)[D::Q], std::size_t n) const {
    central_moment_collide<D, T, Forced>(f, wall[n] ? omega_wall : op.omega, op.omega_bulk, op.F);
  }
};

template <class D, class T, template <class, class, bool> class Op>
class SinglePhaseImpl final : public SinglePhase {
 public:
  explicit SinglePhaseImpl(const SinglePhaseConfig& c)
      : SinglePhase(c), pop_(c.block), links_(make_boundary_links<D>(c.block, c.faces)) {
    forced_ = c.force[0] != 0 || c.force[1] != 0 || c.force[2] != 0;
    // The wall floor (wall_floor.hpp), for the central-moment operator whose tau - 1/2 lies below it:
    // the mask stays empty (and the kernel the plain one) unless two walls meet.
    if constexpr (std::is_same_v<Op<D, T, false>, CentralMoment<D, T, false>>)
      if (1.0 / c.omega - 0.5 < c.wall_tau_floor) {
        wall_cells_ = wall_cell_mask(c.block, c.faces);
        omega_wall_ = 1.0 / (0.5 + c.wall_tau_floor);
      }
  }

  int q() const override { return D::Q; }
  std::size_t bytes_per_cell_update() const override { return 2 * D::Q * sizeof(T); }
  const void* raw_data(std::size_t& bytes) const override {
    bytes = sizeof(T) * std::size_t(D::Q) * pop_.stride();
    return pop_.data();
  }

  void initialize_equilibrium(const FlowField& in) override {
    const Block& b = pop_.block();
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t k = in.index(x, y, z), n = b.index(x, y, z);
          const double rho = in.rho[k], u[3] = {in.ux[k], in.uy[k], in.uz[k]};
          const double usq = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
          for (int i = 0; i < D::Q; ++i) {
            const double cu = D::c[i][0] * u[0] + D::c[i][1] * u[1] + D::c[i][2] * u[2];
            pop_.at(i, n) = T(D::w[i] * ((rho - 1) + rho * (3 * cu + 4.5 * cu * cu - 1.5 * usq)));
          }
        }
    if (pop_.odd_next()) throw std::logic_error("initialize_equilibrium on a post-even state");
  }

  void step() override {
    const SinglePhaseConfig& c = config_;
    const std::array<T, 3> F{T(c.force[0]), T(c.force[1]), T(c.force[2])};
    if (forced_) run(make_op<true>(F));
    else run(make_op<false>(F));
    ++steps_;
  }

  void macroscopic(FlowField& out) const override {
    const Block& b = pop_.block();
    out.resize(b.nx, b.ny, b.nz);
    prepare_incoming(pop_, links_);  // fields of the current time level, whatever the parity
    const auto& F = config_.force;
#pragma omp parallel for collapse(2) schedule(static)
    for (int z = 0; z < b.nz; ++z)
      for (int y = 0; y < b.ny; ++y)
        for (int x = 0; x < b.nx; ++x) {
          const std::size_t n = b.index(x, y, z), k = out.index(x, y, z);
          double drho = 0, j[3] = {0, 0, 0};
          for (int i = 0; i < D::Q; ++i) {
            const double f = double(incoming(pop_, i, n));
            drho += f;
            for (int a = 0; a < 3; ++a) j[a] += D::c[i][a] * f;
          }
          const double rho = 1 + drho;
          out.rho[k] = rho;
          out.p[k] = (rho - 1.0) * D::cs2;
          out.ux[k] = (j[0] + 0.5 * F[0]) / rho;
          out.uy[k] = (j[1] + 0.5 * F[1]) / rho;
          out.uz[k] = (j[2] + 0.5 * F[2]) / rho;
        }
  }

  void state(StateArchive& a) override { pop_.state(a, "f"); }

 private:
  template <bool Forced>
  Op<D, T, Forced> make_op(const std::array<T, 3>& F) const {
    const SinglePhaseConfig& c = config_;
    Op<D, T, Forced> op{};
    op.omega = T(c.omega);
    op.F = F;
    if constexpr (requires { op.omega_minus; })
      op.omega_minus = TRT<D, T, Forced>::omega_minus_for(T(c.omega), T(c.trt_magic));
    if constexpr (requires { op.omega_bulk; }) op.omega_bulk = T(c.omega_bulk);
    return op;
  }

  template <bool Forced>
  void run(const Op<D, T, Forced>& op) {
    if constexpr (std::is_same_v<Op<D, T, Forced>, CentralMoment<D, T, Forced>>)
      if (!wall_cells_.empty()) {
        collide_stream<D, T>(pop_, links_, CentralMomentWallFloor<D, T, Forced>{op, T(omega_wall_), wall_cells_.data()});
        return;
      }
    collide_stream<D, T>(pop_, links_, op);
  }

  mutable Populations<D, T> pop_;  // mutable: macroscopic() refreshes ghost slots (a boundary cache)
  BoundaryLinks links_;
  bool forced_ = false;
  std::vector<std::uint8_t> wall_cells_;  // wall_floor.hpp: 1 next to a wall; empty unless the floor applies
  double omega_wall_ = 1.0;
};

template <class D, class T>
std::unique_ptr<SinglePhase> make_typed(const SinglePhaseConfig& c) {
  switch (c.collision) {
    case CollisionKind::bgk: return std::make_unique<SinglePhaseImpl<D, T, BGK>>(c);
    case CollisionKind::trt: return std::make_unique<SinglePhaseImpl<D, T, TRT>>(c);
    case CollisionKind::central_moment: return std::make_unique<SinglePhaseImpl<D, T, CentralMoment>>(c);
  }
  return nullptr;
}

}  // namespace leap::lbm
