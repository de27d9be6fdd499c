#include "boundary.hpp"

namespace leap::lbm {

const char* face_name(int face) {
  static const char* names[6] = {"x_min", "x_max", "y_min", "y_max", "z_min", "z_max"};
  return names[face];
}

std::string face_type_name(FaceType t) {
  switch (t) {
    case FaceType::periodic: return "periodic";
    case FaceType::no_slip: return "no_slip";
    case FaceType::free_slip: return "free_slip";
    case FaceType::moving_wall: return "moving_wall";
    case FaceType::outflow: return "outflow";
  }
  return "?";
}

}  // namespace leap::lbm
