// A mutable copy of the generated JVRC-1 model spec, for tests that change
// one thing (a malformed value, a small offset) and build a model from it.
#pragma once

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>

#include "core/control/generated/jvrc1_model.hpp"

namespace namo::control::test {

struct SpecCopy {
  LinkSpec links[limits::kMaxModelLinks + 1];
  JointSpec joints[limits::kMaxModelLinks];
  RobotModelSpec spec = generated::kJvrc1Model;
  SpecCopy() {
    std::copy(generated::kJvrc1Links, generated::kJvrc1Links + spec.linkCount, links);
    std::copy(generated::kJvrc1Joints, generated::kJvrc1Joints + spec.jointCount, joints);
    spec.links = links;
    spec.joints = joints;
  }
  SpecCopy(const SpecCopy&) = delete;  // spec points into this object
  SpecCopy& operator=(const SpecCopy&) = delete;
  JointSpec& joint(const char* name) {
    for (std::size_t j = 0; j < spec.jointCount; ++j) {
      if (std::strcmp(joints[j].name, name) == 0) return joints[j];
    }
    ADD_FAILURE() << name;
    return joints[0];
  }
};

}  // namespace namo::control::test
