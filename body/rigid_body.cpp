#include "rigid_body.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <cvode/cvode.h>
#include <nvector/nvector_serial.h>
#include <sundials/sundials_context.h>
#include <sunnonlinsol/sunnonlinsol_fixedpoint.h>

namespace leap::body {

namespace {
constexpr int kN = 13;  // x (3), q (4: w, x, y, z), P (3), L (3)

// x = A^-1 b for a symmetric positive definite A of size n <= 3, by A = L D L^T (no pivoting: the
// inertia block of the free axes is positive definite). Written out rather than Eigen's LDLT: on a
// 1 x 1 block it is the same b / a, and Eigen's dynamic-size LDLT draws a false
// -Wmaybe-uninitialized from GCC 12 in its AVX-512 code (-march=native).
void solve_spd(int n, const double (&A)[3][3], const double (&b)[3], double (&x)[3]) {
  double Lm[3][3] = {}, D[3] = {}, y[3];
  for (int j = 0; j < n; ++j) {
    D[j] = A[j][j];
    for (int k = 0; k < j; ++k) D[j] -= Lm[j][k] * Lm[j][k] * D[k];
    for (int i = j + 1; i < n; ++i) {
      double s = A[i][j];
      for (int k = 0; k < j; ++k) s -= Lm[i][k] * Lm[j][k] * D[k];
      Lm[i][j] = s / D[j];
    }
  }
  for (int i = 0; i < n; ++i) {
    y[i] = b[i];
    for (int k = 0; k < i; ++k) y[i] -= Lm[i][k] * y[k];
  }
  for (int i = n - 1; i >= 0; --i) {
    x[i] = y[i] / D[i];
    for (int k = i + 1; k < n; ++k) x[i] -= Lm[k][i] * x[k];
  }
}

void check(int flag, const char* what) {
  if (flag < 0) throw std::runtime_error(std::string("CVODE: ") + what + " failed: " + CVodeGetReturnFlagName(flag));
}
}  // namespace

struct RigidBody::Cvode {
  SUNContext ctx = nullptr;
  N_Vector y = nullptr, atol = nullptr;
  void* mem = nullptr;
  SUNNonlinearSolver nls = nullptr;
  const RigidBody* self = nullptr;
  const LoadFn* loads = nullptr;
  int roots = 0;

  ~Cvode() {
    if (nls) SUNNonlinSolFree(nls);
    if (mem) CVodeFree(&mem);
    if (atol) N_VDestroy(atol);
    if (y) N_VDestroy(y);
    if (ctx) SUNContext_Free(&ctx);
  }

  static int rhs(realtype t, N_Vector y, N_Vector dy, void* user) {
    const auto* c = static_cast<const Cvode*>(user);
    c->self->derivative(t, N_VGetArrayPointer(y), N_VGetArrayPointer(dy), *c->loads);
    return 0;
  }

