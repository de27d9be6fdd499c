// The names that case files, logs and summaries use for the lattice, collision and precision choices.
#include <stdexcept>
#include <string>

#include "single_phase.hpp"

namespace leap::lbm {

std::string lattice_name(LatticeKind k) { return k == LatticeKind::d3q19 ? "D3Q19" : "D3Q27"; }

std::string collision_name(CollisionKind k) {
  switch (k) {
    case CollisionKind::bgk: return "bgk";
    case CollisionKind::trt: return "trt";
    case CollisionKind::central_moment: return "central_moment";
  }
  throw std::logic_error("unknown collision kind");
}

std::string precision_name(Precision p) { return p == Precision::float64 ? "double" : "float"; }

}  // namespace leap::lbm
