# The MuJoCo plant on its own (sim_host/mujoco), host only: built when the
# host build has MuJoCo (NAMO_HAVE_MUJOCO).
if(NAMO_HAVE_MUJOCO)
  namo_add_test(mujoco_plant_test HOST_ONLY SOURCES mujoco_plant_test.cpp LIBS namo_mujoco namo_sim)
endif()
