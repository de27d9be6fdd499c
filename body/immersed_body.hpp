#pragma once
// One immersed body: its shape, its rigid-body dynamics, and its map onto the grid (DESIGN 4,
// DESIGN 5 stage 1). The shape frame is the frame of the shape's own coordinates (analytic shapes
// centred at the origin, meshes as in their file); the body's centre of mass x_G sits at the
// shape's centroid c0, so a shape point s is at x = x_G + R (s - c0) in the world.
// The map gives each cell the solid fraction B of its centre's signed distance (shapes.hpp), the
// body velocity U + Omega x (x - x_G) in lattice units where B > 0, and the surface cells where
// the phase field takes the body's wetting value (lbm/solid.hpp). Cells are visited in the
// world bounding box of the body only; the result does not depend on the thread count.
#include <memory>

#include "lbm/block.hpp"
#include "lbm/solid.hpp"
#include "rigid_body.hpp"
#include "shapes.hpp"

namespace leap::body {

// The grid in SI: cell (i, j, k) has its centre at origin + (i + 1/2, j + 1/2, k + 1/2) dx.
struct Grid {
  lbm::Block block;
  Vec3 origin = Vec3::Zero();
  double dx = 1, dt = 1;
};

class ImmersedBody {
 public:
  // density: kg/m^3 (uniform); initial.x: the centre of mass in the world; contact angle in radians.
  ImmersedBody(std::shared_ptr<const Shape> shape, double density, double contact_angle, const RigidBodyState& initial,
               double t0, const Vec3& gravity, const RigidBodyOptions& options = {});

  const Shape& shape() const { return *shape_; }
  const MassProperties& unit_mass_properties() const { return mass_; }  // at unit density, shape frame
  double density() const { return density_; }
  double volume() const { return mass_.volume; }
  double contact_angle() const { return theta_; }
  RigidBody& dynamics() { return *dyn_; }
  const RigidBody& dynamics() const { return *dyn_; }

  double signed_distance(const Vec3& x) const;  // m, world point
  Vec3 velocity_at(const Vec3& x) const;        // m/s, rigid motion at a world point
  Aabb world_bounds() const;

  // Adds this body to the solid field (B = max over bodies where they overlap); the field's
  // `cells` list comes out sorted. Interior cells only.
  void map(const Grid& g, lbm::SolidField& field) const;

 private:
  std::shared_ptr<const Shape> shape_;
  MassProperties mass_;
  double density_, theta_;
  std::unique_ptr<RigidBody> dyn_;
};

}  // namespace leap::body
