// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The MuJoCo engine (inhand_sim/mujoco_engine.hpp) against the library and
// the paper's experiments: its hand is the library's model (the link frames
// of its generated MJCF equal the forward kinematics), and the four objects
// are translated and rotated within the experiments' targets.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

#include "inhand_sim/experiment.hpp"
#include "inhand_sim/mujoco_engine.hpp"
#include "sphere_on_finger.hpp"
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

// Both engines: a free 2.5 cm sphere (no gravity) pushed with 1 N onto the
// first finger's pad, always along the line from its centre to the pad
// sphere's (a fixed direction would roll it off), the finger held by stiff
// servos. The sensed normal force is the push in each (the sphere's statics)
// and the two agree within 5 %, the normals within 0.05 rad: the contact
// force, its frame and its sign come out of both engines alike.
TEST(BothEngines, ASpherePushedOntoAFingertipFeelsTheSameNormalForce) {
  const auto model = inhand::shadowHand<double>();
  const auto& tip = model.fingers[0].fingertip;
  inhand_sim::SimOptions options = inhand_test::sphereOnFirstFinger(0.2e-3);
  options.palm_collision = false;
  options.servo.kp = 50;
  options.servo.kd = 0.5;
  const double push = 1.0;  // [N]
  double force[2] = {0, 0};
  Eigen::Vector3d normal[2];
  for (int e = 0; e < 2; ++e) {
    options.engine = e == 0 ? inhand_sim::EngineKind::kSimbody : inhand_sim::EngineKind::kMujoco;
    const auto sim = inhand_sim::makeEngine(model, options);
    ASSERT_TRUE(sim->error().empty()) << sim->error();
    sim->setJointAngles(model.neutralConfiguration());
    int samples = 0;  // the mean over the last 0.1 s
    normal[e].setZero();
    for (int k = 1; k <= 500; ++k) {
      const Eigen::Vector3d pad = sim->linkPose(0, model.fingers[0].numJoints() - 1).act(tip.center);
      sim->setObjectExternalForce(push * (pad - sim->objectPose().translation).normalized());
      ASSERT_TRUE(sim->advanceTo(1e-3 * k)) << sim->name() << ": " << sim->error();
      if (k <= 400 || k % 10 != 0) continue;
      const auto contacts = sim->contacts();
      ASSERT_TRUE(contacts[0].in_contact) << sim->name() << " at t = " << sim->time();
      for (int f = 1; f < 5; ++f) EXPECT_FALSE(contacts[std::size_t(f)].in_contact) << sim->name() << " " << f;
      force[e] += contacts[0].normal_force;
      normal[e] += contacts[0].normal;
      ++samples;
    }
    force[e] /= samples;
    normal[e].normalize();
    EXPECT_NEAR(force[e], push, 0.05 * push) << sim->name();
    std::printf("%s: normal force %.4f N\n", sim->name(), force[e]);
    EXPECT_LT((normal[e] + Eigen::Vector3d::UnitY()).norm(), 0.05) << sim->name();
  }
  EXPECT_NEAR(force[1], force[0], 0.05 * force[0]) << "MuJoCo against Simbody [N]";
  EXPECT_LT(std::acos(std::min(1.0, normal[0].dot(normal[1]))), 0.05) << "[rad]";
}

// The paper's default task (translate, then rotate) on each object with
// MuJoCo: the experiments' exact-sensing targets (translate y RMS <= 0.5 mm,
// rotate RMS <= 0.01 rad) and the object kept (docs/simulation.md, "Two
// engines").
class MujocoExperiment : public ::testing::TestWithParam<inhand_sim::ObjectShape> {};

/// The default experiment on @p shape with MuJoCo, the plain or the coupled hand.
inhand_sim::ExperimentResult runOnMujoco(inhand_sim::ObjectShape shape, bool coupled) {
  inhand_sim::ExperimentOptions config;
  config.sim.engine = inhand_sim::EngineKind::kMujoco;
  config.sim.object.shape = shape;
  config.hand.coupled = coupled;
  return inhand_sim::runExperiment(config);
}

/// Kept, and translated and rotated within the exact-sensing targets.
void expectTrackingTargets(const inhand_sim::ExperimentResult& r) {
  ASSERT_TRUE(r.ok) << r.message;
  EXPECT_FALSE(r.dropped);
  ASSERT_EQ(r.phases.size(), 3u);
  EXPECT_LE(r.phases[1].rms_task, 0.5e-3);
  EXPECT_LE(r.phases[2].rms_task, 0.01);
}

TEST_P(MujocoExperiment, MeetsTheTrackingTargets) {
  const auto r = runOnMujoco(GetParam(), false);
  expectTrackingTargets(r);
  EXPECT_GT(r.grasp.contact_time, 0);
}

std::string shapeName(const ::testing::TestParamInfo<inhand_sim::ObjectShape>& info) {
  return inhand_sim::toString(info.param);
}

INSTANTIATE_TEST_SUITE_P(Objects, MujocoExperiment,
                         ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kCylinder,
                                           inhand_sim::ObjectShape::kBox, inhand_sim::ObjectShape::kEllipsoid),
                         shapeName);

// The same with the coupled hand (J0 = J1 + J2 as one actuator, an equality
// constraint J1 = J2), on the objects where the Simbody rig meets the targets
// coupled (the coupled cylinder misses the rotation on both engines:
// docs/results.md, docs/simulation.md).
class MujocoCoupledExperiment : public ::testing::TestWithParam<inhand_sim::ObjectShape> {};

TEST_P(MujocoCoupledExperiment, MeetsTheTrackingTargets) { expectTrackingTargets(runOnMujoco(GetParam(), true)); }

INSTANTIATE_TEST_SUITE_P(Objects, MujocoCoupledExperiment,
                         ::testing::Values(inhand_sim::ObjectShape::kSphere, inhand_sim::ObjectShape::kBox,
                                           inhand_sim::ObjectShape::kEllipsoid),
                         shapeName);

}  // namespace
