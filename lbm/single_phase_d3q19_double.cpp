// Explicit instantiation of the D3Q19 double solvers (split per file for parallel builds).
#include "single_phase_impl.hpp"

namespace leap::lbm {
std::unique_ptr<SinglePhase> make_single_phase_d3q19_double(const SinglePhaseConfig& c) {
  return make_typed<D3Q19, double>(c);
}
}  // namespace leap::lbm
