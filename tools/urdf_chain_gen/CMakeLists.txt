# urdf_chain_gen: URDF -> constexpr chains and whole-robot model headers for core/control.
add_executable(urdf_chain_gen main.cpp)
target_link_libraries(urdf_chain_gen PRIVATE namo_port_host namo_warnings namo_determinism)

# The committed generated headers and the arguments that write them; the
# staleness tests (tests/control) run the same commands with --check.
set(NAMO_CONTROL_CHAINS_ARGS
  --urdf data/robots/jvrc1/jvrc1.urdf
  --chains tools/urdf_chain_gen/jvrc1_chains.txt
  --out core/control/generated/jvrc1_chains.hpp
  CACHE INTERNAL "urdf_chain_gen arguments for jvrc1_chains.hpp")
set(NAMO_CONTROL_MODEL_ARGS
  --urdf data/robots/jvrc1/jvrc1.urdf --model kJvrc1
  --sole-left L_ANKLE_P_S=data/robots/jvrc1/meshes/L_ANKLE_P_S.obj
  --sole-right R_ANKLE_P_S=data/robots/jvrc1/meshes/R_ANKLE_P_S.obj
  --model-out core/control/generated/jvrc1_model.hpp
  CACHE INTERNAL "urdf_chain_gen arguments for jvrc1_model.hpp")

# Rewrites the committed headers from the committed URDF, chain list and meshes.
add_custom_target(regen_control_chains
  COMMAND urdf_chain_gen ${NAMO_CONTROL_CHAINS_ARGS}
  COMMAND urdf_chain_gen ${NAMO_CONTROL_MODEL_ARGS}
  WORKING_DIRECTORY ${PROJECT_SOURCE_DIR}
  COMMENT "Regenerating core/control/generated/jvrc1_chains.hpp and jvrc1_model.hpp"
  VERBATIM)
