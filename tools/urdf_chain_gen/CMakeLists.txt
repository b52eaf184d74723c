# urdf_chain_gen: URDF -> constexpr chains header for core/control.
add_executable(urdf_chain_gen main.cpp)
target_link_libraries(urdf_chain_gen PRIVATE namo_port_host namo_warnings namo_determinism)

# Rewrites the committed header from the committed URDF and chain list.
add_custom_target(regen_control_chains
  COMMAND urdf_chain_gen --urdf data/robots/jvrc1/jvrc1.urdf
          --chains tools/urdf_chain_gen/jvrc1_chains.txt
          --out core/control/generated/jvrc1_chains.hpp
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating core/control/generated/jvrc1_chains.hpp"
  VERBATIM)
