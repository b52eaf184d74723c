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

namespace {

Status checkInput(const common::VectorBase<Pose2>& path, const FootstepSettings& s) {
  if (path.empty()) return Status::kInvalidArgument;
  if (!finitePositive(s.footOffset) || !finitePositive(s.singleSupport) ||
      !finitePositive(s.doubleSupport) || !std::isfinite(s.initialHold) || s.initialHold < 0.0 ||
      !std::isfinite(s.finalHold) || s.finalHold < 0.0 || !std::isfinite(s.zmpInward) || s.zmpInward < 0.0 ||
      s.zmpInward >= s.footOffset || !std::isfinite(s.zmpForward)) {
    return Status::kInvalidArgument;
  }
  for (const Pose2& p : path) {
    if (!std::isfinite(p.x) || !std::isfinite(p.y) || !std::isfinite(p.yaw)) return Status::kInvalidArgument;
  }
  if (path.size() > limits::kMaxNavPathPoses) return Status::kCapacityExceeded;
  return Status::kOk;
}

ZmpPhase phaseAtZmp(const Vec2& zmp, double tStart, double tEnd, double yawStart, double yawEnd) {
  ZmpPhase ph;
  ph.zmp_world = zmp;
  ph.tHoldStart = tStart;
  ph.tHoldEnd = tEnd;
  ph.torsoYawStart = yawStart;
  ph.torsoYawEnd = yawEnd;
  return ph;
}

// Swings 1..n-1 follow the path; swing n closes beside the last pose.
// t: the time the swings start, then the time the last one lands.
Status planSwings(const common::VectorBase<Pose2>& path, const FootstepSettings& s, Foot swing, Footstep stance,
                  WalkPlan* out, double* t, double* yaw) {
  const std::size_t n = path.size();
  for (std::size_t i = 1; i <= n; ++i) {
    const Pose2& target = path[i < n ? i : n - 1];
    const double yawNext = i < n ? *yaw + common::wrapAngle(target.yaw - path[i - 1].yaw) : *yaw;
    *t += s.doubleSupport;
    const Vec2 zmp =
        stance.T_world_foot.apply({s.zmpForward, stance.foot == Foot::kLeft ? -s.zmpInward : s.zmpInward});
    NAMO_TRY(out->phases.pushBack(phaseAtZmp(zmp, *t, *t + s.singleSupport, *yaw, yawNext)));
    *t += s.singleSupport;
    stance = Footstep{footBeside(target, swing, s.footOffset), swing, *t};
    NAMO_TRY(out->footsteps.pushBack(stance));
    swing = other(swing);
    *yaw = yawNext;
  }
  return Status::kOk;
}

Status planFrom(const common::VectorBase<Pose2>& path, const Pose2* startFeet, const Foot* firstSwing,
                const FootstepSettings& s, WalkPlan* plan) {
  if (plan == nullptr) return Status::kInvalidArgument;
  plan->footsteps.clear();
  plan->phases.clear();
  plan->duration = 0.0;
  NAMO_TRY(checkInput(path, s));
  const std::size_t n = path.size();
  // Torso yaw unwrapped along the path so turns interpolate the short way.
  double yaw = path[0].yaw;
  Foot swing = Foot::kLeft;
  if (n > 1 && common::wrapAngle(path[1].yaw - path[0].yaw) < 0.0) swing = Foot::kRight;
  if (firstSwing != nullptr) swing = *firstSwing;
  const Footstep left{startFeet != nullptr ? startFeet[0] : footBeside(path[0], Foot::kLeft, s.footOffset), Foot::kLeft,
                      0.0};
  const Footstep right{startFeet != nullptr ? startFeet[1] : footBeside(path[0], Foot::kRight, s.footOffset),
                       Foot::kRight, 0.0};
  NAMO_TRY(plan->footsteps.pushBack(left));
  NAMO_TRY(plan->footsteps.pushBack(right));
  double t = s.initialHold;
  const Vec2 ahead{s.zmpForward, 0.0};
  const Vec2 mid = (left.T_world_foot.apply(ahead) + right.T_world_foot.apply(ahead)) * 0.5;
  NAMO_TRY(plan->phases.pushBack(phaseAtZmp(mid, 0.0, t, yaw, yaw)));
  NAMO_TRY(planSwings(path, s, swing, swing == Foot::kLeft ? right : left, plan, &t, &yaw));
  // Back to double support between the last two feet.
  const std::size_t m = plan->footsteps.size();
  const Vec2 end =
      (plan->footsteps[m - 1].T_world_foot.apply(ahead) + plan->footsteps[m - 2].T_world_foot.apply(ahead)) * 0.5;
  NAMO_TRY(plan->phases.pushBack(phaseAtZmp(end, t + s.doubleSupport, t + s.doubleSupport + s.finalHold, yaw, yaw)));
  plan->duration = t + s.doubleSupport + s.finalHold;
  return Status::kOk;
}

}  // namespace

Status planFootsteps(const common::VectorBase<Pose2>& path, const FootstepSettings& s, WalkPlan* walk) {
  return planFrom(path, nullptr, nullptr, s, walk);
}

namespace {

Status planFromFeet(const common::VectorBase<Pose2>& path, const Pose2 (&startFeet)[2], const Foot* firstSwing,
                    const FootstepSettings& s, WalkPlan* walk) {
  for (const Pose2& f : startFeet) {
    if (!std::isfinite(f.x) || !std::isfinite(f.y) || !std::isfinite(f.yaw)) return Status::kInvalidArgument;
  }
  return planFrom(path, startFeet, firstSwing, s, walk);
}

}  // namespace

