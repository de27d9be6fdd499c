#pragma once
// One immersed body: what it is and how it deforms (Kinematics), its rigid-body dynamics
// (RigidBody), and where it is (Placement). A body-frame point s is at x = x_G + R (s - c0) in the
// world, c0 the reference centroid (kinematics.hpp).
// The velocity of the body's material at a world point is the rigid part U + Omega x (x - x_G) plus
// the deformation part, rotated into the world; the map onto the grid (coupling.hpp), the ghost
// cells and the load all read it through velocity_at.
#include <memory>
#include <string>

#include "kinematics.hpp"
#include "rigid_body.hpp"

namespace leap::body {

class ImmersedBody {
 public:
  // density: kg/m^3 (uniform); initial.x: the centre of mass in the world; contact angle in radians.
  // The kinematics is brought to t0; constrain() hands it the dynamics once the caller has set the
  // case's degrees of freedom and events.
  ImmersedBody(std::shared_ptr<Kinematics> kinematics, double density, double contact_angle, const RigidBodyState& initial,
               double t0, const Vec3& gravity, const RigidBodyOptions& options = {});

  const Kinematics& kinematics() const { return *kin_; }
  double density() const { return density_; }
  double volume() const { return mass_.volume; }
  double contact_angle() const { return theta_; }
  RigidBody& dynamics() { return *dyn_; }
  const RigidBody& dynamics() const { return *dyn_; }
  std::string describe() const { return kin_->describe(); }
  void constrain() { kin_->constrain(*dyn_); }
  // Checkpoints: what the kinematics carries (Kinematics::state); update() then refreshes the rest.
  void kinematics_state(lbm::StateArchive& a) { kin_->state(a); }

  // Brings the shape to the dynamics' time (a deforming body: its new surface, and its inertia and
  // dJ/dt into the Newton-Euler step) and caches the rigid motion; call after every advance.
  void update();

  Placement placement() const;
  double signed_distance(const Vec3& x) const;  // m, world point
  std::optional<double> signed_distance_within(const Vec3& x, double radius) const {
    return kin_->signed_distance_within(placement().to_body(x), radius);
  }
  // signed_distance_within with, for a deforming body, its outward unit normal at x from the same
  // query (Kinematics::distance_and_normal_within), zero otherwise.
  std::optional<double> distance_and_normal_within(const Vec3& x, double radius, Vec3& normal) const;
  // The outward normal at world point x (not necessarily unit): a rigid body's by central
  // differences of signed_distance over +-h along the world axes; a deforming one's from its
  // kinematics (Kinematics::surface_normal).
  Vec3 surface_normal(const Vec3& x, double h) const;
  Vec3 velocity_at(const Vec3& x) const;        // m/s, world point: rigid plus deformation part
  Aabb world_bounds() const;
  // max over the body of d . x, world frame (Kinematics::support): -extent(-up) is the lowest point.
  double world_support(const Vec3& d) const;
  // The surface mesh in the world frame (m), or nothing for an analytic shape (field output).
  std::optional<TriangleMesh> world_surface() const;

 private:
  std::shared_ptr<Kinematics> kin_;
  MassProperties mass_;
  Vec3 c0_;  // reference centroid: the body-frame point at x_G
  double density_, theta_;
  std::unique_ptr<RigidBody> dyn_;
  RigidMotion motion_;
};

}  // namespace leap::body