  static int root_fn(realtype, N_Vector y, realtype* g, void* user) {
    const auto* c = static_cast<const Cvode*>(user);
    const double* v = N_VGetArrayPointer(y);
    for (std::size_t i = 0; i < c->self->events_.size(); ++i) {
      const EventSpec& e = c->self->events_[i];
      g[i] = v[e.axis] - e.level;
    }
    return 0;
  }
};

std::string check_inertia(const Eigen::Matrix3d& J) {
  if (!J.allFinite()) return "the inertia tensor has non-finite entries";
  if ((J - J.transpose()).norm() > 1e-12 * J.norm()) return "the inertia tensor is not symmetric";
  const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(J).eigenvalues();
  if (!(e.minCoeff() > 0)) return "the inertia tensor is not positive definite";
  const double tol = 1e-12 * e.sum();
  if (e[0] > e[1] + e[2] + tol || e[1] > e[0] + e[2] + tol || e[2] > e[0] + e[1] + tol)
    return "the principal moments violate the triangle inequality (no mass distribution has them)";
  return "";
}

RigidBody::RigidBody(double mass, const Eigen::Matrix3d& inertia_body, const RigidBodyState& initial, double t0,
                     const Eigen::Vector3d& gravity, const RigidBodyOptions& options)
    : mass_(mass), state_(initial), t_(t0), gravity_(gravity), options_(options) {
  if (!(mass > 0) || !std::isfinite(mass)) throw std::invalid_argument("rigid body: the mass must be positive");
  state_.q.normalize();
  set_inertia(inertia_body);
}

RigidBody::~RigidBody() = default;

void RigidBody::set_inertia(const Eigen::Matrix3d& inertia_body, const Eigen::Matrix3d& rate) {
  if (const std::string e = check_inertia(inertia_body); !e.empty()) throw std::invalid_argument("rigid body: " + e);
  if (!rate.allFinite()) throw std::invalid_argument("rigid body: the inertia rate has non-finite entries");
  J_ = inertia_body;
  J_inv_ = inertia_body.inverse();
  J_rate_ = rate;
  deforming_ = !rate.isZero(0.0);
}

std::optional<double> RigidBody::imposed_velocity(int axis) const {
  const Dof d = trans_[std::size_t(axis)];
  if (d == Dof::free) return std::nullopt;
  return d == Dof::fixed ? 0.0 : trans_fn_[std::size_t(axis)](t_);
}

std::optional<double> RigidBody::imposed_angular_velocity(int axis) const {
  const Dof d = rot_[std::size_t(axis)];
  if (d == Dof::free) return std::nullopt;
  return d == Dof::fixed ? 0.0 : rot_fn_[std::size_t(axis)](t_);
}

void RigidBody::set_translation(int axis, Dof dof, VelocityFn fn) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("rigid body: axis must be 0, 1 or 2");
  if (dof == Dof::prescribed && !fn) throw std::invalid_argument("rigid body: a prescribed translation needs a velocity");
  trans_[std::size_t(axis)] = dof;
  trans_fn_[std::size_t(axis)] = fn;
  if (dof == Dof::fixed) state_.P[axis] = 0;
  if (dof == Dof::prescribed) state_.P[axis] = mass_ * fn(t_);
}

void RigidBody::set_rotation(int axis, Dof dof, VelocityFn fn) {
  if (axis < 0 || axis > 2) throw std::invalid_argument("rigid body: axis must be 0, 1 or 2");
  if (dof == Dof::prescribed && !fn) throw std::invalid_argument("rigid body: a prescribed rotation needs a velocity");
  rot_[std::size_t(axis)] = dof;
  rot_fn_[std::size_t(axis)] = fn;
  // the constrained angular momentum follows the imposed omega
  state_.L = (state_.q.toRotationMatrix() * J_ * state_.q.toRotationMatrix().transpose()) * omega_of(state_.q, state_.L);
}

void RigidBody::on_event(const std::string& name, EventAction action) {
  if (!action) throw std::invalid_argument("rigid body: an event action must be callable");
  actions_.emplace_back(name, std::move(action));
}

// The actions of the events hit at time() (state() there); whether any ran.
bool RigidBody::run_actions(const std::vector<EventHit>& hits) {
  bool ran = false;
  for (const EventHit& h : hits)
    for (const auto& [name, action] : actions_)
      if (name == h.name) {
        action(h, *this);
        ran = true;
      }
  return ran;
}

