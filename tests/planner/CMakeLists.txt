namo_add_test(planner_test
  SOURCES namo_planner_test.cpp heuristic_test.cpp manip_search_test.cpp
  LIBS namo_planner)
# Scene files and golden plans from disk: host only (nlohmann, files).
namo_add_test(planner_suite_test HOST_ONLY
  SOURCES suite_test.cpp
  LIBS namo_planner namo_port_host)
