# NAMO-PLAN benchmarks (Google Benchmark): the paper's Figures 1 and 4,
# growth with the number of objects and with the grid size.
namo_add_benchmark(planner_bench SOURCES planner_bench.cpp LIBS namo_planner)
