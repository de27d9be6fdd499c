// Two-phase model with the D3Q27 phase field (the [interface] lattice option) on D3Q27
// hydrodynamics in double (one file per instantiation for parallel builds).
#include "model_two_phase.hpp"

namespace leap::drivers {
std::unique_ptr<Model> make_two_phase_q27_d3q27_double(const CaseSpec& c, const Conversion& v) {
  return std::make_unique<TwoPhaseModel<lbm::D3Q27, lbm::D3Q27, double>>(c, v);
}
}  // namespace leap::drivers
