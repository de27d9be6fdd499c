#include "units.hpp"

#include <cmath>
#include <fmt/format.h>

#include "lbm/wall_floor.hpp"
#include "memory.hpp"
#include "model.hpp"
#include "toml_reader.hpp"

namespace leap::drivers {

lbm::Faces lattice_faces(const CaseSpec& c, const Units& u) {
  lbm::Faces f;
  for (int k = 0; k < 6; ++k) {
    f[k].type = c.faces[k].type;
    for (int a = 0; a < 3; ++a) f[k].velocity[a] = u.velocity_to_lattice(c.faces[k].velocity[a]);
  }
  return f;
}

// Whether two bounce-back walls meet at an edge: the test of the solvers' wall floor
// (lbm/wall_floor.hpp) on the faces they get (a velocity inlet or outlet is no wall there).

static bool walls_meet(const CaseSpec& c, const Units& u) { return lbm::walls_meet(lattice_faces(c, u)); }

// The laminar boundary-layer thickness on a body, about 5 L / sqrt(Re) with L the body's largest
// extent and Re = peak_speed L / nu of the (heavy) fluid, in cells: whether a no-slip surface is
// resolved ([body] wall).
static double body_boundary_layer_cells(const CaseSpec& c) {
  const auto bb = c.body->kinematics->bounds();
  const double L = (bb.hi - bb.lo).maxCoeff();
  const double nu = c.two_phase ? c.two_phase->heavy_viscosity : c.kinematic_viscosity;
  const double re = c.peak_speed * L / nu;
  return re > 0 ? 5.0 * L / std::sqrt(re) / c.dx : 1e30;
}

// dt from the case's rule, tau and the lattice numbers (DESIGN 6).
static Conversion lattice_numbers(const CaseSpec& c) {
  Conversion v;
  Units& u = v.units;
  u.dx = c.dx;
  u.rho0 = c.density;
  const double nu = c.kinematic_viscosity;
  switch (c.dt_rule) {
    case TimeStepRule::dt: u.dt = c.dt_value; break;
    case TimeStepRule::tau: u.dt = (c.dt_value - 0.5) / 3.0 * c.dx * c.dx / nu; break;
    case TimeStepRule::lattice_velocity: u.dt = c.dt_value * c.dx / c.peak_speed; break;
  }
  v.nu_lattice = u.viscosity_to_lattice(nu);
  v.tau = 0.5 + 3.0 * v.nu_lattice;  // c_s^2 = 1/3
  v.omega = 1.0 / v.tau;
  v.peak_lattice_velocity = u.velocity_to_lattice(c.peak_speed);
  v.mach = v.peak_lattice_velocity * std::sqrt(3.0);
  const auto& a = c.acceleration;
  v.acceleration_lattice = u.acceleration_to_lattice(std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]));
  v.reynolds_cell = v.peak_lattice_velocity / v.nu_lattice;
  for (int a = 0; a < 3; ++a)
    v.force_density_lattice[a] = u.force_density_to_lattice(c.pressure_gradient[a]);
  if (c.two_phase) {
    const TwoPhaseSpec& tp = *c.two_phase;
    v.nu_light_lattice = u.viscosity_to_lattice(tp.light_viscosity);
    v.tau_light = 0.5 + 3.0 * v.nu_light_lattice;
    v.rho_light_lattice = tp.light_density / tp.heavy_density;
    v.sigma_lattice = u.surface_tension_to_lattice(tp.surface_tension);  // rho0 is the water's density
  }
  return v;
}

// The time step's rule (file, line, key) as the place to fix an unstable parameter.
[[noreturn]] static void refuse(const CaseSpec& c, const std::string& msg) {
  throw CaseError(c.time_origin + ": [time] " + c.time_key + ": " + msg);
}

// Parameters that cannot run: the peak speed above the lattice-velocity guard, tau <= 1/2.
static void refuse_unstable(const CaseSpec& c, const Conversion& v) {
  if (v.peak_lattice_velocity >= c.max_lattice_velocity)
    refuse(c, fmt::format("unstable parameters: the peak speed {} m/s is {:.4f} in lattice units, above the "
                       "guard [guard] max_lattice_velocity = {}; reduce dt (or dx/peak_speed)",
                       c.peak_speed, v.peak_lattice_velocity, c.max_lattice_velocity));
  if (v.omega >= 2.0 || !(v.tau > 0.5)) refuse(c, "unstable parameters: tau must exceed 1/2");
}

