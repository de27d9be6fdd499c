#include "swimmer.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

namespace leap::body {

namespace {

Mat3 cross_matrix(const Vec3& w) {
  Mat3 W;
  W << 0, -w.z(), w.y(), w.z(), 0, -w.x(), -w.y(), w.x(), 0;
  return W;
}

// Cubic Hermite basis on [0, 1].
struct Hermite {
  double h00, h10, h01, h11;
  explicit Hermite(double u) {
    const double u2 = u * u, u3 = u2 * u;
    h00 = 2 * u3 - 3 * u2 + 1;
    h10 = u3 - 2 * u2 + u;
    h01 = -2 * u3 + 3 * u2;
    h11 = u3 - u2;
  }
};

}  // namespace

std::string WaveCurvatureLaw::describe() const {
  return fmt::format("the paper's wave law (26)-(27): A = {:g} m, f = {:g} Hz, lambda = {:g} m, p = {:g}, q = {:g}, kappa_bar = {:g} 1/m",
                     wave_.amplitude, wave_.frequency, wave_.wavelength, p_, q_, kappa_bar_);
}

std::string AnguilliformLaw::describe() const {
  return fmt::format("the anguilliform law of Kern & Koumoutsakos (2006): T = {:g} s, L = {:g} m", period_, length_);
}

Swimmer::Swimmer(TriangleMesh reference, double length, std::shared_ptr<SwimmingLaw> law, std::string name,
                 const SwimmerOptions& options)
    : law_(std::move(law)),
      name_(std::move(name)),
      length_(length),
      midline_(length, options.segments),
      shape_(reference, name_),
      reference_vertices_(reference.vertices),
      scratch_(std::move(reference)) {
  if (!law_) throw std::invalid_argument("a swimmer needs a swimming law");
  if (!(law_->time_scale() > 0)) throw std::invalid_argument("a swimming law needs a positive time scale");
  delta_ = 1e-4 * law_->time_scale();
  // Mass samples: cell centres of a lattice over the bounding box, spacing h = (V / samples)^(1/3),
  // each with the volume h^3 (1/2 - psi / h) clamped to [0, 1].
  const Aabb box = shape_.bounds();
  const double volume = shape_.mass_properties().volume;
  const double h = std::cbrt(volume / std::max(options.samples, 1));
  int n[3];
  for (int a = 0; a < 3; ++a) n[a] = std::max(1, int(std::ceil((box.hi[a] - box.lo[a]) / h)));
  for (int k = 0; k < n[2]; ++k)
    for (int j = 0; j < n[1]; ++j)
      for (int i = 0; i < n[0]; ++i) {
        const Vec3 p = box.lo + h * Vec3(i + 0.5, j + 0.5, k + 0.5);
        const double f = std::clamp(0.5 - shape_.signed_distance(p) / h, 0.0, 1.0);
        if (f <= 0) continue;
        sample_.push_back(p);
        weight_.push_back(f * h * h * h);
      }
  for (std::size_t k = 0; k < sample_.size(); ++k) {
    total_mass_ += weight_[k];
    centroid_ += weight_[k] * sample_[k];
  }
  if (!(total_mass_ > 0)) throw std::invalid_argument(name_ + ": no mass samples inside the swimmer's surface");
  centroid_ /= total_mass_;
  sample_stations_ = stations_of(sample_);
  vertex_stations_ = stations_of(reference_vertices_);
}

Swimmer::Frame Swimmer::frame_at(double t) {
  Frame f;
  midline_.integrate([&](double s) { return law_->curvature(s, t); });
  f.theta = midline_.angles();
  f.r = midline_.points();
  f.kappa.resize(f.theta.size());
  f.tangent.resize(f.theta.size());
  for (std::size_t i = 0; i < f.kappa.size(); ++i) {
    f.kappa[i] = law_->curvature(midline_.station(int(i)), t);
    f.tangent[i] = Eigen::Vector2d(std::cos(f.theta[i]), std::sin(f.theta[i]));
  }
  // Procrustes (Kabsch): R minimises sum m |R (x_m - c_m) - (X0 - c)|^2; H = sum m (x_m - c_m)(X0 - c)^T = U S V^T,
  // R = V diag(1, 1, det(V U^T)) U^T.
  f.sample_sections.resize(sample_stations_.x.size());
  f.vertex_sections.resize(vertex_stations_.x.size());
  const long ns = long(f.sample_sections.size()), nv = long(f.vertex_sections.size()), K = long(sample_.size());
#pragma omp parallel for schedule(static)
  for (long i = 0; i < ns; ++i) f.sample_sections[std::size_t(i)] = section_at(f, sample_stations_.x[std::size_t(i)]);
#pragma omp parallel for schedule(static)
  for (long i = 0; i < nv; ++i) f.vertex_sections[std::size_t(i)] = section_at(f, vertex_stations_.x[std::size_t(i)]);
  std::vector<Vec3> xm(sample_.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < K; ++k)
    xm[std::size_t(k)] = on_section(f.sample_sections[std::size_t(sample_stations_.of[std::size_t(k)])], sample_[std::size_t(k)]);
  // The sums run in sample order on one thread: the fit does not depend on the thread count.
  Vec3 cm = Vec3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) cm += weight_[k] * xm[k];
  cm /= total_mass_;
  Mat3 H = Mat3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) H += weight_[k] * (xm[k] - cm) * (sample_[k] - centroid_).transpose();
  const Eigen::JacobiSVD<Mat3> svd(H, Eigen::ComputeFullU | Eigen::ComputeFullV);
  Mat3 D = Mat3::Identity();
  D(2, 2) = (svd.matrixV() * svd.matrixU().transpose()).determinant() < 0 ? -1 : 1;
  f.R = svd.matrixV() * D * svd.matrixU().transpose();
  f.cm = cm;
  return f;
}

