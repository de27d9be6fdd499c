// The extension point of body/kinematics.hpp through the whole driver path (case file -> model ->
// steps): a rigid rotation prescribed by a kinematics gives bitwise the run of the case file's
// prescribed angular velocity; a sphere moved by its deformation part alone gives the fields of
// the same sphere translated rigidly; an event's action switches a prescribed velocity at the root
// time; a deforming body's inertia reaches the Newton-Euler step; a refitted mesh gives the
// distances of a rebuilt one; body.csv's angles do not wrap.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>

#include "body/mesh.hpp"
#include "case_files.hpp"
#include "body/rigid_body.hpp"
#include "drivers/body_case.hpp"
#include "drivers/case_spec.hpp"
#include "drivers/model.hpp"
#include "drivers/units.hpp"

using namespace leap::drivers;
namespace lb = leap::body;
namespace fs = std::filesystem;
using lb::Vec3;

namespace {

fs::path write_case(const std::string& name, const std::string& text) { return leap::tests::write_case("kinematics_test", name, text); }

// One fluid (water) in a periodic 24^3 box of 1 mm cells, tau = 0.8, with the body given.
std::string periodic_case(const std::string& body) {
  return R"([domain]
cells = [24, 24, 24]
dx = 0.001
[fluid]
density = 1000.0
dynamic_viscosity = 0.1
[time]
peak_speed = 0.01
lattice_velocity = 0.02
end_time = 1.0
)" + leap::tests::kPeriodicD3Q27 + R"([body]
density = 1140.0
position = [0.012, 0.012, 0.012]
)" + body;
}

struct Outcome {
  leap::lbm::FlowField field;
  std::string summary;
};

Outcome run(const CaseSpec& c, int steps) {
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  for (int n = 0; n < steps; ++n) model->step();
  Outcome r;
  model->fields(r.field);
  r.summary = model->body_summary();
  return r;
}

// A rigid shape whose kinematics prescribes a spin about z at a constant rate.
class Spin final : public lb::RigidKinematics {
 public:
  Spin(std::shared_ptr<const lb::Shape> s, double w) : RigidKinematics(std::move(s)), w_(w) {}
  void constrain(lb::RigidBody& d) override {
    const double w = w_;
    d.set_rotation(2, lb::Dof::prescribed, [w](double) { return w; });
  }

 private:
  double w_;
};

// A sphere of radius r whose surface moves at the constant velocity u through its own frame: all of
// its motion is the deformation part (the rigid part is held fixed by the case).
class GlidingSphere final : public lb::Kinematics {
 public:
  GlidingSphere(double r, const Vec3& u) : r_(r), u_(u), sphere_(r) {}
  void set_time(double t) override { t_ = t; }
  bool deforms() const override { return true; }
  double signed_distance(const Vec3& s) const override { return (s - u_ * t_).norm() - r_; }
  Vec3 deformation_velocity(const Vec3&) const override { return u_; }
  lb::MassProperties mass_properties() const override { return sphere_.mass_properties(); }
  lb::Mat3 inertia_rate() const override { return lb::Mat3::Zero(); }
  lb::Aabb bounds() const override {
    lb::Aabb b = sphere_.bounds();
    b.lo += u_ * t_;
    b.hi += u_ * t_;
    return b;
  }
  std::string describe() const override { return "gliding sphere"; }

 private:
  double r_, t_ = 0;
  Vec3 u_;
  lb::Sphere sphere_;
};

double max_abs(const std::vector<double>& v) {
  double m = 0;
  for (double x : v) m = std::max(m, std::abs(x));
  return m;
}

double max_diff(const std::vector<double>& a, const std::vector<double>& b) {
  double m = 0;
  for (std::size_t i = 0; i < a.size(); ++i) m = std::max(m, std::abs(a[i] - b[i]));
  return m;
}

}  // namespace

