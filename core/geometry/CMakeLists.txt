namo_core_library(namo_geometry
  SOURCES predicates.cpp polygon.cpp hull.cpp minkowski.cpp intersect.cpp mesh.cpp
  DEPS namo_common Eigen3::Eigen ccd)
