#pragma once
// The one place where SI meets lattice units (STYLE 5). Lattice: dx = dt = 1, c_s^2 = 1/3,
// reference density 1. Every module converts through it: the drivers (case file to lattice, fields
// to SI output) and body/ (the body's velocity onto the grid, the load back to SI).
#include <cmath>

namespace leap::lbm {

struct Units {
  double dx = 1, dt = 1, rho0 = 1;  // m, s, kg/m^3 per lattice unit

  double velocity_to_lattice(double v) const { return v * dt / dx; }
  double velocity_to_si(double u) const { return u * dx / dt; }
  // Lattice velocity per m/s: the factor a vector of velocities is multiplied by.
  double velocity_scale() const { return dt / dx; }
  double viscosity_to_lattice(double nu) const { return nu * dt / (dx * dx); }
  double acceleration_to_lattice(double a) const { return a * dt * dt / dx; }
  double acceleration_to_si(double a_lat) const { return a_lat * dx / (dt * dt); }
  // A force per volume (Pa/m, e.g. a pressure gradient) and a surface tension (N/m).
  double force_density_to_lattice(double f) const { return f * dt * dt / (rho0 * dx); }
  double surface_tension_to_lattice(double sigma) const { return sigma * dt * dt / (rho0 * dx * dx * dx); }
  // Case files give angles in degrees; everything inside takes radians.
  static double degrees_to_radians(double degrees) { return degrees * M_PI / 180.0; }
  double density_to_si(double rho) const { return rho * rho0; }
  double pressure_to_si(double p_lat) const { return p_lat * rho0 * dx * dx / (dt * dt); }
  double mass_to_si(double m_lat) const { return m_lat * rho0 * dx * dx * dx; }
  double energy_to_si(double e_lat) const { return e_lat * rho0 * dx * dx * dx * dx * dx / (dt * dt); }
  // A force (N per lattice force unit rho0 dx^4 / dt^2) and a torque (one dx more); V: a scalar or
  // a vector type that scales by a double.
  template <class V>
  V force_to_si(const V& f_lat) const {
    return f_lat * (rho0 * std::pow(dx, 4) / (dt * dt));
  }
  template <class V>
  V torque_to_si(const V& t_lat) const {
    return force_to_si(t_lat) * dx;
  }
};

}  // namespace leap::lbm
