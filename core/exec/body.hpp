// The executive's walking body (paper 6.1): a walk's footsteps and ZMP
// reference, ZMP preview control for the whole-body COM, the online
// balancer's correction from the measured ZMP, and where both feet go.
//
// Feet. A foot on the floor is planted where it landed, in the odometry
// frame (where the robot put it: it does not move with the world estimate);
// a swinging foot moves from where it was planted to the walk's next
// footstep in the world estimate, so each landing corrects the odometry's
// drift. A walk starts from the planted feet, with the COM at rest where it
// is. The body's path is the path of the whole-body COM (the robot's
// reference point): walking, the COM follows the preview-control COM plus
// the balancer's offset; standing, it stays over the middle of the feet.
// World frame: the executive's estimate (T_world_odom given each tick).
// [m], [rad]; no heap.
#pragma once

#include <cstddef>

#include "core/common/fixed_vector.hpp"
#include "core/common/status.hpp"
#include "core/control/kinematics.hpp"
#include "core/geometry/vec2.hpp"
#include "core/locomotion/balancer.hpp"
#include "core/locomotion/footsteps.hpp"
#include "core/locomotion/preview_control.hpp"
#include "core/locomotion/walk_generator.hpp"

namespace namo::exec {

// How a landing foot is planted from leg odometry's soles (Body::tickWalk).
// In physics the feet land short of the asked yaw and position; planted as
// asked, the miss carried into every later step and the torso (the IK
// builds the pelvis from the planted, not the real, stance foot).
// Physics (forPhysics): the yaw share 1, eased in over 0.8 s; the position
// share 0 (at once, every Figure 1 and 4 run fell within 9 s).
struct PlantingSettings {
  double yawShare = 0.0;       // [0, 1] of the yaw miss beyond deadBand_rad (0: as the walk put it)
  double positionShare = 0.0;  // [0, 1] of the position miss beyond deadBand_m
  double deadBand_rad = 0.0;   // >= 0: the part of the miss left as asked
  double deadBand_m = 0.0;     // >= 0
  double easeTime_s = 0.0;     // >= 0: the correction is eased in linearly over this after touch-down (0: at once)
};
[[nodiscard]] bool validPlanting(const PlantingSettings& s);

struct MeasuredPlanting {
  const control::Pose3* T_odom_sole = nullptr;  // [0] left, odometry frame; nullptr: planted as asked
  PlantingSettings settings;
};

// What the body wants in one tick.
struct BodySample {
  bool walking = false;                 // the COM follows the walk's pattern (else it stands)
  geometry::Vec2 com_world;             // the whole-body COM wanted: the pattern's plus the balancer's [m]
  geometry::Vec2 comPattern_world;      // the preview-control COM (standing: the middle of the feet) [m]
  double torsoYaw = 0.0;                // pelvis heading [rad]
  geometry::Vec2 zmpReference_world;    // r(k) [m]
  geometry::Vec2 zmpModel_world;        // cart-table ZMP of the pattern [m]
  geometry::Vec2 balancerOffset_world;  // [m]
  locomotion::FootState feet[2];        // [0] left, [1] right (common::Side)
};

class Body {
 public:
  // Memory the caller owns (the walk plan is large): both must outlive the body.
  [[nodiscard]] common::Status configure(const locomotion::FootstepSettings& footsteps,
                                         const locomotion::BalancerSettings& balancer,
                                         const locomotion::PreviewGains* gains, locomotion::WalkPlan* walk);
  // The feet planted at these odometry poses ([0] left), standing.
  void placeFeet(const geometry::Pose2 (&T_odom_sole)[2]);
  // Feet beside a torso pose (odometry frame), footOffset either side.
  void placeFeetBeside(const geometry::Pose2& T_odom_torso);

  // Footsteps along the path (of the COM, with the torso's heading) from
  // the planted feet, then walking. The walk's COM starts at rest at comNow_world.
  // firstSwing: the foot that swings first (nullptr: planFootsteps' choice).
  [[nodiscard]] common::Status startWalk(const common::VectorBase<geometry::Pose2>& path_world,
                                         const geometry::Pose2& T_world_odom, const geometry::Vec2& comNow_world,
                                         const locomotion::Foot* firstSwing = nullptr);
  // One walking tick; false once the walk is over (nothing is written then).
  // measured (nullptr or no soles: none): a foot that lands is planted
  // where the walk put it, then moved its shares of the way to the sole
  // leg odometry measures, so the next swing and the torso start from the
  // real foot (its miss does not carry on).
  [[nodiscard]] bool tickWalk(bool zmpValid, const geometry::Vec2& zmpMeasured_world,
                              const geometry::Vec2& comMeasured_world, const geometry::Pose2& T_world_odom,
                              BodySample* out, const MeasuredPlanting* measured = nullptr);
  // Ends the walk under way at its next footstep (locomotion::stopWalk:
  // noNewSwing, none after a foot now swinging); tickWalk then stops when
  // the COM has come to rest over the feet.
  [[nodiscard]] common::Status stopWalk(bool noNewSwing);
  // Moves the footsteps of the walk under way that have not begun to swing,
  // and the ZMP reference over them, by offset_world (locomotion::shiftWalk):
  // the preview COM turns towards them gently.
  [[nodiscard]] common::Status shiftWalk(const geometry::Vec2& offset_world);
  // The torso path poses still ahead: the walk's footsteps that have not
  // landed belong to path poses from this index on.
  [[nodiscard]] std::size_t nextPathPose() const;
  // Standing on the planted feet, the torso heading torsoYaw. Once per tick:
  // after a walk the COM glides from where the walk left it to the stand
  // point, critically damped, so the command never jumps (the snap was up to
  // 5 mm in a tick: metres of ZMP). The walk's balancer offset is part of
  // that start unless the balancer holds across phases (then it goes on).
  void stand(double torsoYaw, const geometry::Pose2& T_world_odom, BodySample* out);
  // A balancer whose state holds across phases (the COM-ZMP law) keeps
  // balancing a standing body (out from stand()); otherwise nothing.
  void balanceStanding(bool zmpValid, const geometry::Vec2& zmpMeasured_world,
                       const geometry::Vec2& comMeasured_world, BodySample* out);

  [[nodiscard]] const geometry::Pose2& planted(std::size_t side) const { return m_planted[side]; }
  [[nodiscard]] const locomotion::WalkPlan& walk() const { return *m_walk; }

 private:
  void moveFeet(const geometry::Pose2& T_world_odom, const MeasuredPlanting* measured, BodySample* out);
  void easePlanted(std::size_t side, double easeTime_s);
  geometry::Vec2 glide(const geometry::Vec2& target_world);

  locomotion::FootstepSettings m_footsteps;
  const locomotion::PreviewGains* m_gains = nullptr;
  locomotion::WalkPlan* m_walk = nullptr;
  locomotion::WalkGenerator m_walker;
  locomotion::ZmpBalancer m_balancer;
  locomotion::WalkSample m_sample;
  geometry::Pose2 m_planted[2];   // odometry frame
  std::size_t m_onStep[2] = {};   // the footstep each foot is planted on (this walk)
  geometry::Pose2 m_plantPending[2];  // measured correction not yet eased into m_planted (48 B)
  // The commanded COM and its rate, carried from the walk into standing.
  geometry::Vec2 m_com_world;
  geometry::Vec2 m_comRate_world;  // [m/s]
  bool m_comKnown = false;         // false until the first stand or walk tick
};

}  // namespace namo::exec
