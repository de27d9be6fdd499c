// Rigid-body dynamics with CVODE (body/rigid_body.hpp) against closed-form solutions.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "body/rigid_body.hpp"

using leap::body::Dof;
using leap::body::EventSpec;
using leap::body::Loads;
using leap::body::RigidBody;
using leap::body::RigidBodyState;

namespace {
const RigidBody::LoadFn kNoLoads = [](double, const RigidBodyState&) { return Loads{}; };
}

// Torque-free asymmetric top (principal moments 1, 2, 3 kg m^2), spun mostly about the axis of
// the largest moment with a tilt: L is constant in the world frame and the kinetic energy
// L . omega / 2 is constant; the orientation integration is what can break the second. Required:
// both to 1e-8 relative over 100 rotation periods.
TEST(RigidBody, TorqueFreeAsymmetricTopConservesEnergyAndAngularMomentum) {
  const Eigen::Matrix3d J = Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal();
  RigidBodyState s;
  const Eigen::Vector3d w0(0.3, 0.2, 2.0);  // rad/s, body frame = world frame at t = 0
  s.L = J * w0;
  RigidBody b(5.0, J, s);
  const double E0 = b.kinetic_energy(), L0 = b.state().L.norm();
  const double period = 2 * M_PI / w0.norm();
  const int n = 100;
  double max_dE = 0, max_dL = 0;
  for (int k = 0; k < 10 * n; ++k) {
    b.advance(period / 10, kNoLoads);
    max_dE = std::max(max_dE, std::abs(b.kinetic_energy() / E0 - 1));
    max_dL = std::max(max_dL, std::abs(b.state().L.norm() / L0 - 1));
  }
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3e / %.3e", max_dE, max_dL);
  RecordProperty("energy_and_L_drift", buf);
  EXPECT_LT(max_dE, 1e-8);
  EXPECT_LT(max_dL, 1e-8);
  // The body did tumble: the body-frame angular velocity left its start (w_x, w_y exchange
  // energy with the nutation), so the test is not passed by a body at rest.
  const Eigen::Matrix3d R = b.state().q.toRotationMatrix();
  const Eigen::Vector3d wb = R.transpose() * b.angular_velocity();
  EXPECT_GT((wb - w0).norm(), 1e-3);
  EXPECT_NEAR(b.time(), n * period, 1e-9 * n * period);
}

// Euler's equations in the body frame for the same top, integrated by a fine RK4 here, against
// the body-frame angular velocity CVODE's quaternion gives after 3 s: an independent check of the
// orientation, not only of the invariants.
TEST(RigidBody, AsymmetricTopFollowsEulersEquations) {
  const Eigen::Vector3d I(1.0, 2.0, 3.0);
  const Eigen::Matrix3d J = I.asDiagonal();
  const Eigen::Vector3d w0(0.3, 0.2, 2.0);
  RigidBodyState s;
  s.L = J * w0;
  RigidBody b(5.0, J, s);
  for (int k = 0; k < 30; ++k) b.advance(0.1, kNoLoads);
  auto f = [&](const Eigen::Vector3d& w) {
    return Eigen::Vector3d((I[1] - I[2]) / I[0] * w[1] * w[2], (I[2] - I[0]) / I[1] * w[2] * w[0],
                           (I[0] - I[1]) / I[2] * w[0] * w[1]);
  };
  Eigen::Vector3d w = w0;
  const int steps = 300000;
  const double h = 3.0 / steps;
  for (int k = 0; k < steps; ++k) {
    const Eigen::Vector3d k1 = f(w), k2 = f(w + 0.5 * h * k1), k3 = f(w + 0.5 * h * k2), k4 = f(w + h * k3);
    w += h / 6 * (k1 + 2 * k2 + 2 * k3 + k4);
  }
  const Eigen::Vector3d wb = b.state().q.toRotationMatrix().transpose() * b.angular_velocity();
  EXPECT_LT((wb - w).norm(), 1e-7 * w.norm()) << "CVODE " << wb.transpose() << " RK4 " << w.transpose();
}

