#include "shapes.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

namespace leap::body {

namespace {

std::string fmt3(const Vec3& v) {
  std::ostringstream s;
  s << "[" << v.x() << ", " << v.y() << ", " << v.z() << "]";
  return s.str();
}

void require_positive(double v, const char* what) {
  if (!(v > 0) || !std::isfinite(v)) throw std::invalid_argument(std::string(what) + " must be positive and finite");
}

// Signed distance of a point with coordinates q (|p| - extent per axis) for boxes and cylinders.
double box_like(double qx, double qy, double qz) {
  const double ox = std::max(qx, 0.0), oy = std::max(qy, 0.0), oz = std::max(qz, 0.0);
  return std::sqrt(ox * ox + oy * oy + oz * oz) + std::min(std::max({qx, qy, qz}), 0.0);
}

}  // namespace

Sphere::Sphere(double radius) : r_(radius) { require_positive(radius, "sphere radius"); }

MassProperties Sphere::mass_properties() const {
  MassProperties m;
  m.volume = 4.0 / 3.0 * M_PI * r_ * r_ * r_;
  m.inertia = Mat3::Identity() * (0.4 * m.volume * r_ * r_);
  return m;
}

double Shape::support(const Vec3& d) const { return bounds().support(d); }

Aabb Sphere::bounds() const { return {Vec3::Constant(-r_), Vec3::Constant(r_)}; }
double Sphere::support(const Vec3& d) const { return r_ * d.norm(); }
std::string Sphere::describe() const { return "sphere, radius " + std::to_string(r_) + " m"; }

Ellipsoid::Ellipsoid(const Vec3& semi_axes) : a_(semi_axes) {
  for (int i = 0; i < 3; ++i) require_positive(a_[i], "ellipsoid semi-axis");
}

// Closest point x on the surface sum (x_i / a_i)^2 = 1 to y = |p| (first octant by symmetry):
// x_i = a_i^2 y_i / (t + a_i^2) with t the root of F(t) = sum (a_i y_i / (t + a_i^2))^2 - 1, which
// decreases monotonically on t > -min a_i^2 over the axes with y_i > 0 (Eberly, "Distance from a
// point to an ellipse, an ellipsoid, or a hyperellipsoid", Geometric Tools, 2013). A point inside
// that lies on a plane y_j = 0 of a shorter axis j can have its closest point off that plane
// (t = -a_j^2): handled as the degenerate case of the same reference.
double Ellipsoid::signed_distance(const Vec3& p) const {
  const Vec3 y = p.cwiseAbs();
  const double scale = a_.maxCoeff();
  bool on[3];
  double lo = -1e300;
  for (int i = 0; i < 3; ++i) {
    on[i] = y[i] > 1e-14 * scale;
    if (on[i]) lo = std::max(lo, -a_[i] * a_[i]);
  }
  const bool inside = (y.cwiseQuotient(a_)).squaredNorm() < 1.0;
  if (lo == -1e300) return -a_.minCoeff();  // the centre
  auto F = [&](double t, double& dF) {
    double f = -1;
    dF = 0;
    for (int i = 0; i < 3; ++i)
      if (on[i]) {
        const double r = a_[i] * y[i] / (t + a_[i] * a_[i]);
        f += r * r;
        dF -= 2 * r * r / (t + a_[i] * a_[i]);
      }
    return f;
  };
  double tl = lo, th = a_.maxCoeff() * y.norm();  // F(th) <= 0
  double t = inside ? 0.5 * (tl + 0.0) : 0.5 * th, dF;
  for (int it = 0; it < 200; ++it) {
    const double f = F(t, dF);
    if (f > 0) tl = t;
    else th = t;
    if (th - tl <= 1e-15 * (std::abs(t) + scale * scale)) break;
    double tn = t - f / dF;
    if (!(tn > tl && tn < th)) tn = 0.5 * (tl + th);
    if (tn == t) break;
    t = tn;
  }
  Vec3 x = Vec3::Zero();
  int degenerate = -1;
  for (int j = 0; j < 3; ++j)
    if (!on[j] && t + a_[j] * a_[j] < 0 && (degenerate < 0 || a_[j] < a_[degenerate])) degenerate = j;
  if (degenerate >= 0) t = -a_[degenerate] * a_[degenerate];
  double s = 0;
  for (int i = 0; i < 3; ++i)
    if (on[i]) {
      x[i] = a_[i] * a_[i] * y[i] / (t + a_[i] * a_[i]);
      s += (x[i] / a_[i]) * (x[i] / a_[i]);
    }
  if (degenerate >= 0) x[degenerate] = a_[degenerate] * std::sqrt(std::max(0.0, 1.0 - s));
  const double d = (y - x).norm();
  return inside ? -d : d;
}

MassProperties Ellipsoid::mass_properties() const {
  MassProperties m;
  m.volume = 4.0 / 3.0 * M_PI * a_.prod();
  const Vec3 s = a_.cwiseProduct(a_);
  m.inertia.diagonal() << s.y() + s.z(), s.x() + s.z(), s.x() + s.y();
  m.inertia *= m.volume / 5.0;
  return m;
}

Aabb Ellipsoid::bounds() const { return {-a_, a_}; }
double Ellipsoid::support(const Vec3& d) const { return a_.cwiseProduct(d).norm(); }
std::string Ellipsoid::describe() const { return "ellipsoid, semi-axes " + fmt3(a_) + " m"; }

Box::Box(const Vec3& half_extents) : h_(half_extents) {
  for (int i = 0; i < 3; ++i) require_positive(h_[i], "box half extent");
}

double Box::signed_distance(const Vec3& p) const {
  const Vec3 q = p.cwiseAbs() - h_;
  return box_like(q.x(), q.y(), q.z());
}

MassProperties Box::mass_properties() const {
  MassProperties m;
  m.volume = 8.0 * h_.prod();
  const Vec3 s = h_.cwiseProduct(h_);
  m.inertia.diagonal() << s.y() + s.z(), s.x() + s.z(), s.x() + s.y();
  m.inertia *= m.volume / 3.0;
  return m;
}

Aabb Box::bounds() const { return {-h_, h_}; }
double Box::support(const Vec3& d) const { return h_.cwiseProduct(d.cwiseAbs()).sum(); }
std::string Box::describe() const { return "box, half extents " + fmt3(h_) + " m"; }

Cylinder::Cylinder(double radius, double half_length) : r_(radius), h_(half_length) {
  require_positive(radius, "cylinder radius");
  require_positive(half_length, "cylinder half length");
}

double Cylinder::signed_distance(const Vec3& p) const {
  return box_like(std::hypot(p.x(), p.y()) - r_, std::abs(p.z()) - h_, -1e300);
}

MassProperties Cylinder::mass_properties() const {
  MassProperties m;
  m.volume = 2.0 * M_PI * r_ * r_ * h_;
  const double t = m.volume * (0.25 * r_ * r_ + h_ * h_ / 3.0);
  m.inertia.diagonal() << t, t, 0.5 * m.volume * r_ * r_;
  return m;
}

Aabb Cylinder::bounds() const { return {Vec3(-r_, -r_, -h_), Vec3(r_, r_, h_)}; }
double Cylinder::support(const Vec3& d) const { return r_ * std::hypot(d[0], d[1]) + h_ * std::abs(d[2]); }
std::string Cylinder::describe() const {
  return "cylinder along z, radius " + std::to_string(r_) + " m, length " + std::to_string(2 * h_) + " m";
}

}  // namespace leap::body
