#pragma once
// Rigid-body dynamics (DESIGN 4, paper eq. (29)): Newton-Euler for the centre of mass x_G and the
// orientation, integrated by SUNDIALS CVODE (non-stiff Adams-Moulton with fixed-point iteration).
// State: x_G, the unit quaternion q (body to world), the linear momentum P and the angular
// momentum L about x_G, both in the world frame:
//   dx_G/dt = P / m,   dq/dt = 1/2 (0, omega) q,   dP/dt = F + m g,   dL/dt = T,
//   omega = R J_b^-1 R^T L,
// with J_b the inertia tensor in the body frame, which may change in time (a deforming body:
// set_inertia gives J_b and dJ_b/dt at the start of the next advance, and J_b is linear in t over it). Loads F, T (world frame, torque about x_G) come from a callback evaluated at CVODE's
// internal times, so a caller can hold them constant over a fluid step or interpolate them.
// Degrees of freedom per world axis: free, fixed (velocity zero), or prescribed (a velocity
// function of time); the momentum of a constrained axis follows the constraint, not the loads.
// Events: root functions on a coordinate of x_G (for instance "y_G crosses 4.5 m upward"), located
// by CVODE's root finding to its tolerance and returned with their time and state. An event may
// carry actions (on_event): they run at the root time, with the state there, and may change the
// degrees of freedom (a prescribed velocity switched to another function, say); the integration
// then restarts from the root time, so the change takes effect there and not at the end of the step.
// SI units throughout (the driver converts from lattice units). CVODE's memory is kept between
// calls and reinitialised at each advance(), since the loads are discontinuous between fluid steps.
#include <array>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include <Eigen/Dense>

#include "lbm/state.hpp"

namespace leap::body {

struct RigidBodyState {
  Eigen::Vector3d x = Eigen::Vector3d::Zero();           // centre of mass, m
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();  // body to world
  Eigen::Vector3d P = Eigen::Vector3d::Zero();           // linear momentum, kg m/s
  Eigen::Vector3d L = Eigen::Vector3d::Zero();           // angular momentum about x_G, kg m^2/s
};

struct Loads {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   // N, world frame (gravity is added separately)
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  // N m about x_G, world frame
};

enum class Dof { free, fixed, prescribed };

// A crossing of coordinate `axis` of x_G through `level`; direction +1 upward (increasing),
// -1 downward, 0 either.
struct EventSpec {
  std::string name;
  int axis = 1;
  double level = 0;
  int direction = 0;
};

struct EventHit {
  std::string name;
  double time;
  RigidBodyState state;
};

class RigidBody;
// What an event does when it happens: hit.time is the root time, body.state() the state there.
using EventAction = std::function<void(const EventHit& hit, RigidBody& body)>;

struct RigidBodyOptions {
  double relative_tolerance = 1e-12;
  double absolute_tolerance = 1e-14;  // scaled per component by the body's length and velocity (see .cpp)
  long max_steps = 100000;            // CVODE steps per advance()
};

class RigidBody {
 public:
  using LoadFn = std::function<Loads(double t, const RigidBodyState&)>;
  using VelocityFn = std::function<double(double t)>;

  // mass > 0 (kg); inertia: symmetric positive definite body-frame tensor about x_G (kg m^2).
  RigidBody(double mass, const Eigen::Matrix3d& inertia_body, const RigidBodyState& initial, double t0 = 0,
            const Eigen::Vector3d& gravity = Eigen::Vector3d::Zero(), const RigidBodyOptions& options = {});
  ~RigidBody();
  RigidBody(const RigidBody&) = delete;
  RigidBody& operator=(const RigidBody&) = delete;

  // Degrees of freedom per world axis; a prescribed one takes its velocity (m/s or rad/s) from fn.
  void set_translation(int axis, Dof dof, VelocityFn fn = nullptr);
  void set_rotation(int axis, Dof dof, VelocityFn fn = nullptr);
  void add_event(const EventSpec& e);
  // Registers an action on the event of that name (one that add_event added, or will add); actions
  // run in the order they were registered, and may change degrees of freedom and the inertia but
  // not add events.
  void on_event(const std::string& name, EventAction action);
  // Takes effect at the next advance(): J_b(t) = inertia_body + (t - time()) rate over it.
  void set_inertia(const Eigen::Matrix3d& inertia_body, const Eigen::Matrix3d& rate = Eigen::Matrix3d::Zero());
  // The velocity a constrained axis imposes at time(): 0 for a fixed one, its function for a
  // prescribed one; nothing for a free axis.
  std::optional<double> imposed_velocity(int axis) const;
  std::optional<double> imposed_angular_velocity(int axis) const;

  // Integrates from time() to time() + dt with the loads callback; returns the events passed.
  std::vector<EventHit> advance(double dt, const LoadFn& loads);

  double time() const { return t_; }
  double mass() const { return mass_; }
  const RigidBodyState& state() const { return state_; }
  Eigen::Vector3d velocity() const;          // m/s
  Eigen::Vector3d angular_velocity() const;  // rad/s, world frame
  double kinetic_energy() const;             // J
  long cvode_steps() const { return steps_; }
  // Checkpoints (lbm/state.hpp): the state, time, inertia and CVODE's step count. On a restore the
  // actions of the events in `history` (in order) run again first, so that the prescribed axes they
  // switched are switched again, then the state is set; CVODE starts afresh from it, as it does
  // after every step (CVodeReInit).
  void state(lbm::StateArchive& a, const std::vector<EventHit>& history);

  // The constrained right-hand side, public for tests: y = (x, q (w, x, y, z), P, L), 13 values.
  void derivative(double t, const double* y, double* dy, const LoadFn& loads) const;

 private:
  struct Cvode;
  Eigen::Vector3d omega_of(const Eigen::Quaterniond& q, const Eigen::Vector3d& L) const;
  bool run_actions(const std::vector<EventHit>& hits);
  Eigen::Vector3d omega_constrained(const Eigen::Matrix3d& R, const Eigen::Vector3d& L, double t) const;
  void pack(const RigidBodyState& s, double* y) const;
  RigidBodyState unpack(const double* y) const;

  double mass_;
  Eigen::Matrix3d J_, J_inv_, J_rate_ = Eigen::Matrix3d::Zero();
  bool deforming_ = false;  // J_rate_ != 0: J_b(t) = J_ + (t - t_) J_rate_
  RigidBodyState state_;
  double t_;
  Eigen::Vector3d gravity_;
  RigidBodyOptions options_;
  std::array<Dof, 3> trans_{Dof::free, Dof::free, Dof::free}, rot_{Dof::free, Dof::free, Dof::free};
  std::array<VelocityFn, 3> trans_fn_{}, rot_fn_{};
  std::vector<EventSpec> events_;
  std::vector<std::pair<std::string, EventAction>> actions_;
  bool advancing_ = false;  // inside an event action
  std::unique_ptr<Cvode> cvode_;
  std::array<double, 13> atol_{};  // CVODE's absolute tolerances, fixed when it is first created
  bool atol_set_ = false;
  long steps_ = 0;
};

// Eigenvalues of a symmetric inertia tensor must be positive and satisfy the triangle
// inequalities (I1 <= I2 + I3 and permutations) for a physical mass distribution; "" when they do.
std::string check_inertia(const Eigen::Matrix3d& J);

}  // namespace leap::body
