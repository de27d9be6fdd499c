#include "bench.hpp"

#include <omp.h>

#include <algorithm>
#include <chrono>
#include <filesystem>
#include <unistd.h>
#include <fmt/format.h>
#include <fstream>
#include <iostream>
#include <map>
#include <memory>
#include <utility>
#include <vector>

#include "lbm/single_phase.hpp"
#include "body/shapes.hpp"
#include "model.hpp"

#ifndef LEAP_ARCH_FLAGS
#define LEAP_ARCH_FLAGS "unknown"
#endif

namespace leap::drivers {

namespace {

using Clock = std::chrono::steady_clock;

// STREAM triad a = b + s c (McCalpin), 3 x 8 bytes per element, arrays far beyond cache.
double stream_triad_gbs(int threads) {
  omp_set_num_threads(threads);
  const std::size_t n = std::size_t(1) << 25;  // 256 MiB per array
  std::unique_ptr<double[]> a(new double[n]), b(new double[n]), c(new double[n]);
  const std::ptrdiff_t N = std::ptrdiff_t(n);
#pragma omp parallel for schedule(static)
  for (std::ptrdiff_t i = 0; i < N; ++i) a[i] = 0, b[i] = 1, c[i] = 2;
  double best = 1e30;
  for (int rep = 0; rep < 8; ++rep) {
    const auto t0 = Clock::now();
    const double s = 3.0;
#pragma omp parallel for schedule(static)
    for (std::ptrdiff_t i = 0; i < N; ++i) a[i] = b[i] + s * c[i];
    best = std::min(best, std::chrono::duration<double>(Clock::now() - t0).count());
  }
  if (a[n / 2] != 7.0) throw std::logic_error("STREAM triad result is wrong");
  return 24.0 * double(n) / best / 1e9;
}

// Two warm-up steps, then pairs of steps (an AA-pattern period) until min_time has passed and at
// least 4 steps were timed. Returns (steps, seconds).
template <class Step>
std::pair<long, double> time_steps(Step&& step, double min_time) {
  step();
  step();
  long steps = 0;
  const auto t0 = Clock::now();
  double el = 0;
  while (el < min_time || steps < 4) {
    step();
    step();
    steps += 2;
    el = std::chrono::duration<double>(Clock::now() - t0).count();
  }
  return {steps, el};
}

std::string cpu_model() {
  std::ifstream f("/proc/cpuinfo");
  std::string line;
  while (std::getline(f, line))
    if (line.rfind("model name", 0) == 0) return line.substr(line.find(':') + 2);
  return "unknown";
}

// Water and air (the paper's fluids) with gravity, the water region given by shapes.
CaseSpec water_air(const std::vector<ShapeSpec>& shapes, const std::string& les) {
  CaseSpec c;
  TwoPhaseSpec tp;
  tp.heavy_density = 1000, tp.heavy_viscosity = 1e-6, tp.light_density = 1.2, tp.light_viscosity = 1.87e-5 / 1.2;
  tp.surface_tension = 0.0728;
  tp.shapes = shapes;
  tp.les_model = les;
  tp.les_constant = 0.07;
  c.two_phase = tp;
  c.acceleration = {0, -9.81, 0};
  c.density = tp.heavy_density;
  c.kinematic_viscosity = tp.heavy_viscosity;
  return c;
}

// A water drop (R = size/4) in air in a periodic box, water/air properties, tau_water = 0.56:
// the full coupled step (phase field, all forces including gravity, Vreman LES, velocity-based
// central-moment hydrodynamics).
std::unique_ptr<Model> two_phase_box(int size, const std::string& lattice, const std::string& precision,
                                     const std::string& les) {
  const double dx = 1e-6;
  ShapeSpec drop;
  drop.type = ShapeSpec::Type::sphere;
  drop.point = {size * dx / 2, size * dx / 2, size * dx / 2};
  drop.radius = size * dx / 4;
  CaseSpec c = water_air({drop}, les);
  c.name = "bench_two_phase";
  c.cells = {size, size, size};
  c.dx = dx;
  c.dt_rule = TimeStepRule::tau;
  c.dt_value = 0.56;
  c.peak_speed = 1e-3;
  c.end_time = 1;
  c.lattice = lattice == "D3Q19" ? lbm::LatticeKind::d3q19 : lbm::LatticeKind::d3q27;
  c.precision = precision == "float" ? lbm::Precision::float32 : lbm::Precision::float64;
  return make_model(c, derive_conversion(c));
}

// The sphere-entry case (validation/sphere_entry: quarter of the paper's box at dx = 1 mm, a
// 25.4-cell sphere entering water at 2.17 m/s, Vreman LES), with or without its body: the cost of
// the body coupling is the difference.
std::unique_ptr<Model> sphere_entry_case(const std::string& lattice, const std::string& precision, bool with_body) {
  ShapeSpec water;
  water.type = ShapeSpec::Type::half_space;
  water.point = {0, 0, 0};
  water.vector = {0, 1, 0};
  CaseSpec c = water_air({water}, "vreman");
  c.two_phase->mobility = 0.1;
  c.name = "bench_sphere_entry";
  c.dx = 1e-3;
  c.cells = {60, 300, 60};
  c.origin = {0, -0.2, 0};
  c.dt_rule = TimeStepRule::lattice_velocity;
  c.dt_value = 0.05;
  c.peak_speed = 3.0;
  c.end_time = 0.085;
  c.bulk_rate = 0.5;
  c.lattice = lattice == "D3Q19" ? lbm::LatticeKind::d3q19 : lbm::LatticeKind::d3q27;
  c.precision = precision == "float" ? lbm::Precision::float32 : lbm::Precision::float64;
  for (int k = 0; k < 6; ++k) c.faces[k].type = lbm::FaceType::no_slip;
  c.faces[0].type = c.faces[4].type = lbm::FaceType::free_slip;  // x_min, z_min: symmetry planes
  if (with_body) {
    BodySpec b;
    b.shape_name = "sphere";
    b.shape = std::make_shared<body::Sphere>(0.0127);
    b.kinematics = std::make_shared<body::RigidKinematics>(b.shape);
    b.density = 1140;
    b.position = {0, -0.02, 0};  // just under the surface: the coupling with water around the body
    b.velocity = {0, -2.17, 0};
    b.contact_angle = 120;
    b.translation = {"fixed", "free", "fixed"};
    b.rotation = {"fixed", "fixed", "fixed"};
    c.body = b;
  }
  return make_model(c, derive_conversion(c));
}

// The byte bound of the coupled step (docs/performance.md): the least a step must move per cell,
// h (D3Q15) and g populations read and written once, plus the fields that persist between steps,
// phi (read and written) and the velocity (3 doubles read and written). What the passes move today
// is more (the phi update reads h again); this is the bound the kernels are measured against.
double two_phase_bytes(const std::string& lattice, const std::string& precision) {
  const int qg = lattice == "D3Q19" ? 19 : 27;
  const int real = precision == "float" ? 4 : 8;
  return 2.0 * (15 + qg) * real + 2 * 8 + 2 * 3 * 8;
}

// The result rows: JSON objects (--json) or table lines.
struct Rows {
  const BenchOptions& o;
  std::map<int, double>& stream;
  std::vector<std::string> json;
  void emit(const std::string& model, const std::string& lat, const std::string& prec, const std::string& col, int size, int t,
            long steps, double el, double bpc, const std::vector<std::pair<std::string, double>>& passes = {}) {
    const double cells = double(size) * size * size;
    const double mlups = cells * double(steps) / el / 1e6;
    const double gbs = mlups * 1e6 * bpc / 1e9;
    const double frac = gbs / stream[t];
    if (o.json) {
      json.push_back(fmt::format(
          "{{\"model\": \"{}\", \"lattice\": \"{}\", \"precision\": \"{}\", \"collision\": \"{}\", \"threads\": {}, "
          "\"cells\": {}, \"size\": {}, \"mlups\": {:.3f}, \"bytes_per_cell\": {}, \"gbs\": {:.3f}, \"stream_gbs\": {:.3f}, "
          "\"stream_fraction\": {:.4f}, \"steps\": {}, \"compiled\": \"{}\"{}}}",
          model, lat, prec, col, t, long(cells), size, mlups, long(bpc), gbs, stream[t], frac, steps, LEAP_ARCH_FLAGS,
          pass_json(passes)));
    } else {
      std::cout << fmt::format("{:>12} {:>11} {:>6} {:>4}^3 {:>15} {:>7} {:>9.1f} {:>8} {:>10.2f} {:>7.0f}% {:>7}\n", model, lat,
                               prec, size, col, t, mlups, long(bpc), gbs, 100 * frac, steps)
                << std::flush;
      for (const auto& [name, sec] : passes)
        std::cout << fmt::format("{:>14}{:<30} {:8.2f} ms per step ({:.0f} ns per cell)\n", "", name, 1e3 * sec,
                                 1e9 * sec / cells);
    }
  }
  static std::string pass_json(const std::vector<std::pair<std::string, double>>& passes) {
    if (passes.empty()) return "";
    std::string s = ", \"pass_seconds_per_step\": {";
    for (std::size_t k = 0; k < passes.size(); ++k)
      s += fmt::format("{}\"{}\": {:.6f}", k ? ", " : "", passes[k].first, passes[k].second);
    return s + "}";
  }
};

bool wants(const BenchOptions& o, const std::string& model) {
  return std::find(o.models.begin(), o.models.end(), model) != o.models.end();
}

// The fused collide-stream kernel of the single-phase solver.
void bench_single_phase(const BenchOptions& o, Rows& rows) {
  for (int size : o.sizes)
    for (const auto& lat : o.lattices)
      for (const auto& prec : o.precisions)
        for (const auto& col : o.collisions) {
          lbm::SinglePhaseConfig cfg;
          cfg.block = {size, size, size};
          cfg.lattice = lat == "D3Q27" ? lbm::LatticeKind::d3q27 : lbm::LatticeKind::d3q19;
          cfg.precision = prec == "float" ? lbm::Precision::float32 : lbm::Precision::float64;
          cfg.collision = col == "bgk" ? lbm::CollisionKind::bgk
                          : col == "trt" ? lbm::CollisionKind::trt : lbm::CollisionKind::central_moment;
          cfg.omega = 1.0 / 0.55;
          auto solver = lbm::make_single_phase(cfg);
          lbm::FlowField init;
          init.resize(size, size, size);
          std::fill(init.ux.begin(), init.ux.end(), 0.02);
          solver->initialize_equilibrium(init);
          for (int t : o.threads) {
            omp_set_num_threads(t);
            const auto [steps, el] = time_steps([&] { solver->step(); }, o.min_time);
            rows.emit("single-phase", lat, prec, col, size, t, steps, el, double(solver->bytes_per_cell_update()));
          }
        }
}

// The coupled water/air step (phase field and hydrodynamics), with and without LES.
void bench_two_phase(const BenchOptions& o, Rows& rows) {
  for (int size : o.sizes)
    for (const auto& lat : o.lattices)
      for (const auto& prec : o.precisions)
        for (const std::string les : {"vreman", "none"}) {  // the full step, then its cost without LES
          auto model = two_phase_box(size, lat, prec, les);
          for (int t : o.threads) {
            omp_set_num_threads(t);
            model->enable_pass_times();  // (re)starts the per-pass clocks
            const auto [steps, el] = time_steps([&] { model->step(); }, o.min_time);
            rows.emit("two-phase", "D3Q15+" + lat, prec, les == "none" ? "cm" : "cm+vreman", size, t, steps, el,
                 two_phase_bytes(lat, prec), model->pass_seconds_per_step());
          }
        }
}

// A model against the same case without its body, timed in alternating rounds so that a drift of
// the machine's speed (a shared VM's neighbours, its clock) falls on both: a single back-to-back
// pair gave a body cost of -0.3% and 33% in two runs of the same command here. The per-step times
// are the medians over the rounds; the body cost is the median of the rounds' ratios (each pair
// timed back to back), with their range.
struct PairTiming {
  static constexpr int rounds = 5;
  double t0 = 0, t1 = 0, cost = 0, lo = 0, hi = 0;  // s per step without and with the body; t1 / t0 - 1
  long s0 = 0, s1 = 0;                              // steps timed
};
PairTiming time_pair(Model& fluid, Model& coupled, double min_time) {
  PairTiming p;
  std::vector<double> t0s, t1s, costs;
  for (int r = 0; r < PairTiming::rounds; ++r) {
    const auto [n0, e0] = time_steps([&] { fluid.step(); }, min_time / PairTiming::rounds);
    const auto [n1, e1] = time_steps([&] { coupled.step(); }, min_time / PairTiming::rounds);
    t0s.push_back(e0 / double(n0));
    t1s.push_back(e1 / double(n1));
    costs.push_back(t1s.back() / t0s.back() - 1);
    p.s0 += n0;
    p.s1 += n1;
  }
  const auto median = [](std::vector<double> v) {
    std::sort(v.begin(), v.end());
    return v[v.size() / 2];
  };
  p.t0 = median(t0s), p.t1 = median(t1s), p.cost = median(costs);
  const auto [lo, hi] = std::minmax_element(costs.begin(), costs.end());
  p.lo = *lo, p.hi = *hi;
  return p;
}

// The body coupling's cost (map, ghost targets, wetting cells, the forcing in the kernel,
// the load, CVODE) per step, as a fraction of the same case's fluid step without the body.
void bench_body(const BenchOptions& o, Rows& rows) {
  for (const auto& lat : std::vector<std::string>{"D3Q27"})
    for (const auto& prec : o.precisions) {
      auto fluid = sphere_entry_case(lat, prec, false);
      auto coupled_model = sphere_entry_case(lat, prec, true);
      for (int t : o.threads) {
        omp_set_num_threads(t);
        const PairTiming pt = time_pair(*fluid, *coupled_model, o.min_time);
        const double t0 = pt.t0, t1 = pt.t1, cost = pt.cost, cells = 60.0 * 300 * 60;
        const int rounds = PairTiming::rounds;
        const long s0 = pt.s0, s1 = pt.s1;
        const double *lo = &pt.lo, *hi = &pt.hi;
        if (o.json) {
          rows.json.push_back(fmt::format(
              "{{\"model\": \"two-phase+body\", \"case\": \"sphere_entry\", \"lattice\": \"D3Q15+{}\", \"precision\": \"{}\", "
              "\"threads\": {}, \"cells\": {}, \"step_s_without_body\": {:.6f}, \"step_s_with_body\": {:.6f}, "
              "\"mlups_without_body\": {:.3f}, \"mlups_with_body\": {:.3f}, \"body_cost_fraction\": {:.4f}, "
              "\"body_cost_fraction_min\": {:.4f}, \"body_cost_fraction_max\": {:.4f}, \"rounds\": {}, "
              "\"steps_without_body\": {}, \"steps_with_body\": {}, \"compiled\": \"{}\"}}",
              lat, prec, t, long(cells), t0, t1, cells / t0 / 1e6, cells / t1 / 1e6, cost, *lo, *hi, rounds, s0, s1,
              LEAP_ARCH_FLAGS));
        } else {
          std::cout << fmt::format("sphere_entry (60 x 300 x 60, D3Q15+{}, {}, {} thread(s), median of {} alternating "
                                   "rounds, {} + {} steps): fluid step {:.1f} ms ({:.1f} MLUPS), with the body {:.1f} ms "
                                   "({:.1f} MLUPS); body coupling {:.1f}% of the fluid step, {:.1f} ms per step (median of the "
                                   "rounds' ratios; the rounds range from {:.1f} to {:.1f}%)\n",
                                   lat, prec, t, rounds, s0, s1, 1e3 * t0, cells / t0 / 1e6, 1e3 * t1, cells / t1 / 1e6,
                                   100 * cost, 1e3 * cost * t0, 100 * *lo, 100 * *hi)
                    << std::flush;
        }
      }
    }
}

// The paper's dolphin case (sec. 3: 16 x 12 x 4 m, the surface at y = 4.5 m, the dolphin 4.5 m below it
// swimming up at 4 m/s, 60 degrees from the horizontal, by the paper's schedule) at dx, with or
// without the dolphin, read from a case file as a user's would be.
std::unique_ptr<Model> dolphin_case(double dx, const std::string& precision, bool with_body) {
  std::string text = fmt::format(R"([case]
name = "bench_dolphin"
[domain]
size = [16.0, 12.0, 4.0]
origin = [-12.0, -3.0, -2.0]
dx = {}
[fluids]
water = {{ density = 1000.0, dynamic_viscosity = 1.0e-3 }}
air = {{ density = 1.2, dynamic_viscosity = 1.87e-5 }}
surface_tension = 0.0728
[les]
model = "vreman"
[time]
peak_speed = 24.0
lattice_velocity = 0.047
end_time = 3.0
[lattice]
velocity_set = "D3Q27"
precision = "{}"
[forcing]
acceleration = [0.0, -9.81, 0.0]
[boundary]
x_min = "periodic"
x_max = "periodic"
y_min = "no_slip"
y_max = "free_slip"
z_min = "periodic"
z_max = "periodic"
[initial.water]
shapes = [{{ type = "half_space", point = [0.0, 4.5, 0.0], normal = [0.0, 1.0, 0.0] }}]
)", dx, precision);
  if (with_body)
    text += R"([body]
shape = "dolphin"
length = 3.0
density = 1000.0
position = [0.0, 0.0, 0.0]
orientation = [0.8660254037844387, 0.0, 0.0, -0.5]
velocity = [0.0, 4.0, 0.0]
wall = "free_slip"
virtual_mass = 1.0
[body.swimming]
law = "wave"
schedule = "paper"
surface = 4.5
)";
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / fmt::format("leap_bench_dolphin_{}", getpid());
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "case.toml") << text;
  const CaseSpec c = read_case(dir);
  std::filesystem::remove_all(dir);
  return make_model(c, derive_conversion(c));
}

