# freesurface/: the conservative Allen-Cahn phase field (issue 3). Depends on lbm/ only.
add_library(leap_freesurface INTERFACE)
target_link_libraries(leap_freesurface INTERFACE leap_lbm)
