namo_add_test(search_test
  SOURCES grid_test.cpp components_test.cpp grid_search_test.cpp
  LIBS namo_search)
