# mesh_prep: voxel reduction of object meshes (host tool).
add_library(namo_mesh_prep_lib STATIC voxel_reduce.cpp)
target_include_directories(namo_mesh_prep_lib PUBLIC ${PROJECT_SOURCE_DIR})
target_link_libraries(namo_mesh_prep_lib PUBLIC namo_port_host PRIVATE namo_warnings namo_determinism)

add_executable(namo_mesh_prep main.cpp)
target_link_libraries(namo_mesh_prep PRIVATE namo_mesh_prep_lib CLI11::CLI11 namo_warnings
                      namo_determinism)