// The deforming dolphin's cost per step (its kinematics: midline, Procrustes, surface and inertia;
// the map with its narrow band; ghost targets, forcing, load, CVODE) as a fraction of the same case's
// fluid step without it, at dx = 0.1 and 0.05 m; alternating rounds as in bench_body.
void bench_swimmer(const BenchOptions& o, Rows& rows) {
  for (double dx : {0.1, 0.05})
    for (const auto& prec : o.precisions) {
      auto fluid = dolphin_case(dx, prec, false);
      auto coupled_model = dolphin_case(dx, prec, true);
      const double cells = double(fluid->cells());
      for (int t : o.threads) {
        omp_set_num_threads(t);
        const PairTiming pt = time_pair(*fluid, *coupled_model, o.min_time);
        const double t0 = pt.t0, t1 = pt.t1, cost = pt.cost;
        const int rounds = PairTiming::rounds;
        const long s0 = pt.s0, s1 = pt.s1;
        const double *lo = &pt.lo, *hi = &pt.hi;
        if (o.json) {
          rows.json.push_back(fmt::format(
              "{{\"model\": \"two-phase+swimmer\", \"case\": \"dolphin\", \"dx\": {}, \"precision\": \"{}\", \"threads\": {}, "
              "\"cells\": {}, \"step_s_without_body\": {:.6f}, \"step_s_with_body\": {:.6f}, \"body_cost_fraction\": {:.4f}, "
              "\"body_cost_fraction_min\": {:.4f}, \"body_cost_fraction_max\": {:.4f}, \"rounds\": {}, \"steps_without_body\": {}, "
              "\"steps_with_body\": {}, \"compiled\": \"{}\"}}",
              dx, prec, t, long(cells), t0, t1, cost, *lo, *hi, rounds, s0, s1, LEAP_ARCH_FLAGS));
        } else {
          std::cout << fmt::format("dolphin (dx = {:g} m, {:.3g} cells, D3Q15+D3Q27, {}, {} thread(s), median of {} alternating "
                                   "rounds, {} + {} steps): fluid step {:.1f} ms ({:.1f} MLUPS), with the deforming dolphin "
                                   "{:.1f} ms; the swimmer {:.1f}% of the fluid step, {:.1f} ms per step (rounds {:.1f} to {:.1f}%)\n",
                                   dx, cells, prec, t, rounds, s0, s1, 1e3 * t0, cells / t0 / 1e6, 1e3 * t1, 100 * cost,
                                   1e3 * cost * t0, 100 * *lo, 100 * *hi)
                    << std::flush;
        }
      }
    }
}

}  // namespace

