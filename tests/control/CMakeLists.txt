# Portable control tests (also run on aarch64 under qemu; each is small).
namo_add_test(control_test
  SOURCES kinematics_test.cpp ik_test.cpp spline_test.cpp compliance_test.cpp
          grasp_test.cpp torso_positioning_test.cpp fixed_hands_test.cpp
          determinism_test.cpp
  LIBS namo_control)

if(NAMO_TARGET STREQUAL "host")
  # FK / Jacobian against Orocos KDL (chains built from urdfdom's parse of the
  # same URDF), 10,000 configurations per chain.
  find_package(orocos_kdl REQUIRED)
  find_package(urdfdom REQUIRED)
  namo_add_test(control_kdl_compare_test HOST_ONLY
    SOURCES kdl_compare_test.cpp
    LIBS namo_control ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)
  target_include_directories(control_kdl_compare_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  # The full IK acceptance run: 10,000 targets per chain and mode.
  namo_add_test(control_ik_full_test HOST_ONLY SOURCES ik_full_test.cpp LIBS namo_control)
  # The committed generated header must equal what the generator writes now.
  add_test(NAME control_generated_chains_current
    COMMAND urdf_chain_gen --check --urdf data/robots/jvrc1/jvrc1.urdf
            --chains tools/urdf_chain_gen/jvrc1_chains.txt
            --out core/control/generated/jvrc1_chains.hpp
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(control_generated_chains_current PROPERTIES LABELS "host")
endif()
