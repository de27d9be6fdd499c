# drivers/: case files, units, the time loop, output and benchmarks; the `leap` executable.
add_library(leap_drivers
  bench.cpp
  case_spec.cpp
  diagnostics.cpp
  mesh_info.cpp
  model.cpp
  model_two_phase_d3q19_double.cpp
  model_two_phase_d3q19_float.cpp
  model_two_phase_d3q27_double.cpp
  model_two_phase_d3q27_float.cpp
  model_two_phase_q27_d3q27_double.cpp
  output.cpp
  run.cpp
  toml_reader.cpp
  units.cpp)
target_include_directories(leap_drivers PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(leap_drivers PUBLIC leap_lbm leap_freesurface leap_body tomlplusplus::tomlplusplus
  fmt::fmt HDF5::HDF5 OpenMP::OpenMP_CXX)
target_compile_definitions(leap_drivers PRIVATE LEAP_ARCH_FLAGS="${LEAP_ARCH_FLAGS}")

add_executable(leap main.cpp)
target_link_libraries(leap PRIVATE leap_drivers CLI11::CLI11)
set_target_properties(leap PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
