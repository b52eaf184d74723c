// HOST_ONLY helpers: the JVRC-1 URDF read by urdfdom and KDL chains built
// from it (an implementation independent of port/host/urdf_chain and of
// core/control), for the KDL comparison tests.
#pragma once

#include <gtest/gtest.h>

#include <kdl/chain.hpp>
#include <kdl/frames.hpp>
#include <urdf_parser/urdf_parser.h>

#include <string>
#include <vector>

namespace namo::control::test {

inline constexpr const char* kUrdfPath = "data/robots/jvrc1/jvrc1.urdf";

inline KDL::Frame toKdl(const urdf::Pose& p) {
  return KDL::Frame(KDL::Rotation::Quaternion(p.rotation.x, p.rotation.y, p.rotation.z, p.rotation.w),
                    KDL::Vector(p.position.x, p.position.y, p.position.z));
}

// KDL chain base -> tip (tip must descend from base).
inline KDL::Chain kdlChain(const urdf::ModelInterface& model, const std::string& base, const std::string& tip) {
  std::vector<urdf::JointConstSharedPtr> joints;
  for (urdf::LinkConstSharedPtr link = model.getLink(tip); link && link->name != base; link = link->getParent()) {
    EXPECT_TRUE(link->parent_joint) << "no path from " << tip << " to " << base;
    if (!link->parent_joint) break;
    joints.push_back(link->parent_joint);
  }
  KDL::Chain chain;
  for (auto it = joints.rbegin(); it != joints.rend(); ++it) {
    const urdf::Joint& j = **it;
    const KDL::Frame F = toKdl(j.parent_to_joint_origin_transform);
    const KDL::Vector axis = F.M * KDL::Vector(j.axis.x, j.axis.y, j.axis.z);
    KDL::Joint kj(j.name, KDL::Joint::None);
    if (j.type == urdf::Joint::REVOLUTE || j.type == urdf::Joint::CONTINUOUS) {
      kj = KDL::Joint(j.name, F.p, axis, KDL::Joint::RotAxis);
    } else if (j.type == urdf::Joint::PRISMATIC) {
      kj = KDL::Joint(j.name, F.p, axis, KDL::Joint::TransAxis);
    }
    chain.addSegment(KDL::Segment(j.child_link_name, kj, F));
  }
  return chain;
}

inline urdf::ModelInterfaceSharedPtr loadModel() {
  urdf::ModelInterfaceSharedPtr model = urdf::parseURDFFile(kUrdfPath);
  EXPECT_TRUE(model) << kUrdfPath;
  return model;
}

}  // namespace namo::control::test
