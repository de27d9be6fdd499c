#pragma once
// Interface diagnostics (DESIGN 2): per-phase volume, centroid and mean velocity, and the
// connected components of the air phase (phi < 1/2, face neighbours, across periodic faces):
// a cavity pinching off shows as a new component. Serial and in scan order, so the labels and
// every figure are independent of the thread count.
#include <array>
#include <vector>

#include "lbm/boundary.hpp"

namespace leap::freesurface {

struct PhaseStats {
  double volume = 0;                     // cells (sum of the phase fraction)
  std::array<double, 3> centroid{0, 0, 0};   // cell units, origin at the lower box corner
  std::array<double, 3> mean_velocity{0, 0, 0};  // lattice units
};

struct AirComponent {
  long cells = 0;
  std::array<double, 3> centroid{0, 0, 0};  // cell units, periodic images unwrapped then folded back
};

struct InterfaceDiagnostics {
  PhaseStats water, air;
  std::vector<AirComponent> air_components;  // largest first
};

// phi, ux, uy, uz on the interior cells, x fastest.
InterfaceDiagnostics diagnose_interface(int nx, int ny, int nz, const lbm::Faces& faces, const std::vector<double>& phi,
                                        const std::vector<double>& ux, const std::vector<double>& uy,
                                        const std::vector<double>& uz);

}  // namespace leap::freesurface