TEST(Kinematics, PrescribedRotationThroughTheKinematicsIsBitwiseTheCaseFilesRotation) {
  const std::string shape = "shape = \"ellipsoid\"\nsemi_axes = [0.007, 0.004, 0.003]\ntranslation = [\"fixed\", \"fixed\", \"fixed\"]\n";
  const CaseSpec by_case = read_case(write_case(
      "spin_case", periodic_case(shape + "rotation = [\"fixed\", \"fixed\", \"prescribed\"]\nangular_velocity = [0.0, 0.0, 0.5]\n")));
  CaseSpec by_kinematics =
      read_case(write_case("spin_kin", periodic_case(shape + "rotation = [\"fixed\", \"fixed\", \"fixed\"]\n")));
  by_kinematics.body->kinematics = std::make_shared<Spin>(by_kinematics.body->shape, 0.5);
  const Outcome a = run(by_case, 40), b = run(by_kinematics, 40);
  EXPECT_TRUE(a.field.ux == b.field.ux && a.field.uy == b.field.uy && a.field.uz == b.field.uz);
  EXPECT_TRUE(a.field.rho == b.field.rho && a.field.p == b.field.p && a.field.solid == b.field.solid);
  EXPECT_EQ(a.summary, b.summary);
  EXPECT_GT(max_abs(a.field.ux), 1e-4);  // the spinning ellipsoid moves the fluid
}

// The same sphere (radius 4 mm), once translated rigidly at a prescribed 5 mm/s and once held fixed
// with its surface gliding at 5 mm/s: the moving distance and the deformation velocity must reach the
// forcing, the ghost cells and the load as the rigid motion does. They differ only by the round-off
// of where the centre is (x_G integrated by CVODE, against u t), 1e-10 relative allowed.
TEST(Kinematics, ASphereMovedByItsDeformationAloneMatchesTheRigidTranslation) {
  const std::string sphere = "shape = \"sphere\"\nradius = 0.004\n";
  const CaseSpec rigid = read_case(write_case(
      "glide_rigid", periodic_case(sphere + "translation = [\"prescribed\", \"fixed\", \"fixed\"]\nrotation = [\"fixed\", \"fixed\", "
                                            "\"fixed\"]\nvelocity = [0.005, 0.0, 0.0]\n")));
  CaseSpec glide = read_case(write_case(
      "glide_def", periodic_case(sphere + "translation = [\"fixed\", \"fixed\", \"fixed\"]\nrotation = [\"fixed\", \"fixed\", \"fixed\"]\n")));
  glide.body->kinematics = std::make_shared<GlidingSphere>(0.004, Vec3(0.005, 0, 0));
  const int steps = 60;  // the sphere moves 0.6 cells: cells enter and leave the map
  const Outcome a = run(rigid, steps), b = run(glide, steps);
  const double scale = max_abs(a.field.ux);
  ASSERT_GT(scale, 1e-3);
  for (const auto& [x, y] : {std::pair{&a.field.ux, &b.field.ux}, {&a.field.uy, &b.field.uy}, {&a.field.uz, &b.field.uz}})
    EXPECT_LT(max_diff(*x, *y), 1e-10 * scale);
  EXPECT_LT(max_diff(a.field.p, b.field.p), 1e-10 * max_abs(a.field.p));
  EXPECT_LT(max_diff(a.field.solid, b.field.solid), 1e-10);
  // The load: the hydrodynamic force of the last step (summary.json's body object).
  auto force_x = [](const std::string& s) {
    const std::size_t p = s.find("\"hydrodynamic_force_N\": [");
    return std::strtod(s.c_str() + p + 25, nullptr);
  };
  EXPECT_NE(force_x(a.summary), 0.0);
  EXPECT_NEAR(force_x(b.summary), force_x(a.summary), 1e-10 * std::abs(force_x(a.summary)));
}

