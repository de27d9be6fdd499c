// Two-phase model on D3Q19 hydrodynamics in double (one file per instantiation for parallel builds).
#include "model_two_phase.hpp"

namespace leap::drivers {
std::unique_ptr<Model> make_two_phase_d3q19_double(const CaseSpec& c, const Conversion& v) {
  return std::make_unique<TwoPhaseModel<lbm::D3Q15, lbm::D3Q19, double>>(c, v);
}
}  // namespace leap::drivers
