# Physics speed: the MuJoCo plant's simulated seconds per wall second
# (host with MuJoCo only).
if(NAMO_HAVE_MUJOCO)
  namo_add_benchmark(physics_bench SOURCES physics_bench.cpp LIBS namo_mujoco namo_port_host namo_control)
endif()
