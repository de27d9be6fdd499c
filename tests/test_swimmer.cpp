// The deforming swimmer (body/swimmer.hpp): what the Procrustes step and the velocity-level
// correction promise (no net linear or angular momentum in the deformation), that the shape moves
// with the deformation velocity it reports, that sections stay normal to the midline, and that
// a restore gives the same shape bit for bit.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <memory>

#include "body/eel.hpp"
#include "body/swimmer.hpp"

namespace lb = leap::body;
using lb::Vec3;

namespace {

constexpr double kL = 1.0, kT = 1.0;  // the eel of unit length and period

std::unique_ptr<lb::Swimmer> make_eel_swimmer(std::shared_ptr<lb::SwimmingLaw> law, int samples = 3000) {
  lb::TriangleMesh m = lb::make_eel(kL, 120, 32);
  lb::require_closed(m, "eel");
  lb::SwimmerOptions o;
  o.samples = samples;
  return std::make_unique<lb::Swimmer>(std::move(m), kL, std::move(law), "eel", o);
}

std::shared_ptr<lb::SwimmingLaw> anguilliform() { return std::make_shared<lb::AnguilliformLaw>(kL, kT); }

// The scale of the deformation's momentum: sum m |u| and sum m |r| |u| over the mesh vertices' speeds is not a
// mass integral, so take the speed of the tail (the largest) times the body's mass.
double tail_speed(const lb::Swimmer& s) { return s.deformation_velocity(s.position_of(Vec3(kL, 0, 0))).norm(); }

class MemoryArchive final : public leap::lbm::StateArchive {
 public:
  bool restore = false;
  std::map<std::string, std::vector<double>> data;
  void array(const std::string& n, double* d, std::size_t k) override {
    if (restore) std::copy(data.at(n).begin(), data.at(n).end(), d);
    else data[n].assign(d, d + k);
  }
  void array(const std::string& n, float* d, std::size_t k) override {
    if (restore) std::copy(data.at(n).begin(), data.at(n).end(), d);
    else data[n].assign(d, d + k);
  }
  void vector(const std::string& n, std::vector<double>& v) override {
    if (restore) v = data.at(n);
    else data[n] = v;
  }
  void value(const std::string& n, long& v) override {
    if (restore) v = long(data.at(n)[0]);
    else data[n] = {double(v)};
  }
  void value(const std::string& n, double& v) override {
    if (restore) v = data.at(n)[0];
    else data[n] = {v};
  }
  bool restoring() const override { return restore; }
};

}  // namespace

// The eel's surface against its section law: the volume of elliptical sections, pi w h ds integrated
// (Kern & Koumoutsakos 2006 via IBAMR eel3d; 2,000-point midpoint rule).
TEST(EelShape, VolumeMatchesTheSectionIntegral) {
  lb::TriangleMesh m = lb::make_eel(kL, 160, 48);
  lb::require_closed(m, "eel");
  const lb::MeshTopology t = lb::mesh_topology(m);
  EXPECT_TRUE(t.watertight() && t.oriented());
  EXPECT_EQ(t.components, 1);
  double V = 0;
  const int n = 2000;
  for (int i = 0; i < n; ++i) {
    const double s = (i + 0.5) / n * kL, wh = 0.04 * kL;
    const double w = s < wh ? std::sqrt(2 * wh * s - s * s) : wh * (kL - s) / (kL - wh);
    const double h = 0.08 * kL * std::sqrt(1 - std::pow((s - 0.51 * kL) / (0.51 * kL), 2));
    V += M_PI * w * h * kL / n;
  }
  // An inscribed polygon of 48 sides holds 1 - sin(2 pi / 48) / (2 pi / 48) = 0.29% less area.
  EXPECT_NEAR(lb::mesh_mass_properties(m).volume / V, 1.0, 0.005);
}

// Procrustes: sum m u_def = 0 to round-off; after the velocity-level correction, sum m r x u_def = 0
// below 1e-8 of M L U_tail. Round-off here: each of the N samples' positions carries about eps L,
// and the velocity divides their difference by 2 delta = 2e-4 T, so the sum of N of them is about
// sqrt(N) eps L / (2 delta) = 8e-11 of M U for N = 8,000 (3e-11 measured); a missing translation
// or rotation would leave order 1.
TEST(Swimmer, DeformationCarriesNoMomentum) {
  auto eel = make_eel_swimmer(anguilliform(), 8000);
  for (double t : {0.35, 0.8, 1.3, 2.05}) {
    eel->set_time(t);
    const double M = eel->sample_volume(), U = tail_speed(*eel);
    ASSERT_GT(U, 0.1 * kL / kT);
    EXPECT_LT(eel->momentum().norm() / (M * U), 1e-9) << "t = " << t;
    EXPECT_LT(eel->angular_momentum().norm() / (M * kL * U), 1e-8) << "t = " << t;
    // What the position-level fit alone leaves, for the record (it is what the correction removes).
    RecordProperty("procrustes_angular_momentum_t" + std::to_string(t),
                   std::to_string(eel->procrustes_angular_momentum().norm() / (M * kL * U)));
  }
}

