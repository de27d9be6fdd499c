#pragma once
// One immersed body coupled to the fluid (DESIGN 4 and 5), in lattice units on the padded block:
//   placement (stage 1, before the fluid step): the body at t^n on the grid (map): the forcing
//     weight B, the solid volume fraction V, the target velocity u_s, and the surface cells where the
//     phase field takes the body's wetting value and whose targets come from ghost-cell
//     extrapolation (ghost_targets);
//   the hydrodynamic step forces the fluid towards u_s and stores rho a_b per cell (lbm/solid.hpp);
//   load (stage 4): the hydrodynamic force and torque on the body from the step just taken;
//   Newton-Euler (stage 5): CVODE advances the body over the step with the load held constant.
// The fluid is read through FluidAccess, so every piece can be tested on a fluid with known fields.
//
// The load of a no-slip body, with the internal-fluid terms of Kempe & Froehlich (2012,
// J. Comput. Phys. 231, 3663, eq. 18-19):
//   F_h = -sum rho a_b + (M^{n+1} - M^n) / dt - (sum V rho) g,
// the forcing's reaction, the rate of change of the momentum M = sum B rho j of the fluid inside the
// body (j the first moment of the populations, what the next collision starts from), and minus the
// weight of that fluid (gravity acts on it in the fluid step; the body's own weight is added by the
// rigid-body equations), V = 1/2 - psi so that the buoyancy is that of the body's own volume, not of
// its staircase; the torque about x_G likewise with r x. M^{n+1} is over this step's map and M^n over
// the last step's, so that the difference also holds the momentum of the cells the moving body swept
// (the surface term of the Reynolds transport theorem): the sum over steps telescopes, and body plus
// outside fluid conserve momentum. (With both over the same map, a free sphere in a periodic box
// gained 3 % momentum in 200 steps: measured.) The sums run in increasing cell order, so they do
// not depend on the thread count.
// With j (not the half-force velocity u = j + a / 2) in M, the momentum of the fluid outside the
// body plus the body's is conserved exactly where the fluid density is uniform: streaming conserves
// momentum, so sum over all cells of rho (j^{n+1} - j^n) = sum rho a_b, of which the inside takes
// M^{n+1} - M^n. Measured with u in M instead: a sphere of density 1.14 launched through still water
// lost 49 % of its speed in the first step. M takes the forcing's own weights (B, not V): a cell the
// moving body newly covers receives the forcing rho (u_s - u) once, and M^{n+1} - M^n must count all
// of it. Measured with V in M: a sphere entering water at 2.17 m/s was braked about four times too
// hard.
// With [body] inside = "outside" (CouplingOptions::content_free) the content of the body does not
// push it. M^{n+1} - M^n is taken as
//   sum over the cells in both maps of (B rho)^{n+1} (j^{n+1} - j^n)
//   + rho_x (sum over the cells joining the map of B j^{n+1} - sum over those leaving it of B j^n),
// rho_x the mean density of the joining and leaving cells: the change of the inside fluid's velocity,
// not of its mass. Where the density is uniform this is M^{n+1} - M^n itself, so the momentum
// bookkeeping above is unchanged. Where it is not (a body crossing the water surface), the mass
// of the inside changes as the body moves through the surface (its density follows the fluid
// outside: freesurface/two_phase.hpp), and d(m) u is no force anyone applied: the model carries u,
// not rho u, so the inside obeys rho Du/Dt = forces, and the load needs sum rho Du/Dt. The joining
// cells at the front and the leaving cells at the back (air and water, for a body leaving the
// water) take one density, because that exchange is the body's motion through its own volume, not
// a flux of mass. This term was measured only together with the rest of "outside" (docs/bodies.md,
// "The inside of a body"; rigid_exit); with "transported" the load takes the plain difference.
//
// A free-slip body: the ghost cells take the body's velocity only for the normal component and their
// probe's tangential velocity, so the fluid slides along the surface. Its load is the surface
// pressure alone, F_h = -sum p n dA over the outermost layer of surface cells (0 < depth <= 1 cell,
// each with the same area dA, set so that sum (r . n) dA = 3 V), p the pressure at the cell's probe
// less the hydrostatic head from the probe to the surface: no friction, and no internal-fluid terms
// (the buoyancy is in the pressure). Why not the forcing's reaction: with the slip targets the fluid
// in the surface band moves with the outside flow, and the band's exchange with the rigid interior
// came into the load; a sphere entering water at 2.17 m/s then slowed to 0.62 m/s within 6 ms
// (measured, D = 12.7 cells).
//
// A body centred on symmetry planes (free-slip faces) gets the load of its mirror images too.
#include <array>
#include <cstddef>
#include <utility>
#include <vector>

