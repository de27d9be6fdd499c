#include "immersed_body.hpp"

#include <stdexcept>

namespace leap::body {

ImmersedBody::ImmersedBody(std::shared_ptr<Kinematics> kinematics, double density, double contact_angle,
                           const RigidBodyState& initial, double t0, const Vec3& gravity, const RigidBodyOptions& options)
    : kin_(std::move(kinematics)), density_(density), theta_(contact_angle) {
  if (!kin_) throw std::invalid_argument("a body needs its kinematics");
  kin_->set_time(t0);
  mass_ = kin_->mass_properties();
  c0_ = mass_.centroid;
  if (!(density > 0)) throw std::invalid_argument("body density must be positive");
  if (!(mass_.volume > 0)) throw std::invalid_argument("body volume must be positive");
  dyn_ = std::make_unique<RigidBody>(density * mass_.volume, density * mass_.inertia, initial, t0, gravity, options);
  if (kin_->deforms()) dyn_->set_inertia(density * mass_.inertia, density * kin_->inertia_rate());
  motion_ = {dyn_->velocity(), dyn_->angular_velocity(), dyn_->state().x};
}

void ImmersedBody::update() {
  if (kin_->deforms()) {
    kin_->set_time(dyn_->time());
    mass_ = kin_->mass_properties();
    dyn_->set_inertia(density_ * mass_.inertia, density_ * kin_->inertia_rate());
  }
  motion_ = {dyn_->velocity(), dyn_->angular_velocity(), dyn_->state().x};
}

Placement ImmersedBody::placement() const { return {dyn_->state().x, dyn_->state().q, c0_}; }

double ImmersedBody::signed_distance(const Vec3& x) const { return kin_->signed_distance(placement().to_body(x)); }

std::optional<double> ImmersedBody::distance_and_normal_within(const Vec3& x, double radius, Vec3& normal) const {
  const Placement p = placement();
  const auto d = kin_->distance_and_normal_within(p.to_body(x), radius, normal);
  normal = p.q * normal;
  return d;
}

Vec3 ImmersedBody::surface_normal(const Vec3& x, double h) const {
  if (kin_->deforms()) {
    const Placement p = placement();
    return p.q * kin_->surface_normal(p.to_body(x), h);
  }
  return central_differences([this](const Vec3& p) { return signed_distance(p); }, x, h);
}

Vec3 ImmersedBody::velocity_at(const Vec3& x) const {
  if (!kin_->deforms()) return motion_.at(x);
  const Placement p = placement();
  return motion_.at(x) + p.q * kin_->deformation_velocity(p.to_body(x));
}

double ImmersedBody::world_support(const Vec3& d) const {
  const RigidBodyState& s = dyn_->state();
  const Vec3 db = s.q.conjugate() * d;
  return d.dot(s.x) + kin_->support(db) - db.dot(c0_);
}

std::optional<TriangleMesh> ImmersedBody::world_surface() const {
  const TriangleMesh* m = kin_->surface_mesh();
  if (!m) return std::nullopt;
  const RigidBodyState& s = dyn_->state();
  TriangleMesh w = *m;
  for (Vec3& v : w.vertices) v = s.x + s.q * (v - c0_);
  return w;
}

Aabb ImmersedBody::world_bounds() const {
  const Aabb b = kin_->bounds();
  const RigidBodyState& s = dyn_->state();
  Aabb w;
  for (int k = 0; k < 8; ++k) {
    const Vec3 corner((k & 1) ? b.hi.x() : b.lo.x(), (k & 2) ? b.hi.y() : b.lo.y(), (k & 4) ? b.hi.z() : b.lo.z());
    w.add(s.x + s.q * (corner - c0_));
  }
  return w;
}

}  // namespace leap::body
