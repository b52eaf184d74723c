namo_core_library(namo_geometry DEPS namo_common Eigen3::Eigen ccd)