// An event's action switches a prescribed velocity: x moves at 1 m/s until it crosses 0.5 m, then
// at -2 m/s. The root falls inside a step (steps of 0.3 s); the switch must happen at the root time,
// to the ODE tolerance, not at the end of the step: x(1.2 s) = 0.5 - 2 (1.2 - 0.5) = -0.9 m.
TEST(Kinematics, AnEventSwitchesAPrescribedVelocityAtTheRootTime) {
  lb::RigidBody b(2.0, lb::Mat3::Identity(), {}, 0.0);
  b.set_translation(0, lb::Dof::prescribed, [](double) { return 1.0; });
  b.add_event({"turn", 0, 0.5, +1});
  double switched_at = -1;
  b.on_event("turn", [&](const lb::EventHit& h, lb::RigidBody& body) {
    switched_at = body.time();
    EXPECT_EQ(h.time, body.time());
    body.set_translation(0, lb::Dof::prescribed, [](double) { return -2.0; });
  });
  std::vector<lb::EventHit> hits;
  for (int n = 0; n < 4; ++n)
    for (const auto& h : b.advance(0.3, nullptr)) hits.push_back(h);
  ASSERT_EQ(hits.size(), 1u);
  EXPECT_NEAR(hits[0].time, 0.5, 1e-9);
  EXPECT_NEAR(switched_at, 0.5, 1e-9);
  EXPECT_NEAR(b.state().x[0], -0.9, 1e-9);
  EXPECT_EQ(b.velocity()[0], -2.0);
  EXPECT_NEAR(b.time(), 1.2, 1e-15);
}

// A prescribed degree of freedom follows a function of time: v(t) = cos(t) gives x(t) = sin(t).
TEST(Kinematics, APrescribedVelocityFollowsAFunctionOfTime) {
  lb::RigidBody b(1.0, lb::Mat3::Identity(), {}, 0.0);
  b.set_translation(1, lb::Dof::prescribed, [](double t) { return std::cos(t); });
  for (int n = 0; n < 20; ++n) b.advance(0.1, nullptr);
  EXPECT_NEAR(b.state().x[1], std::sin(2.0), 1e-9);
  EXPECT_EQ(b.velocity()[1], std::cos(b.time()));
}

// A deforming body's inertia reaches the Newton-Euler step: with no torque the angular momentum is
// constant, so a body whose inertia about z grows linearly, J(t) = J0 (1 + t), slows its spin as
// omega(t) = L / J(t) (a skater opening her arms).
TEST(Kinematics, TheInertiaRateOfADeformingBodySlowsItsSpin) {
  const lb::Mat3 J0 = Eigen::Vector3d(1.0, 1.0, 1.5).asDiagonal();
  lb::RigidBodyState s;
  s.L = Vec3(0, 0, 1.5 * 2.0);  // omega_z = 2 rad/s at t = 0
  lb::RigidBody b(1.0, J0, s, 0.0);
  b.set_inertia(J0, J0);
  b.advance(0.5, nullptr);
  EXPECT_NEAR(b.angular_velocity()[2], 2.0 / 1.5, 1e-9);
  EXPECT_NEAR(b.state().L[2], 3.0, 1e-12);
}

// MeshShape::set_vertices refits the bounding-volume tree: the distances of a moved and deformed
// mesh equal those of a mesh built from the moved vertices.
TEST(Kinematics, ARefittedMeshGivesTheDistancesOfARebuiltOne) {
  lb::TriangleMesh m = lb::load_mesh(std::string(LEAP_TEST_DATA) + "/meshes/blub_fish_low_resolution.obj");
  lb::require_closed(m, "fish");
  lb::MeshShape refit(m, "fish");
  std::vector<Vec3> moved = m.vertices;
  const lb::Aabb box = refit.bounds();
  const double L = (box.hi - box.lo).maxCoeff();
  for (Vec3& v : moved) v += Vec3(0.3 * L, 0.1 * L * std::sin(3.0 * v.x() / L), 0.0);  // shifted and bent
  refit.set_vertices(moved);
  lb::TriangleMesh m2 = m;
  m2.vertices = moved;
  const lb::MeshShape rebuilt(m2, "fish");
  EXPECT_DOUBLE_EQ(refit.mass_properties().volume, rebuilt.mass_properties().volume);
  for (int k = 0; k < 400; ++k) {
    const Vec3 p = box.lo + Vec3(0.3 * L, 0, 0) + (box.hi - box.lo).cwiseProduct(Vec3(std::fmod(0.37 * k, 1.0), std::fmod(0.61 * k, 1.0),
                                                                                       std::fmod(0.83 * k, 1.0)));
    EXPECT_NEAR(refit.signed_distance(p), rebuilt.signed_distance(p), 1e-12 * L) << p.transpose();
  }
}

