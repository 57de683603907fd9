// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The MuJoCo engine (inhand_sim/mujoco_engine.hpp) against the library and
// the paper's experiments: its hand is the library's model (the link frames
// of its generated MJCF equal the forward kinematics), and the four objects
// are translated and rotated within the experiments' targets.
#include <gtest/gtest.h>

#include <random>

#include "inhand_sim/experiment.hpp"
#include "inhand_sim/mujoco_engine.hpp"
#include "test_support.hpp"

namespace {

TEST(MujocoEngine, LinkFramesEqualTheLibrarysForwardKinematics) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions options;
  options.with_object = false;
  inhand_sim::MujocoSimulation sim(model, options);
  ASSERT_TRUE(sim.error().empty()) << sim.error();
  inhand::HandData<double, 5, 5> data(model);
  std::mt19937 rng(5);
  double worst_p = 0, worst_r = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = inhand_test::randomConfiguration(model, rng);
    sim.setJointAngles(q);
    ASSERT_LT((sim.jointAngles() - q).norm(), 1e-12);
    ASSERT_EQ(inhand::forwardKinematics(model, data, q), inhand::Status::kOk);
    for (int f = 0; f < model.numFingers(); ++f)
      for (int j = 0; j < model.fingers[std::size_t(f)].numJoints(); ++j) {
        const inhand::Pose<double> a = data.finger[std::size_t(f)].link[std::size_t(j)];
        const inhand::Pose<double> b = sim.linkPose(f, j);
        worst_p = std::max(worst_p, (a.translation - b.translation).norm());
        worst_r = std::max(worst_r, (a.rotation - b.rotation).cwiseAbs().maxCoeff());
      }
  }
  EXPECT_LT(worst_p, 1e-9) << "[m]";
  EXPECT_LT(worst_r, 1e-9);
}

// The paper's default task (translate, then rotate) on each object with
// MuJoCo: the experiments' exact-sensing targets (translate y RMS <= 0.5 mm,
// rotate RMS <= 0.01 rad) and the object kept (docs/simulation.md, "Two
// engines").
class MujocoExperiment : public ::testing::TestWithParam<inhand_sim::ObjectShape> {};

TEST_P(MujocoExperiment, MeetsTheTrackingTargets) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::ExperimentOptions config;
  config.sim.engine = inhand_sim::EngineKind::kMujoco;
  config.sim.object.shape = GetParam();
  const auto r = inhand_sim::runExperiment(model, config);
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.dropped);
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_LE(r.phases[1].rms_task, 0.5e-3);
  EXPECT_LE(r.phases[2].rms_task, 0.01);
  EXPECT_GT(r.grasp.contact_time, 0);
}

std::string shapeName(const ::testing::TestParamInfo<inhand_sim::ObjectShape>& info) {
  return inhand_sim::toString(info.param);
}

INSTANTIATE_TEST_SUITE_P(Objects, MujocoExperiment,
                         ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kCylinder,
                                           inhand_sim::ObjectShape::kBox, inhand_sim::ObjectShape::kEllipsoid),
                         shapeName);

}  // namespace
