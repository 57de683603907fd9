// Status values: the sign convention and their names.
#include <gtest/gtest.h>

#include <string>

#include <inhand/core/status.hpp>

namespace {

using inhand::Status;

TEST(Status, SignConventionAndNames) {
  EXPECT_TRUE(inhand::isUsable(Status::kOk));
  EXPECT_TRUE(inhand::isUsable(Status::kInactive));
  EXPECT_TRUE(inhand::isUsable(Status::kInvalidNormal));
  EXPECT_TRUE(inhand::isFailure(Status::kNonFiniteInput));
  EXPECT_TRUE(inhand::isFailure(Status::kSizeMismatch));
  EXPECT_TRUE(inhand::isFailure(Status::kInvalidIndex));
  EXPECT_TRUE(inhand::isFailure(Status::kInvalidParameter));
  EXPECT_TRUE(inhand::isFailure(Status::kNumericalFailure));
  EXPECT_TRUE(inhand::isUsable(Status::kDamped));
  EXPECT_TRUE(inhand::isUsable(Status::kVelocityLimited));
  EXPECT_FALSE(inhand::isFailure(Status::kOk));
  for (Status s :
       {Status::kOk, Status::kInactive, Status::kInvalidNormal, Status::kNonFiniteInput, Status::kSizeMismatch,
        Status::kInvalidIndex, Status::kDamped, Status::kVelocityLimited, Status::kInvalidParameter,
        Status::kNumericalFailure, Status::kInvalidObjectPose, Status::kContactLost, Status::kNoGrasp,
        Status::kJointOutOfLimits, Status::kInvalidContact, Status::kStaleInput, Status::kInvalidTimeStep}) {
    const std::string name = inhand::toString(s);
    EXPECT_FALSE(name.empty());
    EXPECT_NE(name, "unknown status");
  }
  EXPECT_EQ(std::string(inhand::toString(Status::kNonFiniteInput)), "non-finite input");
}

}  // namespace
