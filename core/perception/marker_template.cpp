#include "core/perception/marker_template.hpp"

#include <cmath>

#include "core/perception/rigid_fit.hpp"

namespace namo::perception {

common::Status validateTemplate(const MarkerTemplate& tmpl, double minSeparation) {
  using common::Status;
  if (tmpl.count < limits::kMinMarkersPerObject || tmpl.count > limits::kMaxMarkersPerObject) {
    return Status::kInvalidArgument;
  }
  if (!std::isfinite(minSeparation) || minSeparation < 0.0) return Status::kInvalidArgument;
  for (std::size_t i = 0; i < tmpl.count; ++i) {
    const Eigen::Vector3d& p = tmpl.p_model[i];
    if (!std::isfinite(p.x()) || !std::isfinite(p.y()) || !std::isfinite(p.z())) return Status::kInvalidArgument;
    for (std::size_t j = 0; j < i; ++j) {
      if ((p - tmpl.p_model[j]).norm() < minSeparation) return Status::kDegenerate;
    }
  }
  // The template fitted onto itself: degenerate exactly when its markers
  // cannot fix a rotation (collinear or coincident).
  RigidFitSettings settings;
  settings.maxRmsResidual = 1.0;
  settings.maxRotationSigma = INFINITY;  // size is the user's business here
  RigidFitResult fit;
  return solveRigidFit(RigidFitInput{tmpl.p_model, tmpl.p_model, tmpl.count}, settings, fit);
}

}  // namespace namo::perception