// body.csv's angles: R = Rz(yaw) Ry(pitch) Rx(roll), each in (-180, 180] (pitch in [-90, 90]); a
// rotation of -10 degrees about z is yaw -10, not 170.
TEST(Kinematics, TaitBryanAnglesDoNotWrap) {
  const double d = M_PI / 180;
  auto angles = [&](double roll, double pitch, double yaw) {
    return tait_bryan_degrees(Eigen::Quaterniond(Eigen::AngleAxisd(yaw * d, Vec3::UnitZ()) * Eigen::AngleAxisd(pitch * d, Vec3::UnitY()) *
                                                 Eigen::AngleAxisd(roll * d, Vec3::UnitX())));
  };
  const auto a = angles(0, 0, -10);
  EXPECT_NEAR(a[0], 0, 1e-12);
  EXPECT_NEAR(a[1], 0, 1e-12);
  EXPECT_NEAR(a[2], -10, 1e-12);
  const auto b = angles(-150, 40, 170);
  EXPECT_NEAR(b[0], -150, 1e-9);
  EXPECT_NEAR(b[1], 40, 1e-9);
  EXPECT_NEAR(b[2], 170, 1e-9);
  EXPECT_NEAR(angles(180, 0, 0)[0], 180, 1e-9);  // the half-open end: +180, not -180
  EXPECT_GT(angles(180, 0, 0)[0], 0);
  EXPECT_FALSE(std::signbit(angles(0, 0, 0)[1]));
}

// The case file's event actions: a sphere prescribed to move at 5 mm/s along x, whose event at
// x = 12.2 mm sets its velocity to 0 (set_velocity), stops there, at the root time, not at the end
// of the fluid step in which it crossed (dt = 2 ms, 10 um of travel per step).
TEST(Kinematics, ACaseFileEventStopsAPrescribedMotionAtItsLevel) {
  const CaseSpec c = read_case(write_case(
      "stop", periodic_case("shape = \"sphere\"\nradius = 0.004\ntranslation = [\"prescribed\", \"fixed\", \"fixed\"]\n"
                            "rotation = [\"fixed\", \"fixed\", \"fixed\"]\nvelocity = [0.005, 0.0, 0.0]\n"
                            "events = [{ name = \"stop\", axis = \"x\", level = 0.01225, direction = \"up\", "
                            "set_velocity = [0.0, 0.0, 0.0] }]\n")));
  const Conversion v = derive_conversion(c);
  auto model = make_model(c, v);
  for (int n = 0; n < 40; ++n) model->step();  // 0.08 s: 0.4 mm at 5 mm/s without the stop
  const std::string s = model->body_summary();
  const std::size_t p = s.find("\"position_m\": [");
  ASSERT_NE(p, std::string::npos) << s;
  EXPECT_NEAR(std::strtod(s.c_str() + p + 15, nullptr), 0.01225, 1e-10);
  EXPECT_NE(s.find("\"events\": 1"), std::string::npos) << s;
  // Only prescribed axes can be set.
  try {
    read_case(write_case("stop_bad", periodic_case("shape = \"sphere\"\nradius = 0.004\nevents = [{ name = \"e\", axis = \"x\", "
                                                   "level = 0.013, set_velocity = [1.0, 0.0, 0.0] }]\n")));
    ADD_FAILURE() << "a set_velocity on a free axis was accepted";
  } catch (const std::exception& e) {
    EXPECT_NE(std::string(e.what()).find("set_velocity"), std::string::npos) << e.what();
  }
}
