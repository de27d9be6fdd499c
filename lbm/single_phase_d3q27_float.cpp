// Explicit instantiation of the D3Q27 float solvers (split per file for parallel builds).
#include "single_phase_impl.hpp"

namespace leap::lbm {
std::unique_ptr<SinglePhase> make_single_phase_d3q27_float(const SinglePhaseConfig& c) {
  return make_typed<D3Q27, float>(c);
}
}  // namespace leap::lbm