// The time step dt as the case's rule sets it: "dt <= 2e-4 s (tau <= 0.61)".
static std::string time_step_bound(const CaseSpec& c, const Conversion& v, double dt) {
  switch (c.dt_rule) {
    case TimeStepRule::tau:
      return fmt::format("dt <= {:.4g} s (tau <= {:.6g}; now {:.4g} s, tau = {:.6g})", dt, 0.5 + 3.0 * v.nu_lattice * dt / v.units.dt,
                         v.units.dt, v.tau);
    case TimeStepRule::lattice_velocity:
      return fmt::format("dt <= {:.4g} s (lattice_velocity <= {:.4g}; now {:.4g} s, {:.4g})", dt,
                         v.peak_lattice_velocity * dt / v.units.dt, v.units.dt, v.peak_lattice_velocity);
    case TimeStepRule::dt: break;
  }
  return fmt::format("dt <= {:.4g} s (now {:.4g} s)", dt, v.units.dt);
}

// Whether the initial interface is level: water below flat planes normal to gravity (boxes that
// fill the domain or miss it add no interface), and no body that moves (a body held fixed in all
// six degrees of freedom, at rest, without events, stays out).
static bool level_start(const CaseSpec& c) {
  if (!c.two_phase) return false;
  if (c.body) {
    const BodySpec& b = *c.body;
    bool held = b.events.empty();
    for (int a = 0; a < 3; ++a)
      held = held && b.translation[a] == "fixed" && b.rotation[a] == "fixed" && b.velocity[a] == 0 && b.angular_velocity[a] == 0;
    if (!held) return false;
  }
  const double ga = std::sqrt(c.acceleration[0] * c.acceleration[0] + c.acceleration[1] * c.acceleration[1] +
                              c.acceleration[2] * c.acceleration[2]);
  for (const ShapeSpec& s : c.two_phase->shapes) {
    if (s.type == ShapeSpec::Type::box) {  // a box that fills the domain or misses it: no interface of its own
      bool fills = !s.subtract, misses = false;
      for (int a = 0; a < 3; ++a) {
        const double lo = c.origin[a], hi = c.origin[a] + c.cells[a] * c.dx;
        fills = fills && s.point[a] <= lo && s.vector[a] >= hi;
        misses = misses || s.vector[a] <= lo || s.point[a] >= hi;
      }
      if (fills || misses) continue;
    }
    if (s.type != ShapeSpec::Type::half_space || s.amplitude != 0) return false;
    const double n = std::sqrt(s.vector[0] * s.vector[0] + s.vector[1] * s.vector[1] + s.vector[2] * s.vector[2]);
    const double cosine = (s.vector[0] * c.acceleration[0] + s.vector[1] * c.acceleration[1] + s.vector[2] * c.acceleration[2]) / (n * ga);
    if (std::abs(std::abs(cosine) - 1) > 1e-9) return false;
  }
  return true;
}

