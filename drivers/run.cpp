#include "run.hpp"

#include <omp.h>
#include <unistd.h>

#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <numbers>
#include <optional>

#include "case_spec.hpp"
#include "diagnostics.hpp"
#include "lbm/single_phase.hpp"
#include "model.hpp"
#include "output.hpp"
#include "toml_reader.hpp"
#include "units.hpp"

namespace leap::drivers {

namespace {

using Clock = std::chrono::steady_clock;

std::string duration(double s) {
  if (!std::isfinite(s) || s < 0) return "?";
  const long t = std::lround(s);
  if (t >= 3600) return fmt::format("{}h{:02d}m", t / 3600, (t % 3600) / 60);
  if (t >= 60) return fmt::format("{}m{:02d}s", t / 60, t % 60);
  return fmt::format("{}s", t);
}

}  // namespace

int check_case(const std::filesystem::path& case_dir, const std::vector<std::string>& overrides) {
  const CaseSpec c = read_case(case_dir, overrides);
  const Conversion v = derive_conversion(c);
  std::cout << describe(c, v) << "ok          " << c.file.string() << " is valid\n";
  return 0;
}

int run_case(const std::filesystem::path& case_dir, const RunOptions& opt) {
  const CaseSpec c = read_case(case_dir, opt.overrides);
  const Conversion conv = derive_conversion(c);
  const Units& u = conv.units;
  const std::filesystem::path out = opt.output.value_or(c.output_dir);
  std::filesystem::create_directories(out);
  Log log(out / "log.txt");
  log.print(describe(c, conv));
  log.print(fmt::format("threads     {} (OpenMP)\noutput      {}\n", omp_get_max_threads(), out.string()));

  long total = std::max(1L, long(std::ceil(c.end_time / u.dt - 1e-9)));
  if (opt.until) total = std::max(1L, long(std::ceil(*opt.until / u.dt - 1e-9)));
  if (opt.steps) total = *opt.steps;
  // An output is due at the first step at or past each multiple of its interval (no drift).
  const double series_every = c.series_every > 0 ? c.series_every : std::max(1L, total / 1000) * u.dt;
  auto due = [&](long n, double every) {
    if (every <= 0) return false;
    const double eps = 1e-9;
    return std::floor(n * u.dt / every + eps) > std::floor((n - 1) * u.dt / every + eps);
  };

  auto model = make_model(c, conv);
  // Pinch-off (issue 4): with a body in a two-phase case, the first series time after the body's
  // first event (the reference: e.g. its centre crossing the surface) at which the air, outside
  // the body, falls into two or more components each at least a quarter of the body's volume on
  // the grid (smaller ones are entrained bubbles, not a cavity: with a fixed 27-cell threshold a
  // bubble from the splash passed for a pinch-off at 30 ms, D = 19 cells, measured). Reported in
  // summary.json as pinch_off_time (s, from the reference event) and depth_at_pinch_off (m, the
  // event's level minus the centre's coordinate).
  std::optional<JsonObject> pinch;
  double pinch_time = 0, pinch_depth = 0;
  auto track_pinch_off = [&](double t, const Diagnostics& d) {
    if (pinch || !c.two_phase || c.two_phase->one_fluid) return;
    const auto ref = model->body_reference();
    if (!ref || !ref->event) return;
    long big = 0;
    for (const auto& a : d.air_components)
      if (double(a.cells) >= 0.25 * ref->volume_cells) ++big;
    if (big < 2) return;
    pinch = JsonObject();
    pinch_time = t - ref->event_time;
    pinch_depth = ref->event_level - ref->position[std::size_t(ref->event_axis)];
    pinch->add("pinch_off_time", t - ref->event_time)
        .add("depth_at_pinch_off", ref->event_level - ref->position[std::size_t(ref->event_axis)])
        .add("simulation_time_s", t)
        .add("air_components", big);
    log.print(fmt::format("pinch-off   at t = {:.6g} s ({:.6g} s after the first event), depth {:.6g} m, {} air components\n", t,
                          t - ref->event_time, ref->event_level - ref->position[std::size_t(ref->event_axis)], big));
  };
  if (const std::string note = model->start_note(); !note.empty()) log.print(note);
  model->open_outputs(out);
  const lbm::Faces faces = lattice_faces(c, u);
  auto measure = [&](const lbm::FlowField& f) {
    Diagnostics d = diagnose(f, u, faces);
    for (int a = 0; a < 3; ++a) d.water_centroid[a] += c.origin[a];
    return d;
  };
  lbm::FlowField field;

  FieldWriter fields(out, c, u);
  SeriesWriter series(out / "series.csv", bool(c.two_phase));
  model->fields(field);
  const Diagnostics d0 = measure(field);
  series.write(0, 0.0, d0);
  model->write_series(0, 0.0);
  fields.write(0, 0.0, field);
  Diagnostics last = d0;

  const bool tty = isatty(STDOUT_FILENO);
  const auto start = Clock::now();
  auto last_print = start;
  double stepping = 0;  // wall seconds spent in solver steps
  std::string status = "completed", message;
  long n = 0;
  const double cells = double(model->cells());
  while (n < total) {
    const auto t0 = Clock::now();
    model->step();
    stepping += std::chrono::duration<double>(Clock::now() - t0).count();
    ++n;
    const bool series_due = due(n, series_every) || n == total;
    const bool field_due = due(n, c.fields_every) || n == total;
    if (series_due || field_due) {
      model->fields(field);
      last = measure(field);
      series.write(n, n * u.dt, last);
      model->write_series(n, n * u.dt);
      track_pinch_off(n * u.dt, last);
      const bool phi_bad = c.two_phase && (last.phi_min < -0.05 || last.phi_max > 1.05);  // issue 3 guard
      const std::string model_failure = model->failure();
      if (!last.finite || last.max_lattice_velocity > c.max_lattice_velocity || phi_bad || !model_failure.empty()) {
        const auto& w = last.worst_cell;
        status = "blow_up";
        if (!model_failure.empty()) message = fmt::format("blow-up at step {} (t = {:.6g} s): {}", n, n * u.dt, model_failure);
        else message = fmt::format(
            "blow-up at step {} (t = {:.6g} s): {} at cell ({}, {}, {}), position ({:.4g}, {:.4g}, {:.4g}) m", n, n * u.dt,
            !last.finite ? std::string("non-finite density or velocity")
            : phi_bad    ? fmt::format("phase field out of [-0.05, 1.05]: min {:.4f}, max {:.4f}", last.phi_min, last.phi_max)
                         : fmt::format("lattice velocity {:.4f} above the guard {}", last.max_lattice_velocity,
                                       c.max_lattice_velocity),
            w[0], w[1], w[2], c.origin[0] + (w[0] + 0.5) * c.dx, c.origin[1] + (w[1] + 0.5) * c.dx,
            c.origin[2] + (w[2] + 0.5) * c.dx);
        fields.write(n, n * u.dt, field);
        break;
      }
      if (field_due) fields.write(n, n * u.dt, field);
    }
    const auto now = Clock::now();
    const double since = std::chrono::duration<double>(now - last_print).count();
    if (since > (tty ? 1.0 : 10.0) || n == total) {
      last_print = now;
      const double wall = std::chrono::duration<double>(now - start).count();
      const double mlups = cells * n / stepping / 1e6;
      const std::string line = fmt::format("step {}/{} ({:.1f}%)  t = {:.6g} s  {:.1f} MLUPS  max u_lat {:.4f}  ETA {}",
                                           n, total, 100.0 * n / total, n * u.dt, mlups, last.max_lattice_velocity,
                                           duration(wall / n * (total - n)));
      std::cout << (tty ? "\r" : "") << line << (tty ? "   " : "\n") << std::flush;
    }
  }
  if (tty) std::cout << "\n";
  const double wall = std::chrono::duration<double>(Clock::now() - start).count();
  const double mlups = cells * n / std::max(stepping, 1e-12) / 1e6;
  if (!message.empty()) log.print("error       " + message + "\n");
  log.print(fmt::format("done        {} steps, t = {:.6g} s, wall {:.2f} s, {:.2f} MLUPS (solver), status {}\n", n,
                        n * u.dt, wall, mlups, status));

  JsonObject fin;
  fin.add("mass_kg", last.mass)
      .add("mass_drift", d0.mass > 0 ? (last.mass - d0.mass) / d0.mass : 0.0)
      .add("kinetic_energy_J", last.kinetic_energy)
      .add("max_speed_m_s", last.max_speed)
      .add("max_lattice_velocity", last.max_lattice_velocity);
  if (c.two_phase)
    fin.add("phase_volume_m3", last.phase_volume)
        .add("phase_mass_drift", d0.phase_volume > 0 ? (last.phase_volume - d0.phase_volume) / d0.phase_volume : 0.0)
        .add("phi_min", last.phi_min)
        .add("phi_max", last.phi_max)
        .add("air_components", long(last.air_components.size()))
        .add("water_centroid_m", last.water_centroid);
  std::string warnings = "[";
  for (std::size_t i = 0; i < conv.warnings.size(); ++i) warnings += (i ? ", " : "") + json_string(conv.warnings[i]);
  warnings += "]";
  JsonObject s;
  s.add("case", c.name)
      .add("status", status)
      .add("message", message)
      .add("steps", n)
      .add("simulated_time_s", n * u.dt)
      .add("wall_time_s", wall)
      .add("mlups", mlups)
      .add("threads", long(omp_get_max_threads()))
      .add_raw("cells", fmt::format("[{}, {}, {}]", c.cells[0], c.cells[1], c.cells[2]))
      .add("model", model->description())
      .add("lattice", lbm::lattice_name(c.lattice))
      .add("collision", lbm::collision_name(c.collision))
      .add("precision", lbm::precision_name(c.precision))
      .add("dx_m", u.dx)
      .add("dt_s", u.dt)
      .add("tau", conv.tau)
      .add("nu_lattice", conv.nu_lattice)
      .add("peak_lattice_velocity", conv.peak_lattice_velocity)
      .add("lattice_mach", conv.mach)
      .add("les", c.two_phase ? c.two_phase->les_model : std::string("none"))
      .add("les_constant", c.two_phase ? c.two_phase->les_constant : 0.0)
      .add_raw("final", fin.str(2))
      .add_raw("warnings", warnings)
      .add("fields", std::string("fields.xdmf"))
      .add("series", std::string("series.csv"));
  if (const std::string b = model->body_summary(); !b.empty()) s.add_raw("body", b);
  if (model->body_reference() && c.two_phase && !c.two_phase->one_fluid) {
    if (pinch) s.add("pinch_off_time", pinch_time).add("depth_at_pinch_off", pinch_depth).add_raw("pinch_off", pinch->str(2));
    else s.add_raw("pinch_off_time", "null").add_raw("depth_at_pinch_off", "null");
  }
  std::ofstream(out / "summary.json") << s.str() << "\n";
  return status == "completed" ? 0 : 3;
}

}  // namespace leap::drivers
