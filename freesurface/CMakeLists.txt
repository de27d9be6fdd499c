# freesurface/: the conservative Allen-Cahn phase field (issue 3). Depends on lbm/ only.
add_library(leap_freesurface INTERFACE)
target_include_directories(leap_freesurface INTERFACE ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(leap_freesurface INTERFACE leap_lbm)