Status planFootsteps(const common::VectorBase<Pose2>& path, const Pose2 (&startFeet)[2], const FootstepSettings& s,
                     WalkPlan* walk) {
  return planFromFeet(path, startFeet, nullptr, s, walk);
}

Status planFootsteps(const common::VectorBase<Pose2>& path, const Pose2 (&startFeet)[2], Foot firstSwing,
                     const FootstepSettings& s, WalkPlan* walk) {
  if (firstSwing != Foot::kLeft && firstSwing != Foot::kRight) return Status::kInvalidArgument;
  return planFromFeet(path, startFeet, &firstSwing, s, walk);
}

Status stopWalk(double t, bool noNewSwing, const FootstepSettings& s, WalkPlan* plan) {
  if (plan == nullptr || plan->footsteps.size() < 2 || plan->phases.size() + 1 < plan->footsteps.size()) {
    return Status::kInvalidArgument;
  }
  const std::size_t n = plan->footsteps.size();
  // Footstep k >= 2 swings during phases[k - 1]'s hold and lands at its end.
  std::size_t k = 2;
  while (k < n && plan->footsteps[k].tLand <= t) ++k;
  const bool swinging = k < n && t > plan->phases[k - 1].tHoldStart;
  const std::size_t last = noNewSwing && !swinging ? k - 1 : k;
  if (last + 1 >= n) return Status::kOk;  // the walk ends with that footstep anyway
  const ZmpPhase before = plan->phases[last - 1];
  const Vec2 ahead{s.zmpForward, 0.0};
  const Vec2 end = (plan->footsteps[last].T_world_foot.apply(ahead) +
                    plan->footsteps[last - 1].T_world_foot.apply(ahead)) * 0.5;
  NAMO_TRY(plan->footsteps.resize(last + 1));
  NAMO_TRY(plan->phases.resize(last));
  const double t0 = before.tHoldEnd + s.doubleSupport;
  NAMO_TRY(plan->phases.pushBack(phaseAtZmp(end, t0, t0 + s.finalHold, before.torsoYawEnd, before.torsoYawEnd)));
  plan->duration = t0 + s.finalHold;
  return Status::kOk;
}

Status shiftWalk(double t, const Vec2& offset, const FootstepSettings& s, WalkPlan* plan) {
  if (plan == nullptr || plan->footsteps.size() < 2 || plan->phases.size() != plan->footsteps.size() ||
      !geometry::isFinite(offset)) {
    return Status::kInvalidArgument;
  }
  const std::size_t n = plan->footsteps.size();
  // Footstep k >= 2 swings during phases[k - 1]'s hold; phases[k] holds the
  // ZMP on it (k >= 2), the last phase between the last two feet.
  std::size_t k = 2;
  while (k < n && plan->footsteps[k].tLand <= t) ++k;
  if (k < n && t > plan->phases[k - 1].tHoldStart) ++k;  // swinging: it lands where it was going
  if (k >= n) return Status::kOk;
  for (std::size_t j = k; j < n; ++j) {
    plan->footsteps[j].T_world_foot.x += offset.x;
    plan->footsteps[j].T_world_foot.y += offset.y;
  }
  for (std::size_t j = k; j + 1 < n; ++j) plan->phases[j].zmp_world = plan->phases[j].zmp_world + offset;
  const Vec2 ahead{s.zmpForward, 0.0};
  plan->phases[n - 1].zmp_world =
      (plan->footsteps[n - 1].T_world_foot.apply(ahead) + plan->footsteps[n - 2].T_world_foot.apply(ahead)) * 0.5;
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


void footPhasesAt(const WalkPlan& plan, double t, const FootstepSettings& settings, FootPhase phases[2]) {
  for (int side = 0; side < 2; ++side) {
    const Foot foot = side == 0 ? Foot::kLeft : Foot::kRight;
    FootPhase& ph = phases[side];
    ph = FootPhase{};
    bool haveNext = false;
    for (std::size_t i = 0; i < plan.footsteps.size(); ++i) {
      const Footstep& f = plan.footsteps[i];
      if (f.foot != foot) continue;
      if (f.tLand <= t) {
        ph.landed = true;
        ph.on = i;
      } else {
        ph.to = i;
        haveNext = true;
        break;
      }
    }
    const double ss = settings.singleSupport;
    if (!ph.landed || !haveNext || !(ss > 0.0) || !(t > plan.footsteps[ph.to].tLand - ss)) continue;
    double s = (t - (plan.footsteps[ph.to].tLand - ss)) / ss;
    s = s < 0.0 ? 0.0 : (s > 1.0 ? 1.0 : s);
    ph.swinging = true;
    ph.s = s;
    ph.lift_m = settings.swingHeight * common::dsin(common::kPi * s);
  }
}

void feetAt(const WalkPlan& plan, double t, const FootstepSettings& settings, FootState feet[2]) {
  FootPhase phases[2];
  footPhasesAt(plan, t, settings, phases);
  for (int side = 0; side < 2; ++side) {
    const FootPhase& ph = phases[side];
    if (!ph.landed) continue;
    const Pose2& on = plan.footsteps[ph.on].T_world_foot;
    feet[side].T_world_foot = ph.swinging ? geometry::lerp(on, plan.footsteps[ph.to].T_world_foot, ph.s) : on;
    feet[side].lift_m = ph.lift_m;
  }
}

}  // namespace namo::locomotion
