#include "sim_host/sim/trajectory.hpp"

#include <cmath>
#include <cstdio>
#include <string>

#include "core/exec/leg_odometry.hpp"

namespace namo::sim_host {

using common::Side;
using geometry::Pose2;

namespace {

// Closes f; false when any write to it failed (a full disk, a size limit).
bool closeOk(std::FILE* f) {
  const bool ok = std::ferror(f) == 0;
  return std::fclose(f) == 0 && ok;
}

double seconds(std::int64_t us) { return 1e-6 * static_cast<double>(us); }

// The measured ZMP's x (axis 0) or y, empty while the feet carry nothing
// (zmp_valid 0): the executive's (0, 0) then is no measurement, and drawn
// it is a spike metres from the robot (issue 15).
std::string measured(const exec::ExecCommand& c, int axis) {
  if (!c.zmpValid) return "";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", axis == 0 ? c.zmpMeasured_world.x : c.zmpMeasured_world.y);
  return buf;
}

}  // namespace

void checkPosture(const control::RobotModel& model, const exec::ExecCommand& c, control::LinkPoses& poses,
                  PostureCheck* check) {
  if (c.jointCount != model.dof() || model.forwardKinematics(c.jointTarget, poses) != common::Status::kOk) return;
  ++check->ticks;
  const control::Pose3 T_odom_pelvis = exec::flatPose(c.T_odom_torso, c.pelvisHeight);
  for (Side side : {Side::kLeft, Side::kRight}) {
    const std::size_t i = common::index(side);
    const control::Pose3 asked = T_odom_pelvis.inverse() * exec::flatPose(c.T_odom_foot[i], c.footLift[i]);
    const control::Pose3 got = model.T_root_sole(poses, side);
    check->footPosition_m = std::fmax(check->footPosition_m, (asked.p - got.p).norm());
    check->footAngle_rad = std::fmax(check->footAngle_rad, control::rotationVector(asked.R * got.R.transpose()).norm());
  }
  if (!c.walking) return;
  ++check->walkingTicks;
  control::CenterOfMass com;
  if (model.centerOfMass(poses, control::PointLoads{}, com) != common::Status::kOk) return;
  const Eigen::Vector3d p = exec::flatPose(c.T_world_torso, c.pelvisHeight).apply(com.p_root_m);
  const geometry::Vec2 xy{p.x(), p.y()};
  check->comAsked_m = std::fmax(check->comAsked_m, geometry::norm(xy - c.com_world));
  check->comPattern_m = std::fmax(check->comPattern_m, geometry::norm(xy - c.comPattern_world));
}

std::string describe(const PostureCheck& k) {
  char buf[320];
  std::snprintf(buf, sizeof buf,
                "posture over %lld ticks: feet within %.2e m and %.2e rad of the asked; walking (%lld ticks), "
                "whole-body COM within %.2e m of the asked COM and %.4f m of the preview-control COM",
                static_cast<long long>(k.ticks), k.footPosition_m, k.footAngle_rad,
                static_cast<long long>(k.walkingTicks), k.comAsked_m, k.comPattern_m);
  return buf;
}

bool writeTrajectoryCsv(const std::string& path, const std::vector<TrajRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f,
               "t,phase,step,torso_x,torso_y,torso_yaw,odom_x,odom_y,odom_yaw,pelvis_z,com_x,com_y,com_pattern_x,"
               "com_pattern_y,com_wb_x,com_wb_y,zmp_ref_x,zmp_ref_y,zmp_model_x,zmp_model_y,zmp_meas_x,zmp_meas_y,"
               "zmp_valid,bal_x,bal_y,lfoot_x,lfoot_y,lfoot_lift,rfoot_x,rfoot_y,rfoot_lift,grip_l,grip_r,held\n");
  for (const TrajRow& r : rows) {
    const exec::ExecCommand& c = r.c;
    std::fprintf(f,
                 "%.3f,%s,%d,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.9g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,%.17g,"
                 "%.17g,%.17g,%.17g,%s,%s,%d,%.17g,%.17g,%.17g,%.17g,%.9g,%.17g,%.17g,%.9g,%.6g,%.6g,%d\n",
                 seconds(c.timeUs), exec::toString(c.phase), static_cast<int>(c.step), c.T_world_torso.x,
                 c.T_world_torso.y, c.T_world_torso.yaw, c.T_odom_torso.x, c.T_odom_torso.y, c.T_odom_torso.yaw,
                 c.pelvisHeight, c.com_world.x, c.com_world.y, c.comPattern_world.x, c.comPattern_world.y,
                 c.comAchieved_world.x, c.comAchieved_world.y, c.zmpReference_world.x, c.zmpReference_world.y,
                 c.zmpModel_world.x, c.zmpModel_world.y, measured(c, 0).c_str(), measured(c, 1).c_str(),
                 c.zmpValid ? 1 : 0, c.balancerOffset_world.x, c.balancerOffset_world.y, c.T_odom_foot[0].x,
                 c.T_odom_foot[0].y, c.footLift[0], c.T_odom_foot[1].x, c.T_odom_foot[1].y, c.footLift[1], c.grip[0],
                 c.grip[1], static_cast<int>(c.heldObject));
  }
  return closeOk(f);
}

