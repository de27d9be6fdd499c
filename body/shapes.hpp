#pragma once
// Body shapes in their own frame (SI lengths): signed distance (negative inside), bounds and the
// mass properties at unit density. Analytic shapes are centred at the origin; a mesh keeps the
// coordinates of its file (times the scale), so its centroid is wherever the file puts it.
// DESIGN 4: the signed distance is exact for the analytic shapes (the ellipsoid's by the root of
// the closest-point equation) and the closest-triangle distance for meshes (mesh.hpp).
#include <algorithm>
#include <Eigen/Dense>
#include <memory>
#include <string>

namespace leap::body {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;

struct Aabb {
  Vec3 lo{Vec3::Constant(1e300)}, hi{Vec3::Constant(-1e300)};
  void add(const Vec3& p) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  void add(const Aabb& b) {
    lo = lo.cwiseMin(b.lo);
    hi = hi.cwiseMax(b.hi);
  }
  // Distance from p to the box (0 inside).
  double distance(const Vec3& p) const { return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm(); }
  // max over the box of d . x: an upper bound of any shape's support function inside it.
  double support(const Vec3& d) const {
    double s = 0;
    for (int a = 0; a < 3; ++a) s += std::max(d[a] * lo[a], d[a] * hi[a]);
    return s;
  }
};

// Volume, centroid and inertia tensor about the centroid, at unit density (kg/m^3 = 1), in the
// shape's frame. Multiply the inertia by the density for a uniform body.
struct MassProperties {
  double volume = 0;
  Vec3 centroid = Vec3::Zero();
  Mat3 inertia = Mat3::Zero();
};

class Shape {
 public:
  virtual ~Shape() = default;
  virtual double signed_distance(const Vec3& p) const = 0;  // m, < 0 inside
  virtual MassProperties mass_properties() const = 0;
  virtual Aabb bounds() const = 0;
  // The support function, max over the body of d . x (body frame): the extent along d. Default: the
  // bounds' corners (an upper bound); the shapes below give it exactly.
  virtual double support(const Vec3& d) const;
  virtual std::string describe() const = 0;
};

class Sphere final : public Shape {
 public:
  explicit Sphere(double radius);
  double signed_distance(const Vec3& p) const override { return p.norm() - r_; }
  MassProperties mass_properties() const override;
  Aabb bounds() const override;
  double support(const Vec3& d) const override;
  std::string describe() const override;

 private:
  double r_;
};

// Semi-axes a, b, c along x, y, z.
class Ellipsoid final : public Shape {
 public:
  explicit Ellipsoid(const Vec3& semi_axes);
  double signed_distance(const Vec3& p) const override;
  MassProperties mass_properties() const override;
  Aabb bounds() const override;
  double support(const Vec3& d) const override;
  std::string describe() const override;

 private:
  Vec3 a_;
};

// Half extents along x, y, z.
class Box final : public Shape {
 public:
  explicit Box(const Vec3& half_extents);
  double signed_distance(const Vec3& p) const override;
  MassProperties mass_properties() const override;
  Aabb bounds() const override;
  double support(const Vec3& d) const override;
  std::string describe() const override;

 private:
  Vec3 h_;
};

// Axis z, radius r, length 2 h (flat ends).
class Cylinder final : public Shape {
 public:
  Cylinder(double radius, double half_length);
  double signed_distance(const Vec3& p) const override;
  MassProperties mass_properties() const override;
  Aabb bounds() const override;
  double support(const Vec3& d) const override;
  std::string describe() const override;

 private:
  double r_, h_;
};

// Solid fraction of a cell from the signed distance at its centre: linear over one cell,
// B = 1/2 - psi / dx clamped to [0, 1] (DESIGN 4; the exact covered volume of a cell cut by a plane
// through it along an axis).
inline double solid_fraction(double psi, double dx) {
  const double b = 0.5 - psi / dx;
  return b < 0 ? 0.0 : (b > 1 ? 1.0 : b);
}

}  // namespace leap::body
