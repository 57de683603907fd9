// The controller's defaults are the settings the closed-loop experiments run
// with, and ControllerOptions::paper() is the paper's position law on top of
// them (what paper_experiment --paper-law runs).
#include <gtest/gtest.h>

#include "test_support.hpp"

namespace {

template <typename S>
class ControllerDefaults : public ::testing::Test {};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(ControllerDefaults, Scalars);

TYPED_TEST(ControllerDefaults, AreTheExperimentsSettings) {
  using S = TypeParam;
  const auto model = inhand::shadowHand<S>();
  const inhand::ControllerOptions<S, 5, 5> config(model);
  EXPECT_TRUE(config.velocity_feedforward);
  for (const auto& g : config.gains) {
    EXPECT_EQ(g.kPp, S(0.1));
    EXPECT_EQ(g.kPf, S(0.02));
    EXPECT_EQ(g.kIf, S(0));
  }
  for (const S f : config.desired_force) EXPECT_EQ(f, S(1));
  EXPECT_EQ(config.planner.type, inhand::ForcePlannerType::kGeneral);
  EXPECT_EQ(config.planner.balance_weight, S(100));
  EXPECT_FALSE(config.planner.balance_moment);
  EXPECT_EQ(config.planner.opposing_finger, inhand::kShadowTH);
  EXPECT_EQ(config.motion.max_linear_speed, S(0.05));
  EXPECT_EQ(config.motion.max_angular_speed, S(3));
  EXPECT_EQ(config.force_rigid_rejection, S(0));
  EXPECT_FALSE(config.grip.enabled);
  EXPECT_FALSE(config.load.enabled);
}

TYPED_TEST(ControllerDefaults, PaperIsThePapersPositionLawOnTheDefaults) {
  using S = TypeParam;
  const auto model = inhand::shadowHand<S>();
  const inhand::ControllerOptions<S, 5, 5> defaults(model);
  const auto paper = inhand::ControllerOptions<S, 5, 5>::paper(model);
  EXPECT_FALSE(paper.velocity_feedforward);
  EXPECT_EQ(paper.motion.max_angular_speed, S(1));
  EXPECT_EQ(paper.motion.max_linear_speed, defaults.motion.max_linear_speed);
  for (std::size_t f = 0; f < paper.gains.size(); ++f) {
    EXPECT_EQ(paper.gains[f].kPp, S(0.3));
    EXPECT_EQ(paper.gains[f].kPf, defaults.gains[f].kPf);
    EXPECT_EQ(paper.gains[f].kIf, defaults.gains[f].kIf);
    EXPECT_EQ(paper.desired_force[f], defaults.desired_force[f]);
  }
  EXPECT_EQ(paper.planner.type, defaults.planner.type);
  EXPECT_EQ(paper.planner.balance_weight, defaults.planner.balance_weight);
}

// The run-time-sized controller has the same defaults.
TEST(ControllerDefaultsDynamic, MatchTheFixedSizeOnes) {
  const auto model = inhand::shadowHand<double>().resized<inhand::Dynamic, inhand::Dynamic>();
  const inhand::ControllerOptions<double, inhand::Dynamic, inhand::Dynamic> config(model);
  ASSERT_EQ(config.gains.size(), std::size_t(5));
  EXPECT_EQ(config.gains[4].kPp, 0.1);
  EXPECT_TRUE(config.velocity_feedforward);
  EXPECT_EQ(config.planner.opposing_finger, 4);
  const auto paper = inhand::ControllerOptions<double, inhand::Dynamic, inhand::Dynamic>::paper(model);
  EXPECT_EQ(paper.gains[2].kPp, 0.3);
  EXPECT_FALSE(paper.velocity_feedforward);
}

}  // namespace