#include "immersed_body.hpp"
#include "lbm/block.hpp"
#include "lbm/state.hpp"
#include "lbm/solid.hpp"
#include "lbm/units.hpp"

namespace leap::body {

// The grid in SI: cell (i, j, k) has its centre at origin + (i + 1/2, j + 1/2, k + 1/2) dx.
struct Grid {
  lbm::Block block;
  Vec3 origin = Vec3::Zero();
  lbm::Units units;
  Vec3 cell_centre(int x, int y, int z) const { return origin + units.dx * Vec3(x + 0.5, y + 0.5, z + 0.5); }
};

// What the coupling reads from the fluid, lattice units, padded block.
class FluidAccess {
 public:
  virtual ~FluidAccess() = default;
  // u at the current time level, component a of padded cell n at [a * cells + n], ghost layer filled.
  virtual const std::vector<double>& velocity() const = 0;
  // Call once before a batch of the reads below.
  virtual void prepare_read() = 0;
  virtual double density(std::size_t n) const = 0;  // rho of padded cell n
  virtual double pstar(std::size_t n) const = 0;    // p* = sum g, interior cells
  virtual std::array<double, 3> population_momentum(std::size_t n) const = 0;  // j = sum c_i g_i
  // The body's surface cells after each map: the phase field takes the wetting value there.
  virtual void set_solid_surface(const std::vector<lbm::SolidSurfaceCell>& surface) = 0;
  // The solid field the next steps force towards (its owner keeps it filled).
  virtual void set_solid(lbm::SolidField* field) = 0;
};

// Adds the body to the solid field (B = max over bodies where they overlap): the cells whose centres
// lie inside the body, and those outside within forced_outside cells of the surface (their targets
// come from the same linear profile as the ghost cells', here an interpolation between the wall and
// the probe, so the wall stays at the surface; at 0.5 every cell the body covers in part is forced,
// and a fin thinner than a cell still has a forced cell across it wherever a link crosses it
// head-on); the field's `cells` and `surface` lists come out in increasing cell order. Only cells within the
// body's world bounding box (plus the surface band) are visited, and bricks of cells that the
// signed distance at their centre puts wholly inside or outside are filled without a query per
// cell; the result is the same as a query per cell and does not depend on the thread count.
void map_body(const ImmersedBody& body, const Grid& g, lbm::SolidField& field, double forced_outside = 0);

// The target of a ghost cell (lbm/solid.hpp), linear through the wall velocity u_w at the surface
// and the fluid velocity u_p at the probe, u_g = u_w - (u_p - u_w) d / 2 (d the cell's depth below
// the surface, negative outside it); free slip: that for the normal component, the probe's tangential velocity.
std::array<double, 3> ghost_target(const lbm::SolidSurfaceCell& s, const std::array<double, 3>& u_probe, bool free_slip);
// The fluid velocity at a surface cell's probe (trilinear).
std::array<double, 3> probe_velocity(const lbm::SolidSurfaceCell& s, const std::vector<double>& u, std::size_t cells);

// At a surface cell's probe (trilinear; p* of the interior cell next to a probe cell in the ghost
// layer): g . n, P = p* rho (= p / c_s^2) and rho.
struct ProbePressure {
  double gn = 0, P = 0, rho = 0;
};
ProbePressure probe_pressure(const lbm::SolidSurfaceCell& s, const FluidAccess& fluid, const lbm::Block& b,
                             const std::array<double, 3>& g_lat);

// The fluid inside a body: M = sum B rho j, its angular momentum about x_G, sum V rho r and sum V rho;
// per forced cell (increasing cell order) its B rho, j and r x j, for the load's content-free
// difference (Coupling::forcing_load).
struct InsideFluid {
  Vec3 momentum = Vec3::Zero(), angular = Vec3::Zero(), weight_moment_arm = Vec3::Zero();
  double mass = 0;
  std::vector<std::size_t> cells;
  std::vector<double> forced_density;  // B rho
  std::vector<double> j, arm_cross_j;  // 3 per cell
};

// M^{n+1} - M^n (force) and the same for the angular momentum (torque), without the change of the
// inside's content (the comment at the top).
std::pair<Vec3, Vec3> inside_change(const InsideFluid& before, const InsideFluid& after);

// The load in lattice units: force and torque about x_G.
struct LatticeLoad {
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
};

struct CouplingOptions {
  bool free_slip = false;      // [body] wall = "free_slip"
  bool sets_pressure = false;  // the ghost and solid cells' pressure targets (lbm/solid.hpp)
  // The forced cells' P: the harmonic extension of the fluid's P around the body (two-phase cases),
  // not the probes' values and their least-squares plane (one-fluid cases; Coupling::ghost_targets).
  bool harmonic_pressure = false;
  // The load's M^{n+1} - M^n without the change of the inside's content (inside_change; two-phase
  // cases with [body] inside = "outside"), else the plain difference of the sums.
  bool content_free = false;
  std::array<double, 3> gravity_lattice{0, 0, 0};
  // Per axis, whether the body's centre lies on a symmetry plane normal to it.
  std::array<bool, 3> mirror{false, false, false};
  // [body] virtual_mass = C: the body moves as if C times its own mass (and inertia) heavier, with the
  // force of that extra mass's last acceleration added back (DESIGN 4: an accepted stabiliser),
  //   (m + C m) a^n = F^n + m g + C m a^(n-1),  i.e. the applied load F'^n = (F^n + C F'^(n-1)) / (1 + C).
  // Why: the explicit coupling answers a change of the body's velocity within one step with the
  // reaction of the fluid in its ghost and surface cells (about two cells deep); where that fluid
  // outweighs the body (a thin swimmer), the velocity flips sign every step and grows. The linear
  // recursion above is stable for C > (r - 2) / 4, r the ratio of that reacting mass to the body's.
  // The applied load lags the fluid's by C / (1 + C) of its last change, so fluid plus body momentum
  // is conserved up to that lag. 0 (the default) applies the load as it comes.
  double virtual_mass = 0;
  // [body] forced_outside = b (cells): the cells whose centres lie outside the surface but within b
  // of it are forced too, to the value between the wall and the probe (map_body).
  double forced_outside = 0;
};

class Coupling {
 public:
  // Maps the body once and hands the map to the fluid.
  Coupling(ImmersedBody& body, const Grid& grid, const CouplingOptions& options, FluidAccess& fluid);

