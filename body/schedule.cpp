#include "schedule.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include <fmt/format.h>

#include "rigid_body.hpp"

namespace leap::body {

const Ramped::Segment& Ramped::at(double t) const {
  for (std::size_t k = segments_.size(); k-- > 1;)
    if (segments_[k].t0 <= t) return segments_[k];
  return segments_[0];
}

double Ramped::value(double t) const {
  const Segment& g = at(t);
  const double tau = t - g.t0;
  if (g.ramp > 0 && tau < g.ramp) return g.from + (g.to - g.from) * std::max(tau, 0.0) / g.ramp;
  return g.to;
}

double Ramped::integral_in(const Segment& g, double t) {
  const double tau = t - g.t0;
  if (g.ramp > 0 && tau < g.ramp) return g.from * tau + (g.to - g.from) * (tau > 0 ? tau * tau / (2 * g.ramp) : 0.0);
  if (g.ramp > 0) return 0.5 * (g.from + g.to) * g.ramp + g.to * (tau - g.ramp);
  return g.to * tau;
}

double Ramped::integral(double t) const {
  const Segment& g = at(t);
  return g.integral0 + integral_in(g, t);
}

void Ramped::change(double t0, double ramp, double target) {
  if (t0 < segments_.back().t0) throw std::logic_error("Ramped: changes must come in time order");
  segments_.push_back({t0, std::max(ramp, 0.0), value(t0), target, integral(t0)});
}

// (34)
double minmod(double a, double b) {
  if (a * b <= 0) return 0;
  return std::abs(a) < std::abs(b) ? a : b;
}

// (33): q = 1 / max(1, 1 / (1e-4 + minmod(0.7 (t - t_I+), 1) (y_G - y_I-))^2).
double paper_q(double t, double t_up, double y_G, double y_down) {
  const double m = std::isfinite(t_up) ? minmod(0.7 * (t - t_up), 1.0) : 0.0;
  const double v = 1e-4 + m * (y_G - y_down);
  return 1.0 / std::max(1.0, 1.0 / (v * v));
}

ScheduledWaveLaw::ScheduledWaveLaw(const WaveLaw& base, double p, double q, double kappa_bar, std::vector<SchedulePhase> phases)
    : base_(base), p0_(p), q0_(q), kbar0_(kappa_bar), phases_(std::move(phases)) {
  reset();
}

ScheduledWaveLaw ScheduledWaveLaw::paper(double length, double wavelength, const PaperSchedule& s) {
  WaveLaw w;
  w.length = length;
  w.amplitude = s.amplitude;
  w.frequency = s.frequency;
  w.wavelength = wavelength;
  // (32): p from 0 to 1 over T from t = 0; to 0 over T from t_I+; to 1 over T from t_I-, with
  // stage (iii)'s amplitude and frequency.
  SchedulePhase start, up, down;
  start.ramp = up.ramp = down.ramp = s.ramp;
  start.p = 1.0;
  up.event = PaperSchedule::kUp;
  up.p = 0.0;
  down.event = PaperSchedule::kDown;
  down.p = 1.0;
  down.amplitude = s.after_amplitude;
  down.frequency = s.after_frequency;
  ScheduledWaveLaw law(w, 0.0, 0.0, s.curvature, {start, up, down});
  law.paper_ = s;
  return law;
}

void ScheduledWaveLaw::reset() {
  amplitude_ = Ramped(base_.amplitude);
  frequency_ = Ramped(base_.frequency);
  wavelength_ = Ramped(base_.wavelength);
  kappa_bar_ = Ramped(kbar0_);
  p_ = Ramped(p0_);
  q_ = Ramped(q0_);
  started_.clear();
  t_up_ = t_down_ = std::numeric_limits<double>::infinity();
  if (!phases_.empty() && phases_[0].event == "start") start(0, 0.0);
}

void ScheduledWaveLaw::start(std::size_t k, double t) {
  const SchedulePhase& ph = phases_[k];
  started_.push_back(t);
  const double T = ph.ramp;
  if (ph.amplitude) amplitude_.change(t, T, *ph.amplitude);
  if (ph.frequency) frequency_.change(t, T, *ph.frequency);
  if (ph.wavelength) wavelength_.change(t, T, *ph.wavelength);
  if (ph.curvature) kappa_bar_.change(t, T, *ph.curvature);
  if (ph.p) p_.change(t, T, *ph.p);
  if (ph.q) q_.change(t, T, *ph.q);
  if (paper_ && ph.event == PaperSchedule::kUp) t_up_ = t;
  if (paper_ && ph.event == PaperSchedule::kDown) t_down_ = t;
}

void ScheduledWaveLaw::trigger(const std::string& name, double t) {
  const std::size_t next = started_.size();
  if (next < phases_.size() && phases_[next].event == name) start(next, t);
}

double ScheduledWaveLaw::q(double t) const {
  if (!paper_) return q_.value(t);
  if (t >= t_down_) return 0.0;  // q is set to zero after t_I-
  return paper_q(t, t_up_, height_ ? height_(t) : 0.0, paper_->surface - paper_->below);
}

double ScheduledWaveLaw::curvature(double s, double t) const {
  const double p = p_.value(t);
  double k = q(t) * kappa_bar_.value(t);
  if (p != 0) {
    WaveLaw w = base_;
    w.amplitude = amplitude_.value(t);
    w.wavelength = wavelength_.value(t);
    k += p * w.curvature_at(s, 2 * M_PI * frequency_.integral(t));
  }
  return k;
}

double ScheduledWaveLaw::time_scale() const {
  double f = base_.frequency;
  for (const SchedulePhase& ph : phases_)
    if (ph.frequency) f = std::max(f, *ph.frequency);
  return f > 0 ? 1 / f : 1.0;
}

std::string ScheduledWaveLaw::describe() const {
  if (paper_)
    return fmt::format("the paper's schedule (32)-(34): A = {:g} m, f = {:g} Hz until t_I+ (y_G = {:g} m), kappa_bar = {:g} 1/m, "
                       "A = {:g} m, f = {:g} Hz after t_I- (y_G = {:g} m), ramps T = {:g} s, lambda = {:g} m",
                       paper_->amplitude, paper_->frequency, paper_->surface + paper_->above, paper_->curvature,
                       paper_->after_amplitude, paper_->after_frequency, paper_->surface - paper_->below, paper_->ramp,
                       base_.wavelength);
  return fmt::format("the paper's wave law (26)-(28) in {} phase(s): A = {:g} m, f = {:g} Hz, lambda = {:g} m, p = {:g}, q = {:g}, "
                     "kappa_bar = {:g} 1/m at first",
                     phases_.size(), base_.amplitude, base_.frequency, base_.wavelength, p0_, q0_, kbar0_);
}

void ScheduledWaveLaw::constrain(RigidBody& d) {
  // y_G(t) over the step ahead: the state at the dynamics' time, moved on at its velocity (the
  // swimmer evaluates the law at t +- delta around that time).
  set_height([&d](double t) { return d.state().x[1] + (t - d.time()) * d.velocity()[1]; });
  if (paper_) {
    d.add_event({PaperSchedule::kUp, 1, paper_->surface + paper_->above, +1});
    d.add_event({PaperSchedule::kSurface, 1, paper_->surface, 0});
    d.add_event({PaperSchedule::kDown, 1, paper_->surface - paper_->below, -1});
  }
  std::vector<std::string> names;
  for (const SchedulePhase& ph : phases_)
    if (ph.event != "start" && std::find(names.begin(), names.end(), ph.event) == names.end()) names.push_back(ph.event);
  for (const std::string& n : names) d.on_event(n, [this](const EventHit& h, RigidBody&) { trigger(h.name, h.time); });
}

// The phases' start times; the rest follows from them.
void ScheduledWaveLaw::state(lbm::StateArchive& a) {
  std::vector<double> times = started_;
  a.vector("schedule_phase_times", times);
  if (!a.restoring()) return;
  if (times.size() > phases_.size()) throw std::runtime_error("checkpoint: more schedule phases than the case has");
  reset();
  for (std::size_t k = started_.size(); k < times.size(); ++k) start(k, times[k]);
}

}  // namespace leap::body
