# The simulated plants on their own (sim_host/plant: the kinematic plant and
# the simulated tracker), without the executive; portable like them.
namo_add_test(plant_test SOURCES kinematic_plant_test.cpp sim_tracker_test.cpp LIBS namo_sim_plant)
