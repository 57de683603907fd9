// The hand model template: validation, conversions between scalars and sizes,
// the Shadow wrist mount, couplings and limits as data; the three-finger
// hand's grasp postures.
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <stdexcept>

#include "test_support.hpp"

namespace {

using inhand::Dynamic;
using inhand::Status;
using namespace inhand_test;

TEST(HandModel, BuiltInModelsAreValid) {
  EXPECT_EQ(inhand::shadowHand<double>().validate(), "");
  EXPECT_EQ(inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kPad}).validate(), "");
  EXPECT_EQ(inhand::allegroHand<double>().validate(), "");
  EXPECT_EQ(inhand::threeFingerHand<double>().validate(), "");
}

// The three-finger hand holds the simulator's objects: in these postures (palm
// frame, objects in front of the palm) the three fingertip spheres touch the
// object, F1 and F2 from above and the thumb from below, each pad (-y of the
// distal link) facing it, the thumb's normal opposite the sum of the fingers',
// every joint 0.15 rad or more inside its limits and the two finger pads apart.
TEST(HandModel, ThreeFingerHandPosturesHoldTheObjects) {
  const auto hand = inhand::threeFingerHand<double>();
  inhand::HandData<double, 3, 4> data(hand);
  struct Grasp {
    const char* object;
    double centre_y, centre_z, theta;  // centre (0, y, z) [m]; grasp axis (0, cos theta, sin theta)
    double q[12];
  };
  const Grasp grasps[] = {
      {"sphere r 25 mm",
       -0.045,
       0.105,
       1.55,
       {0.0678, -0.0474, 1.2170, 0.3805, 0.0678, -0.0474, 1.2170, 0.3805, 1.2186, -0.7545, 1.1217, 0.0078}},
      {"cylinder r 14 mm along x",
       -0.045,
       0.105,
       1.50,
       {0, -0.0066, 1.0910, 0.8906, 0, -0.0066, 1.0910, 0.8906, 1.2064, -0.5793, 1.0667, 0.0376}},
      {"box 40 mm across the grasp axis",
       -0.0525,
       0.11,
       1.25,
       {0, 0.0310, 0.8318, 0.8871, 0, 0.0310, 0.8318, 0.8871, 1.0308, -0.3270, 0.6900, 0.0120}},
  };
  for (int g = 0; g < 3; ++g) {
    const Grasp& k = grasps[g];
    SCOPED_TRACE(k.object);
    const Eigen::Vector3d centre(0, k.centre_y, k.centre_z);
    const Eigen::Vector3d axis(0, std::cos(k.theta), std::sin(k.theta));
    Eigen::VectorXd q(12);
    for (int i = 0; i < 12; ++i) q[i] = k.q[i];
    ASSERT_EQ(inhand::forwardKinematics(hand, data, q), Status::kOk);
    Eigen::Vector3d normal[3];  // from each fingertip into the object
    for (int f = 0; f < 3; ++f) {
      const auto& chain = hand.fingers[std::size_t(f)];
      const Eigen::Vector3d c = data.finger[std::size_t(f)].link.back().act(chain.fingertip.center);
      double distance = 0;  // from the sphere centre to the object's surface [m]
      if (g == 0) {
        normal[f] = (centre - c).normalized();
        distance = (centre - c).norm() - 0.025;
      } else {
        Eigen::Vector3d radial = centre - c;
        radial.x() = 0;
        normal[f] = g == 1 ? radial.normalized() : Eigen::Vector3d(f == inhand::kThreeFingerTH ? axis : -axis);
        distance = g == 1 ? radial.norm() - 0.014 : std::abs(radial.dot(axis)) - 0.02;
      }
      EXPECT_NEAR(distance, chain.fingertip.radius, 5e-5) << chain.name;
      const Eigen::Vector3d local = data.finger[std::size_t(f)].link.back().rotation.transpose() * normal[f];
      EXPECT_GT(-local.y(), std::cos(0.6)) << chain.name << ": the pad does not face the object";
    }
    EXPECT_GT(normal[inhand::kThreeFingerF1].dot(-axis), 0.8);
    EXPECT_GT(normal[inhand::kThreeFingerTH].dot(-(normal[0] + normal[1]).normalized()), std::cos(0.01));
    EXPECT_GE(std::min((q - hand.lowerLimits()).minCoeff(), (hand.upperLimits() - q).minCoeff()), 0.15);
    const double gap = (data.finger[0].link.back().act(hand.fingers[0].fingertip.center) -
                        data.finger[1].link.back().act(hand.fingers[1].fingertip.center))
                           .norm() -
                       2 * hand.fingers[0].fingertip.radius;
    EXPECT_GE(gap, 0.002);
  }
}

