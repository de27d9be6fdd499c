# body/: shapes, meshes, kinematics and rigid-body dynamics (issues 4-5). Depends on lbm/ only.
add_library(leap_body STATIC immersed_body.cpp mesh.cpp rigid_body.cpp shapes.cpp)
target_include_directories(leap_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leap_body PUBLIC leap_lbm Eigen3::Eigen assimp::assimp SUNDIALS::cvode_shared)
