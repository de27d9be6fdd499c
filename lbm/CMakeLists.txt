# lbm/: lattices, collision, in-place streaming, boundaries. Knows nothing about bodies or cases.
add_library(leap_lbm
  boundary.cpp
  single_phase.cpp
  single_phase_d3q19_double.cpp
  single_phase_d3q19_float.cpp
  single_phase_d3q27_double.cpp
  single_phase_d3q27_float.cpp)
target_include_directories(leap_lbm PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(leap_lbm PUBLIC OpenMP::OpenMP_CXX)