TEST(HandModel, ValidationNamesTheProblem) {
  auto m = inhand::shadowHand<double>();
  m.fingers[1].joints[2].axis = Eigen::Vector3d(1, 1, 0);
  EXPECT_NE(m.validate().find("MFJ2"), std::string::npos);
  EXPECT_NE(m.validate().find("unit"), std::string::npos);
  EXPECT_THROW(m.checkValid(), std::invalid_argument);

  m = inhand::shadowHand<double>();
  m.fingers[4].joints[0].lower = 2.0;
  EXPECT_NE(m.validate().find("THJ5"), std::string::npos);

  m = inhand::shadowHand<double>();
  m.fingers[0].joints[0].origin.rotation(0, 0) = 2.0;
  EXPECT_NE(m.validate().find("orthonormal"), std::string::npos);

  m = inhand::shadowHand<double>();
  m.couplings[0].joints[0] = 99;
  EXPECT_NE(m.validate().find("FFJ0"), std::string::npos);

  inhand::HandModel<double, Dynamic, Dynamic> empty;
  EXPECT_EQ(empty.validate(), "model has no fingers");
  EXPECT_THROW((inhand::HandModel<double, Dynamic, Dynamic>(0)), std::invalid_argument);
  EXPECT_THROW((inhand::HandModel<double, 5, 5>(4)), std::invalid_argument);
}

TEST(HandModel, SizesAndOrderingOfTheShadowHand) {
  const auto m = inhand::shadowHand<double>();
  EXPECT_EQ(m.numFingers(), 5);
  EXPECT_EQ(m.nq(), 22);
  EXPECT_EQ(m.fingers[inhand::kShadowFF].numJoints(), 4);
  EXPECT_EQ(m.fingers[inhand::kShadowLF].numJoints(), 5);
  EXPECT_EQ(m.fingers[inhand::kShadowTH].numJoints(), 5);
  EXPECT_EQ(m.fingerOffset(inhand::kShadowTH), 17);
  EXPECT_EQ(m.jointIndex("FFJ4"), 0);
  EXPECT_EQ(m.jointIndex("LFJ5"), 12);
  EXPECT_EQ(m.jointIndex("THJ1"), 21);
  EXPECT_EQ(m.jointIndex("nope"), -1);
  EXPECT_EQ(m.fingerIndex("TH"), inhand::kShadowTH);
  EXPECT_EQ(m.lowerLimits()[m.jointIndex("THJ4")], 0.0);
  EXPECT_DOUBLE_EQ(m.upperLimits()[m.jointIndex("FFJ3")], 1.5708);
  EXPECT_DOUBLE_EQ(m.velocityLimits()[m.jointIndex("THJ5")], 4.0);
  // Couplings J0 = J2 + J1 as data, with indices into q.
  ASSERT_EQ(m.couplings.size(), 4u);
  EXPECT_EQ(m.couplings[0].name, "FFJ0");
  EXPECT_EQ(m.couplings[0].joints, (std::vector<int>{m.jointIndex("FFJ2"), m.jointIndex("FFJ1")}));
  EXPECT_EQ(m.couplings[3].joints, (std::vector<int>{m.jointIndex("LFJ2"), m.jointIndex("LFJ1")}));
  EXPECT_DOUBLE_EQ(m.couplings[3].upper, 3.1415);
}

