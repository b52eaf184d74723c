// Footsteps and the ZMP reference of a walk along a torso path (paper 6.1).
//
// Feet: for each torso pose P_i of the path (i >= 1) the next foot, left and
// right alternating, is placed footOffset (0.09 m) to its side of P_i,
// orthogonal to P_i's heading, with P_i's yaw. The walk starts in double
// support with both feet beside P_0 and ends with a closing step that puts
// the other foot beside the last pose. The first swing foot is the left one
// unless the first motion turns clockwise (then the right one leads, which
// opens the turn rather than crossing the legs).
//
// Timing and ZMP reference r(t), world frame [m], t [s] from the walk start:
//   hold the midpoint of the initial feet for initialHold, then for each
//   swing: a linear double-support transition of doubleSupport to the
//   stance foot (zmpInward inside its centre), held for singleSupport while
//   the other foot swings and lands; after the closing step a transition to the midpoint of the final
//   feet, held for finalHold.
// The torso yaw turns linearly from P_{i-1}'s to P_i's yaw during the
// single support of the swing that places P_i's foot.
#pragma once

#include <cstddef>
#include <cstdint>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/status.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::locomotion {

enum class Foot : std::uint8_t { kLeft = 0, kRight = 1 };

struct Footstep {
  geometry::Pose2 T_world_foot;  // sole centre, heading
  Foot foot = Foot::kLeft;
  double tLand = 0.0;  // [s] when it touches down (0 for the initial feet)
};

// A ZMP support phase: hold `zmp_world` over [tHoldStart, tHoldEnd], then
// move linearly to the next phase's point by its tHoldStart.
struct ZmpPhase {
  geometry::Vec2 zmp_world;
  double tHoldStart = 0.0;  // [s]
  double tHoldEnd = 0.0;    // [s]
  double torsoYawStart = 0.0;  // [rad] torso yaw at tHoldStart (unwrapped)
  double torsoYawEnd = 0.0;    // [rad] at tHoldEnd
};

struct FootstepSettings {
  double footOffset = 0.09;     // [m] sole centre from the torso path
  double singleSupport = 0.7;   // [s]
  double doubleSupport = 0.1;   // [s] linear ZMP transition
  double initialHold = 1.6;     // [s] standing before the first transition (one preview
                                // horizon: the first step enters the preview gently)
  double finalHold = 1.6;       // [s] standing at the end (the preview horizon)
  double swingHeight = 0.05;    // [m] highest lift of a swinging sole
  // [m] the single-support ZMP sits this far inside the stance sole centre,
  // towards the other foot: less lateral COM sway (BaselineWalkingController
  // walks JVRC-1 with 0.02 m). 0 keeps it at the centre.
  double zmpInward = 0.0;
  // [m] the ZMP (standing and single support) this far ahead of the sole
  // frames: JVRC-1's sole frame is under the ankle, 6 cm from the heel and
  // 14 cm from the toe. 0 keeps it under the ankles.
  double zmpForward = 0.0;
};

struct WalkPlan {
  common::FixedVector<Footstep, limits::kMaxFootsteps> footsteps;  // [0], [1]: initial feet
  common::FixedVector<ZmpPhase, limits::kMaxFootsteps + 1> phases;
  double duration = 0.0;  // [s] end of the final hold
};

// kInvalidArgument (empty path, non-finite poses or settings),
// kCapacityExceeded (more poses than kMaxNavPathPoses allows).
[[nodiscard]] common::Status planFootsteps(const common::VectorBase<geometry::Pose2>& torsoPath_world,
                                           const FootstepSettings& settings, WalkPlan* plan);
// The same from where the feet stand now (startFeet_world: [0] left, [1]
// right) instead of beside the path's first pose.
[[nodiscard]] common::Status planFootsteps(const common::VectorBase<geometry::Pose2>& torsoPath_world,
                                           const geometry::Pose2 (&startFeet_world)[2],
                                           const FootstepSettings& settings, WalkPlan* plan);
// The same with the first swing foot given: the first single support shifts
// the COM onto the other one (a walk starting next to an obstacle swings the
// foot on its side first, so that shift goes away from it).
[[nodiscard]] common::Status planFootsteps(const common::VectorBase<geometry::Pose2>& torsoPath_world,
                                           const geometry::Pose2 (&startFeet_world)[2], Foot firstSwing,
                                           const FootstepSettings& settings, WalkPlan* plan);

// Ends a walk under way early (a walk that must not finish, t [s] from its
// start): the swinging foot lands (or, when none swings, the next one to
// swing takes its step, unless noNewSwing), then the ZMP moves to the
// midpoint of the last two feet for finalHold, as at a walk's end. Nothing
// before the first footstep landing after t changes (with noNewSwing, a ZMP
// transition under way turns towards the new end).
// kOk and no change when the walk would end with that footstep anyway;
// kInvalidArgument for a plan with no footsteps.
[[nodiscard]] common::Status stopWalk(double t, bool noNewSwing, const FootstepSettings& settings, WalkPlan* plan);

// Re-aims a walk under way (t [s] from its start) by offset_world: every
// footstep that has not begun its swing by t, and the ZMP reference over
// them, moves by the offset; the swinging foot, the feet standing and the
// reference up to that swing's landing stay (the preview only sees a
// changed future). kOk and no change when no footstep is left to move;
// kInvalidArgument for a plan with no footsteps or a non-finite offset.
[[nodiscard]] common::Status shiftWalk(double t, const geometry::Vec2& offset_world, const FootstepSettings& settings,
                                       WalkPlan* plan);

// Where one foot is at a moment of a walk.
struct FootState {
  geometry::Pose2 T_world_foot;  // sole centre, heading
  double lift_m = 0.0;           // sole height above the floor, 0 in contact
};

// What one foot does at a moment of a walk: it stands on footstep `on`
// (the last of its footsteps that has landed) or, during the single support
// before its next landing, swings from there to footstep `to`, a fraction
// `s` of the way, lifted by swingHeight sin(pi s).
struct FootPhase {
  bool landed = false;    // some footstep of this foot has landed by t
  bool swinging = false;
  std::size_t on = 0;     // footstep index
  std::size_t to = 0;     // footstep index while swinging
  double s = 0.0;         // [0, 1]
  double lift_m = 0.0;
};

// Both feet's phases at t [s] ([0] left, [1] right).
void footPhasesAt(const WalkPlan& plan, double t, const FootstepSettings& settings, FootPhase phases[2]);

// Both feet at t [s] ([0] left, [1] right), moving linearly between the
// footsteps while they swing. A foot with no footstep landed by t keeps
// its value in `feet`.
void feetAt(const WalkPlan& plan, double t, const FootstepSettings& settings, FootState feet[2]);

// r(t) [m]; before 0 and after duration it holds the first / last point.
[[nodiscard]] geometry::Vec2 zmpReferenceAt(const WalkPlan& plan, double t);
// Planned torso yaw [rad], wrapped.
[[nodiscard]] double torsoYawAt(const WalkPlan& plan, double t);

}  // namespace namo::locomotion
