// Grip adaptation: the triggers raise the scale at their rates up to
// max_scale, the relaxation lets it fall after a quiet spell, and off (or
// with a bad max_scale) nothing changes.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <vector>

#include "test_support.hpp"

namespace {

template <typename S>
class GripAdaptation : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(GripAdaptation, Scalars);

TYPED_TEST(GripAdaptation, OffChangesNothing) {
  using S = TypeParam;
  inhand::GripAdaptationOptions<S> grip;
  inhand::GripAdaptationState<S> st;
  inhand::resetGripAdaptation(grip, st);
  EXPECT_FALSE(inhand::updateGripAdaptation(grip, true, true, inhand::Vector3<S>(1, 0, 0), S(0.001), st));
  EXPECT_EQ(st.scale, S(1));
  EXPECT_EQ(inhand::gripScale(grip, st), S(1));
  grip.enabled = true;
  grip.max_scale = std::numeric_limits<S>::quiet_NaN();
  EXPECT_FALSE(inhand::updateGripAdaptation(grip, true, true, inhand::Vector3<S>(1, 0, 0), S(0.001), st));
  EXPECT_EQ(st.scale, S(1));
}

TYPED_TEST(GripAdaptation, SlipAndPositionRaiseTheScaleUpToTheMaximum) {
  using S = TypeParam;
  inhand::GripAdaptationOptions<S> grip;
  grip.enabled = true;
  inhand::GripAdaptationState<S> st;
  inhand::resetGripAdaptation(grip, st);
  const S dt(0.01);
  const inhand::Vector3<S> small(S(0.001), 0, 0), large(S(0.01), 0, 0);
  // Slip: slip_rate per second.
  EXPECT_TRUE(inhand::updateGripAdaptation(grip, true, true, small, dt, st));
  EXPECT_NEAR(double(st.scale), 1 + 20 * 0.01, 1e-6);
  // Position: rate per second, only with feedback and beyond position_error.
  const S before = st.scale;
  EXPECT_FALSE(inhand::updateGripAdaptation(grip, false, true, small, dt, st));
  EXPECT_FALSE(inhand::updateGripAdaptation(grip, false, false, large, dt, st));
  EXPECT_EQ(st.scale, before);
  EXPECT_TRUE(inhand::updateGripAdaptation(grip, false, true, large, dt, st));
  EXPECT_NEAR(double(st.scale - before), 2 * 0.01, 1e-6);
  // Both: the faster rate. Then the bound.
  for (int k = 0; k < 100; ++k) (void)inhand::updateGripAdaptation(grip, true, true, large, dt, st);
  EXPECT_EQ(st.scale, grip.max_scale);
  EXPECT_EQ(inhand::gripScale(grip, st), grip.max_scale);
  EXPECT_FALSE(inhand::updateGripAdaptation(grip, true, true, large, dt, st));  // at the bound: not raised
}

TYPED_TEST(GripAdaptation, RelaxesAfterAQuietSpellUntilATriggerEndsIt) {
  using S = TypeParam;
  inhand::GripAdaptationOptions<S> grip;
  grip.enabled = true;
  grip.start_scale = S(2);
  grip.relax_delay = S(0.1);
  grip.relax_rate = S(1);
  inhand::GripAdaptationState<S> st;
  inhand::resetGripAdaptation(grip, st);
  EXPECT_EQ(st.scale, S(2));
  const S dt(0.01);
  const inhand::Vector3<S> zero = inhand::Vector3<S>::Zero();
  for (int k = 0; k < 10; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  EXPECT_EQ(st.scale, S(2));  // quiet for 0.1 s: not yet past the delay
  for (int k = 0; k < 20; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  EXPECT_LT(st.scale, S(2));
  EXPECT_TRUE(st.fell);
  // A slip raises it again and, with relax_once, ends the relaxation.
  EXPECT_TRUE(inhand::updateGripAdaptation(grip, true, true, zero, dt, st));
  EXPECT_TRUE(st.relaxed);
  const S raised = st.scale;
  for (int k = 0; k < 100; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  EXPECT_EQ(st.scale, raised);
  // Without relax_once each quiet spell falls again.
  grip.relax_once = false;
  inhand::resetGripAdaptation(grip, st);
  for (int k = 0; k < 30; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  (void)inhand::updateGripAdaptation(grip, true, true, zero, dt, st);
  const S again = st.scale;
  for (int k = 0; k < 30; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  EXPECT_LT(st.scale, again);
  for (int k = 0; k < 1000; ++k) (void)inhand::updateGripAdaptation(grip, false, true, zero, dt, st);
  EXPECT_EQ(st.scale, S(1));  // never below 1
}

TYPED_TEST(GripAdaptation, StartScaleIsClampedIntoItsRange) {
  using S = TypeParam;
  inhand::GripAdaptationOptions<S> grip;
  grip.start_scale = S(10);
  EXPECT_EQ(inhand::gripStartScale(grip), grip.max_scale);
  grip.start_scale = S(0.5);
  EXPECT_EQ(inhand::gripStartScale(grip), S(1));
  grip.start_scale = std::numeric_limits<S>::quiet_NaN();
  EXPECT_EQ(inhand::gripStartScale(grip), S(1));
  grip.start_scale = S(2);
  grip.max_scale = S(0.5);
  EXPECT_EQ(inhand::gripStartScale(grip), S(1));
}

}  // namespace

namespace {

TYPED_TEST(GripAdaptation, TheCeilingKeepsTheLargestDesiredForceWithinTheFingerMaximum) {
  using S = TypeParam;
  inhand::GripAdaptationOptions<S> grip;
  grip.enabled = true;
  grip.max_scale = S(3);
  EXPECT_EQ(inhand::gripCeiling(grip, S(2)), S(3)) << "no maximum: max_scale";
  grip.max_finger_force = S(5);
  EXPECT_EQ(inhand::gripCeiling(grip, S(2)), S(2.5));
  EXPECT_EQ(inhand::gripCeiling(grip, S(1)), S(3)) << "max_scale binds first";
  EXPECT_NEAR(inhand::gripCeiling(grip, S(6)), S(5) / S(6), S(1e-6)) << "the maximum wins over a desired force";
  EXPECT_EQ(inhand::gripCeiling(grip, std::numeric_limits<S>::quiet_NaN()), S(3));
  EXPECT_EQ(inhand::gripCeiling(grip, S(0)), S(3));
  const std::vector<S> desired{S(1), S(2), S(0.5)};
  EXPECT_EQ(inhand::gripCeilingFor(grip, desired), S(2.5));
  // Start at the ceiling (infinity), and never grow past it.
  grip.start_scale = std::numeric_limits<S>::infinity();
  inhand::GripAdaptationState<S> st;
  inhand::resetGripAdaptation(grip, st, S(2.5));
  EXPECT_EQ(st.scale, S(2.5));
  for (int k = 0; k < 100; ++k)
    (void)inhand::updateGripAdaptation(grip, true, true, inhand::Vector3<S>(1, 0, 0), S(0.01), st, S(2.5));
  EXPECT_EQ(st.scale, S(2.5));
  // A lower ceiling (the desired forces grew) pulls the scale down to it.
  (void)inhand::updateGripAdaptation(grip, false, false, inhand::Vector3<S>(inhand::Vector3<S>::Zero()), S(0.01), st,
                                     S(2));
  EXPECT_EQ(st.scale, S(2));
  grip.start_scale = -std::numeric_limits<S>::infinity();
  inhand::resetGripAdaptation(grip, st, S(2.5));
  EXPECT_EQ(st.scale, S(1));
  // Below 1: the scale stays at the ceiling, whatever the triggers and the relaxation.
  grip.start_scale = S(2);
  grip.relax_delay = S(0);
  inhand::resetGripAdaptation(grip, st, S(0.5));
  EXPECT_EQ(st.scale, S(0.5));
  for (int k = 0; k < 100; ++k)
    (void)inhand::updateGripAdaptation(grip, k % 2 == 0, true, inhand::Vector3<S>(1, 0, 0), S(0.01), st, S(0.5));
  EXPECT_EQ(st.scale, S(0.5));
}

}  // namespace
