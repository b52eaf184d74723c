// The whole robot from its URDF (RobotModelSpec, generated into
// core/control/generated/): the joint order of the robot, limits, masses,
// whole-body forward kinematics, the whole-body centre of mass (with point
// loads such as a carried object) and serial chains between any two links.
//
// Joints: the model joints are the moving (revolute, continuous, prismatic)
// URDF joints in URDF order; index i of a ModelJointVector is model joint i,
// which is also the order of the robot port's joint command. Code looks a
// joint up by name (findJoint), never by a hard-coded index.
//
// Frames: poses are in the frame of the root link (the URDF link that is no
// joint's child). JVRC-1's root is base_link, which the fixed joint "waist"
// puts at PELVIS_S with the identity transform, so for JVRC-1 the root frame
// is the pelvis frame.
//
// The model keeps pointers into the spec (names, limits, masses), which must
// outlive it (generated specs are static). It is a few KiB, built once, then
// used read-only; nothing here allocates.
#pragma once

#include <cstddef>
#include <cstdint>

#include <Eigen/Core>

#include "core/common/fixed_vector.hpp"
#include "core/common/limits.hpp"
#include "core/common/side.hpp"
#include "core/common/status.hpp"
#include "core/control/kinematics.hpp"
#include "core/control/robot_model_spec.hpp"
#include "core/geometry/vec2.hpp"

namespace namo::control {

// One value per model joint [rad] or [m]; entries at index >= dof() unused.
using ModelJointVector = Eigen::Matrix<double, static_cast<int>(limits::kMaxModelDof), 1>;

// T_root_link of every link, indexed like the model's links.
struct LinkPoses {
  Pose3 T_root_link[limits::kMaxModelLinks];
};

// A point mass rigidly attached to a link (e.g. half of a carried object at
// each hand): position in the link frame [m].
struct PointLoad {
  std::size_t link = 0;  // RobotModel link index (findLink)
  double mass_kg = 0.0;
  Eigen::Vector3d p_link_m = Eigen::Vector3d::Zero();
};
using PointLoads = common::FixedVector<PointLoad, limits::kMaxPointLoads>;

struct CenterOfMass {
  Eigen::Vector3d p_root_m = Eigen::Vector3d::Zero();  // in the root frame
  double mass_kg = 0.0;                                // links plus loads
};

// A foot's sole frame (robot_model_spec.hpp SoleSpec): on the floor under the
// ankle, x forward, z up when the foot is flat.
struct SoleFrame {
  std::size_t ankleLink = 0;  // link index
  Pose3 T_ankle_sole;         // constant
  double xMin_m = 0.0;        // contact face in the sole frame [m]
  double xMax_m = 0.0;
  double yMin_m = 0.0;
  double yMax_m = 0.0;
  // The contact face's corners in the sole frame, counter-clockwise from
  // (xMin, yMin) [m].
  void corners(geometry::Vec2 out_sole[4]) const {
    out_sole[0] = {xMin_m, yMin_m};
    out_sole[1] = {xMax_m, yMin_m};
    out_sole[2] = {xMax_m, yMax_m};
    out_sole[3] = {xMin_m, yMax_m};
  }
};

// A Chain between two links of the model and, per chain joint, the model
// joint it is (so solvers on chains read and write model joint vectors).
struct ModelChain {
  Chain chain;
  std::size_t modelJoint[limits::kMaxChainDof] = {};

  // Chain joint values from / into a model joint vector.
  void gather(const ModelJointVector& q_model, JointVector& q_chain) const;
  void scatter(const JointVector& q_chain, ModelJointVector& q_model) const;
};

class RobotModel {
 public:
  RobotModel() = default;

