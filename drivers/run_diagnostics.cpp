#include "run_diagnostics.hpp"

#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <iostream>

#include <fmt/format.h>

namespace leap::drivers {

bool Schedule::due(long n, double every) const {
  if (every <= 0) return false;
  const double eps = 1e-9;
  return std::floor(n * dt / every + eps) > std::floor((n - 1) * dt / every + eps);
}

Schedule make_schedule(const CaseSpec& c, const Units& u, std::optional<long> steps, std::optional<double> until) {
  Schedule s;
  s.dt = u.dt;
  s.total = std::max(1L, long(std::ceil(c.end_time / u.dt - 1e-9)));
  if (until) s.total = std::max(1L, long(std::ceil(*until / u.dt - 1e-9)));
  if (steps) s.total = *steps;
  s.series_every = c.series_every > 0 ? c.series_every : std::max(1L, s.total / 1000) * u.dt;
  return s;
}

std::string BlowUpGuard::check(long n, double t, const Diagnostics& d) const {
  const CaseSpec& c = case_;
  const bool phi_bad = runs_two_phase_kernel(c) && (d.phi_min < -0.05 || d.phi_max > 1.05);
  const std::string model_failure = model_.failure();
  if (d.finite && d.max_lattice_velocity <= c.max_lattice_velocity && !phi_bad && model_failure.empty()) return "";
  if (!model_failure.empty()) return fmt::format("blow-up at step {} (t = {:.6g} s): {}", n, t, model_failure);
  const auto& w = d.worst_cell;
  return fmt::format(
      "blow-up at step {} (t = {:.6g} s): {} at cell ({}, {}, {}), position ({:.4g}, {:.4g}, {:.4g}) m", n, t,
      !d.finite ? std::string("non-finite density or velocity")
      : phi_bad ? fmt::format("phase field out of [-0.05, 1.05]: min {:.4f}, max {:.4f}", d.phi_min, d.phi_max)
                : fmt::format("lattice velocity {:.4f} above the guard {}", d.max_lattice_velocity, c.max_lattice_velocity),
      w[0], w[1], w[2], c.origin[0] + (w[0] + 0.5) * c.dx, c.origin[1] + (w[1] + 0.5) * c.dx, c.origin[2] + (w[2] + 0.5) * c.dx);
}

void PinchOffDetector::at_series(double t, const Diagnostics& d, Log& log) {
  if (found_ || !active_) return;
  const auto ref = model_.body_reference();
  if (!ref || !ref->event) return;
  long big = 0;
  for (const auto& a : d.air_components)
    if (double(a.cells) >= 0.25 * ref->volume_cells) ++big;
  if (big < 2) return;
  restore({1.0, t - ref->event_time, ref->event_level - ref->position[std::size_t(ref->event_axis)], t, double(big)});
  log.print(fmt::format("pinch-off   at t = {:.6g} s ({:.6g} s after the first event), depth {:.6g} m, {} air components\n", t,
                        time_, depth_, big));
}

void PinchOffDetector::restore(const std::array<double, 5>& v) {
  if (v[0] == 0) return;
  time_ = v[1];
  depth_ = v[2];
  sim_time_ = v[3];
  components_ = long(v[4]);
  found_ = JsonObject();
  found_->add("pinch_off_time", time_).add("depth_at_pinch_off", depth_).add("simulation_time_s", sim_time_).add("air_components", components_);
}

void PinchOffDetector::summary(JsonObject& s) const {
  if (!active_) return;
  if (found_) s.add("pinch_off_time", time_).add("depth_at_pinch_off", depth_).add_raw("pinch_off", found_->str(2));
  else s.add_raw("pinch_off_time", "null").add_raw("depth_at_pinch_off", "null");
}

std::string duration_text(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

Progress::Progress(long total, double dt, double cells, long first)
    : total_(total), first_(first), dt_(dt), cells_(cells), tty_(isatty(STDOUT_FILENO)), start_(Clock::now()), last_print_(start_) {}

void Progress::after_step(long n, double stepping, const Diagnostics& last) {
  const auto now = Clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (!(since > (tty_ ? 1.0 : 10.0) || n == total_)) return;
  last_print_ = now;
  const double wall = std::chrono::duration<double>(now - start_).count();
  const double done = double(std::max(n - first_, 1L));
  const double mlups = cells_ * done / stepping / 1e6;
  const std::string line = fmt::format("step {}/{} ({:.1f}%)  t = {:.6g} s  {:.1f} MLUPS  max u_lat {:.4f}  ETA {}", n, total_,
                                       100.0 * n / total_, n * dt_, mlups, last.max_lattice_velocity,
                                       duration_text(wall / done * double(total_ - n)));
  std::cout << (tty_ ? "\r" : "") << line << (tty_ ? "   " : "\n") << std::flush;
}

void Progress::finish() const {
  if (tty_) std::cout << "\n";
}

}  // namespace leap::drivers
