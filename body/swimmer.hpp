#pragma once
// A deforming swimmer (DESIGN 4; the paper's sec. 2.5, eqs. (26)-(28)) as a Kinematics.
//
// Reference: a closed mesh of the straight body in its own frame, its midline on the x axis from the
// head (x = 0) to the tail (x = L), bending in the x-y plane (the dolphin: y dorsal; an eel: y
// lateral). A material point is named by its reference position (s, eta, zeta): the section at
// s (clamped to [0, L]; beyond, the straight extension xi = s - clamp(s) along the end tangent) and
// its place (eta, zeta) in that section. Sections stay rigid and normal to the midline
// (Euler-Bernoulli):
//   x_m = r(s) + xi t(s) + eta n(s) + zeta e_z,  t = (cos theta, sin theta, 0), n = (-sin theta, cos theta, 0),
// r and theta from the imposed curvature (Midline), evaluated between stations by cubic Hermite
// interpolation of the station values (theta' = kappa, r' = t).
//
// Procrustes: the mass-weighted best rotation R and translation of the deformed material onto the
// reference (Kabsch, by an Eigen SVD): X = R (x_m - c_m) + c, c the reference centroid, c_m the
// deformed one. So sum m X = M c at every time, and the deformation velocity dX/dt carries no net
// linear momentum. The Procrustes fit leaves an angular momentum (procrustes_angular_momentum()); it
// is removed at the velocity level, u = dX/dt - omega_c x (X - c), omega_c = J^-1 sum m (X - c) x dX/dt,
// and the shape follows that velocity: the body-frame shape is Y = Q^T (X - c) + c, dQ/dt = [omega_c]x Q
// (Q integrated by the trapezoidal rule from one set_time to the next), whose rate of change is
// Q^T u, with zero angular momentum. The body frame of the Newton-Euler step is then the one in
// which the deformation carries neither momentum, and J omega is the whole angular momentum.
//
// Mass: samples on a regular lattice in the reference body, each weighted by its cell's volume
// fraction (linear in the signed distance over one spacing), unit density. The volume, centroid and
// inertia that the Newton-Euler step reads are the deformed mesh's (divergence theorem); dJ/dt is the
// central difference of the mesh's inertia over +-delta.
// Time derivatives: central differences of the whole pipeline over +-delta, delta = 1e-4 of the law's
// time scale (truncation about 1e-8 relative, round-off about 1e-12).
#include <memory>
#include <string>
#include <vector>

#include "kinematics.hpp"
#include "mesh.hpp"
#include "midline.hpp"
#include "swimming_law.hpp"

namespace leap::body {

struct SwimmerOptions {
  int segments = 200;   // midline segments
  int samples = 20000;  // about this many mass samples in the reference body
};

class Swimmer final : public Kinematics {
 public:
  // reference: closed (require_closed passed), straight, in the frame above; length: L (m).
  Swimmer(TriangleMesh reference, double length, std::shared_ptr<SwimmingLaw> law, std::string name,
          const SwimmerOptions& options = {});

  void set_time(double t) override;
  bool deforms() const override { return true; }
  double signed_distance(const Vec3& s) const override { return shape_.signed_distance(s); }
  Vec3 surface_normal(const Vec3& s, double) const override { return shape_.distance_gradient(s); }
  std::optional<double> signed_distance_within(const Vec3& s, double radius) const override {
    return shape_.signed_distance_within(s, radius);
  }
  std::optional<double> distance_and_normal_within(const Vec3& s, double radius, Vec3& normal) const override {
    return shape_.signed_distance_within(s, radius, &normal);
  }
  Vec3 deformation_velocity(const Vec3& s) const override;
  MassProperties mass_properties() const override { return shape_.mass_properties(); }
  Mat3 inertia_rate() const override { return inertia_rate_; }
  Aabb bounds() const override { return shape_.bounds(); }
  double support(const Vec3& d) const override { return shape_.support(d); }
  const TriangleMesh* surface_mesh() const override { return &shape_.mesh(); }
  std::string describe() const override;
  void state(lbm::StateArchive& a) override;
  void constrain(RigidBody& dynamics) override { law_->constrain(dynamics); }
  // p, q and q kappa_bar where the law has them, and the tail's end (the midline's at s = L) in the world.
  std::vector<std::pair<std::string, double>> series(const Placement& where) const override;

