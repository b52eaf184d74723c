namo_core_library(namo_common
  SOURCES status.cpp assert.cpp dmath.cpp)
