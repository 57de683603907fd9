// Slip estimation: zero without history or for a fingertip that moves with
// the object, the tangential speed of the object under a still fingertip,
// blind to motion along the normal.
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

template <typename S>
class SlipEstimation : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::HandData<S, 5, 5> data{model};
  inhand::GripAdaptationOptions<S> grip;
  inhand::SlipState<S, 5> state;

  SlipEstimation() {
    grip.slip_filter = S(0);  // speeds as measured
    grip.contact_filter = S(0);
    EXPECT_EQ(inhand::forwardKinematics(model, data, model.neutralConfiguration()), inhand::Status::kOk);
    // Finger 0 in contact at its tip, normal along z of R.
    EXPECT_EQ(inhand::setContact(model, data, 0, inhand::Vector3<S>(data.finger[0].tip.translation),
                                 inhand::Vector3<S>(inhand::Vector3<S>::UnitZ())),
              inhand::Status::kOk);
  }
  /// Object poses moving at @p velocity [m/s]: the slip speed after a few cycles.
  double slipOf(const inhand::Vector3<S>& velocity, bool pose_ok = true) {
    const S h(0.001);
    inhand::Pose<S> object;
    object.translation = inhand::Vector3<S>(S(0.01), S(0), S(0.05));
    bool slipping = false;
    for (int k = 0; k < 5; ++k) {
      object.translation += velocity * h;
      slipping = inhand::updateSlip(grip, data, S(k) * h, object, pose_ok, state);
    }
    EXPECT_EQ(slipping, state.finger[0].speed > grip.slip_speed);
    return double(state.finger[0].speed);
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(SlipEstimation, Scalars);

TYPED_TEST(SlipEstimation, ZeroOnTheFirstCycleAndForAStillObject) {
  using S = TypeParam;
  inhand::Pose<S> object;
  EXPECT_FALSE(inhand::updateSlip(this->grip, this->data, S(0), object, true, this->state));
  EXPECT_EQ(this->state.finger[0].speed, S(0));
  EXPECT_EQ(this->slipOf(inhand::Vector3<S>::Zero()), 0.0);
}

TYPED_TEST(SlipEstimation, TangentialObjectMotionIsSlip) {
  using S = TypeParam;
  EXPECT_NEAR(this->slipOf(inhand::Vector3<S>(S(0.03), S(0.04), S(0))), 0.05, 1e-3);
  for (std::size_t f = 1; f < 5; ++f) EXPECT_EQ(this->state.finger[f].speed, S(0));  // no contact
}

TYPED_TEST(SlipEstimation, NormalMotionIsNotSlip) {
  using S = TypeParam;
  EXPECT_NEAR(this->slipOf(inhand::Vector3<S>(S(0), S(0), S(0.05))), 0.0, 1e-3);
}

TYPED_TEST(SlipEstimation, WithoutAValidPoseNoSlip) {
  using S = TypeParam;
  EXPECT_EQ(this->slipOf(inhand::Vector3<S>(S(0.05), S(0), S(0)), false), 0.0);
  EXPECT_FALSE(this->state.object_valid);
}

TYPED_TEST(SlipEstimation, ResetForgetsTheHistory) {
  using S = TypeParam;
  EXPECT_GT(this->slipOf(inhand::Vector3<S>(S(0.05), S(0), S(0))), 0.04);
  this->state.reset();
  EXPECT_FALSE(this->state.finger[0].valid);
  EXPECT_FALSE(this->state.object_valid);
  inhand::Pose<S> object;
  (void)inhand::updateSlip(this->grip, this->data, S(1), object, true, this->state);
  EXPECT_EQ(this->state.finger[0].speed, S(0));
}

}  // namespace
