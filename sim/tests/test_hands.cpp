// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// The hands the harness simulates (inhand_sim/hands.hpp): each built-in hand
// is usable, its model in the harness's palm frame is the library's model
// carried by its mount, and both engines build the hand the library's
// forward kinematics describes; the shipped hand description files describe
// the built-in hands, and a bad description is refused with what is wrong.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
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

const std::string kModels = INHAND_SIM_MODELS_DIR;

// The description file shipped beside each hand's URDF gives the built-in
// hand: the same grasp data, number for number, and a model whose frames
// agree with the built-in one to rounding (the URDF's decimals, the mount's
// roll-pitch-yaw).
TEST(SimHands, TheShippedDescriptionsDescribeTheBuiltInHands) {
  const std::pair<const char*, const char*> shipped[] = {
      {"shadow", "shadow_hand"}, {"allegro", "allegro_hand"}, {"three_finger", "three_finger_hand"}};
  for (const auto& [name, file] : shipped) {
    const SimHand ref = hand(name);
    SimHand h;
    std::string error;
    const std::string path = kModels + "/" + file + ".hand.json";
    ASSERT_TRUE(inhand_sim::loadSimHand(path, h, error)) << error;
    EXPECT_EQ(h.name, path);
    EXPECT_EQ(h.grasp.fingers, ref.grasp.fingers) << name;
    EXPECT_EQ(h.grasp.thumb, ref.grasp.thumb) << name;
    EXPECT_EQ(h.grasp.start_posture, ref.grasp.start_posture) << name;
    ASSERT_EQ(h.grasp.pad_normal.size(), ref.grasp.pad_normal.size()) << name;
    for (std::size_t f = 0; f < ref.grasp.pad_normal.size(); ++f)
      EXPECT_EQ(h.grasp.pad_normal[f], ref.grasp.pad_normal[f]) << name << " finger " << f;
    EXPECT_EQ(h.grasp.palm_face_y, ref.grasp.palm_face_y) << name;
    EXPECT_EQ(h.grasp.object_z_min, ref.grasp.object_z_min) << name;
    EXPECT_EQ(h.grasp.object_z_max, ref.grasp.object_z_max) << name;
    EXPECT_EQ(h.grasp.object_gap_min, ref.grasp.object_gap_min) << name;
    EXPECT_EQ(h.grasp.object_gap_max, ref.grasp.object_gap_max) << name;
    EXPECT_EQ(h.grasp.object_x_shifts, ref.grasp.object_x_shifts) << name;
    EXPECT_EQ(h.grasp.thumb_x_shifts, ref.grasp.thumb_x_shifts) << name;
    EXPECT_LT((h.mount.rotation - ref.mount.rotation).cwiseAbs().maxCoeff(), 1e-15) << name;
    ASSERT_EQ(h.model.numFingers(), ref.model.numFingers()) << name;
    ASSERT_EQ(h.model.nq(), ref.model.nq()) << name;
    EXPECT_EQ(h.model.numActuators(), ref.model.numActuators()) << name;
    EXPECT_EQ(h.model.lowerLimits(), ref.model.lowerLimits()) << name;
    EXPECT_EQ(h.model.upperLimits(), ref.model.upperLimits()) << name;
    inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> a(h.model), b(ref.model);
    std::mt19937 rng(5);
    double worst = 0;
    for (int trial = 0; trial < 30; ++trial) {
      const Eigen::VectorXd q = inhand_test::randomConfiguration(ref.model, rng);
      ASSERT_EQ(inhand::forwardKinematics(h.model, a, q), inhand::Status::kOk);
      ASSERT_EQ(inhand::forwardKinematics(ref.model, b, q), inhand::Status::kOk);
      for (int f = 0; f < ref.model.numFingers(); ++f) {
        const inhand::Pose<double>& x = a.finger[std::size_t(f)].tip;
        const inhand::Pose<double>& y = b.finger[std::size_t(f)].tip;
        worst = std::max(worst, (x.translation - y.translation).norm());
        worst = std::max(worst, (x.rotation - y.rotation).cwiseAbs().maxCoeff());
      }
      for (int f = 0; f < ref.model.numFingers(); ++f)
        EXPECT_EQ(h.model.fingers[std::size_t(f)].fingertip.radius, ref.model.fingers[std::size_t(f)].fingertip.radius);
    }
    EXPECT_LT(worst, 1e-12) << name;
  }
}

