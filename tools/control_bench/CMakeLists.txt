# Control benchmarks: IK solve times and one fixed-hand walking tick.
namo_add_benchmark(control_bench SOURCES control_bench.cpp LIBS namo_control)
