# furniture_gen: furniture meshes (parts as boxes) for mesh scenes (host tool).
add_executable(namo_furniture_gen main.cpp)
target_link_libraries(namo_furniture_gen PRIVATE namo_port_host CLI11::CLI11 namo_warnings namo_determinism)