// Water and air: the phase field's boundedness, the capillary time-step limit and gravity on an
// interface that is not level (refused beyond their bounds), the air's tau, the two-phase
// lattice-velocity limit.
static void check_two_phase(const CaseSpec& c, Conversion& v) {
  if (c.two_phase) {
    const double M = c.two_phase->mobility, W = c.two_phase->width;
    // DESIGN 2: the phase field stays bounded while M >= |u|max W / 4.
    if (M < v.peak_lattice_velocity * W / 4)
      v.warnings.push_back(fmt::format("[interface] mobility {} is below |u|max W / 4 = {:.4f}: the phase field may lose boundedness",
                                       M, v.peak_lattice_velocity * W / 4));
    // Capillary time-step limit (Brackbill, Kothe & Zemach 1992, J. Comput. Phys. 100, 335):
    // dt < sqrt(rho_mean dx^3 / (2 pi sigma)), i.e. 2 pi sigma_lat / rho_mean < 1 in lattice units.
    // Above density ratio 3000 a quarter of it (measured on the static drop, docs/two-phase.md:
    // ratio 3000 ran at 0.75, ratio 10000 blew up at 0.38 and ran at 0.25). sigma_lat grows as dt^2.
    const double cap = 2 * M_PI * v.sigma_lattice / (0.5 * (1.0 + v.rho_light_lattice));
    const double ratio = 1.0 / v.rho_light_lattice;
    const double cap_limit = ratio > 3000 ? 0.25 : 1.0;
    if (cap >= cap_limit)
      refuse(c, fmt::format("unstable parameters: surface tension {} N/m is {:.4g} in lattice units, beyond the capillary "
                            "time-step limit (2 pi sigma_lat / rho_mean = {:.3g} >= {}{}); {} satisfies it, "
                            "or reduce [fluids] surface_tension",
                            c.two_phase->surface_tension, v.sigma_lattice, cap, cap_limit,
                            ratio > 3000 ? ", a quarter of the Brackbill bound above density ratio 3000" : "",
                            time_step_bound(c, v, 0.99 * v.units.dt * std::sqrt(cap_limit / cap))));
    if (cap > 0.1 * cap_limit)
      v.warnings.push_back(fmt::format("sigma_lat = {:.3g} is near the capillary time-step limit (2 pi sigma_lat / rho_mean = {:.3f}, "
                                       "limit {})", v.sigma_lattice, cap, cap_limit));
    // Gravity on an interface that is not level (a drop, a bubble, a wave, a body that will cross
    // it): measured on a rising bubble (R = 10 cells, W = 5, docs/two-phase.md), runs with
    // g_lat sqrt(rho_water / rho_air) up to 1.1e-3 completed their 1000-2000 steps; at 1.18e-3 the
    // bubble blew up after 1819 steps, from 1.6e-3 within 155-1568 (density ratios 100 to 3000, air
    // tau 1.5 to 4). Refused above 1e-3; g_lat grows as dt^2. Level layers run far beyond it (1 at
    // ratio 1000).
    const double g = v.acceleration_lattice * std::sqrt(ratio);
    if (c.two_phase->light_density < c.two_phase->heavy_density && g > 0 && !level_start(c)) {
      constexpr double kGravityBound = 1.0e-3;
      if (g > kGravityBound)
        refuse(c, fmt::format("unstable parameters: gravity {:.4g} m/s^2 is {:.3g} in lattice units; with density ratio {:.0f} "
                              "and an interface that is not level (a drop, a bubble, a wave or a body), g_lat sqrt(rho_water / "
                              "rho_air) = {:.3g} is above {}, the bound measured on a rising bubble (docs/two-phase.md); "
                              "{} satisfies it",
                              std::sqrt(c.acceleration[0] * c.acceleration[0] + c.acceleration[1] * c.acceleration[1] +
                                        c.acceleration[2] * c.acceleration[2]),
                              v.acceleration_lattice, ratio, g, kGravityBound,
                              time_step_bound(c, v, 0.99 * v.units.dt * std::sqrt(kGravityBound / g))));
      if (g > 0.5 * kGravityBound)
        v.warnings.push_back(fmt::format("g_lat sqrt(rho_water / rho_air) = {:.3g} is near its bound {} (an interface that is "
                                         "not level under gravity, docs/two-phase.md)", g, kGravityBound));
    }
    if (v.tau_light > 3.0)
      v.warnings.push_back(fmt::format("air tau = {:.3f} > 3: walls lose accuracy in the air; reduce dt", v.tau_light));
    if (v.peak_lattice_velocity > 0.05 * (1 + 1e-9))
      v.warnings.push_back(fmt::format("lattice velocity {:.3f} above 0.05, the two-phase stability limit measured in DESIGN 3",
                                       v.peak_lattice_velocity));
  }
}

// Lattice velocity, tau and forcing near their bounds.
static void check_lattice(const CaseSpec& c, Conversion& v) {
  if (v.peak_lattice_velocity > 0.1 * (1 + 1e-9))
    v.warnings.push_back(fmt::format("lattice velocity {:.3f} (Mach {:.3f}) above 0.1: compressibility errors grow as Ma^2",
                                     v.peak_lattice_velocity, v.mach));
  if (v.tau - 0.5 < 0.01 && c.collision != lbm::CollisionKind::central_moment)
    v.warnings.push_back(fmt::format("tau - 1/2 = {:.2e} is close to the stability bound of {}; use collision = \"central_moment\"",
                                     v.tau - 0.5, lbm::collision_name(c.collision)));
  if (v.tau - 0.5 < 1e-3)
    v.warnings.push_back(fmt::format("tau - 1/2 = {:.2e}: the flow is far beyond what the lattice resolves (cell Reynolds {:.0f}); "
                                     "stability rests on the collision operator{}", v.tau - 0.5, v.reynolds_cell,
                                     !c.two_phase                         ? ""
                                     : c.two_phase->les_model != "none" ? " and the LES"
                                                                          : " alone: consider [les] model = \"vreman\""));
  if (v.tau > 3.0)
    v.warnings.push_back(fmt::format("tau = {:.3f} > 3: bounce-back walls lose accuracy; reduce dt", v.tau));
  if (v.acceleration_lattice > 1e-3)
    v.warnings.push_back(fmt::format("body-force acceleration {:.2e} in lattice units is large (> 1e-3)", v.acceleration_lattice));
}

