# Portable control tests (also run on aarch64 under qemu; each is small).
namo_add_test(control_test
  SOURCES kinematics_test.cpp ik_test.cpp compliance_test.cpp
          grasp_test.cpp torso_positioning_test.cpp fixed_hands_test.cpp
          determinism_test.cpp robot_model_test.cpp leg_ik_test.cpp
          whole_body_test.cpp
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
  # The whole-robot model against urdfdom's parse and KDL (every joint and
  # link, every link's pose and the COM on 1,000 postures).
  namo_add_test(control_model_urdf_compare_test HOST_ONLY
    SOURCES model_urdf_compare_test.cpp
    LIBS namo_control ${orocos_kdl_LIBRARIES} urdfdom::urdfdom_model)
  target_include_directories(control_model_urdf_compare_test SYSTEM PRIVATE ${orocos_kdl_INCLUDE_DIRS})
  # The full IK acceptance run: 10,000 targets per chain and mode.
  namo_add_test(control_ik_full_test HOST_ONLY SOURCES ik_full_test.cpp LIBS namo_control)
  # The committed generated headers must equal what the generator writes now
  # (arguments from tools/urdf_chain_gen/CMakeLists.txt, as regen uses them).
  add_test(NAME control_generated_chains_current
    COMMAND urdf_chain_gen --check ${NAMO_CONTROL_CHAINS_ARGS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  add_test(NAME control_generated_model_current
    COMMAND urdf_chain_gen --check ${NAMO_CONTROL_MODEL_ARGS}
    WORKING_DIRECTORY ${PROJECT_SOURCE_DIR})
  set_tests_properties(control_generated_chains_current control_generated_model_current PROPERTIES LABELS "host")
endif()
