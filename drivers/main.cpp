// The `leap` command: run, check and benchmark case directories; inspect meshes.
#include <CLI/CLI.hpp>
#include <malloc.h>
#include <iostream>

#include "bench.hpp"
#include "compare.hpp"
#include "mesh_info.hpp"
#include "run.hpp"
#include "sweep.hpp"
#include "toml_reader.hpp"

int main(int argc, char** argv) {
  // Large blocks always from mmap, so that the set-up's temporary fields go back to the system when
  // freed. glibc's default raises its mmap threshold to the size of each freed block (up to 32 MiB),
  // after which the next field-sized temporaries came from the heap and stayed resident: 140 B/cell
  // more than the solver's arrays (sphere entry, 2.56M cells, measured).
  mallopt(M_MMAP_THRESHOLD, 1 << 20);
  CLI::App app{"LEAP: lattice-Boltzmann engine for free-surface fluid-structure interaction"};
  app.require_subcommand(1);

  leap::drivers::RunOptions run;
  std::string run_dir;
  std::string out_dir;
  auto* r = app.add_subcommand("run", "run a case directory (case.toml, SI units)");
  r->add_option("case_dir", run_dir, "case directory")->required();
  r->add_option("--output,-o", out_dir, "output directory (default: [output] directory in the case)");
  r->add_option("--set", run.overrides, "override a case key: section.key=value (TOML value)");
  r->add_option("--preset", run.preset, "apply the case file's [presets.NAME] before --set");
  const auto positive = [](const std::string& v) -> std::string {
    try {
      return std::stod(v) > 0 ? "" : "must be positive, got " + v;
    } catch (const std::exception&) {
      return "not a number: " + v;
    }
  };
  auto* steps = r->add_option("--steps", run.steps, "stop after N time steps")->check(positive);
  auto* until = r->add_option("--until", run.until, "stop at this simulated time (s)")->check(positive);
  steps->excludes(until);
  r->add_option("--restart", run.restart,
                "continue from a checkpoint (FILE, or latest: the newest in OUTPUT/checkpoints) into the same output "
                "directory; --steps and --until count from the start of the run")
      ->expected(0, 1)
      ->default_str("latest");

  std::string check_dir;
  std::vector<std::string> check_sets;
  auto* c = app.add_subcommand("check", "validate a case directory and print its unit conversion");
  c->add_option("case_dir", check_dir, "case directory")->required();
  c->add_option("--set", check_sets, "override a case key: section.key=value");
  std::string check_preset;
  c->add_option("--preset", check_preset, "apply the case file's [presets.NAME] before --set");

  leap::drivers::BenchOptions bench;
  auto* b = app.add_subcommand("bench", "time the fused collide-stream kernel against STREAM bandwidth");
  b->add_option("--sizes", bench.sizes, "cubic box edges (cells)")->delimiter(',');
  b->add_option("--lattices", bench.lattices, "D3Q19,D3Q27")->delimiter(',')->check(CLI::IsMember({"D3Q19", "D3Q27"}));
  b->add_option("--precisions", bench.precisions, "double,float")->delimiter(',')->check(CLI::IsMember({"double", "float"}));
  b->add_option("--collisions", bench.collisions, "bgk,trt,central_moment")
      ->delimiter(',')
      ->check(CLI::IsMember({"bgk", "trt", "central_moment"}));
  b->add_option("--threads", bench.threads, "thread counts")->delimiter(',');
  b->add_option("--models", bench.models,
                 "single-phase,two-phase,body,swimmer (body: the sphere-entry case with and without its body; swimmer: the "
                 "paper's dolphin case at dx = 0.1 and 0.05 m with and without the deforming dolphin)")
      ->delimiter(',')
      ->check(CLI::IsMember({"single-phase", "two-phase", "body", "swimmer"}));
  b->add_option("--min-time", bench.min_time, "seconds of timed stepping per configuration (--models body: per model, split over 5 alternating rounds)");
  b->add_flag("--json", bench.json, "machine-readable output, one row per configuration");

  std::string mesh_file;
  double mesh_scale = 1.0, mesh_density = 1000.0;
  auto* m = app.add_subcommand("mesh", "inspect mesh files; write the parametric dolphin");
  m->require_subcommand(1);
  auto* mi = m->add_subcommand("info", "counts, watertightness, volume, centre of mass and inertia of a mesh file");
  mi->add_option("file", mesh_file, "mesh file (STL, OBJ, PLY, ...)")->required();
  mi->add_option("--scale", mesh_scale, "multiply the coordinates by S (to metres)")->check(CLI::PositiveNumber);
  mi->add_option("--density", mesh_density, "uniform density for mass and inertia (kg/m^3)")->check(CLI::PositiveNumber);
  leap::body::DolphinOptions dolphin;
  std::string dolphin_file = "dolphin.stl";
  auto* md = m->add_subcommand("dolphin", "write the parametric dolphin as a binary STL; print mesh info and its shape numbers");
  md->add_option("--length", dolphin.length, "rostrum tip to fluke notch (m)")->check(CLI::PositiveNumber);
  md->add_option("--stations", dolphin.stations, "rings of vertices along the body (16-10000)");
  md->add_option("--around", dolphin.around, "vertices per ring (16-10000)");
  md->add_option("--out", dolphin_file, "output STL file");

  std::string compare_dir, compare_reference;
  bool compare_markdown = false;
  auto* cmp = app.add_subcommand("compare", "a run's summary.json next to the paper's numbers (a reference CSV)");
  cmp->add_option("run_dir", compare_dir, "output directory of a run (summary.json)")->required();
  cmp->add_option("reference", compare_reference, "reference CSV: case,quantity,value,unit,where")->required();
  cmp->add_flag("--markdown", compare_markdown, "a Markdown table (for the validation report)");

  leap::drivers::SweepOptions sweep;
  std::string sweep_dir, sweep_out;
  bool sweep_no_plot = false;
  auto* sw = app.add_subcommand("sweep", "run a case for every combination of varied keys; tabulate and plot the runs");
  sw->add_option("case_dir", sweep_dir, "case directory")->required();
  sw->add_option("--vary", sweep.vary,
                 "KEY=V1,V2,...: TOML values split at top-level commas ([0,3,0],[0,4,0] is two); repeat for more "
                 "keys, the first varying slowest");
  sw->add_option("--output,-o", sweep_out, "output directory (default: CASE_DIR/sweep), one run_<k> per run");
  sw->add_option("--set", sweep.overrides, "override a case key in every run: section.key=value (TOML value)");
  sw->add_option("--preset", sweep.preset, "apply the case file's [presets.NAME] before --set");
  auto* sweep_steps = sw->add_option("--steps", sweep.steps, "stop each run after N time steps")->check(positive);
  auto* sweep_until = sw->add_option("--until", sweep.until, "stop each run at this simulated time (s)")->check(positive);
  sweep_steps->excludes(sweep_until);
  sw->add_flag("--no-plot", sweep_no_plot, "write no plot_sweep.py and trajectories.png");

  CLI11_PARSE(app, argc, argv);
  try {
    if (*r) {
      if (!out_dir.empty()) run.output = out_dir;
      return leap::drivers::run_case(run_dir, run);
    }
    if (*c) return leap::drivers::check_case(check_dir, check_sets, check_preset);
    if (*b) return leap::drivers::run_bench(bench);
    if (*mi) return leap::drivers::mesh_info(mesh_file, mesh_scale, mesh_density, std::cout, std::cerr);
    if (*md) return leap::drivers::mesh_dolphin(dolphin, dolphin_file, std::cout, std::cerr);
    if (*cmp) return leap::drivers::compare_run(compare_dir, compare_reference, compare_markdown, std::cout);
    if (*sw) {
      sweep.case_dir = sweep_dir;
      if (!sweep_out.empty()) sweep.output = sweep_out;
      sweep.plot = !sweep_no_plot;
      return leap::drivers::run_sweep(sweep, std::cout, std::cerr);
    }
  } catch (const leap::drivers::CaseError& e) {
    std::cerr << "leap: error: " << e.what() << "\n";
    return 2;
  } catch (const std::exception& e) {
    std::cerr << "leap: error: " << e.what() << "\n";
    return 1;
  }
  return 0;
}
