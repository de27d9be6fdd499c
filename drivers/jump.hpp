#pragma once
// The jump's figures (the paper's sec. 3.2), gathered every step of a swimmer with the paper's
// schedule (32)-(34) and written to summary.json as "jump": the vertical velocity at t_I+, the apex,
// the jump length, the time fully and partly out of the water, the mean air force in flight, the
// ballistic check and theta_z after re-entry. `leap compare` reads them (docs/tools.md).
#include <optional>
#include <string>
#include <vector>

#include "body/coupling.hpp"
#include "lbm/state.hpp"

namespace leap::drivers {

class JumpTracker {
 public:
  // surface: y_I (m); fit: the height above it from which the ballistic curve (35) is fitted (the
  // paper's y_I + 0.8 m, sec. 3.2, fig. 13); gravity: |g| (m/s^2).
  // v0, theta0: the start's vertical velocity (m/s) and theta_z (degrees), the case's.
  JumpTracker(double surface, double fit, double gravity, double v0, double theta0)
      : surface_(surface), fit_(fit), g_(gravity), v_initial_(v0), theta_initial_(theta0) {}
  // After each step: the body at time t after a step of dt, the load of that step (N), and the
  // events it passed.
  void step(double t, double dt, const body::Coupling& coupling, const body::Loads& loads,
            const std::vector<body::EventHit>& hits);
  std::string summary() const;  // a JSON object
  void state(lbm::StateArchive& a);

 private:
  double surface_, fit_, g_;
  double v_initial_, theta_initial_;
  double t_surface_ = -1, t_up_ = -1, t_down_ = -1, t_fit_ = -1, v_up_ = 0;
  double x_cross_up_ = 0, x_cross_down_ = 0, t_cross_down_ = -1;
  double apex_ = -1e300, out_time_ = 0, partly_time_ = 0, air_time_ = 0;
  double air_impulse_x_ = 0, air_impulse_y_ = 0, air_impulse_z_ = 0;  // the integral of the load while fully out (N s)
  double fit_x_ = 0, fit_y_ = 0, fit_vx_ = 0, fit_vy_ = 0, fit_z_ = 0, fit_vz_ = 0;
  double max_dev_ = -1, t_max_dev_ = 0, t_reentry_ = -1;
  bool was_out_ = false;
  double theta_sum_ = 0, theta_time_ = 0;  // theta_z after t_I-
};

}  // namespace leap::drivers
