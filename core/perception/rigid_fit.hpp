// Least-squares rigid transform between two marker sets (Kabsch/Umeyama
// without scale, with the reflection fix), fixed-size Eigen, no heap.
#pragma once

#include <Eigen/Core>
#include <cstddef>

#include "core/common/limits.hpp"
#include "core/common/status.hpp"

namespace namo::perception {

// A rigid transform T_A_B: p_A = rotation * p_B + translation. Rotation is
// proper (det +1); translation [m].
struct RigidTransform3 {
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();

  [[nodiscard]] Eigen::Vector3d apply(const Eigen::Vector3d& p_B) const { return rotation * p_B + translation; }
  // T_A_C = T_A_B * T_B_C
  [[nodiscard]] RigidTransform3 compose(const RigidTransform3& T_B_C) const {
    RigidTransform3 out;
    out.rotation = rotation * T_B_C.rotation;
    out.translation = rotation * T_B_C.translation + translation;
    return out;
  }
  // T_B_A
  [[nodiscard]] RigidTransform3 inverse() const {
    RigidTransform3 out;
    out.rotation = rotation.transpose();
    out.translation = -(out.rotation * translation);
    return out;
  }
};

struct RigidFitSettings {
  // A fit whose RMS residual exceeds this is rejected [m]. Tracker noise is
  // about 1 mm per axis; rigid objects with well-placed markers fit within
  // 2 mm, so 5 mm rejects wrong labels without rejecting good frames.
  double maxRmsResidual = 0.005;
  // The model points must span a plane: the second singular value of the
  // cross-covariance must exceed this fraction of the first, else the
  // rotation about their line is unobservable (kDegenerate).
  double minSingularRatio = 1e-6;
  // Geometry gate: with isotropic noise markerNoiseSigma [m] per axis the
  // first-order rotation error is sigma * sqrt(trace(J^-1)), J the inertia
  // sum(|q|^2 I - q q^T) of the centred model points. Fits whose predicted
  // 1-sigma rotation error exceeds maxRotationSigma [rad] are rejected
  // (kDegenerate): three markers a few cm apart give no usable heading.
  double markerNoiseSigma = 0.001;
  double maxRotationSigma = 0.02;
};

// The point pairs to fit: p_model[i] onto p_observed[i] for i < count
// (arrays owned by the caller).
struct RigidFitInput {
  const Eigen::Vector3d* p_model = nullptr;     // [m], model frame
  const Eigen::Vector3d* p_observed = nullptr;  // [m], observed frame
  std::size_t count = 0;                        // 3 .. kMaxMarkersPerObject
};

struct RigidFitResult {
  RigidTransform3 T_observed_model;  // maps model-frame points onto the observed ones
  double rmsResidual = 0.0;          // [m] sqrt(mean |T p_model - p_observed|^2)
  std::size_t count = 0;             // point pairs used
  bool reflectionFixed = false;      // the unconstrained optimum was a reflection
  double rotationSigma = 0.0;        // [rad] predicted 1-sigma rotation error (see settings)
};

// Fits T_observed_model minimising sum |T p_model[i] - p_observed[i]|^2.
// Returns kInvalidArgument for a count outside 3 .. kMaxMarkersPerObject,
// missing arrays or non-finite points, kDegenerate for collinear or
// coincident model points or weak geometry (rotationSigma above the limit;
// result then holds the fit), kOutOfRange when the residual exceeds the
// threshold; in the last case result still holds the fit, for diagnostics.
// No workspace: the solver needs only fixed 3x3 matrices on the stack.
[[nodiscard]] common::Status solveRigidFit(const RigidFitInput& input, const RigidFitSettings& settings,
                                           RigidFitResult& result);

}  // namespace namo::perception
