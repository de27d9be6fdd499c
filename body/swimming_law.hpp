#pragma once
// Swimming laws (DESIGN 4): the curvature kappa(s, t) imposed on a swimmer's midline, s the arc
// length from the head (m), t the time (s). A law is a pure function of (s, t); what switches it
// (the paper's schedule of p and q, events) wraps it from outside.
#include <array>
#include <cmath>
#include <optional>
#include <string>

#include "lbm/state.hpp"
#include "midline.hpp"

namespace leap::body {

class RigidBody;

class SwimmingLaw {
 public:
  virtual ~SwimmingLaw() = default;
  virtual double curvature(double s, double t) const = 0;  // 1/m
  // The time scale of the deformation (s), e.g. its period: time derivatives of the shape are taken
  // by differences over a small fraction of it.
  virtual double time_scale() const = 0;
  virtual std::string describe() const = 0;
  // A law that switches on the body's events registers their actions here (Kinematics::constrain).
  virtual void constrain(RigidBody& dynamics) { (void)dynamics; }
  // Checkpoints: what the law carries beyond the time (the times its phases started).
  virtual void state(lbm::StateArchive& a) { (void)a; }
  // p, q and q kappa_bar (1/m) at time t, for laws of the form (28).
  virtual std::optional<std::array<double, 3>> weights(double t) const {
    (void)t;
    return std::nullopt;
  }
};

// The paper's law (26)-(28) with constant p and q: kappa = p kappa_swim(s, t) + q kappa_bar,
// kappa_swim the curvature of the travelling wave (WaveLaw). p = 1, q = 0 is the plain periodic
// mode, which any shape can swim.
class WaveCurvatureLaw final : public SwimmingLaw {
 public:
  explicit WaveCurvatureLaw(const WaveLaw& wave, double p = 1, double q = 0, double kappa_bar = 0)
      : wave_(wave), p_(p), q_(q), kappa_bar_(kappa_bar) {}
  double curvature(double s, double t) const override { return (p_ != 0 ? p_ * wave_.curvature(s, t) : 0.0) + q_ * kappa_bar_; }
  double time_scale() const override { return wave_.frequency > 0 ? 1 / wave_.frequency : 1.0; }
  std::optional<std::array<double, 3>> weights(double) const override { return std::array<double, 3>{p_, q_, q_ * kappa_bar_}; }
  std::string describe() const override;
  const WaveLaw& wave() const { return wave_; }

 private:
  WaveLaw wave_;
  double p_, q_, kappa_bar_;
};

// The anguilliform law of Kern & Koumoutsakos (2006, J. Exp. Biol. 209, 4841), as given with the
// IBAMR eel3d benchmark (reference/swimmer_kinematics_benchmarks.csv):
//   kappa(s, t) = K(s) sin(2 pi (t / T - tau s / L)) tanh(pi t / T),
// K(s) the cubic a0 + a1 x + a2 x^2 + a3 x^3 in x = s / L, in units of 1/L, through the control
// values 1.29, 0.52, 5.43 and 4.28 at x = 0, 1/3, 2/3 and 1; tau = 1.52 wave phases per body
// length; the tanh ramps the motion up from rest. t counts from the law's start t0.
class AnguilliformLaw final : public SwimmingLaw {
 public:
  AnguilliformLaw(double length, double period, double t0 = 0) : length_(length), period_(period), t0_(t0) {}
  double curvature(double s, double t) const override {
    const double x = s / length_, tt = (t - t0_) / period_;
    const double K = kA0 + x * (kA1 + x * (kA2 + x * kA3));
    return K / length_ * std::sin(2 * M_PI * (tt - kTau * x)) * std::tanh(M_PI * tt);
  }
  double time_scale() const override { return period_; }
  std::string describe() const override;

  // The cubic's coefficients, 1/L (IBAMR eel3d input3d interp_coefs) and the wave phase per length.
  static constexpr double kA0 = 1.29, kA1 = -22.57, kA2 = 78.39, kA3 = -52.83, kTau = 1.52;

 private:
  double length_, period_, t0_;
};

}  // namespace leap::body
