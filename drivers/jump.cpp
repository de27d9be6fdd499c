#include "jump.hpp"

#include <cmath>

#include <fmt/format.h>

#include "body/schedule.hpp"
#include "output.hpp"

namespace leap::drivers {

void JumpTracker::step(double t, double dt, const body::Coupling& coupling, const body::Loads& loads,
                       const std::vector<body::EventHit>& hits) {
  const auto& d = coupling.body().dynamics();
  const body::Vec3 x = d.state().x, v = d.velocity();
  for (const body::EventHit& h : hits) {
    const body::Vec3 vh = h.state.P / d.mass();
    if (h.name == body::PaperSchedule::kUp && t_up_ < 0) {
      t_up_ = h.time;
      v_up_ = vh[1];
    } else if (h.name == body::PaperSchedule::kDown && t_down_ < 0) {
      t_down_ = h.time;
    } else if (h.name == body::PaperSchedule::kSurface) {
      if (vh[1] > 0 && t_surface_ < 0) {
        t_surface_ = h.time;
        x_cross_up_ = h.state.x[0];
      } else if (vh[1] < 0 && t_surface_ >= 0 && t_cross_down_ < 0) {
        t_cross_down_ = h.time;
        x_cross_down_ = h.state.x[0];
      }
    }
  }
  // The ballistic fit at y_G = y_I + fit on the way up (found here between steps: the step's end
  // state is taken, its error at most one step of motion).
  if (t_fit_ < 0 && t_up_ >= 0 && x[1] >= surface_ + fit_ && v[1] > 0) {
    t_fit_ = t;
    fit_x_ = x[0], fit_y_ = x[1], fit_z_ = x[2];
    fit_vx_ = v[0], fit_vy_ = v[1], fit_vz_ = v[2];
  }
  if (t_up_ >= 0 && t_down_ < 0) apex_ = std::max(apex_, x[1] - surface_);
  const body::Vec3 up = coupling.up();
  const double low = -coupling.body().world_support(-up), high = coupling.body().world_support(up);
  const bool out = low > surface_, partly = high > surface_ && !out;
  if (out) {
    out_time_ += dt;
    air_impulse_x_ += loads.force[0] * dt, air_impulse_y_ += loads.force[1] * dt, air_impulse_z_ += loads.force[2] * dt;
    air_time_ += dt;
    was_out_ = true;
  }
  if (partly) partly_time_ += dt;
  if (t_fit_ >= 0 && t_reentry_ < 0) {
    if (was_out_ && !out) {
      t_reentry_ = t;
    } else {
      const double s = t - t_fit_;
      const body::Vec3 b(fit_x_ + fit_vx_ * s, fit_y_ + fit_vy_ * s - 0.5 * g_ * s * s, fit_z_ + fit_vz_ * s);
      const double dev = (x - b).norm();
      if (dev > max_dev_) {
        max_dev_ = dev;
        t_max_dev_ = t;
      }
    }
  }
  if (t_down_ >= 0) {
    theta_sum_ += body::paper_theta_z_deg(d.state().q) * dt;
    theta_time_ += dt;
  }
}

std::string JumpTracker::summary() const {
  JsonObject j;
  const auto opt = [&](const std::string& k, bool known, double v) {
    if (known) j.add(k, v);
    else j.add_raw(k, "null");
  };
  j.add("reference_case", fmt::format("dolphin_jump_theta{:.0f}_v{:g}", theta_initial_, std::round(v_initial_ * 10) / 10))
      .add("surface_m", surface_)
      .add("v_G_initial_m_s", v_initial_)
      .add("theta_z_initial_deg", theta_initial_);
  opt("time_at_surface_s", t_surface_ >= 0, t_surface_);
  opt("time_at_tI_plus_s", t_up_ >= 0, t_up_);
  opt("v_G_at_tI_plus_m_s", t_up_ >= 0, v_up_);
  opt("time_at_ballistic_s", t_fit_ >= 0, t_fit_);
  opt("time_at_tI_minus_s", t_down_ >= 0, t_down_);
  opt("apex_height_m", apex_ > -1e299, apex_);
  opt("jump_length_m", t_cross_down_ >= 0, std::abs(x_cross_down_ - x_cross_up_));
  j.add("time_fully_out_s", out_time_).add("time_partly_out_s", partly_time_);
  // |the mean load| while fully out, not the mean of |load|: each step's load carries one-step kicks
  // as cells join or leave the map, whose norms add up (the demo: 91.5 N; the mean of its rows while
  // fully out, (12.8, 9.2) N, 15.8 N).
  opt("mean_air_force_N", air_time_ > 0,
      air_time_ > 0 ? std::hypot(air_impulse_x_, air_impulse_y_, air_impulse_z_) / air_time_ : 0.0);
  // The ballistic check: the largest distance from (35), fitted at y_I + fit, up to the re-entry
  // (the first step after the full exit with part of the body below y_I), against the fitted
  // curve's apex above y_I.
  const double fit_apex = fit_y_ + fit_vy_ * fit_vy_ / (2 * g_) - surface_;
  const bool checked = t_fit_ >= 0 && max_dev_ >= 0;
  j.add("ballistic_fit_height_m", fit_);
  opt("ballistic_fit_apex_m", t_fit_ >= 0, fit_apex);
  opt("ballistic_max_deviation_m", checked, max_dev_);
  opt("ballistic_max_deviation_of_apex", checked && fit_apex > 0, checked && fit_apex > 0 ? max_dev_ / fit_apex : 0.0);
  opt("ballistic_max_deviation_time_s", checked, t_max_dev_);
  opt("time_at_reentry_s", t_reentry_ >= 0, t_reentry_);
  opt("pitch_after_reentry_deg", theta_time_ > 0, theta_time_ > 0 ? theta_sum_ / theta_time_ : 0.0);
  return j.str(2);
}

void JumpTracker::state(lbm::StateArchive& a) {
  double* const fields[] = {&v_initial_, &theta_initial_, &t_surface_, &t_up_, &t_down_, &t_fit_, &v_up_, &x_cross_up_,
                            &x_cross_down_, &t_cross_down_, &apex_, &out_time_, &partly_time_, &air_impulse_x_, &air_time_,
                            &fit_x_, &fit_y_, &fit_vx_, &fit_vy_, &fit_z_, &fit_vz_, &max_dev_, &t_max_dev_, &t_reentry_,
                            &theta_sum_, &theta_time_, &air_impulse_y_, &air_impulse_z_};
  constexpr std::size_t n = sizeof(fields) / sizeof(fields[0]);
  double v[n + 1];
  for (std::size_t k = 0; k < n; ++k) v[k] = *fields[k];
  v[n] = was_out_ ? 1.0 : 0.0;
  a.array("jump_tracker", v, n + 1);
  if (!a.restoring()) return;
  for (std::size_t k = 0; k < n; ++k) *fields[k] = v[k];
  was_out_ = v[n] != 0;
}

}  // namespace leap::drivers