// The body: its start speed, its thickness in cells, and whether its wall condition suits the
// boundary layer it will have.
static void check_body(const CaseSpec& c, Conversion& v) {
  if (c.body) {
    const double sp = std::sqrt(c.body->velocity[0] * c.body->velocity[0] + c.body->velocity[1] * c.body->velocity[1] +
                                c.body->velocity[2] * c.body->velocity[2]);
    if (sp > c.peak_speed * (1 + 1e-12))
      v.warnings.push_back(fmt::format("the body starts at {:.6g} m/s, faster than [time] peak_speed = {} m/s", sp, c.peak_speed));
    const auto bb = c.body->kinematics->bounds();
    if ((bb.hi - bb.lo).minCoeff() < 4 * c.dx)
      v.warnings.push_back(fmt::format("the body is {:.2f} cells thick: direct forcing needs several cells across a body",
                                       (bb.hi - bb.lo).minCoeff() / c.dx));
    const double delta = body_boundary_layer_cells(c);
    if (c.body->wall == "no_slip" && delta < 1)
      v.warnings.push_back(fmt::format("the body's boundary layer (about 5 L / sqrt(Re) = {:.2f} cells at the peak speed) is thinner "
                                       "than a cell: the no-slip ghost cells make it one to two cells thick (docs/bodies.md, \"A free-slip body\")",
                                       delta));
    if (c.body->wall == "free_slip" && delta > 2)
      v.warnings.push_back(fmt::format("the body's boundary layer (about 5 L / sqrt(Re) = {:.2f} cells at the peak speed) is resolved: "
                                       "[body] wall = \"free_slip\" leaves out its friction", delta));
  }
}

Conversion derive_conversion(const CaseSpec& c) {
  Conversion v = lattice_numbers(c);
  refuse_unstable(c, v);
  check_two_phase(c, v);
  check_lattice(c, v);
  check_body(c, v);
  for (int k = 0; k < 6; ++k) {
    const auto& w = c.faces[k].velocity;
    const double s = std::sqrt(w[0] * w[0] + w[1] * w[1] + w[2] * w[2]);
    if (s > c.peak_speed * (1 + 1e-12))
      v.warnings.push_back(fmt::format("{} moves at {} m/s, faster than [time] peak_speed = {} m/s", lbm::face_name(k), s, c.peak_speed));
  }
  return v;
}

