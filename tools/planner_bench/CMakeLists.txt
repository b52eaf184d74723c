# NAMO-PLAN benchmarks (Google Benchmark): the paper's Figures 1 and 4,
# clutter in one room, and building floors against area and movables.
namo_add_benchmark(planner_bench SOURCES planner_bench.cpp LIBS namo_planner namo_exec namo_building_gen namo_port_host)
