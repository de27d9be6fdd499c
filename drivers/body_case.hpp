#pragma once
// A case's immersed body on the drivers' side: built from the case file ([body], BodySpec), and its
// outputs. The coupling physics is body/coupling.hpp.
// Outputs: body.csv (position, quaternion, Tait-Bryan angles, velocity, angular velocity, and the
// hydrodynamic force and torque averaged over the steps since the last row, at each series output)
// and events.csv (each root-function event with its time and state, flushed when it happens).
// Angles: R = Rz(yaw) Ry(pitch) Rx(roll), the rotations about the world axes x (roll), y (pitch)
// and z (yaw) applied in that order; roll and yaw in (-180, 180], pitch in [-90, 90] degrees.
#include <array>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "body/coupling.hpp"
#include "case_spec.hpp"
#include "jump.hpp"
#include "lbm/state.hpp"
#include "units.hpp"

namespace leap::drivers {

// The body of the case at t = 0: its state, degrees of freedom and events from [body], then its
// kinematics' own constraints and actions (Kinematics::constrain).
std::unique_ptr<body::ImmersedBody> make_body(const CaseSpec& c);

// The grid as body/ sees it, and the coupling's options (wall, pressure targets, gravity, symmetry).
body::Grid body_grid(const CaseSpec& c, const Units& u);
body::CouplingOptions coupling_options(const CaseSpec& c, const Units& u);

// The initial fluid velocity inside the body is the body's material velocity (blended by B over the
// surface cells), so that the internal fluid does not start as extra mass to be accelerated: on an
// axis the dynamics constrains, its imposed velocity; on a free one, the case file's initial velocity.
// With [body] start_layer = s > 0 the fluid outside the surface takes the weight max(B, 1 - psi / s)
// (psi in cells), so the layer that the no-slip ghost cells drag with the body starts moving with it.
// ux, uy, uz: interior cells, x fastest, lattice units.
void body_initial_velocity(const CaseSpec& c, const Units& u, const body::ImmersedBody& b, std::vector<double>& ux,
                           std::vector<double>& uy, std::vector<double>& uz);

// body.csv, events.csv and the body's part of summary.json.
class BodyOutput {
 public:
  explicit BodyOutput(const BodySpec& spec, double gravity = 0)
      : kinematics_(spec.kinematics), first_event_(spec.events.empty() ? BodyEventSpec{} : spec.events.front()),
        length_(spec.swimmer_length) {
    if (spec.jump_surface) {
      const auto& q = spec.orientation;  // [w, x, y, z]
      jump_.emplace(*spec.jump_surface, 0.8, gravity, spec.velocity[1],
                    body::paper_theta_z_deg(Eigen::Quaterniond(q[0], q[1], q[2], q[3])));
    }
  }
  // After each step of a swimmer with the paper's schedule: the jump's figures (jump.hpp).
  void track(double t, double dt, const body::Coupling& coupling, const body::Loads& loads,
             const std::vector<body::EventHit>& hits) {
    if (jump_) jump_->step(t, dt, coupling, loads, hits);
  }
  std::string jump_summary() const { return jump_ ? jump_->summary() : ""; }
  // New files; or, continuing from step `after` (a restart), body.csv cut back to that step and
  // events.csv written anew from the restored events.
  void open(const std::filesystem::path& dir, std::optional<long> after = std::nullopt);
  // Checkpoints: the load sums since the last row and the events passed.
  void state(lbm::StateArchive& a);
  const std::vector<body::EventHit>& events() const { return events_; }
  // After each step: the load it applied and the events it passed.
  void record(const body::Loads& loads, const std::vector<body::EventHit>& hits, double mass);
  // A row of body.csv; the kinematics' own columns (Kinematics::series) follow the rigid ones.
  void write_series(long step, double t, const body::Coupling& coupling);
  // The momentum of the fluid outside the body plus the body's (kg m/s) at a series output: the
  // first and the last go to summary.json.
  void system_momentum(const body::Vec3& P);
  std::string summary(const body::Coupling& coupling) const;
  // The first event that happened (nullptr before), and the first event of the case file.
  const body::EventHit* first_event() const;
  const BodyEventSpec& first_event_spec() const { return first_event_; }

 private:
  std::optional<JumpTracker> jump_;
  body::Loads last_{};  // SI, last step
  // Sums of the load over the steps since the last body.csv row. Why the mean and not the last
  // step's load: a moving body's load takes one-step kicks as cells join or leave its map, at the
  // period of one cell's travel, and a row every k steps samples only some phases of it. Measured
  // (sphere at Re 100, D = 8 cells, moving at lattice velocity 0.04 through fluid at rest, a row
  // every 10 steps): the rows' mean drag coefficient came out 2.87 (step-to-step spread 3.3),
  // while the mean over all steps was 1.36 (the same sphere fixed in a stream: 1.30).
  body::Vec3 force_sum_ = body::Vec3::Zero(), torque_sum_ = body::Vec3::Zero();
  long load_steps_ = 0;
  void write_event(const body::EventHit& h, double mass);
  std::vector<body::EventHit> events_;
  std::shared_ptr<const body::Kinematics> kinematics_;
  body::Vec3 momentum_first_ = body::Vec3::Zero(), momentum_last_ = body::Vec3::Zero();
  bool have_momentum_ = false;
  std::ofstream series_, events_file_;
  double mass_ = 0;  // of the events' velocities
  BodyEventSpec first_event_;
  double length_ = 0;  // m, a generated swimmer's (summary "length_m"), 0 otherwise
};

// Tait-Bryan angles (roll, pitch, yaw) in degrees of a body-to-world rotation, as in the header.
std::array<double, 3> tait_bryan_degrees(const Eigen::Quaterniond& q);

// "" while the body's centre of mass is finite and inside the domain, else what happened.
std::string body_outside_domain(const body::ImmersedBody& b, const body::Grid& g, const std::array<bool, 3>& periodic);

}  // namespace leap::drivers