  // Validates the spec and precomputes the tree: counts within the model
  // capacities (kCapacityExceeded), unique non-empty link and joint names,
  // every joint between two existing links, one parent per link, one root,
  // no loop (kInvalidArgument), finite origins, axes (non-zero for moving
  // joints, kDegenerate otherwise), limits (lower <= upper, never NaN),
  // non-negative masses and finite COMs and inertias, mimic joints that
  // name a moving joint, soles on existing links with finite offsets and
  // ordered faces (kInvalidArgument). On failure `out` is left empty
  // (dof() and linkCount() 0).
  [[nodiscard]] static common::Status build(const RobotModelSpec& spec, RobotModel& out);

  [[nodiscard]] const char* name() const { return m_spec != nullptr ? m_spec->name : ""; }

  // Model joints (moving joints, URDF order).
  [[nodiscard]] std::size_t dof() const { return m_dof; }
  [[nodiscard]] const char* jointName(std::size_t i) const { return joint(i).name; }
  [[nodiscard]] common::Result<std::size_t> findJoint(const char* jointName) const;  // kNotFound for fixed joints
  [[nodiscard]] JointType jointType(std::size_t i) const { return joint(i).type; }
  [[nodiscard]] double lower(std::size_t i) const { return joint(i).lower; }
  [[nodiscard]] double upper(std::size_t i) const { return joint(i).upper; }
  [[nodiscard]] double velocityLimit(std::size_t i) const { return joint(i).velocity; }  // 0 = not given
  [[nodiscard]] double effortLimit(std::size_t i) const { return joint(i).effort; }      // 0 = not given
  // The link the joint moves (its URDF child).
  [[nodiscard]] std::size_t jointLink(std::size_t i) const { return m_dofLink[i]; }
  // The full URDF description of model joint i (mimic, origin, ...).
  [[nodiscard]] const JointSpec& joint(std::size_t i) const { return m_spec->joints[m_dofJoint[i]]; }
  // True when every used entry is finite and within its limits (inclusive).
  [[nodiscard]] bool withinLimits(const ModelJointVector& q) const;
  void clampToLimits(ModelJointVector& q) const;  // NaN -> lower

  // Links (URDF order).
  [[nodiscard]] std::size_t linkCount() const { return m_linkCount; }
  [[nodiscard]] const char* linkName(std::size_t k) const { return m_spec->links[k].name; }
  [[nodiscard]] common::Result<std::size_t> findLink(const char* linkName) const;
  [[nodiscard]] std::size_t rootLink() const { return m_root; }
  // Joints between the root and link k (the root: 0).
  [[nodiscard]] std::size_t linkDepth(std::size_t k) const { return m_depth[k]; }
  // The link above k and the URDF joint between them (k must not be the root).
  [[nodiscard]] std::size_t parentLink(std::size_t k) const { return m_links[k].parent; }
  [[nodiscard]] const JointSpec& parentJoint(std::size_t k) const { return m_spec->joints[m_links[k].joint]; }
  [[nodiscard]] double linkMass_kg(std::size_t k) const { return m_spec->links[k].mass_kg; }
  [[nodiscard]] double totalMass_kg() const { return m_totalMass_kg; }

  [[nodiscard]] const SoleFrame& sole(common::Side side) const { return m_soles[common::index(side)]; }

