#pragma once
// The one place where SI meets lattice units (STYLE 5). Lattice: dx = dt = 1, c_s^2 = 1/3,
// reference density 1.
#include <string>
#include <vector>

#include "case_spec.hpp"

namespace leap::drivers {

struct Units {
  double dx = 1, dt = 1, rho0 = 1;  // m, s, kg/m^3 per lattice unit

  double velocity_to_lattice(double v) const { return v * dt / dx; }
  double velocity_to_si(double u) const { return u * dx / dt; }
  double viscosity_to_lattice(double nu) const { return nu * dt / (dx * dx); }
  double acceleration_to_lattice(double a) const { return a * dt * dt / dx; }
  double density_to_si(double rho) const { return rho * rho0; }
  double pressure_to_si(double p_lat) const { return p_lat * rho0 * dx * dx / (dt * dt); }
  double mass_to_si(double m_lat) const { return m_lat * rho0 * dx * dx * dx; }
  double energy_to_si(double e_lat) const { return e_lat * rho0 * dx * dx * dx * dx * dx / (dt * dt); }
};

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

// The block printed at the start of every run and by `leap check`.
std::string describe(const CaseSpec& c, const Conversion& v);

}  // namespace leap::drivers
