#include "single_phase.hpp"

#include <stdexcept>

namespace leap::lbm {

std::unique_ptr<SinglePhase> make_single_phase_d3q19_double(const SinglePhaseConfig&);
std::unique_ptr<SinglePhase> make_single_phase_d3q19_float(const SinglePhaseConfig&);
std::unique_ptr<SinglePhase> make_single_phase_d3q27_double(const SinglePhaseConfig&);
std::unique_ptr<SinglePhase> make_single_phase_d3q27_float(const SinglePhaseConfig&);

void FlowField::resize(int x, int y, int z) {
  nx = x;
  ny = y;
  nz = z;
  const std::size_t n = std::size_t(x) * std::size_t(y) * std::size_t(z);
  rho.assign(n, 1.0);
  ux.assign(n, 0.0);
  uy.assign(n, 0.0);
  uz.assign(n, 0.0);
  p.assign(n, 0.0);
}

std::unique_ptr<SinglePhase> make_single_phase(const SinglePhaseConfig& c) {
  const bool dbl = c.precision == Precision::float64;
  if (c.lattice == LatticeKind::d3q19)
    return dbl ? make_single_phase_d3q19_double(c) : make_single_phase_d3q19_float(c);
  return dbl ? make_single_phase_d3q27_double(c) : make_single_phase_d3q27_float(c);
}

}  // namespace leap::lbm
