# Perception figures: one tracker frame to world model, TRC parse speed.
namo_add_benchmark(perception_bench
  SOURCES perception_bench.cpp
  LIBS namo_perception namo_port_host)
