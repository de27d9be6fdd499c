# body/: shapes, meshes, kinematics, rigid-body dynamics and the body-fluid coupling. Depends on lbm/ only.
add_library(leap_body STATIC coupling.cpp dolphin.cpp immersed_body.cpp mesh.cpp mesh_readers.cpp midline.cpp rigid_body.cpp shapes.cpp eel.cpp schedule.cpp swimmer.cpp)
target_include_directories(leap_body PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(leap_body PUBLIC leap_lbm_base Eigen3::Eigen assimp::assimp SUNDIALS::cvode_shared)