std::string describe(const CaseSpec& c, const Conversion& v) {
  const Units& u = v.units;
  std::string s;
  s += fmt::format("case        {} ({})\n", c.name, c.file.string());
  s += fmt::format("grid        {} x {} x {} cells, dx = {:.6g} m, lattice {}, collision {}, {}\n", c.cells[0], c.cells[1],
                   c.cells[2], u.dx, lbm::lattice_name(c.lattice), lbm::collision_name(c.collision),
                   lbm::precision_name(c.precision));
  {
    const StorageEstimate m = storage_per_cell(c);
    const double cells = double(c.cells[0]) * c.cells[1] * c.cells[2];
    s += fmt::format("storage     {} populations: {:.0f} B/cell ({}), {:.3g} GB for {:.4g} cells\n",
                     lbm::precision_name(c.precision), m.bytes_per_cell, m.breakdown, m.bytes_per_cell * cells / 1e9, cells);
    const MemoryNeed need = memory_needed(c);
    const std::size_t avail = available_bytes();
    s += fmt::format("memory      {:.3g} GB at the peak: ", need.total / 1e9) + need.text + (avail > 0 ? fmt::format("; {:.3g} GB available\n", double(avail) / 1e9) : "\n");
  }
  s += fmt::format("time step   dt = {:.6g} s, {} steps to end_time = {:.6g} s\n", u.dt,
                   std::llround(std::ceil(c.end_time / u.dt - 1e-9)), c.end_time);
  s += fmt::format("{} rho = {:.6g} kg/m^3, nu = {:.6g} m^2/s -> nu_lat = {:.6g}, tau = {:.6f}, omega = {:.6f}\n",
                   c.two_phase ? "water      " : "fluid      ", c.density, c.kinematic_viscosity, v.nu_lattice, v.tau, v.omega);
  if (!c.two_phase && c.body) {
    s += "one fluid   with a [body]: the two-phase kernel with phi = 1, no phase-field transport\n";
  } else if (c.two_phase) {
    const TwoPhaseSpec& tp = *c.two_phase;
    s += fmt::format("air         rho = {:.6g} kg/m^3, nu = {:.6g} m^2/s -> rho_lat = {:.6g} (ratio {:.1f}), nu_lat = {:.6g}, tau = {:.6f}\n",
                     tp.light_density, tp.light_viscosity, v.rho_light_lattice, 1 / v.rho_light_lattice, v.nu_light_lattice, v.tau_light);
    s += fmt::format("interface   sigma = {:.6g} N/m -> sigma_lat = {:.6g}, W = {} cells, M = {}, viscosity {}\n", tp.surface_tension,
                     v.sigma_lattice, tp.width, tp.mobility, tp.viscosity_interpolation);
    s += tp.les_model == "none" ? std::string("les         off\n")
                                : fmt::format("les         {}, constant {} (eddy viscosity added to nu; filter width dx)\n",
                                              tp.les_model, tp.les_constant);
    for (int k = 0; k < 6; ++k)
      if (c.faces[k].contact_angle != 90)
        s += fmt::format("wetting     {}: contact angle {} degrees\n", lbm::face_name(k), c.faces[k].contact_angle);
  }
  // The wall floor of lbm/wall_floor.hpp, where it raises a fluid's tau: the two-phase kernel, and
  // the single-phase central-moment one.
  if (runs_two_phase_kernel(c) || c.collision == lbm::CollisionKind::central_moment) {
    const double least = !c.two_phase ? v.tau - 0.5 : std::min(v.tau, v.tau_light) - 0.5;
    const double floor = runs_two_phase_kernel(c) ? lbm::kWallTauFloor : lbm::kSinglePhaseWallTauFloor;
    if (walls_meet(c, u) && least < floor)
      s += fmt::format("walls       tau - 1/2 >= {} in the fluid cells next to a wall (here from {:.3g}): at small tau an edge "
                       "where two bounce-back walls meet is unstable (lbm/wall_floor.hpp)\n", floor, least);
  }
  if (c.body) {
    const BodySpec& b = *c.body;
    const body::MassProperties mp = b.kinematics->mass_properties();
    const auto bb = b.kinematics->bounds();
    const double size = (bb.hi - bb.lo).maxCoeff();
    s += fmt::format("body        {}, density {:g} kg/m^3 -> mass {:.6g} kg, volume {:.6g} m^3, {:.1f} cells across\n",
                     b.kinematics->describe(), b.density, b.density * mp.volume, mp.volume, size / u.dx);
    s += fmt::format("            at ({:.6g}, {:.6g}, {:.6g}) m, velocity ({:.6g}, {:.6g}, {:.6g}) m/s, contact angle {:g} degrees\n",
                     b.position[0], b.position[1], b.position[2], b.velocity[0], b.velocity[1], b.velocity[2], b.contact_angle);
    s += fmt::format("            translation [{}, {}, {}], rotation [{}, {}, {}], {} event(s)\n", b.translation[0],
                     b.translation[1], b.translation[2], b.rotation[0], b.rotation[1], b.rotation[2], b.events.size());
    s += fmt::format("            wall {}: boundary layer about 5 L / sqrt(Re) = {:.3g} cells (L = {:.4g} m, the peak speed, the heavy fluid's nu)\n",
                     b.wall, body_boundary_layer_cells(c), size);
    if (!b.mesh_note.empty()) s += "            note: " + b.mesh_note + "\n";
  }
  s += fmt::format("speed       peak {:.6g} m/s -> u_lat = {:.5f}, lattice Mach = {:.5f}, cell Reynolds = {:.4g}\n",
                   c.peak_speed, v.peak_lattice_velocity, v.mach, v.reynolds_cell);
  s += fmt::format("forcing     |a| = {:.6g} m/s^2 -> {:.4e} lattice\n", u.acceleration_to_si(v.acceleration_lattice),
                   v.acceleration_lattice);
  for (const auto& w : v.warnings) s += "warning     " + w + "\n";
  return s;
}

}  // namespace leap::drivers