// --hand takes a URDF whose description lies beside it, and findSimHand()
// resolves paths the way loadSimHand() does.
TEST(SimHands, AUrdfPathFindsTheDescriptionBesideIt) {
  EXPECT_EQ(inhand_sim::handDescriptionPath("a/b/hand.urdf"), "a/b/hand.hand.json");
  EXPECT_EQ(inhand_sim::handDescriptionPath("a/b/hand.hand.json"), "a/b/hand.hand.json");
  SimHand h;
  std::string error;
  ASSERT_TRUE(inhand_sim::findSimHand(kModels + "/allegro_hand.urdf", h, error)) << error;
  EXPECT_EQ(h.model.numFingers(), 4);
  EXPECT_EQ(h.grasp.thumb, inhand::kAllegroTH);
  EXPECT_FALSE(inhand_sim::findSimHand(kModels + "/no_such_hand.urdf", h, error));
  EXPECT_NE(error.find("no_such_hand.hand.json"), std::string::npos) << error;
}

// A description that cannot be used is refused with the file and the key at
// fault; the hand passed in is left as it was.
TEST(SimHands, ABadDescriptionIsRefusedWithWhatIsWrong) {
  const std::filesystem::path dir = std::filesystem::temp_directory_path() / "inhand_test_hand_description";
  std::filesystem::create_directories(dir);
  std::ifstream in(kModels + "/three_finger_hand.hand.json");
  std::string good((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const std::string urdf = "\"urdf\": \"" + kModels + "/three_finger_hand.urdf\"";
  good.replace(good.find("\"urdf\": \"three_finger_hand.urdf\""),
               std::string("\"urdf\": \"three_finger_hand.urdf\"").size(), urdf);
  const auto edited = [&](const std::string& from, const std::string& to) {
    std::string s = good;
    const std::size_t at = s.find(from);
    EXPECT_NE(at, std::string::npos) << from;
    return at == std::string::npos ? s : s.replace(at, from.size(), to);
  };
  const std::pair<std::string, std::string> cases[] = {
      {good, ""},
      {"{ \"format\": ", "is not valid JSON"},
      {edited("\"thumb\": \"TH\"", "\"thumb\": \"T2\""), "grasp.thumb: no finger 'T2' in the model"},
      {edited("\"root_link\"", "\"root\""), "unknown key 'root'"},
      {edited("[1.2, -0.6, 1.0, 0.0]", "[1.2, -0.6, 1.0]"), "grasp.start_posture.TH: needs an array of 4 numbers"},
      {edited("\"f2_tip\"", "\"f9_tip\""), "f9_tip"},
      {edited("three_finger_hand.urdf", "missing.urdf"), "missing.urdf"},
      {edited("\"pad_normal\": [0, -1, 0]", "\"pad_normal\": [0, 0, 0]"),
       "grasp.pad_normal: needs a non-zero direction"},
      {edited("\"fingers\": [\"F1\", \"F2\", \"TH\"]", "\"fingers\": [\"TH\"]"), "fewer than two grasping fingers"},
      {edited("\"inhand-hand 1\"", "\"inhand-hand 2\""), "format: needs to be"},
      {edited("\"thumb_x_shifts\": [0]", "\"thumb_x_shifts\": []"), "need one value or more"},
  };
  int k = 0;
  for (const auto& [contents, expected] : cases) {
    const std::string path = (dir / ("hand" + std::to_string(k++) + ".hand.json")).string();
    std::ofstream(path) << contents;
    SimHand h = inhand_sim::shadowSimHand();
    std::string error;
    const bool ok = inhand_sim::loadSimHand(path, h, error);
    if (expected.empty()) {
      EXPECT_TRUE(ok) << error;
      EXPECT_EQ(h.model.numFingers(), 3);
      continue;
    }
    EXPECT_FALSE(ok) << expected;
    EXPECT_NE(error.find(path), std::string::npos) << error;
    EXPECT_NE(error.find(expected), std::string::npos) << "expected '" << expected << "' in: " << error;
    EXPECT_EQ(h.name, "shadow") << "the hand passed in is unchanged";
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
