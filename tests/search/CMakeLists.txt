namo_add_test(search_test
  SOURCES convex_test.cpp grid_test.cpp components_test.cpp grid_search_test.cpp
  LIBS namo_search)
