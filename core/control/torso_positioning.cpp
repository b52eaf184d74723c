#include "core/control/torso_positioning.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::control {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

bool validRegion(const GraspRegion& r) {
  return std::isfinite(r.xMin_m) && std::isfinite(r.xMax_m) && std::isfinite(r.yMin_m) &&
         std::isfinite(r.yMax_m) && r.xMin_m <= r.xMax_m && r.yMin_m <= r.yMax_m;
}

// Torso pose with heading yaw that maps the region centre onto the contact.
Pose2 poseForContact(const Vec2& contact, double yaw, const Vec2& centre) {
  const Pose2 rot{0.0, 0.0, yaw};
  const Vec2 offset = rot.rotate(centre);
  return {contact.x - offset.x, contact.y - offset.y, yaw};
}

}  // namespace

Status planSecondStep(const SecondStepInput& in, const TorsoPositioningSettings& settings, SecondStep& step) {
  const Pose2& T_world_torso = in.T_world_torso;
  if (!std::isfinite(T_world_torso.x) || !std::isfinite(T_world_torso.y) || !std::isfinite(T_world_torso.yaw) ||
      !geometry::isFinite(in.p_world_contact) || !geometry::isFinite(in.approachDir_world) ||
      !validRegion(settings.region) || !std::isfinite(settings.yawTolerance_rad)) {
    return Status::kInvalidArgument;
  }
  const double n = geometry::norm(in.approachDir_world);
  if (!(n > 1e-9)) return Status::kDegenerate;
  const double desiredYaw = common::datan2(in.approachDir_world.y, in.approachDir_world.x);
  const double yawError = common::wrapAngle(desiredYaw - T_world_torso.yaw);
  const double yaw = std::fabs(yawError) > settings.yawTolerance_rad ? desiredYaw : T_world_torso.yaw;
  step.T_world_final = poseForContact(in.p_world_contact, yaw, settings.region.centre());
  step.T_torso_step = T_world_torso.inverse().compose(step.T_world_final);
  return Status::kOk;
}

bool contactInRegion(const Pose2& T_world_torso, const Vec2& contact, const GraspRegion& region) {
  const Vec2 p = T_world_torso.inverse().apply(contact);
  return p.x >= region.xMin_m && p.x <= region.xMax_m && p.y >= region.yMin_m && p.y <= region.yMax_m;
}

}  // namespace namo::control
