#include "memory.hpp"

#include <fmt/format.h>

#include <fstream>
#include <sstream>

#include "model.hpp"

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
    e.breakdown = fmt::format("populations {:.0f} + wall mask {:.0f} + output fields {:.0f}", pop, mask, flow_field);
    return e;
  }
  const int qh = c.two_phase && c.two_phase->phase_lattice == "D3Q27" ? 27 : 15;
  const double pop = (qh + qg) * real * pad;
  const double phi = 8 * pad, velocity = 2 * 3 * 8 * pad;  // phi; u^n and u^(n+1)
  // A body: the solid field (forcing weight, volume fraction, target velocity, force density, and
  // in one-fluid cases the pressure target and weight, lbm/solid.hpp); the density's phase field
  // near a wetting body is allocated only where a hydrophilic body touches the water and is not
  // counted.
  const bool body_pressure = !c.two_phase || c.two_phase->one_fluid;
  const double solid = c.body ? 8.0 * (1 + 1 + 3 + 3 + (body_pressure ? 2 : 0)) * pad : 0;
  e.bytes_per_cell = pop + phi + velocity + solid + flow_field;
  e.breakdown = fmt::format("populations {:.0f} + phi {:.0f} + velocity {:.0f}{} + output fields {:.0f}", pop, phi, velocity,
                            c.body ? fmt::format(" + body {:.0f}", solid) : std::string(), flow_field);
  return e;
}

namespace {
std::size_t status_kb(const std::string& key) {
  std::ifstream f("/proc/self/status");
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
}  // namespace

std::size_t resident_bytes() { return status_kb("VmRSS:"); }
std::size_t peak_resident_bytes() { return status_kb("VmHWM:"); }

}  // namespace leap::drivers
