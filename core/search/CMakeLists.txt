namo_core_library(namo_search
  SOURCES grid.cpp components.cpp grid_search.cpp
  DEPS namo_geometry namo_common)
