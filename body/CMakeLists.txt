# body/: shapes, meshes, kinematics and rigid-body dynamics (issue 4). Depends on lbm/ only.
add_library(leap_body INTERFACE)
target_link_libraries(leap_body INTERFACE leap_lbm Eigen3::Eigen assimp::assimp SUNDIALS::cvode_shared)