// Constant force and gravity: x(t) = x0 + v0 t + (F/m + g) t^2 / 2, exactly.
TEST(RigidBody, ConstantForceFollowsTheParabola) {
  RigidBodyState s;
  s.x = {1.0, 2.0, -0.5};
  const double m = 2.0;
  const Eigen::Vector3d v0(3.0, 4.0, 0.0), F(0.5, -1.0, 2.0), g(0, -9.81, 0);
  s.P = m * v0;
  RigidBody b(m, Eigen::Matrix3d::Identity() * 0.1, s, 0.0, g);
  const RigidBody::LoadFn loads = [&](double, const RigidBodyState&) { return Loads{F, Eigen::Vector3d::Zero()}; };
  for (int k = 0; k < 200; ++k) b.advance(0.01, loads);
  const double t = 2.0;
  const Eigen::Vector3d x = s.x + v0 * t + 0.5 * (F / m + g) * t * t;
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.3e / %.3e", (b.state().x - x).norm() / x.norm(),
                (b.velocity() - (v0 + (F / m + g) * t)).norm() / v0.norm());
  RecordProperty("position_and_velocity_error", buf);
  EXPECT_LT((b.state().x - x).norm(), 1e-9 * x.norm());
  EXPECT_LT((b.velocity() - (v0 + (F / m + g) * t)).norm(), 1e-9 * v0.norm());
}

// Events: a ballistic centre of mass crossing y = 1 on the way up and on the way down, located to
// CVODE's tolerance; the roots of y0 + v t - g t^2 / 2 = 1 in closed form.
TEST(RigidBody, EventsFindTheCrossingTimes) {
  RigidBodyState s;
  const double m = 1.0, v = 6.0, g = 9.81;
  s.P = {0, m * v, 0};
  RigidBody b(m, Eigen::Matrix3d::Identity() * 0.1, s, 0.0, Eigen::Vector3d(0, -g, 0));
  b.add_event({"up", 1, 1.0, +1});
  b.add_event({"down", 1, 1.0, -1});
  std::vector<leap::body::EventHit> hits;
  for (int k = 0; k < 150; ++k)
    for (const auto& h : b.advance(0.01, kNoLoads)) hits.push_back(h);
  ASSERT_EQ(hits.size(), 2u);
  const double d = std::sqrt(v * v - 2 * g * 1.0);
  EXPECT_EQ(hits[0].name, "up");
  EXPECT_NEAR(hits[0].time, (v - d) / g, 1e-9);
  EXPECT_EQ(hits[1].name, "down");
  EXPECT_NEAR(hits[1].time, (v + d) / g, 1e-9);
  EXPECT_NEAR(hits[1].state.x[1], 1.0, 1e-9);
}

// Fixed and prescribed degrees of freedom: gravity does not move a fixed axis, a prescribed axis
// moves at its velocity, and a rotation prescribed about z turns the body at that rate.
TEST(RigidBody, FixedAndPrescribedDegreesOfFreedom) {
  RigidBodyState s;
  RigidBody b(1.0, Eigen::Vector3d(1.0, 2.0, 3.0).asDiagonal(), s, 0.0, Eigen::Vector3d(0, -9.81, 0));
  b.set_translation(1, Dof::fixed);
  b.set_translation(0, Dof::prescribed, [](double t) { return 0.5 + t; });
  b.set_rotation(0, Dof::fixed);
  b.set_rotation(1, Dof::fixed);
  b.set_rotation(2, Dof::prescribed, [](double) { return 0.25; });
  const RigidBody::LoadFn loads = [](double, const RigidBodyState&) {
    return Loads{Eigen::Vector3d(1, 1, 0), Eigen::Vector3d(0.3, 0.2, 0.1)};
  };
  for (int k = 0; k < 100; ++k) b.advance(0.02, loads);
  EXPECT_NEAR(b.state().x[1], 0.0, 1e-14);
  EXPECT_NEAR(b.state().x[0], 0.5 * 2.0 + 0.5 * 4.0, 1e-9);  // integral of 0.5 + t over [0, 2]
  const Eigen::AngleAxisd aa(b.state().q);
  EXPECT_NEAR(aa.angle(), 0.5, 1e-9);
  EXPECT_NEAR(std::abs(aa.axis()[2]), 1.0, 1e-9);
  EXPECT_NEAR(b.angular_velocity()[2], 0.25, 1e-12);
}

// Bad mass properties are refused with a reason, before any integration.
TEST(RigidBody, RefusesImpossibleInertia) {
  EXPECT_EQ(leap::body::check_inertia(Eigen::Vector3d(1.0, 2.0, 2.5).asDiagonal()), "");
  EXPECT_NE(leap::body::check_inertia(Eigen::Vector3d(1.0, 1.0, 3.0).asDiagonal()).find("triangle"), std::string::npos);
  EXPECT_NE(leap::body::check_inertia(Eigen::Vector3d(1.0, -1.0, 1.0).asDiagonal()).find("positive"), std::string::npos);
  EXPECT_THROW(RigidBody(0.0, Eigen::Matrix3d::Identity(), RigidBodyState{}), std::invalid_argument);
}
