// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// Hands other than the Shadow in closed loop: the same controller template
// at the hand's own sizes grasps each of the paper's objects, holds it
// through the release, and translates and rotates it within the
// experiments' targets, on the Simbody rig (the reference) with the
// paper's contact noise.
#include <gtest/gtest.h>

#include <string>
#include <tuple>

#include "inhand_sim/experiment.hpp"

namespace {

using Param = std::tuple<std::string, inhand_sim::ObjectShape>;

class OtherHands : public ::testing::TestWithParam<Param> {};

TEST_P(OtherHands, GraspHoldTranslateAndRotateWithinTheTargets) {
  inhand_sim::ExperimentOptions config;
  config.hand.name = std::get<0>(GetParam());
  config.sim.object.shape = std::get<1>(GetParam());
  config.sensing.noise = inhand_sim::NoiseOptions::paper();
  const inhand_sim::ExperimentResult r = inhand_sim::runExperiment(config);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.dropped);
  EXPECT_EQ(r.plan.fingers.size(), config.hand.name == "three_finger" ? 3u : 4u);
  ASSERT_EQ(r.phases.size(), 3u);
  // The hold after the release: within 1 mm of the release pose at its end.
  EXPECT_LE(r.phases[0].final_position, 1e-3);
  // The targets for other hands (exact and noisy sensing alike).
  EXPECT_LE(r.phases[1].rms_task, 0.5e-3) << "translate y RMS [m]";
  EXPECT_LE(r.phases[2].rms_task, 0.01) << "rotate RMS [rad]";
  EXPECT_EQ(r.bad_outputs, 0);
}

std::string paramName(const ::testing::TestParamInfo<Param>& info) {
  return std::get<0>(info.param) + "_" + inhand_sim::toString(std::get<1>(info.param));
}

INSTANTIATE_TEST_SUITE_P(
    Allegro, OtherHands,
    ::testing::Combine(::testing::Values(std::string("allegro")),
                       ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kCylinder,
                                         inhand_sim::ObjectShape::kBox, inhand_sim::ObjectShape::kEllipsoid)),
    paramName);

INSTANTIATE_TEST_SUITE_P(
    ThreeFinger, OtherHands,
    ::testing::Combine(::testing::Values(std::string("three_finger")),
                       ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kCylinder,
                                         inhand_sim::ObjectShape::kBox, inhand_sim::ObjectShape::kEllipsoid)),
    paramName);

}  // namespace