void RigidBody::state(lbm::StateArchive& a, const std::vector<EventHit>& history) {
  RigidBodyState s = state_;
  double t = t_;
  Eigen::Matrix3d J = J_, J_inv = J_inv_;
  a.array("body_x", s.x.data(), 3);
  a.array("body_q", s.q.coeffs().data(), 4);
  a.array("body_P", s.P.data(), 3);
  a.array("body_L", s.L.data(), 3);
  a.value("body_t", t);
  a.array("body_J", J.data(), 9);
  a.array("body_J_inv", J_inv.data(), 9);
  a.array("body_J_rate", J_rate_.data(), 9);
  a.flag("body_deforming", deforming_);
  a.value("body_cvode_steps", steps_);
  a.array("body_cvode_atol", atol_.data(), atol_.size());
  a.flag("body_cvode_atol_set", atol_set_);
  if (!a.restoring()) return;
  for (const EventHit& h : history) {
    t_ = h.time;
    state_ = h.state;
    advancing_ = true;
    run_actions({h});
    advancing_ = false;
  }
  state_ = s;
  t_ = t;
  J_ = J;
  J_inv_ = J_inv;
  cvode_.reset();
}

void RigidBody::add_event(const EventSpec& e) {
  // CVODE's root functions are fixed while it integrates (reset below).
  if (advancing_) throw std::logic_error("rigid body: an event action cannot add events");
  if (e.axis < 0 || e.axis > 2) throw std::invalid_argument("rigid body: event axis must be 0, 1 or 2");
  events_.push_back(e);
  cvode_.reset();  // root functions are set when CVODE is created
}

// omega with the constrained world components imposed: the free ones solve
// J_ff omega_f = L_f - J_fc omega_c, J = R J_b R^T the world-frame tensor.
Eigen::Vector3d RigidBody::omega_of(const Eigen::Quaterniond& q, const Eigen::Vector3d& L) const {
  return omega_constrained(q.normalized().toRotationMatrix(), L, t_);
}

Eigen::Vector3d RigidBody::omega_constrained(const Eigen::Matrix3d& R, const Eigen::Vector3d& L, double t) const {
  const Eigen::Matrix3d Jb = deforming_ ? Eigen::Matrix3d(J_ + (t - t_) * J_rate_) : J_;
  if (rot_[0] == Dof::free && rot_[1] == Dof::free && rot_[2] == Dof::free)
    return deforming_ ? Eigen::Vector3d(R * (Jb.inverse() * (R.transpose() * L))) : Eigen::Vector3d(R * (J_inv_ * (R.transpose() * L)));
  const Eigen::Matrix3d J = R * Jb * R.transpose();
  Eigen::Vector3d w = Eigen::Vector3d::Zero();
  int fr[3], nf = 0;
  for (int a = 0; a < 3; ++a) {
    if (rot_[std::size_t(a)] == Dof::free) fr[nf++] = a;
    else if (rot_[std::size_t(a)] == Dof::prescribed) w[a] = rot_fn_[std::size_t(a)](t);
  }
  if (nf == 0) return w;
  double A[3][3], b[3], wf[3];
  for (int i = 0; i < nf; ++i) {
    b[i] = L[fr[i]];
    for (int c = 0; c < 3; ++c)
      if (rot_[std::size_t(c)] != Dof::free) b[i] -= J(fr[i], c) * w[c];
    for (int j = 0; j < nf; ++j) A[i][j] = J(fr[i], fr[j]);
  }
  solve_spd(nf, A, b, wf);
  for (int i = 0; i < nf; ++i) w[fr[i]] = wf[i];
  return w;
}

void RigidBody::derivative(double t, const double* y, double* dy, const LoadFn& loads) const {
  const RigidBodyState s = unpack(y);
  const Loads f = loads ? loads(t, s) : Loads{};
  const Eigen::Vector3d w = omega_constrained(s.q.normalized().toRotationMatrix(), s.L, t);
  for (int a = 0; a < 3; ++a) {
    switch (trans_[std::size_t(a)]) {
      case Dof::free:
        dy[a] = s.P[a] / mass_;
        dy[7 + a] = f.force[a] + mass_ * gravity_[a];
        break;
      case Dof::fixed:
        dy[a] = 0;
        dy[7 + a] = 0;
        break;
      case Dof::prescribed:
        dy[a] = trans_fn_[std::size_t(a)](t);
        dy[7 + a] = 0;
        break;
    }
    dy[10 + a] = rot_[std::size_t(a)] == Dof::free ? f.torque[a] : 0.0;
  }
  // dq/dt = 1/2 (0, w) q: (w0, v) -> 1/2 (-w . v, w0 w + w x v)
  const double qw = y[3];
  const Eigen::Vector3d qv(y[4], y[5], y[6]);
  const Eigen::Vector3d dv = 0.5 * (qw * w + w.cross(qv));
  dy[3] = -0.5 * w.dot(qv);
  dy[4] = dv[0];
  dy[5] = dv[1];
  dy[6] = dv[2];
}

