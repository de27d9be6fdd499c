# freesurface/: the conservative Allen-Cahn phase field, the water/air coupling and the interface
# diagnostics. Depends on lbm/ only.
add_library(leap_freesurface interface_diagnostics.cpp)
target_include_directories(leap_freesurface PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(leap_freesurface PUBLIC leap_lbm)
