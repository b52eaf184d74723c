namo_add_test(planner_test
  SOURCES namo_planner_test.cpp heuristic_test.cpp manip_search_test.cpp
  LIBS namo_planner)
