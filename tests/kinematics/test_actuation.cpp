// Actuated coordinates: the Shadow hand's J0 = J1 + J2 couplings as an
// actuator map (A, S with A S = I), and the model checks on couplings.
#include <gtest/gtest.h>

#include <random>
#include <stdexcept>

#include "test_support.hpp"

namespace {

using Actuation = inhand::Actuation<double, 5, 5>;

TEST(Actuation, ShadowHandHasTwentyActuatorsWithTheWrist) {
  const auto with_wrist = inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf});
  const Actuation a(with_wrist);
  EXPECT_EQ(a.numJoints(), 24);
  EXPECT_EQ(a.numActuators(), 20);
  EXPECT_EQ(with_wrist.numActuators(), 20);
  EXPECT_TRUE(a.coupled());
  const auto hand = inhand::shadowHand<double>();
  const Actuation b(hand);
  EXPECT_EQ(b.numActuators(), hand.nq() - 4);
  // FF: FFJ4, FFJ3, FFJ0 (at FFJ2's place); J2 and J1 share it with the split 1/2.
  const int j4 = hand.jointIndex("FFJ4"), j2 = hand.jointIndex("FFJ2"), j1 = hand.jointIndex("FFJ1");
  EXPECT_EQ(b.names()[std::size_t(b.actuatorOf(j4))], "FFJ4");
  EXPECT_EQ(b.actuatorOf(j2), b.actuatorOf(j1));
  EXPECT_EQ(b.names()[std::size_t(b.actuatorOf(j2))], "FFJ0");
  EXPECT_EQ(b.actuatorOf(j2), b.actuatorOf(j4) + 2);
  EXPECT_DOUBLE_EQ(b.split(j2), 0.5);
  EXPECT_DOUBLE_EQ(b.split(j1), 0.5);
  EXPECT_DOUBLE_EQ(b.lowerLimits()[b.actuatorOf(j2)], 0.0);
  EXPECT_DOUBLE_EQ(b.upperLimits()[b.actuatorOf(j2)], 3.1415);
  // 2 rad/s per joint at half the actuator's rate: 4 rad/s.
  EXPECT_DOUBLE_EQ(b.velocityLimits()[b.actuatorOf(j2)], 4.0);
  // The thumb is not coupled: each joint its own actuator, its own limits.
  const int th1 = hand.jointIndex("THJ1");
  EXPECT_EQ(b.names()[std::size_t(b.actuatorOf(th1))], "THJ1");
  EXPECT_DOUBLE_EQ(b.upperLimits()[b.actuatorOf(th1)], hand.upperLimits()[th1]);
}

TEST(Actuation, SplitIsARightInverseAndProjectKeepsTheSum) {
  const auto hand = inhand::shadowHand<double>();
  const Actuation act(hand);
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> u(-1, 1);
  Actuation::JointVector a(act.numActuators()), q, back;
  for (int i = 0; i < a.size(); ++i) a[i] = u(rng);
  ASSERT_TRUE(act.split(a, q));
  ASSERT_TRUE(act.toActuators(q, back));
  EXPECT_LT((back - a).cwiseAbs().maxCoeff(), 1e-15);  // A S = I
  for (const char* f : {"FF", "MF", "RF", "LF"})
    EXPECT_EQ(q[hand.jointIndex(std::string(f) + "J1")], q[hand.jointIndex(std::string(f) + "J2")]);

  Actuation::JointVector r(hand.nq());
  for (int i = 0; i < r.size(); ++i) r[i] = u(rng);
  Actuation::JointVector p = r, ar, ap;
  ASSERT_TRUE(act.project(p));
  ASSERT_TRUE(act.toActuators(r, ar));
  ASSERT_TRUE(act.toActuators(p, ap));
  EXPECT_LT((ar - ap).cwiseAbs().maxCoeff(), 1e-15);
  const int j1 = hand.jointIndex("MFJ1"), j2 = hand.jointIndex("MFJ2"), j3 = hand.jointIndex("MFJ3");
  EXPECT_DOUBLE_EQ(p[j1], 0.5 * (r[j1] + r[j2]));
  EXPECT_EQ(p[j3], r[j3]);
  // Wrong sizes are refused, the output untouched.
  Actuation::JointVector small(3);
  EXPECT_FALSE(act.toActuators(small, ap));
  EXPECT_EQ(ap.size(), act.numActuators());
  EXPECT_FALSE(act.split(small, q));
}

TEST(Actuation, AnExplicitSplitIsUsed) {
  auto hand = inhand::shadowHand<double>();
  hand.couplings[0].split = {0.75, 0.25};  // FFJ2 moves 3x as fast as FFJ1
  const Actuation act(hand);
  EXPECT_DOUBLE_EQ(act.split(hand.jointIndex("FFJ2")), 0.75);
  EXPECT_DOUBLE_EQ(act.split(hand.jointIndex("FFJ1")), 0.25);
  EXPECT_DOUBLE_EQ(act.velocityLimits()[act.actuatorOf(hand.jointIndex("FFJ1"))], 2.0 / 0.75);
}

TEST(Actuation, BadCouplingsAreNamed) {
  const auto expect_bad = [](const inhand::ShadowHandModel<double>& m, const std::string& what) {
    const std::string e = m.validate();
    EXPECT_NE(e.find(what), std::string::npos) << e;
    EXPECT_THROW(Actuation{m}, std::invalid_argument);
  };
  auto m = inhand::shadowHand<double>();
  m.couplings[0].joints[1] = m.jointIndex("MFJ1");
  expect_bad(m, "different fingers");
  m = inhand::shadowHand<double>();
  m.couplings[1].joints[0] = m.couplings[0].joints[0];
  expect_bad(m, "already in coupling 'FFJ0'");
  m = inhand::shadowHand<double>();
  m.couplings[0].coefficients[0] = 0.0;
  expect_bad(m, "non-zero");
  m = inhand::shadowHand<double>();
  m.couplings[0].split = {0.5, 0.6};
  expect_bad(m, "sum(coefficients * split) = 1");
  m = inhand::shadowHand<double>();
  m.couplings[0].split = {1.0};
  expect_bad(m, "one split entry per joint");
  m = inhand::shadowHand<double>();
  m.couplings[0].upper = -1.0;
  expect_bad(m, "lower <= upper");
  auto w = inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf});
  w.couplings[0].joints[0] = 0;  // WRJ2
  expect_bad(w, "mount joint");
}

TEST(Actuation, AModelWithoutCouplingsIsTheIdentity) {
  const auto hand = inhand::allegroHand<double>();
  const inhand::Actuation<double, 4, 4> act(hand);
  EXPECT_FALSE(act.coupled());
  EXPECT_EQ(act.numActuators(), hand.nq());
  inhand::Actuation<double, 4, 4>::JointVector q = hand.neutralConfiguration(), a;
  q[3] = 0.7;
  ASSERT_TRUE(act.toActuators(q, a));
  EXPECT_EQ((a - q).cwiseAbs().maxCoeff(), 0.0);
}

}  // namespace
