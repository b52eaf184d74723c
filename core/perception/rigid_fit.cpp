#include "core/perception/rigid_fit.hpp"

#include <Eigen/LU>
#include <Eigen/SVD>
#include <cmath>

namespace namo::perception {

namespace {
bool allFinite(const Eigen::Vector3d& v) {
  return std::isfinite(v.x()) && std::isfinite(v.y()) && std::isfinite(v.z());
}
}  // namespace

common::Status solveRigidFit(const RigidFitInput& input, const RigidFitSettings& settings, RigidFitResult& result) {
  using common::Status;
  result = RigidFitResult{};
  const Eigen::Vector3d* p_model = input.p_model;
  const Eigen::Vector3d* p_observed = input.p_observed;
  const std::size_t count = input.count;
  if (p_model == nullptr || p_observed == nullptr) return Status::kInvalidArgument;
  if (count < limits::kMinMarkersPerObject || count > limits::kMaxMarkersPerObject) {
    return Status::kInvalidArgument;
  }
  Eigen::Vector3d centroidModel = Eigen::Vector3d::Zero();
  Eigen::Vector3d centroidObserved = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    if (!allFinite(p_model[i]) || !allFinite(p_observed[i])) return Status::kInvalidArgument;
    centroidModel += p_model[i];
    centroidObserved += p_observed[i];
  }
  const double inv = 1.0 / static_cast<double>(count);
  centroidModel *= inv;
  centroidObserved *= inv;

  // Cross-covariance H = sum q_model q_observed^T of the centred points.
  Eigen::Matrix3d h = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    h += (p_model[i] - centroidModel) * (p_observed[i] - centroidObserved).transpose();
  }
  const Eigen::JacobiSVD<Eigen::Matrix3d> svd(h, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector3d sigma = svd.singularValues();
  if (!(sigma(0) > 0.0) || !(sigma(1) > settings.minSingularRatio * sigma(0))) return Status::kDegenerate;

  const Eigen::Matrix3d u = svd.matrixU();
  const Eigen::Matrix3d v = svd.matrixV();
  // R = V diag(1, 1, d) U^T with d = sign det(V U^T): the closest proper
  // rotation when the unconstrained optimum V U^T is a reflection (planar
  // marker sets, or noise on nearly planar ones).
  const double d = (v * u.transpose()).determinant() < 0.0 ? -1.0 : 1.0;
  Eigen::Matrix3d middle = Eigen::Matrix3d::Identity();
  middle(2, 2) = d;
  RigidFitResult out;
  out.T_observed_model.rotation = v * middle * u.transpose();
  out.T_observed_model.translation = centroidObserved - out.T_observed_model.rotation * centroidModel;
  out.reflectionFixed = d < 0.0;
  out.count = count;
  double sumSquared = 0.0;
  for (std::size_t i = 0; i < count; ++i) {
    sumSquared += (out.T_observed_model.apply(p_model[i]) - p_observed[i]).squaredNorm();
  }
  out.rmsResidual = std::sqrt(sumSquared * inv);
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < count; ++i) {
    const Eigen::Vector3d q = p_model[i] - centroidModel;
    inertia += q.squaredNorm() * Eigen::Matrix3d::Identity() - q * q.transpose();
  }
  // Non-collinear points (checked above) make J positive definite.
  const double det = inertia.determinant();
  const double traceInverse =
      det > 0.0 ? (inertia(1, 1) * inertia(2, 2) - inertia(1, 2) * inertia(2, 1) + inertia(0, 0) * inertia(2, 2) -
                   inertia(0, 2) * inertia(2, 0) + inertia(0, 0) * inertia(1, 1) - inertia(0, 1) * inertia(1, 0)) /
                      det
                : INFINITY;
  out.rotationSigma = settings.markerNoiseSigma * std::sqrt(traceInverse);
  result = out;
  if (!(out.rotationSigma <= settings.maxRotationSigma)) return Status::kDegenerate;
  if (!(out.rmsResidual <= settings.maxRmsResidual)) return Status::kOutOfRange;
  return Status::kOk;
}

}  // namespace namo::perception
