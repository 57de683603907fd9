// Status values (the kernels') and ControllerStatus values (a control
// cycle's): the sign convention and their names.
#include <gtest/gtest.h>

#include <iterator>
#include <set>
#include <string>

#include <inhand/control/controller_flags.hpp>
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
  for (Status s : {Status::kOk, Status::kInactive, Status::kInvalidNormal, Status::kNonFiniteInput,
                   Status::kSizeMismatch, Status::kInvalidIndex, Status::kDamped, Status::kVelocityLimited,
                   Status::kInvalidParameter, Status::kNumericalFailure}) {
    const std::string name = inhand::toString(s);
    EXPECT_FALSE(name.empty());
    EXPECT_NE(name, "unknown status");
  }
  EXPECT_EQ(std::string(inhand::toString(Status::kNonFiniteInput)), "non-finite input");
}

TEST(ControllerStatus, SignConventionAndNames) {
  using inhand::ControllerStatus;
  const ControllerStatus usable[] = {ControllerStatus::kOk,
                                     ControllerStatus::kDamped,
                                     ControllerStatus::kVelocityLimited,
                                     ControllerStatus::kInvalidObjectPose,
                                     ControllerStatus::kContactLost,
                                     ControllerStatus::kNoGrasp,
                                     ControllerStatus::kJointOutOfLimits,
                                     ControllerStatus::kInvalidContact,
                                     ControllerStatus::kStaleInput};
  const ControllerStatus failures[] = {ControllerStatus::kNonFiniteInput, ControllerStatus::kSizeMismatch,
                                       ControllerStatus::kInvalidTimeStep, ControllerStatus::kIkFailure};
  std::set<std::string> names;
  for (ControllerStatus s : usable) {
    EXPECT_TRUE(inhand::isUsable(s));
    EXPECT_FALSE(inhand::isFailure(s));
    names.insert(inhand::toString(s));
  }
  for (ControllerStatus s : failures) {
    EXPECT_TRUE(inhand::isFailure(s));
    names.insert(inhand::toString(s));
  }
  EXPECT_EQ(names.size(), std::size(usable) + std::size(failures)) << "every status has a name of its own";
  EXPECT_EQ(names.count("unknown status"), 0u);
  EXPECT_EQ(std::string(inhand::toString(ControllerStatus::kIkFailure)), "IK failure");
  // The values logs record as integers.
  EXPECT_EQ(int(ControllerStatus::kStaleInput), 10);
  EXPECT_EQ(int(ControllerStatus::kInvalidTimeStep), -6);
}

}  // namespace