  // At the current time, unit density, body frame, about the reference centroid c, over the samples:
  Vec3 momentum() const;                     // sum m u_def
  Vec3 angular_momentum() const;             // sum m (Y - c) x u_def
  Vec3 procrustes_angular_momentum() const;  // sum m (X - c) x dX/dt: what the Procrustes fit leaves
  Mat3 sample_inertia() const;               // sum m (|Y - c|^2 I - (Y - c)(Y - c)^T)
  double sample_volume() const { return total_mass_; }
  Vec3 reference_centroid() const { return centroid_; }
  const TriangleMesh& surface() const { return shape_.mesh(); }
  const Midline& midline() const { return midline_; }
  double time() const { return t_; }
  // The body-frame position (Y) of the material point with reference position `material`, now.
  Vec3 position_of(const Vec3& material) const;

 private:
  // A section of the midline at one time: its point r, the direction (c, s) of its tangent, and xi,
  // the material's distance beyond the midline's end (0 between the ends).
  struct Section {
    double rx = 0, ry = 0, c = 1, s = 0, xi = 0;
  };
  // Points grouped by their station (the material x): a generated surface's rings and the samples'
  // lattice planes share one, so the midline is evaluated once per station, not once per point.
  struct Stations {
    std::vector<double> x;  // distinct stations
    std::vector<int> of;    // per point, its station's index in x
  };
  static Stations stations_of(const std::vector<Vec3>& points);
  // The midline and the Procrustes fit at one time, with the sections at the samples' and the
  // vertices' stations.
  struct Frame {
    std::vector<double> theta, kappa;
    std::vector<Eigen::Vector2d> r, tangent;
    std::vector<Section> sample_sections, vertex_sections;
    Mat3 R = Mat3::Identity();
    Vec3 cm = Vec3::Zero();
  };
  Frame frame_at(double t);
  Section section_at(const Frame& f, double x) const;
  static Vec3 on_section(const Section& q, const Vec3& m) {
    return {q.rx + q.xi * q.c - m.y() * q.s, q.ry + q.xi * q.s + m.y() * q.c, m.z()};
  }
  Vec3 midline_point(const Frame& f, const Vec3& material) const { return on_section(section_at(f, material.x()), material); }  // x_m
  Vec3 place(const Frame& f, const Vec3& material) const { return f.R * (midline_point(f, material) - f.cm) + centroid_; }
  Vec3 place_sample(const Frame& f, std::size_t k) const {
    return f.R * (on_section(f.sample_sections[std::size_t(sample_stations_.of[k])], sample_[k]) - f.cm) + centroid_;
  }
  Vec3 place_vertex(const Frame& f, std::size_t v) const {
    return f.R * (on_section(f.vertex_sections[std::size_t(vertex_stations_.of[v])], reference_vertices_[v]) - f.cm) + centroid_;
  }
  Vec3 sample_rate(std::size_t k) const { return (place_sample(after_, k) - place_sample(before_, k)) / (2 * delta_); }
  Vec3 material_of(const Frame& f, const Vec3& X) const;  // inverse of place
  Vec3 rate(const Vec3& material) const;                   // dX/dt
  void build_shape();                                      // vertices, inertia rate and diagnostics at t_ with Q_

  std::shared_ptr<SwimmingLaw> law_;
  std::string name_;
  double length_, delta_;
  Midline midline_;
  MeshShape shape_;
  std::vector<Vec3> reference_vertices_;
  TriangleMesh scratch_;  // the reference faces with the vertices at t +- delta, for dJ/dt
  std::vector<Vec3> sample_;      // reference positions
  std::vector<double> weight_;    // volumes
  Stations sample_stations_, vertex_stations_;
  double total_mass_ = 0;
  Vec3 centroid_ = Vec3::Zero();  // c
  Frame now_, before_, after_;    // at t, t - delta, t + delta
  double t_ = 0;
  bool started_ = false;
  Eigen::Quaterniond Q_ = Eigen::Quaterniond::Identity();
  Vec3 omega_ = Vec3::Zero();  // omega_c at t_
  Mat3 inertia_rate_ = Mat3::Zero();
  Vec3 procrustes_L_ = Vec3::Zero();
};

}  // namespace leap::body
