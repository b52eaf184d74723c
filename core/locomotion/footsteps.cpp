#include "core/locomotion/footsteps.hpp"

#include <cmath>

#include "core/common/dmath.hpp"

namespace namo::locomotion {

using common::Status;
using geometry::Pose2;
using geometry::Vec2;

namespace {

Pose2 footBeside(const Pose2& torso, Foot foot, double offset) {
  const double side = foot == Foot::kLeft ? offset : -offset;
  const Vec2 p = torso.apply({0.0, side});
  return {p.x, p.y, torso.yaw};
}

Foot other(Foot f) { return f == Foot::kLeft ? Foot::kRight : Foot::kLeft; }

bool finitePositive(double v) { return std::isfinite(v) && v > 0.0; }

}  // namespace

Status planFootsteps(const common::VectorBase<Pose2>& path, const FootstepSettings& s, WalkPlan* plan) {
  if (plan == nullptr) return Status::kInvalidArgument;
  plan->footsteps.clear();
  plan->phases.clear();
  plan->duration = 0.0;
  if (path.empty()) return Status::kInvalidArgument;
  if (!finitePositive(s.footOffset) || !finitePositive(s.singleSupport) ||
      !finitePositive(s.doubleSupport) || !std::isfinite(s.initialHold) || s.initialHold < 0.0 ||
      !std::isfinite(s.finalHold) || s.finalHold < 0.0) {
    return Status::kInvalidArgument;
  }
  for (const Pose2& p : path) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return Status::kInvalidArgument;
  }
  if (path.size() > limits::kMaxNavPathPoses) return Status::kCapacityExceeded;

  const std::size_t n = path.size();
  // Torso yaw unwrapped along the path so turns interpolate the short way.
  double yawPrev = path[0].yaw;

  Foot swing = Foot::kLeft;
  if (n > 1 && common::wrapAngle(path[1].yaw - path[0].yaw) < 0.0) swing = Foot::kRight;

  Footstep left{footBeside(path[0], Foot::kLeft, s.footOffset), Foot::kLeft, 0.0};
  Footstep right{footBeside(path[0], Foot::kRight, s.footOffset), Foot::kRight, 0.0};
  NAMO_TRY(plan->footsteps.pushBack(left));
  NAMO_TRY(plan->footsteps.pushBack(right));

  double t = s.initialHold;
  ZmpPhase first;
  first.zmp_world = (left.T_world_foot.position() + right.T_world_foot.position()) * 0.5;
  first.tHoldStart = 0.0;
  first.tHoldEnd = t;
  first.torsoYawStart = yawPrev;
  first.torsoYawEnd = yawPrev;
  NAMO_TRY(plan->phases.pushBack(first));

  Footstep stance = swing == Foot::kLeft ? right : left;
  // Swings 1..n-1 follow the path; swing n closes beside the last pose.
  for (std::size_t i = 1; i <= n; ++i) {
    const Pose2& target = path[i < n ? i : n - 1];
    const double yawNext = i < n ? yawPrev + common::wrapAngle(target.yaw - path[i - 1].yaw) : yawPrev;
    t += s.doubleSupport;
    ZmpPhase ph;
    ph.zmp_world = stance.T_world_foot.position();
    ph.tHoldStart = t;
    t += s.singleSupport;
    ph.tHoldEnd = t;
    ph.torsoYawStart = yawPrev;
    ph.torsoYawEnd = yawNext;
    NAMO_TRY(plan->phases.pushBack(ph));
    const Footstep landed{footBeside(target, swing, s.footOffset), swing, t};
    NAMO_TRY(plan->footsteps.pushBack(landed));
    stance = landed;
    swing = other(swing);
    yawPrev = yawNext;
  }
  // Back to double support between the last two feet.
  const std::size_t m = plan->footsteps.size();
  ZmpPhase last;
  last.zmp_world =
      (plan->footsteps[m - 1].T_world_foot.position() + plan->footsteps[m - 2].T_world_foot.position()) * 0.5;
  t += s.doubleSupport;
  last.tHoldStart = t;
  t += s.finalHold;
  last.tHoldEnd = t;
  last.torsoYawStart = yawPrev;
  last.torsoYawEnd = yawPrev;
  NAMO_TRY(plan->phases.pushBack(last));
  plan->duration = t;
  return Status::kOk;
}

namespace {

// Index of the last phase with tHoldStart <= t (0 if none).
std::size_t phaseAt(const WalkPlan& plan, double t) {
  std::size_t lo = 0;
  std::size_t hi = plan.phases.size();
  while (hi - lo > 1) {
    const std::size_t mid = lo + (hi - lo) / 2;
    if (plan.phases[mid].tHoldStart <= t) {
      lo = mid;
    } else {
      hi = mid;
    }
  }
  return lo;
}

}  // namespace

Vec2 zmpReferenceAt(const WalkPlan& plan, double t) {
  if (plan.phases.empty()) return {};
  const std::size_t i = phaseAt(plan, t);
  const ZmpPhase& ph = plan.phases[i];
  if (t <= ph.tHoldEnd || i + 1 == plan.phases.size()) return ph.zmp_world;
  const ZmpPhase& next = plan.phases[i + 1];
  const double a = (t - ph.tHoldEnd) / (next.tHoldStart - ph.tHoldEnd);
  return ph.zmp_world + (next.zmp_world - ph.zmp_world) * a;
}

double torsoYawAt(const WalkPlan& plan, double t) {
  if (plan.phases.empty()) return 0.0;
  const std::size_t i = phaseAt(plan, t);
  const ZmpPhase& ph = plan.phases[i];
  if (t <= ph.tHoldStart) return common::wrapAngle(ph.torsoYawStart);
  if (t >= ph.tHoldEnd) return common::wrapAngle(ph.torsoYawEnd);
  const double a = (t - ph.tHoldStart) / (ph.tHoldEnd - ph.tHoldStart);
  return common::wrapAngle(ph.torsoYawStart + (ph.torsoYawEnd - ph.torsoYawStart) * a);
}


void feetAt(const WalkPlan& plan, double t, const FootstepSettings& settings, FootState feet[2]) {
  for (int side = 0; side < 2; ++side) {
    const Foot foot = side == 0 ? Foot::kLeft : Foot::kRight;
    const Footstep* prev = nullptr;
    const Footstep* next = nullptr;
    for (const Footstep& f : plan.footsteps) {
      if (f.foot != foot) continue;
      if (f.tLand <= t) {
        prev = &f;
      } else {
        next = &f;
        break;
      }
    }
    if (prev == nullptr) continue;
    FootState& out = feet[side];
    out.T_world_foot = prev->T_world_foot;
    out.lift_m = 0.0;
    const double ss = settings.singleSupport;
    if (next == nullptr || !(ss > 0.0) || !(t > next->tLand - ss)) continue;
    double s = (t - (next->tLand - ss)) / ss;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    out.T_world_foot = geometry::lerp(prev->T_world_foot, next->T_world_foot, s);
    out.lift_m = settings.swingHeight * common::dsin(common::kPi * s);
  }
}

}  // namespace namo::locomotion