  // T_root_link of every link for q. kInvalidArgument when a used entry of q
  // is not finite (poses untouched).
  [[nodiscard]] common::Status forwardKinematics(const ModelJointVector& q, LinkPoses& poses) const;
  // Whole-body COM from link poses (forwardKinematics) plus point loads.
  // kOutOfRange for a load on no link; kInvalidArgument for a negative or
  // non-finite load mass or position, or a zero total mass.
  [[nodiscard]] common::Status centerOfMass(const LinkPoses& poses, const common::VectorBase<PointLoad>& loads,
                                            CenterOfMass& com) const;
  // The same COM (same bits) straight from q, keeping one pose per tree
  // level on the stack (kMaxModelDepth of them) instead of LinkPoses.
  // kInvalidArgument also for a non-finite q.
  [[nodiscard]] common::Status centerOfMass(const ModelJointVector& q, const common::VectorBase<PointLoad>& loads,
                                            CenterOfMass& com) const;
  // The sole frame in the root frame from link poses.
  [[nodiscard]] Pose3 T_root_sole(const LinkPoses& poses, common::Side side) const;
  // T_root_link of one link for q, composed along its ancestry (no
  // LinkPoses: for the few links a caller needs). kOutOfRange for no such
  // link, kInvalidArgument when a joint value on its path is not finite.
  [[nodiscard]] common::Status linkPose(const ModelJointVector& q, std::size_t link, Pose3& T_root_link) const;
  // The sole frame in the root frame for q.
  [[nodiscard]] common::Status solePose(const ModelJointVector& q, common::Side side, Pose3& T_root_sole) const;
  // The midpoint of the two soles (x, y in the root frame) for q: the robot's
  // reference point when it stands, where a scene's start pose puts it (the
  // pelvis stands where the joints put it from there).
  [[nodiscard]] common::Status feetMidpoint(const ModelJointVector& q, Eigen::Vector2d& mid_root) const;

  // The chain from baseLink to tipLink (up the tree, then down, as in
  // chain_spec.hpp) with its model joint indices. kNotFound for an unknown
  // link; kCapacityExceeded beyond kMaxChainSegments or kMaxChainDof; `out`
  // is only written on success.
  [[nodiscard]] common::Status buildChain(const char* baseLink, const char* tipLink, ModelChain& out) const;

 private:
  static constexpr std::uint8_t kNone = 0xFF;
  // The joint above a link, folded for evaluation:
  //   T_root_link = T_root_parent * Origin * Motion(q).
  struct Link {
    Eigen::Vector3d originP = Eigen::Vector3d::Zero();
    JointAxis motion;
    std::uint8_t parent = kNone;     // link index; kNone for the root
    std::uint8_t joint = kNone;      // spec joint index; kNone for the root
    std::uint8_t dof = kNone;        // model joint index; kNone when fixed
    std::uint8_t originR = kNone;    // index into m_originR; kNone = identity
  };

  void clear();
  [[nodiscard]] static common::Status checkSpec(const RobotModelSpec& spec);
  // T = T_root_parent * Origin_k * Motion_k(q).
  void linkPose(std::size_t k, const Pose3& T_root_parent, const ModelJointVector& q, Pose3& T) const;
  [[nodiscard]] common::Status checkLoads(const common::VectorBase<PointLoad>& loads) const;
  void addMass(std::size_t k, const Pose3& T, const common::VectorBase<PointLoad>& loads, Eigen::Vector3d& moment,
               double& mass) const;
  [[nodiscard]] static common::Status finishCom(const Eigen::Vector3d& moment, double mass, CenterOfMass& com);
  [[nodiscard]] common::Status buildTree();
  [[nodiscard]] common::Status buildJoints();
  [[nodiscard]] common::Status buildSoles();
  // Links from `link` up to the root (the link first); count returned.
  std::size_t ancestry(std::size_t link, std::uint8_t* path) const;

  const RobotModelSpec* m_spec = nullptr;
  Link m_links[limits::kMaxModelLinks] = {};
  std::uint8_t m_order[limits::kMaxModelLinks] = {};  // depth-first preorder, root first
  std::uint8_t m_depth[limits::kMaxModelLinks] = {};  // joints between the root and the link
  std::uint8_t m_dofJoint[limits::kMaxModelDof] = {};  // model joint -> spec joint
  std::uint8_t m_dofLink[limits::kMaxModelDof] = {};   // model joint -> its child link
  Eigen::Matrix3d m_originR[limits::kMaxModelRotatedOrigins];
  SoleFrame m_soles[common::kSideCount] = {};
  std::size_t m_linkCount = 0;
  std::size_t m_dof = 0;
  std::size_t m_rotatedCount = 0;
  std::size_t m_root = 0;
  double m_totalMass_kg = 0.0;
};

}  // namespace namo::control
