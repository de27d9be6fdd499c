#pragma once
// Single-phase LBM solver on one block: populations, boundary links and a collision operator,
// chosen at run time once (lattice, precision, operator) and then fixed at compile time inside.
#include <array>
#include <cstddef>
#include <memory>
#include <string>
#include <vector>

#include "block.hpp"
#include "boundary.hpp"
#include "state.hpp"
#include "wall_floor.hpp"

namespace leap::lbm {

enum class LatticeKind { d3q19, d3q27 };
enum class CollisionKind { bgk, trt, central_moment };
enum class Precision { float64, float32 };

struct SinglePhaseConfig {
  Block block;
  Faces faces;
  LatticeKind lattice = LatticeKind::d3q19;
  CollisionKind collision = CollisionKind::bgk;
  Precision precision = Precision::float64;
  double omega = 1.0;              // 1 / tau (shear)
  double trt_magic = 3.0 / 16.0;   // TRT Lambda
  double omega_bulk = 1.0;         // central moment: bulk rate
  // Central moment: least tau - 1/2 in the cells next to a no-slip or moving wall where two walls
  // meet (wall_floor.hpp); 0 switches the floor off.
  double wall_tau_floor = kSinglePhaseWallTauFloor;
  std::array<double, 3> force{0, 0, 0};  // body-force density, lattice units
};

// Macroscopic fields on the interior cells, x fastest, lattice units. p is the pressure relative
// to the reference state; phi (two-phase models only, else empty) the phase field.
struct FlowField {
  int nx = 0, ny = 0, nz = 0;
  std::vector<double> rho, ux, uy, uz, p, phi;
  std::vector<double> solid;  // immersed-body volume fraction per cell (empty without a body)
  void resize(int x, int y, int z);
  std::size_t index(int x, int y, int z) const { return linear_index(x, y, z, nx, ny); }
};

class SinglePhase {
 public:
  virtual ~SinglePhase() = default;
  virtual void initialize_equilibrium(const FlowField& init) = 0;
  virtual void step() = 0;
  virtual void macroscopic(FlowField& out) const = 0;
  virtual void state(StateArchive& a) = 0;  // checkpoints (state.hpp)
  virtual int q() const = 0;
  virtual std::size_t bytes_per_cell_update() const = 0;  // populations read + written
  virtual const void* raw_data(std::size_t& bytes) const = 0;
  const Block& block() const { return config_.block; }
  const SinglePhaseConfig& config() const { return config_; }
  long steps_done() const { return steps_; }

 protected:
  explicit SinglePhase(const SinglePhaseConfig& c) : config_(c) {}
  SinglePhaseConfig config_;
  long steps_ = 0;
};

std::unique_ptr<SinglePhase> make_single_phase(const SinglePhaseConfig& config);

std::string lattice_name(LatticeKind k);
std::string collision_name(CollisionKind k);
std::string precision_name(Precision p);

}  // namespace leap::lbm
