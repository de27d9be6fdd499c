#pragma once
// A swimming schedule (DESIGN 4; the paper's sec. 3.1, eqs. (32)-(34)): the wave law (26)-(28),
//   kappa(s, t) = p(t) kappa_swim(s, t; A(t), lambda(t), phase(t)) + q(t) kappa_bar(t),
// whose parameters change in phases. A phase starts at an event (a root-function event of the
// body's dynamics, or the start), and moves each parameter it names linearly from its value then
// to its target over the phase's ramp. The wave's phase is 2 pi times the integral of the frequency,
// so a change of frequency does not jump the wave.
// The paper's schedule (PaperSchedule below) is one set of phases, with q from eq. (33) between its
// events t_I+ and t_I-, and q = 0 after t_I-.
// The schedule reads the body's height (the centre of mass on the vertical axis, for (33)) through
// a callback; constrain() connects it to the body's dynamics and registers the events' actions.
#include <functional>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "midline.hpp"
#include "swimming_law.hpp"

namespace leap::body {

// One parameter as piecewise linear ramps in time: change(t0, ramp, target) goes from its value at
// t0 to target over [t0, t0 + ramp] (at once for ramp 0), then holds; changes come in time order.
class Ramped {
 public:
  explicit Ramped(double value = 0) : segments_{{0.0, 0.0, value, value, 0.0}} {}
  void change(double t0, double ramp, double target);
  double value(double t) const;
  double integral(double t) const;  // int_0^t value dt'

 private:
  struct Segment {
    double t0, ramp, from, to, integral0;  // integral0 = int_0^t0
  };
  const Segment& at(double t) const;
  static double integral_in(const Segment& g, double t);  // int_t0^t
  std::vector<Segment> segments_;
};

struct SchedulePhase {
  std::string event = "start";  // "start" (t = 0) or the name of an event of the body
  double ramp = 0;              // s
  std::optional<double> amplitude, frequency, wavelength, curvature, p, q;  // targets: m, Hz, m, 1/m, -, -
};

// The paper's schedule, (32)-(34), with its event levels on the vertical axis y (m).
struct PaperSchedule {
  double surface = 4.5;             // y_I, m
  double above = 0.6, below = 0.8;  // t_I+ at y_I + above (upwards), t_I- at y_I - below (downwards), m
  double ramp = 0.2;                // T, s
  double amplitude = 1.5, frequency = 4.0;              // stage (i): A (m), f (Hz)
  double curvature = 0.5;                               // stage (ii): kappa_bar = 1 / R, 1/m
  double after_amplitude = 1.0, after_frequency = 2.0;  // stage (iii)
  static constexpr const char* kUp = "t_I+";
  static constexpr const char* kSurface = "surface";
  static constexpr const char* kDown = "t_I-";
};

// (33)-(34): q of the paper, given t_I+ (infinite before it), y_G and y_I- = y_I - below.
double paper_q(double t, double t_up, double y_G, double y_down);
double minmod(double a, double b);

class ScheduledWaveLaw final : public SwimmingLaw {
 public:
  // base: the wave before any phase (length, amplitude, frequency, wavelength); p, q, kappa_bar
  // likewise. Phases in the order they may start: each starts at the first occurrence of its event
  // after the one before it started.
  ScheduledWaveLaw(const WaveLaw& base, double p, double q, double kappa_bar, std::vector<SchedulePhase> phases);
  // The paper's schedule on a body of length L (wavelength lambda, the paper gives none).
  static ScheduledWaveLaw paper(double length, double wavelength, const PaperSchedule& s);

  double curvature(double s, double t) const override;
  double time_scale() const override;
  std::string describe() const override;
  void constrain(RigidBody& dynamics) override;
  void state(lbm::StateArchive& a) override;
  std::optional<std::array<double, 3>> weights(double t) const override {
    const double qt = q(t);
    return std::array<double, 3>{p(t), qt, qt * kappa_bar(t)};
  }

  // The event `name` happened at time t: the next phase waiting for it starts (and the paper's q
  // takes t_I+ or t_I-). Called by the body's event actions, or by tests.
  void trigger(const std::string& name, double t);
  // y_G(t), the height the paper's q reads (constrain() sets it from the body).
  void set_height(std::function<double(double)> height) { height_ = std::move(height); }

  double p(double t) const { return p_.value(t); }
  double q(double t) const;
  double kappa_bar(double t) const { return kappa_bar_.value(t); }
  double amplitude(double t) const { return amplitude_.value(t); }
  double frequency(double t) const { return frequency_.value(t); }
  const std::vector<double>& phase_times() const { return started_; }

 private:
  void start(std::size_t phase, double t);
  void reset();

  WaveLaw base_;
  double p0_, q0_, kbar0_;
  std::vector<SchedulePhase> phases_;
  std::vector<double> started_;  // start times of phases 0 .. started_.size() - 1
  Ramped amplitude_, frequency_, wavelength_, kappa_bar_, p_, q_;
  std::optional<PaperSchedule> paper_;
  double t_up_ = std::numeric_limits<double>::infinity(), t_down_ = std::numeric_limits<double>::infinity();
  std::function<double(double)> height_;
};

}  // namespace leap::body
