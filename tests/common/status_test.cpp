#include "core/common/status.hpp"

#include <gtest/gtest.h>

#include <cstring>
#include <set>
#include <string>

namespace namo::common {
namespace {

TEST(Status, EveryStatusHasADistinctName) {
  std::set<std::string> names;
  for (int i = 0; i <= static_cast<int>(kLastStatus); ++i) {
    const char* name = toString(static_cast<Status>(i));
    ASSERT_NE(name, nullptr);
    EXPECT_STRNE(name, "unknown") << i;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), static_cast<std::size_t>(kLastStatus) + 1);
  EXPECT_STREQ(toString(Status::kJointLimit), "joint_limit");
  EXPECT_STREQ(toString(Status::kWedged), "wedged");
  // One past the last is not a status: toString still gives a name.
  EXPECT_STREQ(toString(static_cast<Status>(static_cast<int>(kLastStatus) + 1)), "unknown");
}

Status failIfNegative(int x) { return x < 0 ? Status::kInvalidArgument : Status::kOk; }
Status chain(int x) {
  NAMO_TRY(failIfNegative(x));
  return Status::kNotFound;
}

TEST(Status, TryPropagatesFirstFailure) {
  EXPECT_EQ(chain(-1), Status::kInvalidArgument);
  EXPECT_EQ(chain(1), Status::kNotFound);
}

TEST(Result, FailureHoldsDefinedValue) {
  const Result<double> bad(Status::kDegenerate);
  EXPECT_FALSE(bad.ok());
  EXPECT_EQ(bad.value(), 0.0);
  EXPECT_EQ(bad.valueOr(2.5), 2.5);
  const Result<double> good(1.5);
  EXPECT_TRUE(good.ok());
  EXPECT_EQ(good.value(), 1.5);
}

}  // namespace
}  // namespace namo::common