// The shape moves with the velocity it reports: vertex positions differenced over +-1e-3 T (each time
// reached by steps of 1e-3 T, so that the accumulated rotation Q is integrated as in a run) against
// u_def at the vertex.
TEST(Swimmer, SurfaceMovesWithTheDeformationVelocity) {
  auto eel = make_eel_swimmer(anguilliform());
  const double dt = 1e-3 * kT;
  double t = 0;
  for (; t < 0.6 - 0.5 * dt; t += dt) eel->set_time(t);
  const std::vector<Vec3> before = eel->surface().vertices;
  eel->set_time(t);
  const double t_mid = t;
  std::vector<Vec3> u(before.size());
  for (std::size_t v = 0; v < u.size(); ++v) u[v] = eel->deformation_velocity(eel->surface().vertices[v]);
  eel->set_time(t_mid + dt);
  const std::vector<Vec3>& after = eel->surface().vertices;
  double err = 0, scale = 0;
  for (std::size_t v = 0; v < u.size(); ++v) {
    err = std::max(err, ((after[v] - before[v]) / (2 * dt) - u[v]).norm());
    scale = std::max(scale, u[v].norm());
  }
  // Central differences in time: error O(dt^2 d^3x/dt^3) ~ (2 pi dt / T)^2 / 6 of the speed.
  EXPECT_LT(err / scale, 1e-4);
}

// dJ/dt against the difference of J over +-1e-3 T.
TEST(Swimmer, InertiaRateMatchesTheInertiaChange) {
  auto eel = make_eel_swimmer(anguilliform());
  const double dt = 1e-3 * kT;
  double t = 0;
  for (; t < 0.9 - 0.5 * dt; t += dt) eel->set_time(t);
  const lb::Mat3 Jm = eel->mass_properties().inertia;
  eel->set_time(t);
  const lb::Mat3 rate = eel->inertia_rate();
  eel->set_time(t + dt);
  const lb::Mat3 Jp = eel->mass_properties().inertia;
  EXPECT_LT(((Jp - Jm) / (2 * dt) - rate).norm() / rate.norm(), 1e-3);
  EXPECT_GT(rate.norm(), 1e-3 * Jm.norm() / kT);  // the eel's inertia does change
}

// Euler-Bernoulli: the material line of a section stays normal to the deformed midline, and the
// midline keeps its length (the curve through 2,000 material points of the axis).
TEST(Swimmer, SectionsStayNormalAndTheMidlineInextensible) {
  auto eel = make_eel_swimmer(anguilliform());
  eel->set_time(1.7);
  double length = 0, worst = 0;
  Vec3 prev = eel->position_of(Vec3(0, 0, 0));
  const int n = 2000;
  for (int i = 1; i <= n; ++i) {
    const double s = kL * i / n;
    const Vec3 p = eel->position_of(Vec3(s, 0, 0));
    length += (p - prev).norm();
    prev = p;
    if (i % 50 || i == n) continue;
    const double e = 1e-5 * kL;
    const Vec3 tangent = (eel->position_of(Vec3(s + e, 0, 0)) - eel->position_of(Vec3(s - e, 0, 0))).normalized();
    const Vec3 section = (eel->position_of(Vec3(s, 0.03, 0.02)) - p);
    worst = std::max(worst, std::abs(section.dot(tangent)) / section.norm());
    EXPECT_NEAR(section.norm(), std::hypot(0.03, 0.02), 1e-12);
  }
  EXPECT_LT(worst, 1e-9);
  // The chord sum of 2,000 segments falls short of the arc by about L (kappa ds)^2 / 24: below 1e-6 here.
  EXPECT_NEAR(length / kL, 1.0, 1e-6);
}

// A body bent but still (p = 0, q = 1, constant curvature): no deformation velocity, no rotation.
TEST(Swimmer, BentStillBodyDoesNotMove) {
  lb::WaveLaw wave;
  wave.length = kL, wave.amplitude = 0.2, wave.frequency = 1, wave.wavelength = kL;
  auto eel = make_eel_swimmer(std::make_shared<lb::WaveCurvatureLaw>(wave, 0.0, 1.0, 1.5 / kL));
  eel->set_time(0.1);
  const std::vector<Vec3> first = eel->surface().vertices;
  for (double t = 0.2; t < 1.0; t += 0.1) eel->set_time(t);
  double moved = 0, speed = 0;
  for (std::size_t v = 0; v < first.size(); ++v) {
    moved = std::max(moved, (eel->surface().vertices[v] - first[v]).norm());
    speed = std::max(speed, eel->deformation_velocity(first[v]).norm());
  }
  EXPECT_LT(moved, 1e-13 * kL);
  EXPECT_LT(speed, 1e-10 * kL / kT);
  // and it is bent: the arc's sagitta is R (1 - cos(L / 2R)) = 0.179 L
  const double sagitta = eel->position_of(Vec3(0.5 * kL, 0, 0)).y() -
                         0.5 * (eel->position_of(Vec3(0, 0, 0)).y() + eel->position_of(Vec3(kL, 0, 0)).y());
  EXPECT_NEAR(std::abs(sagitta), 0.179 * kL, 0.01 * kL);  // R (1 - cos(L / 2R)), R = 1 / kappa
}

// A checkpoint of the swimmer, restored into a fresh one, gives the same surface bit for bit.
TEST(Swimmer, RestoreIsBitwise) {
  auto a = make_eel_swimmer(anguilliform(), 3000);
  for (double t = 0; t < 0.3; t += 0.01) a->set_time(t);
  MemoryArchive archive;
  a->state(archive);
  a->set_time(0.31);
  auto b = make_eel_swimmer(anguilliform(), 3000);
  archive.restore = true;
  b->state(archive);
  b->set_time(0.31);
  ASSERT_EQ(a->surface().vertices.size(), b->surface().vertices.size());
  for (std::size_t v = 0; v < a->surface().vertices.size(); ++v) ASSERT_EQ(a->surface().vertices[v], b->surface().vertices[v]);
  EXPECT_EQ(a->inertia_rate(), b->inertia_rate());
}
