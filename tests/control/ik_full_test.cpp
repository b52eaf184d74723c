// HOST_ONLY acceptance run: 10,000 reachable targets per chain and mode.
#include <gtest/gtest.h>

#include "tests/control/ik_cases.hpp"

namespace namo::control {
namespace {

TEST(IkFull, TenThousandReachableTargetsFromMidRangeSeed) {
  for (const ChainSpec* spec : {&generated::kWaistToRightWrist, &generated::kPelvisToRightWrist,
                                &generated::kWaistToLeftWrist, &generated::kPelvisToLeftWrist}) {
    for (IkMode mode : {IkMode::kPose, IkMode::kPosition}) {
      const test::IkRunStats s = test::runIkCases(*spec, mode, 10000, 424242);
      EXPECT_GE(s.successRate(), 0.99) << spec->name;
      EXPECT_EQ(s.limitViolations, 0);
      EXPECT_EQ(s.statusMismatch, 0);
    }
  }
}

TEST(IkFull, TenThousandWarmStartedTargets) {
  for (const ChainSpec* spec : {&generated::kWaistToRightWrist, &generated::kPelvisToRightWrist}) {
    const test::IkRunStats s = test::runIkCases(*spec, IkMode::kPose, 10000, 31337, test::SeedKind::kPerturbed, 0.2);
    EXPECT_GE(s.successRate(), 0.99) << spec->name;
    EXPECT_EQ(s.limitViolations, 0);
  }
}

}  // namespace
}  // namespace namo::control
