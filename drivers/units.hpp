#pragma once
// A case's unit conversion: the Units of lbm/units.hpp (the one place where SI meets lattice units,
// STYLE 5) and the lattice numbers derived from the case file.
#include <string>
#include <vector>

#include "case_spec.hpp"
#include "lbm/boundary.hpp"
#include "lbm/units.hpp"

namespace leap::drivers {

using lbm::Units;  // lbm/units.hpp

struct Conversion {
  Units units;
  double nu_lattice = 0, tau = 0, omega = 0;
  double peak_lattice_velocity = 0, mach = 0;
  double acceleration_lattice = 0;   // |a| dt^2 / dx
  double reynolds_cell = 0;          // u_peak dx / nu
  // two-phase cases: the air's lattice numbers and the surface tension (water is the reference)
  double nu_light_lattice = 0, tau_light = 0, rho_light_lattice = 1;
  double sigma_lattice = 0;          // sigma dt^2 / (rho_water dx^3), DESIGN 6
  double force_density_lattice[3] = {0, 0, 0};  // pressure gradient G dt^2 / (rho0 dx)
  std::vector<std::string> warnings;
};

// Derives dt, tau and the lattice numbers; throws CaseError (file, line, key) when the
// parameters cannot run stably, and collects warnings when a bound is near.
Conversion derive_conversion(const CaseSpec& c);

// Whether the case runs the two-phase kernel: water and air, or one fluid with a body (model.hpp).
inline bool runs_two_phase_kernel(const CaseSpec& c) { return c.two_phase || c.body; }

// The case's six faces in lattice units (types, and wall velocities converted with u).
lbm::Faces lattice_faces(const CaseSpec& c, const Units& u);

// The block printed at the start of every run and by `leap check`.
std::string describe(const CaseSpec& c, const Conversion& v);

}  // namespace leap::drivers