void RigidBody::pack(const RigidBodyState& s, double* y) const {
  for (int a = 0; a < 3; ++a) {
    y[a] = s.x[a];
    y[7 + a] = s.P[a];
    y[10 + a] = s.L[a];
  }
  y[3] = s.q.w();
  y[4] = s.q.x();
  y[5] = s.q.y();
  y[6] = s.q.z();
}

RigidBodyState RigidBody::unpack(const double* y) const {
  RigidBodyState s;
  s.x = Eigen::Vector3d(y[0], y[1], y[2]);
  s.q = Eigen::Quaterniond(y[3], y[4], y[5], y[6]);
  s.P = Eigen::Vector3d(y[7], y[8], y[9]);
  s.L = Eigen::Vector3d(y[10], y[11], y[12]);
  return s;
}

std::vector<EventHit> RigidBody::advance(double dt, const LoadFn& loads) {
  if (!(dt > 0)) throw std::invalid_argument("rigid body: advance needs dt > 0");
  std::vector<EventHit> hits;
  if (!cvode_) {
    cvode_ = std::make_unique<Cvode>();
    Cvode& c = *cvode_;
    c.self = this;
    if (SUNContext_Create(nullptr, &c.ctx) != 0) throw std::runtime_error("CVODE: SUNContext_Create failed");
    c.y = N_VNew_Serial(kN, c.ctx);
    c.atol = N_VNew_Serial(kN, c.ctx);
    pack(state_, N_VGetArrayPointer(c.y));
    // Absolute tolerances on the body's own scales: length l = sqrt(trace J / m) (radius of
    // gyration), velocity v = max(|v0|, sqrt(|g| l), l / 1 s), taken when CVODE is first created
    // and kept (and checkpointed): a CVODE created anew after a restore must integrate as the
    // original one does.
    if (!atol_set_) {
      const double l = std::sqrt(J_.trace() / mass_);
      const double v = std::max({state_.P.norm() / mass_, std::sqrt(gravity_.norm() * l), l});
      const double eps = options_.absolute_tolerance;
      for (int a = 0; a < 3; ++a) {
        atol_[std::size_t(a)] = eps * std::max(l, state_.x.norm());
        atol_[std::size_t(7 + a)] = eps * mass_ * v;
        atol_[std::size_t(10 + a)] = eps * J_.trace() * v / l;
      }
      for (std::size_t k = 3; k < 7; ++k) atol_[k] = eps;
      atol_set_ = true;
    }
    std::copy(atol_.begin(), atol_.end(), N_VGetArrayPointer(c.atol));
    c.mem = CVodeCreate(CV_ADAMS, c.ctx);
    if (!c.mem) throw std::runtime_error("CVODE: CVodeCreate failed");
    check(CVodeInit(c.mem, Cvode::rhs, t_, c.y), "CVodeInit");
    check(CVodeSVtolerances(c.mem, options_.relative_tolerance, c.atol), "CVodeSVtolerances");
    c.nls = SUNNonlinSol_FixedPoint(c.y, 0, c.ctx);
    check(CVodeSetNonlinearSolver(c.mem, c.nls), "CVodeSetNonlinearSolver");
    check(CVodeSetUserData(c.mem, &c), "CVodeSetUserData");
    check(CVodeSetMaxNumSteps(c.mem, options_.max_steps), "CVodeSetMaxNumSteps");
    c.roots = int(events_.size());
    if (c.roots > 0) {
      check(CVodeRootInit(c.mem, c.roots, Cvode::root_fn), "CVodeRootInit");
      std::vector<int> dir;
      for (const EventSpec& e : events_) dir.push_back(e.direction);
      check(CVodeSetRootDirection(c.mem, dir.data()), "CVodeSetRootDirection");
    }
  } else {
    pack(state_, N_VGetArrayPointer(cvode_->y));
    check(CVodeReInit(cvode_->mem, t_, cvode_->y), "CVodeReInit");
  }
  Cvode& c = *cvode_;
  c.loads = &loads;
  const double t_end = t_ + dt;
  check(CVodeSetStopTime(c.mem, t_end), "CVodeSetStopTime");
  double t = t_;
  while (true) {
    const int flag = CVode(c.mem, t_end, c.y, &t, CV_NORMAL);
    check(flag, "CVode");
    if (flag == CV_ROOT_RETURN) {
      std::vector<int> found(std::size_t(c.roots), 0);
      check(CVodeGetRootInfo(c.mem, found.data()), "CVodeGetRootInfo");
      std::vector<EventHit> now;
      for (int i = 0; i < c.roots; ++i)
        if (found[std::size_t(i)] != 0) now.push_back({events_[std::size_t(i)].name, t, unpack(N_VGetArrayPointer(c.y))});
      hits.insert(hits.end(), now.begin(), now.end());
      if (!actions_.empty()) {
        // The actions see the body at the root time; the integration restarts from there.
        state_ = unpack(N_VGetArrayPointer(c.y));
        state_.q.normalize();
        if (deforming_) J_ += (t - t_) * J_rate_;
        t_ = t;
        advancing_ = true;
        const bool ran = run_actions(now);
        advancing_ = false;
        if (ran) {
          long n = 0;
          CVodeGetNumSteps(c.mem, &n);  // the re-init restarts CVODE's count
          steps_ += n;
          pack(state_, N_VGetArrayPointer(c.y));
          check(CVodeReInit(c.mem, t_, c.y), "CVodeReInit");
          check(CVodeSetStopTime(c.mem, t_end), "CVodeSetStopTime");
        }
      }
      if (t < t_end) continue;
    }
    break;
  }
  long n = 0;
  CVodeGetNumSteps(c.mem, &n);
  steps_ += n;
  c.loads = nullptr;
  state_ = unpack(N_VGetArrayPointer(c.y));
  state_.q.normalize();
  if (deforming_) J_ += (t_end - t_) * J_rate_;  // J_b at the new time() (until the next set_inertia)
  t_ = t_end;
  for (int a = 0; a < 3; ++a) {
    if (trans_[std::size_t(a)] == Dof::prescribed) state_.P[a] = mass_ * trans_fn_[std::size_t(a)](t_);
    if (trans_[std::size_t(a)] == Dof::fixed) state_.P[a] = 0;
  }
  return hits;
}

Eigen::Vector3d RigidBody::velocity() const {
  Eigen::Vector3d v = state_.P / mass_;
  for (int a = 0; a < 3; ++a) {
    if (trans_[std::size_t(a)] == Dof::fixed) v[a] = 0;
    if (trans_[std::size_t(a)] == Dof::prescribed) v[a] = trans_fn_[std::size_t(a)](t_);
  }
  return v;
}

Eigen::Vector3d RigidBody::angular_velocity() const { return omega_of(state_.q, state_.L); }

double RigidBody::kinetic_energy() const {
  const Eigen::Vector3d v = velocity(), w = angular_velocity();
  const Eigen::Matrix3d R = state_.q.toRotationMatrix();
  return 0.5 * mass_ * v.squaredNorm() + 0.5 * w.dot(R * J_ * R.transpose() * w);
}

}  // namespace leap::body