Swimmer::Section Swimmer::section_at(const Frame& f, double x) const {
  const int N = midline_.segments();
  const double h = length_ / N;
  const double sc = std::clamp(x, 0.0, length_);
  const int i = std::min(int(sc / h), N - 1);
  const Hermite b((sc - i * h) / h);
  const std::size_t i0 = std::size_t(i), i1 = i0 + 1;
  const double th = b.h00 * f.theta[i0] + b.h10 * h * f.kappa[i0] + b.h01 * f.theta[i1] + b.h11 * h * f.kappa[i1];
  const Eigen::Vector2d r = b.h00 * f.r[i0] + b.h10 * h * f.tangent[i0] + b.h01 * f.r[i1] + b.h11 * h * f.tangent[i1];
  return {r.x(), r.y(), std::cos(th), std::sin(th), x - sc};
}

Swimmer::Stations Swimmer::stations_of(const std::vector<Vec3>& points) {
  Stations st;
  st.x.reserve(points.size());
  for (const Vec3& p : points) st.x.push_back(p.x());
  std::sort(st.x.begin(), st.x.end());
  st.x.erase(std::unique(st.x.begin(), st.x.end()), st.x.end());
  st.of.resize(points.size());
  for (std::size_t k = 0; k < points.size(); ++k)
    st.of[k] = int(std::lower_bound(st.x.begin(), st.x.end(), points[k].x()) - st.x.begin());
  return st;
}

// The inverse of place: the section through x_m is the s where (x_m - r(s)) . t(s) = 0, found by
// Newton's method from the nearest station (the derivative of that residual is -(1 - kappa eta),
// which stays near -1 inside a body thin against its radius of curvature); beyond the ends, the
// straight extension.
Vec3 Swimmer::material_of(const Frame& f, const Vec3& X) const {
  const Vec3 xm = f.R.transpose() * (X - centroid_) + f.cm;
  const Eigen::Vector2d p(xm.x(), xm.y());
  std::size_t best = 0;
  double best2 = 1e300;
  for (std::size_t i = 0; i < f.r.size(); ++i) {
    const double d2 = (p - f.r[i]).squaredNorm();
    if (d2 < best2) best2 = d2, best = i;
  }
  double s = midline_.station(int(best)), g = 0, eta = 0;
  for (int it = 0; it < 6; ++it) {
    const Vec3 on = midline_point(f, Vec3(s, 0, 0));
    const Vec3 off = midline_point(f, Vec3(s, 1, 0));  // on + n
    const Eigen::Vector2d r(on.x(), on.y()), n(off.x() - on.x(), off.y() - on.y()), t(n.y(), -n.x());
    g = (p - r).dot(t);
    eta = (p - r).dot(n);
    const int N = midline_.segments();
    const int i = std::clamp(int(s / length_ * N), 0, N - 1);
    const double u = s / length_ * N - i;
    const double kappa = (1 - u) * f.kappa[std::size_t(i)] + u * f.kappa[std::size_t(i) + 1];
    const double next = std::clamp(s + g / std::max(1 - kappa * eta, 0.2), 0.0, length_);
    if (next == s) break;
    s = next;
  }
  return {s + ((s <= 0 || s >= length_) ? g : 0.0), eta, xm.z()};
}

Vec3 Swimmer::rate(const Vec3& m) const { return (place(after_, m) - place(before_, m)) / (2 * delta_); }

void Swimmer::set_time(double t) {
  if (started_ && t == t_) return;
  before_ = frame_at(t - delta_);
  after_ = frame_at(t + delta_);
  now_ = frame_at(t);
  // omega_c = J^-1 sum m (X - c) x dX/dt over the samples.
  const long K = long(sample_.size());
  std::vector<Vec3> arm(sample_.size()), velocity(sample_.size());
#pragma omp parallel for schedule(static)
  for (long k = 0; k < K; ++k) {
    arm[std::size_t(k)] = place_sample(now_, std::size_t(k)) - centroid_;
    velocity[std::size_t(k)] = sample_rate(std::size_t(k));
  }
  Vec3 L = Vec3::Zero();
  Mat3 J = Mat3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) {
    const Vec3& a = arm[k];
    L += weight_[k] * a.cross(velocity[k]);
    J += weight_[k] * (a.squaredNorm() * Mat3::Identity() - a * a.transpose());
  }
  const Vec3 omega = J.ldlt().solve(L);
  if (started_) {
    const Vec3 turn = 0.5 * (omega_ + omega) * (t - t_);
    if (turn.norm() > 0) Q_ = (Eigen::Quaterniond(Eigen::AngleAxisd(turn.norm(), turn.normalized())) * Q_).normalized();
  }
  omega_ = omega;
  procrustes_L_ = L;
  t_ = t;
  started_ = true;
  build_shape();
}

