#pragma once
// A case directory's case.toml, read into SI quantities and checked before any compute.
// Every key is documented once in docs/case-format.md.
#include <array>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "body/kinematics.hpp"
#include "body/shapes.hpp"
#include "lbm/boundary.hpp"
#include "lbm/single_phase.hpp"

namespace leap::drivers {

struct FaceSpec {
  lbm::FaceType type = lbm::FaceType::periodic;
  std::array<double, 3> velocity{0, 0, 0};  // m/s (moving_wall)
  double contact_angle = 90;                // degrees, through the water (walls in two-phase cases)
  bool inflow_outflow = false;              // type "velocity": a prescribed normal velocity (inflow or outflow)
  double phase = 1;                         // velocity face: phi of what flows in (1 water, 0 air)
};

struct ShearWaveSpec {
  double amplitude = 0;  // m/s
  int velocity_axis = 0, wave_axis = 1, modes = 1;
};

enum class TimeStepRule { dt, tau, lattice_velocity };

// One shape of the initial water region (signed distance > 0 inside). Shapes combine in order:
// union (max of distances) or, with subtract, difference (min with the negated distance).
struct ShapeSpec {
  enum class Type { half_space, sphere, box, cylinder } type = Type::sphere;
  bool subtract = false;
  std::array<double, 3> point{0, 0, 0};   // half_space: a point on the plane; sphere/cylinder: centre; box: min corner
  std::array<double, 3> vector{0, 1, 0};  // half_space: outward normal (water below); cylinder: axis; box: max corner
  double radius = 0;                      // sphere, cylinder (m)
  double amplitude = 0, wavelength = 0;   // half_space: surface displacement a cos(2 pi s / lambda) (m)
  int along = 0;                          // half_space: axis of s
};

struct TwoPhaseSpec {
  double heavy_density = 1000, heavy_viscosity = 1e-6;  // kg/m^3, m^2/s (phi = 1, "water")
  double light_density = 1.2, light_viscosity = 1.5e-5;  // (phi = 0, "air")
  double surface_tension = 0.0728;                      // N/m
  std::string viscosity_interpolation = "harmonic_mu";
  double width = 4.0, mobility = 0.05;                  // interface width (cells), mobility (lattice)
  std::string phase_lattice = "D3Q15";                  // lattice of the phase field
  std::vector<ShapeSpec> shapes;
  std::array<double, 3> velocity_heavy{0, 0, 0}, velocity_light{0, 0, 0};  // m/s
  bool capillary_start = true;  // [initial] pressure = "balanced": add the pressure balancing surface tension
  // [les]
  // Not from a case file: a [fluid] case with a [body] as the two-phase kernel runs it (phi = 1
  // everywhere, no phase-field transport; model.hpp, one_fluid_as_two_phase).
  bool one_fluid = false;
  std::string les_model = "none";  // "none", "vreman", "smagorinsky"
  double les_constant = 0;         // Vreman c or Smagorinsky C_s
};

// [body]: one immersed body (DESIGN 4). The shape is built (and a mesh read and checked) when
// the case is read, so that a bad body stops before any compute.
struct BodyEventSpec {
  std::string name;
  int axis = 1;
  double level = 0;   // m
  int direction = 0;  // +1 upward, -1 downward, 0 either
  // Actions at the event: the prescribed translation / rotation axes take these velocities from the
  // root time on (m/s, rad/s; the components of other axes must be 0).
  std::optional<std::array<double, 3>> set_velocity, set_angular_velocity;
};

struct BodySpec {
  std::string shape_name;                       // sphere, ellipsoid, box, cylinder, mesh
  std::shared_ptr<const body::Shape> shape;
  // What the body is and how it moves (body/kinematics.hpp): a RigidKinematics of the shape, as read.
  // The model built from the case takes it over (a deforming kinematics carries its own time).
  std::shared_ptr<body::Kinematics> kinematics;
  std::string mesh_note;                        // what the mesh check did (e.g. reversed faces), or ""
  double swimmer_length = 0;                    // m, shape = "dolphin" or "eel": the generated length
  std::string position_origin;                  // "file:line" of [body] position (or "--set body.position")
  double density = 1000;                        // kg/m^3
  std::array<double, 3> position{0, 0, 0};      // m, centre of mass
  std::array<double, 4> orientation{1, 0, 0, 0};  // unit quaternion (w, x, y, z), body to world
  std::array<double, 3> velocity{0, 0, 0};      // m/s
  std::array<double, 3> angular_velocity{0, 0, 0};  // rad/s, world frame
  double contact_angle = 90;                    // degrees, through the water
  // The surface condition: "no_slip" (the ghost cells put the body's velocity on the surface; load
  // from the forcing and the internal fluid) or "free_slip" (only the normal velocity; the load is
  // the surface pressure), for flows whose boundary layer is thinner than a cell.
  std::string wall = "no_slip";
  double virtual_mass = 0;  // body/coupling.hpp CouplingOptions::virtual_mass, in units of the body's mass
  // body/coupling.hpp CouplingOptions::forced_outside, cells: by default 0.5 for a swimmer (its fins
  // and tail are thinner than a cell), 0 for a rigid body.
  double forced_outside = 0;
  // The fluid within this distance (cells) outside the surface starts with the body's velocity,
  // tapered linearly to the fluid's own at its outer edge (body_initial_velocity).
  double start_layer = 0;
  // Two-phase cases: what the fluid inside a body is (docs/bodies.md, "The inside of a body"):
  // "transported", the phase its populations carry through it, with p* free; or "outside", a
  // density that follows the fluid around it (the harmonic extension of its phi) and, with a
  // no-slip wall, the extrapolated pressure and the load without the inside's change of content.
  std::string inside = "transported";
  // [body.swimming] schedule = "paper": its surface y_I (m), for the jump's figures (jump.hpp).
  std::optional<double> jump_surface;
  std::array<std::string, 3> translation{"free", "free", "free"}, rotation{"free", "free", "free"};
  std::vector<BodyEventSpec> events;
};

struct CaseSpec {
  std::filesystem::path dir, file;
  std::string name, description;
  // [domain]
  std::array<int, 3> cells{1, 1, 1};
  double dx = 0;                                  // m
  std::array<double, 3> origin{0, 0, 0};          // m
  std::string grid_origin;                        // "file:line" of the key that sets the grid (or "--set ...")
  // [fluid]
  double density = 1000;                          // kg/m^3
  double kinematic_viscosity = 0;                 // m^2/s
  // [time]
  TimeStepRule dt_rule = TimeStepRule::dt;
  double dt_value = 0;                            // s, tau or lattice velocity per rule
  double peak_speed = 0;                          // m/s, expected peak flow speed
  double end_time = 0;                            // s
  std::string time_key, time_origin;              // the key that fixes dt and where it was set
  // [lattice]
  lbm::LatticeKind lattice = lbm::LatticeKind::d3q19;
  lbm::CollisionKind collision = lbm::CollisionKind::central_moment;
  lbm::Precision precision = lbm::Precision::float64;
  double trt_magic = 3.0 / 16.0;
  double bulk_rate = 1.0;
  // [forcing]
  std::array<double, 3> acceleration{0, 0, 0};    // m/s^2
  std::array<double, 3> pressure_gradient{0, 0, 0};  // Pa/m: uniform driving force per volume, -dp/dx
  // [fluids], [interface], [initial.water]: present for a two-phase case
  std::optional<TwoPhaseSpec> two_phase;
  // [boundary]
  std::array<FaceSpec, 6> faces{};
  // [initial]
  std::array<double, 3> initial_velocity{0, 0, 0};  // m/s
  std::optional<ShearWaveSpec> shear_wave;
  // [output]
  std::filesystem::path output_dir;
  double fields_every = 0;                        // s, 0: first and last only
  double series_every = 0;                        // s, 0: end_time / 1000
  std::vector<std::string> fields{"density", "velocity", "pressure"};  // + "phase" in two-phase cases
  double checkpoint_every = 0;                    // s of simulated time, 0: none on that schedule
  double checkpoint_wall = 0;                     // s of wall-clock time, 0: none on that schedule
  int checkpoint_keep = 2;                        // the newest this many are kept
  // [body]
  std::optional<BodySpec> body;
  // [guard]
  double max_lattice_velocity = 0.35;
};

// Reads CASE_DIR/case.toml (with --set overrides) and validates it. Throws CaseError.
CaseSpec read_case(const std::filesystem::path& case_dir, const std::vector<std::string>& overrides = {},
                   const std::string& preset = "");

// A run's body must start clear of the periodic faces: a body is not mapped across one (docs/bodies.md,
// Known limits), and a run stops when its support reaches one (body_outside_domain). `leap check`
// and `leap run` refuse it before any compute, naming [body] position. read_case does not, so that
// tests can build bodies longer than a periodic box (a plate spanning it) for the coupling alone.
// Throws CaseError.
void check_body_start(const CaseSpec& c);

}  // namespace leap::drivers
