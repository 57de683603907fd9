// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The hands the harness simulates (inhand_sim/hands.hpp): each built-in hand
// is usable, its model in the harness's palm frame is the library's model
// carried by its mount, and both engines build the hand the library's
// forward kinematics describes.
#include <gtest/gtest.h>

#include <memory>
#include <random>
#include <string>

#include "inhand_sim/hands.hpp"
#include "inhand_sim/mujoco_engine.hpp"
#include "inhand_sim/simulation.hpp"
#include "test_support.hpp"

namespace {

using inhand_sim::SimHand;

SimHand hand(const std::string& name) {
  SimHand h;
  std::string error;
  EXPECT_TRUE(inhand_sim::findSimHand(name, h, error)) << error;
  return h;
}

TEST(SimHands, EveryBuiltInHandIsUsable) {
  ASSERT_FALSE(inhand_sim::builtInHands().empty());
  for (const std::string& name : inhand_sim::builtInHands()) {
    const SimHand h = hand(name);
    EXPECT_EQ(h.name, name);
    EXPECT_EQ(h.validate(), "") << name;
    EXPECT_GE(h.grasp.fingers.size(), 3u) << name;
  }
}

TEST(SimHands, AnUnknownNameIsRefusedWithTheKnownOnes) {
  SimHand h;
  std::string error;
  EXPECT_FALSE(inhand_sim::findSimHand("barrett", h, error));
  EXPECT_NE(error.find("barrett"), std::string::npos);
  EXPECT_NE(error.find("shadow"), std::string::npos);
}

TEST(SimHands, ValidateNamesWhatIsWrong) {
  SimHand h = inhand_sim::shadowSimHand();
  h.grasp.thumb = 3;  // LF: not among the grasping fingers
  EXPECT_NE(h.validate().find("thumb"), std::string::npos);
  h = inhand_sim::shadowSimHand();
  h.grasp.start_posture.resize(3);
  EXPECT_NE(h.validate().find("start posture"), std::string::npos);
  h = inhand_sim::shadowSimHand();
  h.grasp.pad_normal[0] *= 2;
  EXPECT_NE(h.validate().find("unit"), std::string::npos);
  h = inhand_sim::shadowSimHand();
  h.grasp.object_gap_min = -0.01;
  EXPECT_NE(h.validate().find("gap"), std::string::npos);
}

// The Shadow hand is simulated in its own palm frame: its model is the
// library's, number for number (the demo's results do not change).
TEST(SimHands, TheShadowHandIsTheLibrarysModelUnmounted) {
  const SimHand h = inhand_sim::shadowSimHand();
  const auto ref = inhand::shadowHand<double>();
  ASSERT_EQ(h.model.numFingers(), ref.numFingers());
  for (int f = 0; f < ref.numFingers(); ++f)
    for (int j = 0; j < ref.fingers[std::size_t(f)].numJoints(); ++j) {
      const auto& a = h.model.fingers[std::size_t(f)].joints[std::size_t(j)];
      const auto& b = ref.fingers[std::size_t(f)].joints[std::size_t(j)];
      EXPECT_EQ(a.origin.translation, b.origin.translation);
      EXPECT_EQ(a.origin.rotation, b.origin.rotation);
      EXPECT_EQ(a.axis, b.axis);
    }
}

// A mounted hand's frames are the library model's, carried by the mount.
TEST(SimHands, TheAllegroHandIsTheLibrarysModelCarriedByItsMount) {
  const SimHand h = inhand_sim::allegroSimHand();
  const auto ref = inhand::allegroHand<double>();
  EXPECT_NEAR((h.mount.rotation * Eigen::Vector3d::UnitX() - Eigen::Vector3d(0, -1, 0)).norm(), 0, 1e-15)
      << "the Allegro palm's +x (its front) is the harness's -y";
  inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> mounted(h.model);
  inhand::HandData<double, 4, 4> own(ref);
  std::mt19937 rng(3);
  double worst = 0;
  for (int trial = 0; trial < 50; ++trial) {
    const Eigen::VectorXd q = inhand_test::randomConfiguration(ref, rng);
    ASSERT_EQ(inhand::forwardKinematics(h.model, mounted, q), inhand::Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(ref, own, q), inhand::Status::kOk);
    for (int f = 0; f < ref.numFingers(); ++f) {
      const inhand::Pose<double> a = mounted.finger[std::size_t(f)].tip;
      const inhand::Pose<double> b = h.mount * own.finger[std::size_t(f)].tip;
      worst = std::max(worst, (a.translation - b.translation).norm());
      worst = std::max(worst, (a.rotation - b.rotation).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, 1e-14);
}

// The pad normals say where the pads are: at the start posture every
// grasping finger's pad faces away from the palm or down, toward where the
// object will be (not into the palm's face).
TEST(SimHands, PadsFaceAwayFromThePalmAtTheStartPosture) {
  for (const std::string& name : inhand_sim::builtInHands()) {
    const SimHand h = hand(name);
    inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> data(h.model);
    ASSERT_EQ(inhand::forwardKinematics(h.model, data, h.grasp.start_posture), inhand::Status::kOk);
    for (int f : h.grasp.fingers) {
      if (f == h.grasp.thumb) continue;
      const Eigen::Vector3d pad = data.finger[std::size_t(f)].link.back().rotation * h.grasp.pad_normal[std::size_t(f)];
      EXPECT_LT(pad.y() + pad.z(), 0) << name << " finger " << f << ": pad " << pad.transpose();
    }
  }
}

/// Largest difference of the engine's link frames from the library's
/// forward kinematics of @p h's model over random postures.
double worstLinkFrameError(inhand_sim::Engine& sim, const SimHand& h, int trials) {
  inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> data(h.model);
  std::mt19937 rng(11);
  double worst = 0;
  for (int trial = 0; trial < trials; ++trial) {
    const Eigen::VectorXd q = inhand_test::randomConfiguration(h.model, rng);
    sim.setJointAngles(q);
    EXPECT_LT((sim.jointAngles() - q).norm(), 1e-12);
    EXPECT_EQ(inhand::forwardKinematics(h.model, data, q), inhand::Status::kOk);
    for (int f = 0; f < h.model.numFingers(); ++f)
      for (int j = 0; j < h.model.fingers[std::size_t(f)].numJoints(); ++j) {
        const inhand::Pose<double> a = data.finger[std::size_t(f)].link[std::size_t(j)];
        const inhand::Pose<double> b = sim.linkPose(f, j);
        worst = std::max(worst, (a.translation - b.translation).norm());
        worst = std::max(worst, (a.rotation - b.rotation).cwiseAbs().maxCoeff());
      }
  }
  return worst;
}

TEST(SimHands, BothEnginesBuildTheHandTheModelDescribes) {
  for (const std::string& name : inhand_sim::builtInHands()) {
    const SimHand h = hand(name);
    inhand_sim::SimOptions options;
    options.with_object = false;
    inhand_sim::HandSimulation simbody(h.model, options);
    EXPECT_EQ(simbody.numFingers(), h.model.numFingers());
    EXPECT_LT(worstLinkFrameError(simbody, h, 50), 1e-12) << name << " on simbody";
    inhand_sim::MujocoSimulation mujoco(h.model, options);
    ASSERT_TRUE(mujoco.error().empty()) << name << ": " << mujoco.error();
    EXPECT_EQ(mujoco.numFingers(), h.model.numFingers());
    EXPECT_LT(worstLinkFrameError(mujoco, h, 20), 1e-9) << name << " on mujoco";
  }
}

}  // namespace