bool writeJointsCsv(const std::string& path, const control::RobotModel& model, const std::vector<TrajRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "t");
  for (std::size_t i = 0; i < model.dof(); ++i) std::fprintf(f, ",%s", model.jointName(i));
  std::fprintf(f, "\n");
  for (const TrajRow& r : rows) {
    std::fprintf(f, "%.3f", seconds(r.c.timeUs));
    for (std::size_t i = 0; i < model.dof(); ++i) {
      std::fprintf(f, ",%.9g", i < r.c.jointCount ? r.c.jointTarget(static_cast<int>(i)) : 0.0);
    }
    std::fprintf(f, "\n");
  }
  return closeOk(f);
}

bool writeTruthCsv(const std::string& path, const std::vector<TrajRow>& rows) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  // true_*, cmd_* and est_*: the robot's reference (the whole-body COM with
  // the pelvis heading), as the plant knows it, as the executive commands it
  // and as the executive estimates it (localiser and measured joints).
  std::fprintf(f, "t,true_x,true_y,true_yaw,cmd_x,cmd_y,cmd_yaw,pelvis_x,pelvis_y,held,held_cx,held_cy,hand_l_x,"
                  "hand_l_y,hand_l_z,hand_r_x,hand_r_y,hand_r_z,com_z,grip_l,grip_r,pelvis_z,tilt,foot_l_N,foot_r_N,wrist_l_N,"
                  "wrist_r_N,grip_l_N,grip_r_N,est_x,est_y,est_yaw\n");
  for (std::size_t i = 0; i < rows.size(); i += 4) {
    const TrajRow& r = rows[i];
    const Eigen::Vector3d& l = r.hand[0];
    const Eigen::Vector3d& h = r.hand[1];
    const Pose2 cmd = r.commandedRobot();
    std::fprintf(f,
                 "%.3f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%.6f,%d,%.6f,%.6f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.4f,%.3f,%.3f,"
                 "%.4f,%.5f,%.1f,%.1f,%.1f,%.1f,%.1f,%.1f,%.6f,%.6f,%.6f\n",
                 seconds(r.c.timeUs), r.trueRobot.x, r.trueRobot.y, r.trueRobot.yaw, cmd.x, cmd.y, cmd.yaw,
                 r.truePelvis.x, r.truePelvis.y, r.held, r.heldCentroid.x, r.heldCentroid.y, l.x(), l.y(), l.z(), h.x(),
                 h.y(), h.z(), r.trueCom.z(), r.c.grip[0], r.c.grip[1], r.truePelvisZ, r.trueTilt, r.footLoad_N[0],
                 r.footLoad_N[1], r.wristForce_N[0], r.wristForce_N[1], r.gripForce_N[0], r.gripForce_N[1], r.estimate.x,
                 r.estimate.y, r.estimate.yaw);
  }
  return closeOk(f);
}

bool writeWalksCsv(const std::string& path, const std::vector<WalkRecord>& walks) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "walk,t,step,index,x,y,yaw\n");
  for (std::size_t w = 0; w < walks.size(); ++w) {
    for (std::size_t i = 0; i < walks[w].path_world.size(); ++i) {
      const Pose2& p = walks[w].path_world[i];
      std::fprintf(f, "%zu,%.3f,%d,%zu,%.9g,%.9g,%.9g\n", w, seconds(walks[w].timeUs), static_cast<int>(walks[w].step),
                   i, p.x, p.y, p.yaw);
    }
  }
  return closeOk(f);
}

bool writeEventsCsv(const std::string& path, const std::vector<exec::Event>& events, const planner::Scene& scene) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (f == nullptr) return false;
  std::fprintf(f, "t,event,status,step,object,value,a,b,c\n");
  for (const exec::Event& e : events) {
    const char* obj = e.object >= 0 && static_cast<std::size_t>(e.object) < scene.objects.size()
                          ? scene.objects[static_cast<std::size_t>(e.object)].id.text
                          : "";
    std::fprintf(f, "%.3f,%s,%s,%d,%s,%d,%.17g,%.17g,%.17g\n", seconds(e.timeUs), exec::toString(e.type),
                 common::toString(e.status), static_cast<int>(e.step), obj, static_cast<int>(e.value), e.a, e.b, e.c);
  }
  return closeOk(f);
}

}  // namespace namo::sim_host
