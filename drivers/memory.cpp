#include "memory.hpp"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <optional>
#include <sstream>

#include "model.hpp"
#include "toml_reader.hpp"

namespace leap::drivers {

namespace {
int q_of(lbm::LatticeKind k) { return k == lbm::LatticeKind::d3q27 ? 27 : 19; }
}  // namespace

StorageEstimate storage_per_cell(const CaseSpec& c) {
  const double real = c.precision == lbm::Precision::float32 ? 4 : 8;
  // The solver's arrays cover the block with its ghost layer: per interior cell, this much more.
  const double pad = double(c.cells[0] + 2) * (c.cells[1] + 2) * (c.cells[2] + 2) / (double(c.cells[0]) * c.cells[1] * c.cells[2]);
  const int qg = q_of(c.lattice);
  StorageEstimate e;
  // The run loop's interior copy of the fields for diagnostics and output (lbm::FlowField: rho,
  // u, p, phi, and the solid fraction with a body), in double.
  const double flow_field = 8.0 * (6 + (c.body ? 1 : 0));
  if (!runs_two_phase_kernel(c)) {
    const double pop = qg * real * pad, mask = pad;
    e.bytes_per_cell = pop + mask + flow_field;
    e.after_setup = flow_field;
    e.setup_temporaries = flow_field;  // the initial fields (model.cpp)
    e.breakdown = fmt::format("populations {:.0f} + wall mask {:.0f} + output fields {:.0f}", pop, mask, flow_field);
    return e;
  }
  const int qh = c.two_phase && c.two_phase->phase_lattice == "D3Q27" ? 27 : 15;
  const double pop = (qh + qg) * real * pad;
  const double phi = 8 * pad, velocity = 2 * 3 * 8 * pad;  // phi; u^n and u^(n+1)
  // A body: the solid field (forcing weight, volume fraction, target velocity, force density, the
  // pressure target and weight, lbm/solid.hpp) and, with a transported phase, the density's phase
  // field (freesurface/two_phase.hpp: the body's inside follows the fluid outside).
  const bool density_phase = c.two_phase && !c.two_phase->one_fluid;
  const double solid = c.body ? 8.0 * (1 + 1 + 3 + 3 + 2 + (density_phase ? 1 : 0)) * pad : 0;
  e.bytes_per_cell = pop + phi + velocity + solid + flow_field;
  e.after_setup = solid + flow_field;
  // The initial phi, p* and u (model_two_phase.hpp), and with gravity or the capillary start the
  // start pressure's solve (freesurface/two_phase.hpp, capillary_pressure.hpp): a copy of p*, the
  // density and the hydrostatic pressure, the solution, four conjugate-gradient vectors and the
  // preconditioner.
  const TwoPhaseSpec* tp = c.two_phase ? &*c.two_phase : nullptr;
  const bool gravity = c.acceleration[0] != 0 || c.acceleration[1] != 0 || c.acceleration[2] != 0;
  const bool balanced = tp && !tp->one_fluid &&
                        ((tp->capillary_start && tp->surface_tension > 0) || (gravity && tp->heavy_density != tp->light_density));
  e.setup_temporaries = 5 * 8 + (balanced ? 9 * 8 : 0);
  e.breakdown = fmt::format("populations {:.0f} + phi {:.0f} + velocity {:.0f}{} + output fields {:.0f}", pop, phi, velocity,
                            c.body ? fmt::format(" + body {:.0f}", solid) : std::string(), flow_field);
  return e;
}

namespace {
// A "Key:   123 kB" line of a /proc file, in bytes; 0 if absent.
std::size_t status_kb_of(const char* path, const std::string& key) {
  std::ifstream f(path);
  std::string line;
  while (std::getline(f, line))
    if (line.rfind(key, 0) == 0) {
      std::istringstream s(line.substr(key.size()));
      std::size_t kb = 0;
      s >> kb;
      return kb * 1024;
    }
  return 0;
}
std::size_t status_kb(const std::string& key) { return status_kb_of("/proc/self/status", key); }
}  // namespace

std::size_t resident_bytes() { return status_kb("VmRSS:"); }
std::size_t peak_resident_bytes() { return status_kb("VmHWM:"); }

MemoryNeed memory_needed(const CaseSpec& c) {
  MemoryNeed m;
  m.cells = double(c.cells[0]) * c.cells[1] * c.cells[2];
  const StorageEstimate e = storage_per_cell(c);
  m.per_cell = e.bytes_per_cell;
  // The peak is either in the set-up (its temporaries, before the output copy and the solid field
  // exist) or at an output, when the diagnostics (drivers/diagnostics.cpp) hold the air's component
  // labels (int32) and, with a body, the phase field masked by it (double).
  const double diagnostics = runs_two_phase_kernel(c) && c.two_phase && !c.two_phase->one_fluid ? 4.0 + (c.body ? 8.0 : 0.0) : 0.0;
  m.transient_per_cell = std::max(diagnostics, e.setup_temporaries - e.after_setup);
  // Walls: per face cell the boundary links of both lattices (before and after odd steps, 32-bit
  // indices) and the ghost-cell lists; 256 B, measured on a closed box (RSS at 40^3 to 100^3).
  double face_cells = 0;
  for (int k = 0; k < 6; ++k)
    if (c.faces[std::size_t(k)].type != lbm::FaceType::periodic) face_cells += m.cells / c.cells[std::size_t(k / 2)];
  m.boundary = 256.0 * face_cells;
  // The program as it is now, plus what its start of work adds (the OpenMP threads' stacks, HDF5):
  // 5 MB, measured as the gap on a 20^3 box.
  m.program = double(resident_bytes()) + 5e6;
  m.total = m.cells * (m.per_cell + m.transient_per_cell) + m.boundary + m.program;
  m.text = fmt::format("{:.4g} cells x ({:.0f} B + {:.0f} B of temporaries) + {:.3g} MB walls + {:.0f} MB program",
                       m.cells, m.per_cell, m.transient_per_cell, m.boundary / 1e6, m.program / 1e6);
  return m;
}

namespace {
// A number from a one-line file (cgroup v2: memory.max, memory.current); nullopt for "max" or none.
std::optional<double> file_number(const char* path) {
  std::ifstream f(path);
  std::string v;
  if (!(f >> v) || v == "max") return std::nullopt;
  try {
    return std::stod(v);
  } catch (const std::exception&) {
    return std::nullopt;
  }
}
}  // namespace

std::size_t available_bytes() {
  double avail = double(status_kb_of("/proc/meminfo", "MemAvailable:"));
  const auto limit = file_number("/sys/fs/cgroup/memory.max"), used = file_number("/sys/fs/cgroup/memory.current");
  if (limit && used) avail = avail > 0 ? std::min(avail, std::max(0.0, *limit - *used)) : std::max(0.0, *limit - *used);
  return std::size_t(avail);
}

void check_memory(const CaseSpec& c) {
  const std::size_t avail = available_bytes();
  if (avail == 0) return;
  const MemoryNeed m = memory_needed(c);
  if (m.total <= double(avail)) return;
  std::string fits;
  if (c.precision == lbm::Precision::float64 && !(c.two_phase && c.two_phase->phase_lattice == "D3Q27")) {
    CaseSpec f = c;
    f.precision = lbm::Precision::float32;
    const MemoryNeed mf = memory_needed(f);
    fits += fmt::format(" Float storage ([lattice] precision = \"float\") needs {:.3g} GB{}.", mf.total / 1e9,
                        mf.total <= double(avail) ? " and would fit" : ", which does not fit either");
  }
  const double room = double(avail) - m.program;
  if (room > 0) {
    // Cells scale as dx^-3 (the box kept); 2% margin for the ghost layer's share growing.
    const double factor = std::cbrt(m.cells * (m.per_cell + m.transient_per_cell) / room) * 1.02;
    fits += fmt::format(" In this storage, dx >= {:.4g} m ({:.3g} times the case's {:.4g} m) would fit.", c.dx * factor, factor, c.dx);
  }
  throw CaseError(fmt::format("{}: [domain]: the case needs {:.3g} GB of memory at its peak ({}), more than the {:.3g} GB available.{}",
                              c.grid_origin, m.total / 1e9, m.text, double(avail) / 1e9, fits));
}

}  // namespace leap::drivers
