// The composite law on the hand's contacts: the contact target from the
// object's correction, the velocity of compositeControl(), inactive fingers
// untouched, non-finite gains zeroed.
#include <gtest/gtest.h>

#include <limits>

#include "test_support.hpp"

namespace {

template <typename S>
class ContactVelocities : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::ControllerOptions<S, 5, 5> config{model};
  inhand::HandData<S, 5, 5> data{model};
  inhand::FixedOrDynamicArray<inhand::CompositeState<S>, 5> state{};
  inhand::ControllerOutput<S, 5, 5> out{model};
  inhand::Pose<S> pose;
  const S dt = S(0.001);

  ContactVelocities() {
    out.finger[0].active = true;
    out.finger[0].force_target = S(1.5);
    out.finger[0].force_measured = S(1);
    data.finger[0].contact_point = inhand::Vector3<S>(S(0.02), S(0), S(0));
    data.finger[0].contact_normal = inhand::Vector3<S>(S(-1), S(0), S(0));
    for (auto& s : state) s.reset();
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ContactVelocities, Scalars);

TYPED_TEST(ContactVelocities, CompositeLawOfEachActiveFinger) {
  using S = TypeParam;
  this->out.object_step.translation = inhand::Vector3<S>(S(0), S(0.001), S(0));
  inhand::contactVelocities(this->config, this->data, this->pose, true, this->dt, this->state, this->out);
  const auto& fo = this->out.finger[0];
  EXPECT_NEAR(double(fo.contact_target.y()), 0.001, 1e-6);
  inhand::CompositeState<S> expected_state;
  const auto expected =
      inhand::compositeControl(this->config.gains[0], this->data.finger[0].contact_point, fo.contact_target,
                               this->data.finger[0].contact_normal, S(1.5), S(1), this->dt, expected_state);
  EXPECT_EQ(fo.velocity.total, expected.total);
  EXPECT_EQ(fo.force_integral, expected_state.integral);
  EXPECT_EQ(this->state[0].integral, expected_state.integral);
  EXPECT_EQ(this->out.finger[1].velocity.total, inhand::Vector3<S>::Zero());  // inactive
}

TYPED_TEST(ContactVelocities, WithoutAPoseTheContactStaysItsOwnTarget) {
  using S = TypeParam;
  this->out.object_step.translation = inhand::Vector3<S>(S(0), S(0.001), S(0));
  inhand::contactVelocities(this->config, this->data, this->pose, false, this->dt, this->state, this->out);
  EXPECT_EQ(this->out.finger[0].contact_target, this->data.finger[0].contact_point);
  EXPECT_EQ(this->out.finger[0].velocity.position_part, inhand::Vector3<S>::Zero());
}

TYPED_TEST(ContactVelocities, NonFiniteGainsGiveZeroVelocity) {
  using S = TypeParam;
  this->config.gains[0].kPp = std::numeric_limits<S>::quiet_NaN();
  this->state[0].integral = S(1);
  inhand::contactVelocities(this->config, this->data, this->pose, true, this->dt, this->state, this->out);
  EXPECT_EQ(this->out.finger[0].velocity.total, inhand::Vector3<S>::Zero());
  EXPECT_EQ(this->state[0].integral, S(0));
}

}  // namespace