TEST(HandModel, CastAndResizeRoundTrip) {
  const auto m = inhand::shadowHand<double>();
  const auto dyn = m.resized<Dynamic, Dynamic>();
  EXPECT_EQ(dyn.nq(), m.nq());
  const auto back = dyn.resized<5, 5>();
  const auto f = m.cast<float>();
  EXPECT_EQ(f.validate(), "");
  std::mt19937 rng(3);
  inhand::HandData<double, 5, 5> d1(m), d2(back);
  inhand::HandData<double, Dynamic, Dynamic> d3(dyn);
  inhand::HandData<float, 5, 5> d4(f);
  for (int i = 0; i < 50; ++i) {
    const Eigen::VectorXd q = randomConfiguration(m, rng);
    ASSERT_EQ(inhand::forwardKinematics(m, d1, q), Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(back, d2, q), Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(dyn, d3, q), Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(f, d4, q.cast<float>().eval()), Status::kOk);
    for (int fi = 0; fi < 5; ++fi) {
      EXPECT_EQ(d1.finger[fi].tip.translation, d2.finger[fi].tip.translation);
      EXPECT_EQ(d1.finger[fi].tip.translation, d3.finger[fi].tip.translation);
      EXPECT_LT((d1.finger[fi].tip.translation - d4.finger[fi].tip.translation.cast<double>()).norm(), 1e-6);
    }
  }
  // LF and TH have 5 joints: a 4-joint bound cannot hold them; 4 fingers cannot hold 5.
  EXPECT_THROW((m.resized<5, 4>()), std::length_error);
  EXPECT_THROW((dyn.resized<4, 5>()), std::length_error);
  // The check behind it names what does not fit.
  EXPECT_TRUE((dyn.fits<5, 5>()));
  EXPECT_EQ((dyn.sizeMismatch<5, 5>()), "");
  EXPECT_NE((dyn.sizeMismatch<5, 4>().find("finger 'LF' has 5 joints")), std::string::npos);
  EXPECT_NE((dyn.sizeMismatch<4, 5>().find("5 fingers")), std::string::npos);
}

TEST(HandModel, ShadowWristMountAddsSharedColumns) {
  const auto palm = inhand::shadowHand<double>();
  const auto wrist = inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf});
  EXPECT_EQ(wrist.numMountJoints(), 2);
  EXPECT_EQ(wrist.nq(), 24);
  EXPECT_EQ(wrist.root_name, "rh_forearm");
  inhand::HandData<double, 5, 5> d(wrist), dp(palm);
  // At q = 0: forearm -> palm is a translation (0.01, 0, 0.21301 + 0.034) and a 90 deg turn about z.
  ASSERT_EQ(inhand::forwardKinematics(wrist, d, Eigen::VectorXd::Zero(24)), Status::kOk);
  EXPECT_LT((d.finger[0].tip.translation - Eigen::Vector3d(0.01, 0.033, 0.43801)).norm(), 1e-12);

  std::mt19937 rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(wrist, rng);
    ASSERT_EQ(inhand::forwardKinematics(wrist, d, q), Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(palm, dp, q.tail(22)), Status::kOk);
    const int f = trial % 5;
    // The same finger seen from the palm equals the palm-rooted model.
    EXPECT_LT((d.palm.actInverse(d.finger[f].tip.translation) - dp.finger[f].tip.translation).norm(), 1e-12);
    const Eigen::Vector3d local = wrist.fingers[f].fingertip.center;
    ASSERT_EQ(inhand::setContact(wrist, d, f, d.finger[f].link.back().act(local)), Status::kOk);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(wrist, d)));
    inhand::computeHandJacobian(wrist, d);
    // Mount columns against central differences.
    for (int k = 0; k < 2; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[k] += 1e-6;
      qm[k] -= 1e-6;
      inhand::HandData<double, 5, 5> a(wrist), b(wrist);
      ASSERT_EQ(inhand::forwardKinematics(wrist, a, qp), Status::kOk);
      ASSERT_EQ(inhand::forwardKinematics(wrist, b, qm), Status::kOk);
      const Eigen::Vector3d fdcol = (a.finger[f].link.back().act(local) - b.finger[f].link.back().act(local)) / 2e-6;
      EXPECT_LT((d.finger[f].mount_jacobian.col(k) - fdcol).norm(), 1e-8);
      EXPECT_EQ((d.hand_jacobian.block<3, 1>(3 * f, k)), d.finger[f].mount_jacobian.col(k));
    }
    inhand::clearContact(d, f);
  }
}

}  // namespace