void Swimmer::build_shape() {
  const Mat3 Qm = Q_.toRotationMatrix();
  const long nv = long(reference_vertices_.size());
  std::vector<Vec3> Y(reference_vertices_.size());
#pragma omp parallel for schedule(static)
  for (long v = 0; v < nv; ++v) Y[std::size_t(v)] = Qm.transpose() * (place_vertex(now_, std::size_t(v)) - centroid_) + centroid_;
  shape_.set_vertices(Y);
  // dJ_Y/dt = Q^T (dJ_X/dt - W J_X + J_X W) Q, W = [omega_c]x, from Y = Q^T (X - c) + c, dQ/dt = W Q.
#pragma omp parallel for schedule(static)
  for (long v = 0; v < nv; ++v) scratch_.vertices[std::size_t(v)] = place_vertex(after_, std::size_t(v));
  const Mat3 Jp = mesh_mass_properties(scratch_).inertia;
#pragma omp parallel for schedule(static)
  for (long v = 0; v < nv; ++v) scratch_.vertices[std::size_t(v)] = place_vertex(before_, std::size_t(v));
  const Mat3 Jm = mesh_mass_properties(scratch_).inertia;
  const Mat3 JX = Qm * shape_.mass_properties().inertia * Qm.transpose(), W = cross_matrix(omega_);
  inertia_rate_ = Qm.transpose() * ((Jp - Jm) / (2 * delta_) - W * JX + JX * W) * Qm;
}

Vec3 Swimmer::deformation_velocity(const Vec3& p) const {
  const Vec3 X = Q_ * (p - centroid_) + centroid_;
  const Vec3 u = rate(material_of(now_, X)) - omega_.cross(X - centroid_);
  return Q_.conjugate() * u;
}

Vec3 Swimmer::position_of(const Vec3& m) const { return Q_.conjugate() * (place(now_, m) - centroid_) + centroid_; }

Vec3 Swimmer::momentum() const {
  Vec3 P = Vec3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) {
    const Vec3 a = place(now_, sample_[k]) - centroid_;
    P += weight_[k] * (rate(sample_[k]) - omega_.cross(a));
  }
  return Q_.conjugate() * P;
}

Vec3 Swimmer::angular_momentum() const {
  Vec3 L = Vec3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) {
    const Vec3 a = place(now_, sample_[k]) - centroid_;
    L += weight_[k] * a.cross(rate(sample_[k]) - omega_.cross(a));
  }
  return Q_.conjugate() * L;
}

Vec3 Swimmer::procrustes_angular_momentum() const { return Q_.conjugate() * procrustes_L_; }

Mat3 Swimmer::sample_inertia() const {
  Mat3 J = Mat3::Zero();
  for (std::size_t k = 0; k < sample_.size(); ++k) {
    const Vec3 a = position_of(sample_[k]) - centroid_;
    J += weight_[k] * (a.squaredNorm() * Mat3::Identity() - a * a.transpose());
  }
  return J;
}

std::vector<std::pair<std::string, double>> Swimmer::series(const Placement& where) const {
  std::vector<std::pair<std::string, double>> out;
  if (const auto w = law_->weights(t_)) out = {{"p", (*w)[0]}, {"q", (*w)[1]}, {"q_kappa_bar_1_m", (*w)[2]}};
  const Vec3 tail = where.x + where.q * (position_of(Vec3(length_, 0, 0)) - where.c0);
  out.insert(out.end(), {{"tail_x_m", tail.x()}, {"tail_y_m", tail.y()}, {"tail_z_m", tail.z()}});
  out.emplace_back("theta_z_deg", paper_theta_z_deg(where.q));
  return out;
}

std::string Swimmer::describe() const {
  return fmt::format("swimmer {}: length {:g} m, {} vertices, {} mass samples, {}", name_, length_, reference_vertices_.size(),
                     sample_.size(), law_->describe());
}

// The law's own state, the time and the accumulated rotation Q; the rest follows from them, so
// the restored shape is the saved one bit for bit.
void Swimmer::state(lbm::StateArchive& a) {
  law_->state(a);
  a.value("swimmer_time", t_);
  double q[4] = {Q_.w(), Q_.x(), Q_.y(), Q_.z()};
  a.array("swimmer_rotation", q, 4);
  a.array("swimmer_omega", omega_.data(), 3);
  a.array("swimmer_procrustes_angular_momentum", procrustes_L_.data(), 3);
  if (!a.restoring()) return;
  Q_ = Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  started_ = true;
  before_ = frame_at(t_ - delta_);
  after_ = frame_at(t_ + delta_);
  now_ = frame_at(t_);
  build_shape();
}

}  // namespace leap::body
