// The swimming schedule (body/schedule.hpp): p and q of the paper's (32)-(34) on a scripted jump,
// ramps and the frequency's phase, and phases triggered by events.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "body/schedule.hpp"

namespace lb = leap::body;

namespace {

// A scripted y_G(t): up from 0 at 6 m/s, a ballistic arc through the surface at 4.5 m, down again
// (g = 9.81 m/s^2 from t = 0.7 s).
double scripted_height(double t) {
  if (t < 0.7) return 6.0 * t;
  const double tau = t - 0.7;
  return 4.2 + 6.0 * tau - 0.5 * 9.81 * tau * tau;
}

// The first time after t0 at which y(t) crosses `level` in `direction` (bisection on a fine scan).
double crossing(double level, int direction, double t0) {
  const double h = 1e-4;
  for (double t = t0; t < 5; t += h) {
    const double a = scripted_height(t) - level, b = scripted_height(t + h) - level;
    if ((direction > 0 && a < 0 && b >= 0) || (direction < 0 && a > 0 && b <= 0)) {
      double lo = t, hi = t + h;
      for (int k = 0; k < 60; ++k) {
        const double mid = 0.5 * (lo + hi);
        ((scripted_height(mid) - level) * direction < 0 ? lo : hi) = mid;
      }
      return 0.5 * (lo + hi);
    }
  }
  return std::numeric_limits<double>::infinity();
}

// (32), written out from the paper.
double p32(double t, double T, double tp, double tm) {
  if (t < T) return t / T;
  if (t < tp) return 1;
  if (t < tp + T) return (tp + T - t) / T;
  if (t < tm) return 0;
  if (t < tm + T) return (t - tm) / T;
  return 1;
}

// (33)-(34), written out from the paper, with q = 0 after t_I-.
double q33(double t, double tp, double tm, double y, double y_minus) {
  if (t >= tm) return 0;
  const double a = 0.7 * (t - tp), b = 1.0;
  const double mm = (a * b <= 0) ? 0.0 : (std::abs(a) < std::abs(b) ? a : b);
  const double v = 1e-4 + mm * (y - y_minus);
  return 1.0 / std::max(1.0, 1.0 / (v * v));
}

}  // namespace

TEST(Schedule, MinmodIsEquation34) {
  EXPECT_EQ(lb::minmod(0.3, 1.0), 0.3);
  EXPECT_EQ(lb::minmod(2.0, 1.0), 1.0);
  EXPECT_EQ(lb::minmod(-0.3, 1.0), 0.0);
  EXPECT_EQ(lb::minmod(-0.3, -1.0), -0.3);
}

// The paper's schedule (sec. 3.1: y_I = 4.5 m, t_I+ at y_I + 0.6 m, t_I- at y_I - 0.8 m, T = 0.2 s)
// driven by the scripted height: p and q against (32)-(34) at 2,000 times over the jump, to 1e-14.
TEST(Schedule, PaperScheduleFollowsEquations32To34) {
  lb::PaperSchedule ps;
  auto law = lb::ScheduledWaveLaw::paper(3.0, 3.0, ps);
  law.set_height(scripted_height);
  const double tp = crossing(ps.surface + ps.above, +1, 0.0);
  const double tm = crossing(ps.surface - ps.below, -1, tp);
  ASSERT_TRUE(std::isfinite(tp) && std::isfinite(tm));
  ASSERT_GT(tm, tp + ps.ramp);  // the scripted jump passes through every branch of (32)
  bool up = false, down = false;
  double worst_p = 0, worst_q = 0, q_max = 0;
  for (int k = 0; k <= 2000; ++k) {
    const double t = 3.0 * k / 2000;
    if (!up && t >= tp) law.trigger(lb::PaperSchedule::kUp, tp), up = true;
    if (!down && t >= tm) law.trigger(lb::PaperSchedule::kDown, tm), down = true;
    const double tp_known = up ? tp : std::numeric_limits<double>::infinity();
    const double tm_known = down ? tm : std::numeric_limits<double>::infinity();
    worst_p = std::max(worst_p, std::abs(law.p(t) - p32(t, ps.ramp, tp_known, tm_known)));
    worst_q = std::max(worst_q, std::abs(law.q(t) - q33(t, tp_known, tm_known, scripted_height(t), ps.surface - ps.below)));
    q_max = std::max(q_max, law.q(t));
  }
  EXPECT_LT(worst_p, 1e-14);
  EXPECT_LT(worst_q, 1e-14);
  EXPECT_GT(q_max, 0.5);  // the curvature does come on in the air
  // Stage (iii): A = 1 m, f = 2 Hz once the ramp after t_I- is over; the curvature 1 / R, R = 2 m.
  EXPECT_DOUBLE_EQ(law.amplitude(tm + ps.ramp), 1.0);
  EXPECT_DOUBLE_EQ(law.frequency(tm + ps.ramp), 2.0);
  EXPECT_DOUBLE_EQ(law.kappa_bar(1.0), 0.5);
}

// A linear ramp of the frequency: the wave's phase is 2 pi times its integral, so the curvature at
// time t equals the fixed-frequency law's at the time t* that has the same phase.
TEST(Schedule, FrequencyRampKeepsTheWavePhaseContinuous) {
  lb::WaveLaw w;
  w.length = 1, w.amplitude = 0.2, w.frequency = 2, w.wavelength = 1;
  lb::SchedulePhase later;
  later.event = "go";
  later.ramp = 0.5;
  later.frequency = 4.0;
  lb::ScheduledWaveLaw law(w, 1.0, 0.0, 0.0, {later});
  law.trigger("go", 1.0);
  // Phase/2 pi: 2 t up to 1 s; then 2 + 2 tau + 2 tau^2 (tau < 0.5, f = 2 + 4 tau); then 3.5 + 4 (t - 1.5).
  for (double t : {0.5, 1.25, 2.0}) {
    const double cycles = t <= 1 ? 2 * t : t <= 1.5 ? 2 + 2 * (t - 1) + 2 * (t - 1) * (t - 1) : 3.5 + 4 * (t - 1.5);
    for (double s : {0.1, 0.5, 0.9}) EXPECT_NEAR(law.curvature(s, t), w.curvature(s, cycles / w.frequency), 1e-12) << t;
  }
  // Only the phase waiting for "go" starts, once.
  law.trigger("go", 2.5);
  EXPECT_EQ(law.phase_times().size(), 1u);
}
