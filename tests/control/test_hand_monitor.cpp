// The state monitor over the hand: IK reports copied, degraded IK and limits
// near for fingers in contact flagged, failed fingers' integrals reset.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

template <typename S>
class HandMonitor : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::HandIkResult<S, 5, 5> ik{model};
  inhand::StateMonitorOptions<S> options;
  inhand::FixedOrDynamicArray<inhand::CompositeState<S>, 5> state{};
  inhand::FixedOrDynamicArray<inhand::FingerOutput<S>, 5> finger{};
  typename inhand::ShadowHandModel<S>::JointVector q;

  HandMonitor() {
    // Mid-range angles, well-conditioned reports.
    q = (model.lowerLimits() + model.upperLimits()) / S(2);
    for (auto& r : ik.finger) {
      r.status = inhand::Status::kOk;
      r.singular_values.setConstant(S(0.05));
    }
    for (auto& s : state) s.integral = S(1);
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(HandMonitor, Scalars);

TYPED_TEST(HandMonitor, QuietHand) {
  this->finger[0].active = true;
  EXPECT_EQ(inhand::monitorHand(this->model, this->q, this->ik, this->options, this->state, this->finger), 0u);
  EXPECT_TRUE(this->finger[0].monitor.in_contact);
  EXPECT_EQ(this->finger[2].ik.status, inhand::Status::kOk);
}

TYPED_TEST(HandMonitor, DegradedIkAndFailures) {
  using S = TypeParam;
  this->finger[0].active = this->finger[1].active = true;
  this->ik.finger[0].status = inhand::Status::kDamped;
  this->ik.finger[1].status = inhand::Status::kNonFiniteInput;
  EXPECT_EQ(inhand::monitorHand(this->model, this->q, this->ik, this->options, this->state, this->finger),
            std::uint32_t(inhand::kFlagIkDegraded));
  EXPECT_EQ(this->state[0].integral, S(1));
  EXPECT_EQ(this->state[1].integral, S(0));  // failed: restarts
  EXPECT_EQ(this->finger[1].ik.status, inhand::Status::kNonFiniteInput);
}

TYPED_TEST(HandMonitor, LimitNearOnlyForFingersInContact) {
  const int j = this->model.fingerOffset(2);
  this->q[j] = this->model.upperLimits()[j];
  EXPECT_EQ(inhand::monitorHand(this->model, this->q, this->ik, this->options, this->state, this->finger), 0u);
  EXPECT_TRUE(this->finger[2].monitor.limit_near);  // reported, not flagged
  this->finger[2].active = true;
  EXPECT_EQ(inhand::monitorHand(this->model, this->q, this->ik, this->options, this->state, this->finger),
            std::uint32_t(inhand::kFlagLimitNear));
}

}  // namespace