  ImmersedBody& body() { return body_; }
  const ImmersedBody& body() const { return body_; }
  lbm::SolidField& field() { return field_; }
  const lbm::SolidField& field() const { return field_; }
  const Grid& grid() const { return grid_; }
  double mirror_factor() const { return mirror_factor_; }
  // The unit vector against gravity (y without gravity): what body.csv's low and high are along.
  Vec3 up() const {
    const auto& g = options_.gravity_lattice;
    const Vec3 v(-g[0], -g[1], -g[2]);
    return v.norm() > 0 ? Vec3(v / v.norm()) : Vec3(0, 1, 0);
  }

  // Stage 1: the body at t^n: its shape (Kinematics::set_time), its map and the ghost cells'
  // targets from the fluid at t^n; before the first step, also the fluid momentum inside it.
  void place(FluidAccess& fluid);
  // Stage 4: the load from the step just taken, SI (N, N m about x_G), with the mirror images.
  Loads load(FluidAccess& fluid);
  // Stage 5: the body over [t^n, t^n + dt] under the load; the events passed (their actions ran).
  std::vector<EventHit> advance(const Loads& loads);

  // Pieces of the stages, public for tests; lattice units.
  void map(FluidAccess& fluid);
  void ghost_targets(FluidAccess& fluid);
  InsideFluid inside_fluid(FluidAccess& fluid) const;
  LatticeLoad forcing_load(const InsideFluid& before, const InsideFluid& after) const;
  LatticeLoad pressure_load(FluidAccess& fluid) const;
  LatticeLoad mesh_pressure_load(const TriangleMesh& surface, FluidAccess& fluid) const;
  Vec3 lattice_arm(std::size_t n) const;  // r = x_cell - x_G in cells
  void harmonic_inside_pressure(FluidAccess& fluid);  // ghost_targets, two-phase cases
  // The momentum of the fluid outside the body, sum (1 - B) rho j over the interior cells, SI (kg m/s),
  // in increasing cell order: with the body's momentum, what a periodic box without gravity conserves.
  Vec3 outside_fluid_momentum(FluidAccess& fluid) const;
  // The impulse the virtual mass holds back (N s): the fluid has given sum F dt, the body has taken
  // sum F' dt = sum F dt - C F'_last dt (CouplingOptions::virtual_mass), so fluid, body and this are
  // conserved together.
  Vec3 held_impulse() const { return options_.virtual_mass * applied_.force * grid_.units.dt; }
  // Checkpoints (lbm/state.hpp): the inside fluid of the last step and the body's dynamics
  // (history: the events passed so far, whose actions a restore runs again). The map is made anew
  // by the next step's placement.
  void state(lbm::StateArchive& a, const std::vector<EventHit>& history);

 private:
  ImmersedBody& body_;
  Grid grid_;
  CouplingOptions options_;
  lbm::SolidField field_;
  InsideFluid previous_;  // M at the end of the last step, over that step's map
  Loads applied_;         // the last load applied to the body (virtual_mass > 0)
  bool have_previous_ = false;
  double mirror_factor_ = 1;
};

}  // namespace leap::body
