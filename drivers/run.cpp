#include "run.hpp"


#include <omp.h>

#include <csignal>
#include <chrono>
#include <cmath>
#include <fmt/format.h>
#include <iostream>
#include <numbers>
#include <optional>
#include <stdexcept>

#include "case_spec.hpp"
#include "checkpoint.hpp"
#include "diagnostics.hpp"
#include "run_diagnostics.hpp"
#include "lbm/single_phase.hpp"
#include "memory.hpp"
#include "model.hpp"
#include "output.hpp"
#include "toml_reader.hpp"
#include "units.hpp"

namespace leap::drivers {

namespace {

using Clock = std::chrono::steady_clock;

// SIGINT / SIGTERM: the run finishes its step, writes a checkpoint and stops (run_case).
volatile std::sig_atomic_t g_stop_signal = 0;
extern "C" void on_stop_signal(int sig) { g_stop_signal = sig; }

// Installs the handlers for the lifetime of a run and puts the previous ones back.
class StopSignals {
 public:
  StopSignals() {
    g_stop_signal = 0;
    struct sigaction a {};
    a.sa_handler = on_stop_signal;
    sigemptyset(&a.sa_mask);
    sigaction(SIGINT, &a, &old_int_);
    sigaction(SIGTERM, &a, &old_term_);
  }
  ~StopSignals() {
    sigaction(SIGINT, &old_int_, nullptr);
    sigaction(SIGTERM, &old_term_, nullptr);
  }
  int received() const { return g_stop_signal; }

