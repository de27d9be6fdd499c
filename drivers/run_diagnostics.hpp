#pragma once
// The diagnostics a run schedules (DESIGN 5, stage 6): small objects that the run loop calls at each
// series output with the measured Diagnostics, each adding what it found to summary.json.
#include <chrono>
#include <optional>
#include <string>

#include "case_spec.hpp"
#include "diagnostics.hpp"
#include "model.hpp"
#include "output.hpp"
#include "units.hpp"

namespace leap::drivers {

// Output times: an output is due at the first step at or past each multiple of its interval (no drift).
struct Schedule {
  double dt = 0;
  long total = 0;  // steps of the run
  double series_every = 0;
  bool due(long n, double every) const;
};
Schedule make_schedule(const CaseSpec& c, const Units& u, std::optional<long> steps, std::optional<double> until);

// Stops the run at a blow-up: a non-finite field, the lattice velocity above [guard]
// max_lattice_velocity, the phase field out of [-0.05, 1.05] (two-phase), or a failure the model
// detected itself (a body leaving the domain). check() returns "" or the diagnostic.
class BlowUpGuard {
 public:
  BlowUpGuard(const CaseSpec& c, const Model& m) : case_(c), model_(m) {}
  std::string check(long step, double t, const Diagnostics& d) const;

 private:
  const CaseSpec& case_;
  const Model& model_;
};

// Pinch-off: with a body in a two-phase case, the first series time after the body's first event
// (the reference: e.g. its centre crossing the surface) at which the air, outside the body, falls
// into two or more components each at least a quarter of the body's volume on the grid (smaller
// ones are entrained bubbles, not a cavity: with a fixed 27-cell threshold a bubble from the splash
// passed for a pinch-off at 30 ms, D = 19 cells, measured). Reported in summary.json as
// pinch_off_time (s, from the reference event) and depth_at_pinch_off (m, the event's level minus
// the centre's coordinate), null when none happened.
class PinchOffDetector {
 public:
  // Active only for a body in a two-phase case with water and air.
  PinchOffDetector(const CaseSpec& c, const Model& m) : model_(m), active_(c.body && c.two_phase && !c.two_phase->one_fluid) {}  // water and air
  void at_series(double t, const Diagnostics& d, Log& log);
  void summary(JsonObject& s) const;
  // Checkpoints: whether it was found, its time, depth, simulation time and air components.
  std::array<double, 5> saved() const { return {found_ ? 1.0 : 0.0, time_, depth_, sim_time_, double(components_)}; }
  void restore(const std::array<double, 5>& v);

 private:
  const Model& model_;
  bool active_;
  std::optional<JsonObject> found_;
  double time_ = 0, depth_ = 0, sim_time_ = 0;
  long components_ = 0;
};

// The progress line: step, simulated time, MLUPS and ETA, every second on a terminal, every 10 s
// otherwise.
class Progress {
 public:
  using Clock = std::chrono::steady_clock;
  // first: the step the run starts from (a restart's checkpoint), for the rate and the ETA.
  Progress(long total, double dt, double cells, long first = 0);
  void after_step(long n, double stepping_s, const Diagnostics& last);
  void finish() const;

 private:
  long total_, first_;
  double dt_, cells_;
  bool tty_;
  Clock::time_point start_, last_print_;
};

std::string duration_text(double seconds);

}  // namespace leap::drivers
