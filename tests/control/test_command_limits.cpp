// Command limits after the IK, and the status that names a cycle's flags.
#include <gtest/gtest.h>

#include <limits>

#include "test_support.hpp"

namespace {

template <typename S>
class CommandLimits : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(CommandLimits, Scalars);

TYPED_TEST(CommandLimits, LeadLimitsAndNonFiniteTargets) {
  using S = TypeParam;
  using V = Eigen::Matrix<S, Eigen::Dynamic, 1>;
  const S nan = std::numeric_limits<S>::quiet_NaN();
  V target(4), qdot_ik(4), q(4), prev(4), lo(4), hi(4), out(4), qdot(4);
  target << S(0.1), S(0.9), nan, S(-2);
  qdot_ik << S(1), nan, S(2), S(3);
  q << S(0.05), S(0.2), S(0.3), S(-0.3);
  prev << S(0), S(0), S(0.25), S(0);
  lo = V::Constant(4, S(-0.5));
  hi = V::Constant(4, S(0.5));
  const std::uint32_t flags = inhand::limitCommand(target, qdot_ik, q, prev, lo, hi, S(0.35), out, qdot);
  EXPECT_EQ(flags, std::uint32_t(inhand::kFlagCommandLeadLimited));
  EXPECT_EQ(out[0], S(0.1));               // within the lead and the limits
  EXPECT_NEAR(double(out[1]), 0.5, 1e-6);  // lead 0.55, then the upper limit
  EXPECT_EQ(out[2], S(0.25));              // NaN target: the previous command
  EXPECT_EQ(out[3], S(-0.5));              // lead -0.65, then the lower limit
  EXPECT_EQ(qdot[0], S(1));
  EXPECT_EQ(qdot[1], S(0));  // NaN velocity: 0
  q << S(0.1), S(0.9), S(0), S(-2);
  target = q;
  EXPECT_EQ(inhand::limitCommand(target, qdot_ik, q, prev, lo, hi, S(0.35), out, qdot), 0u);
}

TEST(ControllerFlags, MostSevereStatusFollowsTheOrderOfSeverity) {
  using inhand::ControllerStatus;
  EXPECT_EQ(inhand::mostSevereStatus(0), ControllerStatus::kOk);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagIkDegraded), ControllerStatus::kDamped);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagIkDegraded | inhand::kFlagIkVelocityLimited),
            ControllerStatus::kVelocityLimited);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagIkVelocityLimited | inhand::kFlagJointsOutOfLimits),
            ControllerStatus::kJointOutOfLimits);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagIkDegraded | inhand::kFlagIkFailure), ControllerStatus::kIkFailure);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagIkFailure | inhand::kFlagJointsOutOfLimits),
            ControllerStatus::kJointOutOfLimits);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagContactLost | inhand::kFlagJointsOutOfLimits),
            ControllerStatus::kContactLost);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagContactLost | inhand::kFlagInvalidContact),
            ControllerStatus::kInvalidContact);
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagInvalidObjectPose | inhand::kFlagInvalidContact),
            ControllerStatus::kInvalidObjectPose);
  // Flags that are not problems leave kOk.
  EXPECT_EQ(inhand::mostSevereStatus(inhand::kFlagSlip | inhand::kFlagMotionClipped | inhand::kFlagLimitNear),
            ControllerStatus::kOk);
  static_assert(inhand::mostSevereStatus(0) == ControllerStatus::kOk, "usable at compile time");
}

}  // namespace
