#pragma once
// What a body is and how it moves (DESIGN 4): the extension point between the body's geometry and
// everything that reads it. A Kinematics gives, in the body frame and at the time of its last
// set_time(t):
//   - the signed distance (negative inside), which may change every step (a mesh whose vertices
//     move refits its bounding-volume tree: MeshShape::set_vertices). It must be a distance, with
//     gradient of norm at most 1 (1-Lipschitz), not just any implicit function: the map skips and
//     fills whole bricks of cells on that bound (body/coupling.cpp);
//   - the deformation part of the velocity of the body's material at any point (zero for a rigid
//     body); the rigid part U + Omega x r comes from the Newton-Euler state (RigidMotion);
//   - the mass properties at unit density and the rate of change of the inertia tensor, which the
//     Newton-Euler step reads every step;
//   - the rigid degrees of freedom it prescribes and the event actions it registers (constrain).
// The body frame is the frame of the shape's own coordinates; the centre of mass x_G sits at the
// reference centroid c0 (the centroid at the start), so a body-frame point s is at
// x = x_G + R (s - c0) in the world (Placement). A deformation is expected to keep its centroid at c0
// and to carry no net momentum (the swimmer's Procrustes step); the forcing, the ghost cells and the
// load read the velocity through ImmersedBody::velocity_at whatever the deformation does.
#include <memory>
#include <algorithm>
#include <cmath>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "lbm/state.hpp"
#include "mesh.hpp"
#include "shapes.hpp"

namespace leap::body {

class RigidBody;

// x_G, the orientation q (body to world) and the reference centroid c0 of the body frame.
struct Placement {
  Vec3 x = Vec3::Zero();
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  Vec3 c0 = Vec3::Zero();
  Vec3 to_body(const Vec3& world) const { return q.conjugate() * (world - x) + c0; }
};

// The paper's theta_z (sec. 3) of an orientation q: the head, along the body frame's -x axis, above
// the horizontal, towards -x (degrees; [body] theta_z sets q from it).
inline double paper_theta_z_deg(const Eigen::Quaterniond& q) {
  const Mat3 R = q.toRotationMatrix();
  return std::atan2(-R(1, 0), R(0, 0)) * 180.0 / M_PI + 0.0;
}

// The rigid part of the material velocity: U + Omega x (p - x_G), world frame, m/s.
struct RigidMotion {
  Vec3 velocity = Vec3::Zero(), angular_velocity = Vec3::Zero(), centre = Vec3::Zero();
  Vec3 at(const Vec3& p) const { return velocity + angular_velocity.cross(p - centre); }
};

// f(x + h e_a) - f(x - h e_a) per axis a: twice h times the gradient of f.
template <class F>
Vec3 central_differences(const F& f, const Vec3& x, double h) {
  Vec3 n;
  for (int a = 0; a < 3; ++a) {
    Vec3 e = Vec3::Zero();
    e[a] = h;
    n[a] = f(x + e) - f(x - e);
  }
  return n;
}

class Kinematics {
 public:
  virtual ~Kinematics() = default;
  // Brings the body to time t (s); called once per fluid step, before the body is mapped.
  virtual void set_time(double t) = 0;
  // Whether the shape changes in time (a rigid body skips the deformation terms).
  virtual bool deforms() const = 0;
  virtual double signed_distance(const Vec3& s) const = 0;  // m, body-frame point
  // The signed distance where |d| < radius, or nullopt where the surface is farther than radius from
  // s (the map needs the sign only there, which it takes from nearby; a kinematics whose distance is
  // cheaper to bound overrides it). By default the distance itself.
  virtual std::optional<double> signed_distance_within(const Vec3& s, double radius) const {
    (void)radius;
    return signed_distance(s);
  }
  // signed_distance_within, and where the kinematics finds it in the same query, the outward unit
  // normal (the gradient of the distance) in `normal`; by default `normal` is set to zero, and the map
  // asks surface_normal for it.
  virtual std::optional<double> distance_and_normal_within(const Vec3& s, double radius, Vec3& normal) const {
    normal = Vec3::Zero();
    return signed_distance_within(s, radius);
  }
  // The outward direction of the signed distance's gradient at s (not necessarily unit), read for
  // deforming bodies (ImmersedBody::surface_normal): by default central differences over +-h (m); a
  // kinematics with a cheaper exact gradient overrides it.
  virtual Vec3 surface_normal(const Vec3& s, double h) const {
    return central_differences([this](const Vec3& p) { return signed_distance(p); }, s, h);
  }
  // m/s in the body frame at body-frame point s; read only where deforms().
  virtual Vec3 deformation_velocity(const Vec3& s) const = 0;
  virtual MassProperties mass_properties() const = 0;  // unit density, body frame
  virtual Mat3 inertia_rate() const = 0;               // dJ/dt at unit density, body frame (kg m^2/s per kg/m^3)
  virtual Aabb bounds() const = 0;                     // body frame
  // The body's surface as a closed triangle mesh in the body frame, for the field output; nullptr
  // for an analytic shape.
  virtual const TriangleMesh* surface_mesh() const { return nullptr; }
  // max over the body of d . s (body frame; Shape::support): default from bounds().
  virtual double support(const Vec3& d) const { return bounds().support(d); }
  virtual std::string describe() const = 0;
  // Called once when the body is built, after the case file's degrees of freedom are set: a
  // kinematics may prescribe rigid degrees of freedom (functions of time) and register event actions.
  virtual void constrain(RigidBody& dynamics) { (void)dynamics; }
  // Checkpoints (lbm/state.hpp): what the shape carries from step to step beyond the time (a
  // swimmer's accumulated rotation). A restore leaves the kinematics at the restored time.
  virtual void state(lbm::StateArchive& a) { (void)a; }
  // Extra columns of body.csv at the current time: (name with its unit, value); the same names at
  // every call. `where` places the body frame in the world.
  virtual std::vector<std::pair<std::string, double>> series(const Placement& where) const {
    (void)where;
    return {};
  }
};

// A rigid body: a fixed Shape.
class RigidKinematics : public Kinematics {
 public:
  explicit RigidKinematics(std::shared_ptr<const Shape> shape) : shape_(std::move(shape)), mass_(shape_->mass_properties()) {}
  void set_time(double) override {}
  bool deforms() const override { return false; }
  double signed_distance(const Vec3& s) const override { return shape_->signed_distance(s); }
  Vec3 deformation_velocity(const Vec3&) const override { return Vec3::Zero(); }
  MassProperties mass_properties() const override { return mass_; }
  Mat3 inertia_rate() const override { return Mat3::Zero(); }
  Aabb bounds() const override { return shape_->bounds(); }
  double support(const Vec3& d) const override { return shape_->support(d); }
  const TriangleMesh* surface_mesh() const override {
    const auto* m = dynamic_cast<const MeshShape*>(shape_.get());
    return m ? &m->mesh() : nullptr;
  }
  std::string describe() const override { return shape_->describe(); }
  const Shape& shape() const { return *shape_; }

 private:
  std::shared_ptr<const Shape> shape_;
  MassProperties mass_;
};

}  // namespace leap::body
