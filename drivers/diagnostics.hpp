#pragma once
// Global diagnostics of a flow field: reductions in a fixed order (per z-plane partial sums,
// then planes in sequence), so they are bitwise independent of the thread count and become
// block reductions unchanged under MPI.
#include <array>
#include <cstddef>
#include <vector>

#include "freesurface/interface_diagnostics.hpp"
#include "lbm/single_phase.hpp"
#include "units.hpp"

namespace leap::drivers {

struct Diagnostics {
  double mass = 0;                 // kg
  double kinetic_energy = 0;       // J
  double max_speed = 0;            // m/s
  double max_lattice_velocity = 0;
  std::array<double, 3> mean_velocity{0, 0, 0};  // m/s, volume average
  double phase_volume = 0;          // m^3 of water, sum phi dx^3 (two-phase)
  double phi_min = 0, phi_max = 0;  // two-phase
  std::array<double, 3> water_centroid{0, 0, 0}, water_velocity{0, 0, 0};  // m, m/s (two-phase)
  std::vector<freesurface::AirComponent> air_components;                    // two-phase, cell units
  bool finite = true;
  std::array<int, 3> worst_cell{0, 0, 0};  // cell of max speed, or first non-finite value
};

// faces: the case's boundary types (periodic faces join air components across the box).
Diagnostics diagnose(const lbm::FlowField& f, const Units& u, const lbm::Faces& faces);

}  // namespace leap::drivers
