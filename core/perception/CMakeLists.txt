namo_core_library(namo_perception
  SOURCES rigid_fit.cpp marker_template.cpp marker_labeler.cpp world_model.cpp
  DEPS namo_common namo_geometry Eigen3::Eigen)
