// Measurement validation: time step and staleness (with the clock's
// re-anchoring), joint angles, contacts and the object pose.
#include <gtest/gtest.h>

#include <limits>

#include "test_support.hpp"

namespace {

template <typename S>
class MeasurementValidation : public ::testing::Test {
 protected:
  inhand::ShadowHandModel<S> model = inhand::shadowHand<S>();
  inhand::ControllerOptions<S, 5, 5> config{model};
  inhand::HandData<S, 5, 5> data{model};
  static constexpr S kNaN = std::numeric_limits<S>::quiet_NaN();

  MeasurementValidation() {
    EXPECT_EQ(inhand::forwardKinematics(model, data, model.neutralConfiguration()), inhand::Status::kOk);
  }
  /// A valid measurement at finger @p f's tip.
  inhand::ContactMeasurement<S> contactAtTip(std::size_t f) const {
    inhand::ContactMeasurement<S> m;
    m.valid = true;
    m.point = data.finger[f].tip.translation;
    m.normal = inhand::Vector3<S>::UnitX();
    m.force = S(1);
    return m;
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(MeasurementValidation, Scalars);

TYPED_TEST(MeasurementValidation, TimeStepAndStaleness) {
  using S = TypeParam;
  inhand::MeasurementClock<S> clock;
  S dt = S(0);
  EXPECT_EQ(inhand::validateTiming(this->config, S(5), this->kNaN, clock, dt), 0u);
  EXPECT_EQ(dt, this->config.period);  // the first cycle
  clock.initialized = true;
  clock.last_time = S(5);
  EXPECT_EQ(inhand::validateTiming(this->config, S(5.002), this->kNaN, clock, dt), 0u);
  EXPECT_NEAR(double(dt), 0.002, 1e-5);
  EXPECT_EQ(clock.last_time, S(5));  // accepted: the caller advances the clock
  // Too small, not finite: rejected, the clock stays.
  EXPECT_EQ(inhand::validateTiming(this->config, S(5), this->kNaN, clock, dt), inhand::kFlagInvalidTimeStep);
  EXPECT_EQ(inhand::validateTiming(this->config, this->kNaN, this->kNaN, clock, dt), inhand::kFlagInvalidTimeStep);
  EXPECT_EQ(clock.last_time, S(5));
  // A pause: rejected, the clock re-anchored.
  EXPECT_EQ(inhand::validateTiming(this->config, S(6), this->kNaN, clock, dt), inhand::kFlagInvalidTimeStep);
  EXPECT_EQ(clock.last_time, S(6));
  // Stale data: rejected, re-anchored; fresh stamped data passes.
  EXPECT_EQ(inhand::validateTiming(this->config, S(6.001), S(5.9), clock, dt), inhand::kFlagStaleInput);
  EXPECT_EQ(clock.last_time, S(6.001));
  EXPECT_EQ(inhand::validateTiming(this->config, S(6.002), S(6.0015), clock, dt), 0u);
}

TYPED_TEST(MeasurementValidation, JointAnglesAreClampedAndChecked) {
  using S = TypeParam;
  using JV = typename inhand::ShadowHandModel<S>::JointVector;
  const JV lo = this->model.lowerLimits(), hi = this->model.upperLimits();
  JV q = this->model.neutralConfiguration(), out;
  EXPECT_EQ(inhand::validateJoints(q, lo, hi, this->config.joint_limit_tolerance, out), 0u);
  EXPECT_EQ(out, q);
  q[3] = hi[3] + S(0.5e-3);  // within the tolerance: clamped, not reported
  EXPECT_EQ(inhand::validateJoints(q, lo, hi, this->config.joint_limit_tolerance, out), 0u);
  EXPECT_EQ(out[3], hi[3]);
  q[4] = lo[4] - S(0.01);
  EXPECT_EQ(inhand::validateJoints(q, lo, hi, this->config.joint_limit_tolerance, out), inhand::kFlagJointsOutOfLimits);
  EXPECT_EQ(out[4], lo[4]);
  const JV kept = out;
  q[0] = this->kNaN;
  EXPECT_EQ(inhand::validateJoints(q, lo, hi, this->config.joint_limit_tolerance, out), inhand::kFlagNonFiniteJoints);
  EXPECT_EQ(out, kept);  // untouched
}

TYPED_TEST(MeasurementValidation, ContactsAreCheckedAndNormalised) {
  using S = TypeParam;
  const inhand::Vector3<S> tip = this->data.finger[0].tip.translation;
  bool ok = false;
  inhand::Vector3<S> n;
  S force;
  inhand::ContactMeasurement<S> m = this->contactAtTip(0);
  EXPECT_EQ(inhand::validateContact(m, tip, this->config, ok, n, force), 0u);
  EXPECT_TRUE(ok);
  m.normal *= S(2);
  m.force = S(-1);
  EXPECT_EQ(inhand::validateContact(m, tip, this->config, ok, n, force),
            inhand::kFlagNonUnitNormal | inhand::kFlagNegativeForce);
  EXPECT_TRUE(ok);
  EXPECT_NEAR(double(n.norm()), 1.0, 1e-6);
  EXPECT_EQ(force, S(0));
  const auto rejected = [&](inhand::ContactMeasurement<S> bad) {
    const std::uint32_t flags = inhand::validateContact(bad, tip, this->config, ok, n, force);
    return flags == inhand::kFlagInvalidContact && !ok;
  };
  m = this->contactAtTip(0);
  auto bad = m;
  bad.point.x() = this->kNaN;
  EXPECT_TRUE(rejected(bad));
  bad = m;
  bad.normal.setZero();
  EXPECT_TRUE(rejected(bad));
  bad = m;
  bad.force = this->config.max_contact_force * S(2);
  EXPECT_TRUE(rejected(bad));
  // The limit is symmetric: an absurd negative force is rejected, not used as 0.
  bad.force = -this->config.max_contact_force * S(2);
  EXPECT_TRUE(rejected(bad));
  bad.force = S(-1e30);
  EXPECT_TRUE(rejected(bad));
  bad.force = -this->config.max_contact_force;  // at the limit: noise, used as 0
  EXPECT_EQ(inhand::validateContact(bad, tip, this->config, ok, n, force), std::uint32_t(inhand::kFlagNegativeForce));
  EXPECT_TRUE(ok);
  EXPECT_EQ(force, S(0));
  bad = m;
  bad.point += inhand::Vector3<S>(this->config.max_contact_offset * S(2), S(0), S(0));
  EXPECT_TRUE(rejected(bad));
  bad = m;
  bad.valid = false;  // no contact: not an error
  EXPECT_EQ(inhand::validateContact(bad, tip, this->config, ok, n, force), 0u);
  EXPECT_FALSE(ok);
}

TYPED_TEST(MeasurementValidation, ContactsAttachToTheDataAndTheOutputs) {
  using S = TypeParam;
  inhand::FixedOrDynamicArray<inhand::ContactMeasurement<S>, 5> contacts{};
  contacts[1] = this->contactAtTip(1);
  contacts[4] = this->contactAtTip(4);
  contacts[2] = this->contactAtTip(2);
  contacts[2].force = this->kNaN;
  inhand::FixedOrDynamicArray<inhand::FingerOutput<S>, 5> out{};
  out[0].active = true;  // from an earlier cycle: starts afresh
  out[0].slip_speed = S(1);
  EXPECT_EQ(inhand::updateContacts(this->model, this->data, contacts, this->config, out), inhand::kFlagInvalidContact);
  for (std::size_t f = 0; f < 5; ++f) {
    const bool expected = f == 1 || f == 4;
    EXPECT_EQ(out[f].active, expected) << f;
    EXPECT_EQ(this->data.finger[f].in_contact, expected) << f;
    EXPECT_EQ(out[f].force_measured, expected ? S(1) : S(0)) << f;
    EXPECT_EQ(out[f].slip_speed, S(0)) << f;
  }
}

TYPED_TEST(MeasurementValidation, ObjectPoseNearTheContactsIsAccepted) {
  using S = TypeParam;
  inhand::FixedOrDynamicArray<inhand::ContactMeasurement<S>, 5> contacts{};
  contacts[0] = this->contactAtTip(0);
  contacts[4] = this->contactAtTip(4);
  inhand::FixedOrDynamicArray<inhand::FingerOutput<S>, 5> out{};
  (void)inhand::updateContacts(this->model, this->data, contacts, this->config, out);
  const inhand::Vector3<S> mid = (contacts[0].point + contacts[4].point) / S(2);
  inhand::Pose<S> pose;
  pose.translation = mid;
  inhand::Vector3<S> centroid;
  EXPECT_EQ(inhand::validateObjectPose(pose, this->data, this->config.max_object_distance, centroid), 0u);
  EXPECT_LT(double((centroid - mid).norm()), 1e-6);
  pose.translation.x() += this->config.max_object_distance * S(2);
  EXPECT_EQ(inhand::validateObjectPose(pose, this->data, this->config.max_object_distance, centroid),
            inhand::kFlagInvalidObjectPose);
  pose.translation = mid;
  pose.rotation(0, 0) = S(2);  // not a rotation
  EXPECT_EQ(inhand::validateObjectPose(pose, this->data, this->config.max_object_distance, centroid),
            inhand::kFlagInvalidObjectPose);
}

}  // namespace