 private:
  struct sigaction old_int_ {}, old_term_ {};
};

// The measured diagnostics of the current fields, positions in the world.
Diagnostics measure(const lbm::FlowField& f, const CaseSpec& c, const Units& u, const lbm::Faces& faces) {
  Diagnostics d = diagnose(f, u, faces);
  for (int a = 0; a < 3; ++a) d.water_centroid[a] += c.origin[a];
  return d;
}

// summary.json's "final" object: the last diagnostics against the first.
std::string final_json(const CaseSpec& c, const Diagnostics& d0, const Diagnostics& last) {
  JsonObject fin;
  fin.add("mass_kg", last.mass)
      .add("mass_drift", d0.mass > 0 ? (last.mass - d0.mass) / d0.mass : 0.0)
      .add("kinetic_energy_J", last.kinetic_energy)
      .add("max_speed_m_s", last.max_speed)
      .add("max_lattice_velocity", last.max_lattice_velocity);
  if (runs_two_phase_kernel(c))
    fin.add("phase_volume_m3", last.phase_volume)
        .add("phase_mass_drift", d0.phase_volume > 0 ? (last.phase_volume - d0.phase_volume) / d0.phase_volume : 0.0)
        .add("phi_min", last.phi_min)
        .add("phi_max", last.phi_max)
        .add("air_components", long(last.air_components.size()))
        .add("water_centroid_m", last.water_centroid);
  return fin.str(2);
}

struct RunResult {
  long steps = 0;
  double wall = 0, mlups = 0;
  std::string status = "completed", message;
  struct {
    double resident = 0, peak = 0, estimate = 0;  // B
  } memory;
};

void write_summary(const std::filesystem::path& out, const CaseSpec& c, const Conversion& conv, const Model& model,
                   const RunResult& r, const std::string& final, const PinchOffDetector& pinch) {
  const Units& u = conv.units;
  std::string warnings = "[";
  for (std::size_t i = 0; i < conv.warnings.size(); ++i) warnings += (i ? ", " : "") + json_string(conv.warnings[i]);
  warnings += "]";
  JsonObject s;
  s.add("case", c.name)
      .add("status", r.status)
      .add("message", r.message)
      .add("steps", r.steps)
      .add("simulated_time_s", r.steps * u.dt)
      .add("wall_time_s", r.wall)
      .add("mlups", r.mlups)
      .add("threads", long(omp_get_max_threads()))
      .add_raw("cells", fmt::format("[{}, {}, {}]", c.cells[0], c.cells[1], c.cells[2]))
      .add("model", model.description())
      .add("lattice", lbm::lattice_name(c.lattice))
      .add("collision", lbm::collision_name(c.collision))
      .add("precision", lbm::precision_name(c.precision))
      .add("origin_m", std::array<double, 3>{c.origin[0], c.origin[1], c.origin[2]})
      .add("dx_m", u.dx)
      .add("dt_s", u.dt)
      .add("tau", conv.tau)
      .add("nu_lattice", conv.nu_lattice)
      .add("peak_lattice_velocity", conv.peak_lattice_velocity)
      .add("lattice_mach", conv.mach)
      .add("les", c.two_phase ? c.two_phase->les_model : std::string("none"))
      .add("les_constant", c.two_phase ? c.two_phase->les_constant : 0.0)
      .add_raw("final", final)
      .add_raw("warnings", warnings)
      .add("fields", std::string("fields.xdmf"))
      .add("series", std::string("series.csv"))
      .add_raw("memory", JsonObject()
                             .add("resident_bytes", r.memory.resident)
                             .add("peak_resident_bytes", r.memory.peak)
                             .add("estimate_peak_bytes", r.memory.estimate)
                             .str(2));
  if (const std::string b = model.body_summary(); !b.empty()) s.add_raw("body", b);
  if (const std::string j = model.jump_summary(); !j.empty()) s.add_raw("jump", j);
  pinch.summary(s);
  std::ofstream(out / "summary.json") << s.str() << "\n";
}

}  // namespace

int check_case(const std::filesystem::path& case_dir, const std::vector<std::string>& overrides, const std::string& preset) {
  const CaseSpec c = read_case(case_dir, overrides, preset);
  const Conversion v = derive_conversion(c);
  check_memory(c);
  check_body_start(c);
  std::cout << describe(c, v) << "ok          " << c.file.string() << " is valid\n";
  return 0;
}

// The run loop: the model's step (model.hpp; the two-phase step with a body lists its stages in
// model_two_phase.hpp), then the diagnostics and outputs on their own schedules.
int run_case(const std::filesystem::path& case_dir, const RunOptions& opt) {
  const CaseSpec c = read_case(case_dir, opt.overrides, opt.preset.value_or(""));
  const Conversion conv = derive_conversion(c);
  check_memory(c);  // before any allocation
  check_body_start(c);
  const MemoryNeed need = memory_needed(c);
  const Units& u = conv.units;
  const std::filesystem::path out = opt.output.value_or(c.output_dir);
  const std::filesystem::path checkpoint_dir = out / "checkpoints";
  const bool restart = opt.restart.has_value();
  std::filesystem::path restart_file;
  if (restart) restart_file = find_checkpoint(checkpoint_dir, *opt.restart);  // exit 2 before anything is written
  std::filesystem::create_directories(out);
  Log log(out / "log.txt", restart);
  log.print(describe(c, conv));
  log.print(fmt::format("threads     {} (OpenMP)\noutput      {}\n", omp_get_max_threads(), out.string()));
  if (!restart && std::filesystem::is_directory(out / "fields")) {
    // A fresh run into a used directory: an earlier run's field files would stay beside this one's
    // (the XDMF lists only this run's, a script that globs the folder would not know).
    std::size_t removed = 0;
    for (const auto& e : std::filesystem::directory_iterator(out / "fields")) {
      const std::string n = e.path().filename().string();
      if (n.rfind("fields_", 0) == 0 && e.path().extension() == ".h5") removed += std::filesystem::remove(e.path()) ? 1 : 0;
    }
    if (removed > 0) log.print(fmt::format("output      removed {} field files of an earlier run from {}\n", removed, (out / "fields").string()));
  }
  const Schedule sched = make_schedule(c, u, opt.steps, opt.until);

  auto model = make_model(c, conv);
  const bool checkpoints = c.checkpoint_every > 0 || c.checkpoint_wall > 0;
  const CheckpointCase identity = checkpoint_case(c, u, *model);
  RunLoopState resumed;
  if (restart) {
    resumed = read_checkpoint(restart_file, identity, *model);
    log.print(fmt::format("restart     from {} at step {}, t = {:.6g} s\n", restart_file.string(), resumed.step, resumed.time));
  }
  if (const std::string note = model->start_note(); !note.empty() && !restart) log.print(note);
  model->open_outputs(out, restart ? std::optional<long>(resumed.step) : std::nullopt);
  const lbm::Faces faces = lattice_faces(c, u);
  const BlowUpGuard guard(c, *model);
  PinchOffDetector pinch(c, *model);

  lbm::FlowField field;
  FieldWriter fields(out, c, u);
  // A body with a surface mesh is written with every field snapshot (output.hpp).
  if (const auto m = model->body_surface()) fields.set_surface_size(m->vertices.size(), m->faces.size());
  const auto write_fields = [&](long step, double t) {
    const auto m = model->body_surface();
    fields.write(step, t, field, m ? &*m : nullptr);
  };
  RunResult r;
  long& n = r.steps;
  SeriesWriter series(out / "series.csv", runs_two_phase_kernel(c), restart ? std::optional<long>(resumed.step) : std::nullopt);
  Diagnostics d0;
  if (restart) {
    n = resumed.step;
    d0.mass = resumed.mass0;
    d0.phase_volume = resumed.phase_volume0;
    fields.restore(resumed.snapshots);
    pinch.restore(resumed.pinch_off);
  }
  model->fields(field);
  Diagnostics last = measure(field, c, u, faces);
  if (!restart) {
    d0 = last;
    series.write(0, 0.0, d0);
    model->write_series(0, 0.0);
    write_fields(0, 0.0);
  }

  // A checkpoint of the state after step n, unless the fields have blown up (the last good
  // checkpoint is never replaced by a bad one).
  auto last_checkpoint_wall = Clock::now();
  const auto checkpoint = [&]() -> std::string {
    model->fields(field);
    last = measure(field, c, u, faces);
    if (const std::string bad = guard.check(n, n * u.dt, last); !bad.empty()) return bad;
    RunLoopState st{n, n * u.dt, d0.mass, d0.phase_volume, fields.snapshots(), pinch.saved()};
    const auto path = write_checkpoint(checkpoint_dir, identity, st, *model, c.checkpoint_keep);
    last_checkpoint_wall = Clock::now();
    log.print(fmt::format("checkpoint  step {}, t = {:.6g} s: {}\n", n, n * u.dt, path.string()));
    return "";
  };

  const StopSignals signals;
  Progress progress(sched.total, u.dt, double(model->cells()), resumed.step);
  const auto start = Clock::now();
  double stepping = 0;  // wall seconds spent in solver steps
  int stopped_by = 0;
  while (n < sched.total) {
    const auto t0 = Clock::now();
    try {
      model->step();
    } catch (const std::runtime_error& e) {
      // A step that cannot finish (CVODE giving up on the body's motion: CV_TOO_MUCH_WORK under a
      // load that jumps by orders of magnitude) is a blow-up: its message, the fields as the step
      // left them, the summary; no checkpoint, so the last good one stays.
      ++n;
      r.message = fmt::format("blow-up at step {} (t = {:.6g} s): the step failed: {}", n, n * u.dt, e.what());
      r.status = "blow_up";
      model->fields(field);
      last = measure(field, c, u, faces);
      write_fields(n, n * u.dt);
      break;
    }
    stepping += std::chrono::duration<double>(Clock::now() - t0).count();
    ++n;
    const bool series_due = sched.due(n, sched.series_every) || n == sched.total;
    const bool field_due = sched.due(n, c.fields_every) || n == sched.total;
    if (series_due || field_due) {
      model->fields(field);
      last = measure(field, c, u, faces);
      series.write(n, n * u.dt, last);
      model->write_series(n, n * u.dt);
      pinch.at_series(n * u.dt, last, log);
      r.message = guard.check(n, n * u.dt, last);
      if (!r.message.empty()) {
        r.status = "blow_up";
        write_fields(n, n * u.dt);
        break;
      }
      if (field_due) write_fields(n, n * u.dt);
    }
    progress.after_step(n, stepping, last);
    const bool wall_due =
        c.checkpoint_wall > 0 && std::chrono::duration<double>(Clock::now() - last_checkpoint_wall).count() >= c.checkpoint_wall;
    if ((checkpoints && (sched.due(n, c.checkpoint_every) || wall_due) && n < sched.total) || signals.received()) {
      r.message = checkpoint();
      if (!r.message.empty()) {
        r.status = "blow_up";
        write_fields(n, n * u.dt);
        break;
      }
    }
    if (signals.received()) {
      stopped_by = signals.received();
      r.status = stopped_by == SIGINT ? "interrupted" : "terminated";
      break;
    }
  }
  progress.finish();
  r.wall = std::chrono::duration<double>(Clock::now() - start).count();
  r.mlups = double(model->cells()) * double(n - resumed.step) / std::max(stepping, 1e-12) / 1e6;
  if (!r.message.empty()) log.print("error       " + r.message + "\n");
  log.print(fmt::format("done        {} steps, t = {:.6g} s, wall {:.2f} s, {:.2f} MLUPS (solver), status {}\n", n,
                        n * u.dt, r.wall, r.mlups, r.status));
  if (stopped_by)
    log.print(fmt::format("stopped     by {} after step {}; continue with: leap run {}{} --restart latest\n",
                          stopped_by == SIGINT ? "SIGINT" : "SIGTERM", n, case_dir.string(),
                          opt.output ? " -o " + opt.output->string() : std::string()));
  const double rss = double(resident_bytes()), peak = double(peak_resident_bytes()), cells = double(model->cells());
  log.print(fmt::format("memory      resident {:.3g} GB = {:.0f} B/cell (estimate {:.0f}); peak {:.3g} GB (estimate {:.3g})\n",
                        rss / 1e9, rss / cells, storage_per_cell(c).bytes_per_cell, peak / 1e9, need.total / 1e9));
  r.memory = {rss, peak, need.total};
  write_summary(out, c, conv, *model, r, final_json(c, d0, last), pinch);
  if (stopped_by) return 128 + stopped_by;
  return r.status == "completed" ? 0 : 3;
}

}  // namespace leap::drivers