int run_bench(const BenchOptions& o) {
  std::map<int, double> stream;
  for (int t : o.threads) stream[t] = stream_triad_gbs(t);
  if (!o.json) {
    std::cout << fmt::format("leap bench: {} | compiled with {} | OpenMP max threads {}\n", cpu_model(), LEAP_ARCH_FLAGS,
                             omp_get_num_procs());
    for (auto [t, g] : stream) std::cout << fmt::format("STREAM triad, {} thread(s): {:.1f} GB/s\n", t, g);
    std::cout << fmt::format("{:>12} {:>11} {:>6} {:>7} {:>15} {:>7} {:>9} {:>8} {:>10} {:>8} {:>7}\n", "model", "lattice", "real",
                             "size", "collision", "threads", "MLUPS", "B/cell", "GB/s", "STREAM", "steps");
  }
  Rows rows{o, stream, {}};
  if (wants(o, "single-phase")) bench_single_phase(o, rows);
  if (wants(o, "two-phase")) bench_two_phase(o, rows);
  if (wants(o, "body")) bench_body(o, rows);
  if (wants(o, "swimmer")) bench_swimmer(o, rows);
  if (o.json) {
    std::cout << "[\n";
    for (std::size_t i = 0; i < rows.json.size(); ++i) std::cout << "  " << rows.json[i] << (i + 1 < rows.json.size() ? ",\n" : "\n");
    std::cout << "]\n";
  }
  return 0;
}

}  // namespace leap::drivers
