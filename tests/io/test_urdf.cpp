// URDF loading (inhand/io/urdf.hpp): the shipped Shadow, Allegro and three-finger URDFs give
// the built-in models (data, forward kinematics, contact Jacobians), every
// error case has its code and names the link or joint, and run-time-sized
// models convert to compile-time sizes when they fit.
#include <gtest/gtest.h>

#include <fstream>
#include <functional>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

#include <inhand/io/urdf.hpp>

#include "test_support.hpp"

#ifndef INHAND_URDF_DIR
#error "INHAND_URDF_DIR must be defined (the inhand::urdf target does it)"
#endif

namespace inhand {
/// Prints an error code by name in GoogleTest messages.
inline void PrintTo(UrdfErrorCode c, std::ostream* os) { *os << toString(c); }
}  // namespace inhand

namespace {

using inhand::Dynamic;
using inhand::Status;
using inhand::UrdfErrorCode;
using inhand_test::randomConfiguration;
using inhand_test::randomUnitVector;

using DynModel = inhand::HandModel<double, Dynamic, Dynamic>;

const std::string kShadowPath = std::string(INHAND_URDF_DIR) + "/shadow_hand.urdf";
const std::string kAllegroPath = std::string(INHAND_URDF_DIR) + "/allegro_hand.urdf";
const std::string kThreeFingerPath = std::string(INHAND_URDF_DIR) + "/three_finger_hand.urdf";

std::string readFile(const std::string& path) {
  std::ifstream in(path);
  EXPECT_TRUE(in.good()) << path;
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

/// @p text with the single occurrence of @p from replaced by @p to.
std::string replaceOnce(std::string text, const std::string& from, const std::string& to) {
  const std::size_t at = text.find(from);
  EXPECT_NE(at, std::string::npos) << "'" << from << "' not found";
  if (at == std::string::npos) return text;
  EXPECT_EQ(text.find(from, at + 1), std::string::npos) << "'" << from << "' found twice";
  return text.replace(at, from.size(), to);
}

/// Runs @p load, expects a UrdfError with @p code whose message contains every
/// string of @p names.
void expectUrdfError(const std::function<void()>& load, UrdfErrorCode code, const std::vector<std::string>& names) {
  try {
    load();
    ADD_FAILURE() << "no error, expected " << inhand::toString(code);
  } catch (const inhand::UrdfError& e) {
    const std::string what = e.what();
    EXPECT_EQ(e.code(), code) << what;
    for (const auto& n : names) EXPECT_NE(what.find(n), std::string::npos) << "'" << n << "' not in: " << what;
  }
}

double poseDistance(const inhand::Pose<double>& a, const inhand::Pose<double>& b) {
  return std::max((a.rotation - b.rotation).cwiseAbs().maxCoeff(),
                  (a.translation - b.translation).cwiseAbs().maxCoeff());
}

/// Every field of two models' joints, tips, spheres and couplings: names and
/// limits exactly, frames to @p tol.
template <typename ModelA, typename ModelB>
void expectSameData(const ModelA& a, const ModelB& b, double tol) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.root_name, b.root_name);
  EXPECT_EQ(a.palm_name, b.palm_name);
  ASSERT_EQ(a.numFingers(), b.numFingers());
  ASSERT_EQ(a.numMountJoints(), b.numMountJoints());
  ASSERT_EQ(a.nq(), b.nq());
  const auto same_joint = [&](const inhand::RevoluteJoint<double>& x, const inhand::RevoluteJoint<double>& y) {
    SCOPED_TRACE(x.name);
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.link_name, y.link_name);
    EXPECT_LT(poseDistance(x.origin, y.origin), tol);
    EXPECT_LT((x.axis - y.axis).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(x.lower, y.lower);
    EXPECT_EQ(x.upper, y.upper);
    EXPECT_EQ(x.velocity_limit, y.velocity_limit);
    EXPECT_EQ(x.effort_limit, y.effort_limit);
    EXPECT_EQ(x.link_mass, y.link_mass);
  };
  for (int k = 0; k < a.numMountJoints(); ++k) same_joint(a.mount[std::size_t(k)], b.mount[std::size_t(k)]);
  for (int f = 0; f < a.numFingers(); ++f) {
    const auto& ca = a.fingers[std::size_t(f)];
    const auto& cb = b.fingers[std::size_t(f)];
    SCOPED_TRACE(ca.name);
    EXPECT_EQ(ca.name, cb.name);
    ASSERT_EQ(ca.numJoints(), cb.numJoints());
    for (int j = 0; j < ca.numJoints(); ++j) same_joint(ca.joints[std::size_t(j)], cb.joints[std::size_t(j)]);
    EXPECT_LT(poseDistance(ca.tip, cb.tip), 1e-15);
    EXPECT_LT((ca.fingertip.center - cb.fingertip.center).cwiseAbs().maxCoeff(), 1e-15);
    EXPECT_EQ(ca.fingertip.radius, cb.fingertip.radius);
  }
  ASSERT_EQ(a.couplings.size(), b.couplings.size());
  for (std::size_t k = 0; k < a.couplings.size(); ++k) {
    EXPECT_EQ(a.couplings[k].name, b.couplings[k].name);
    EXPECT_EQ(a.couplings[k].joints, b.couplings[k].joints);
    EXPECT_EQ(a.couplings[k].coefficients, b.couplings[k].coefficients);
    EXPECT_EQ(a.couplings[k].lower, b.couplings[k].lower);
    EXPECT_EQ(a.couplings[k].upper, b.couplings[k].upper);
  }
}

/// Largest difference between two models' link frames, tip frames and contact
/// Jacobians (frame, mount and hand Jacobians) over @p trials random
/// configurations within the limits, with a contact at a random point of each
/// fingertip sphere.
template <typename ModelA, typename ModelB>
double maxKinematicsDifference(const ModelA& a, const ModelB& b, int trials, unsigned seed) {
  inhand::HandData<double, ModelA::kFingers, ModelA::kMaxJoints> da(a);
  inhand::HandData<double, ModelB::kFingers, ModelB::kMaxJoints> db(b);
  std::mt19937 rng(seed);
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    const Eigen::VectorXd q = randomConfiguration(b, rng);
    EXPECT_EQ(inhand::forwardKinematics(a, da, q), Status::kOk);
    EXPECT_EQ(inhand::forwardKinematics(b, db, q), Status::kOk);
    worst = std::max(worst, poseDistance(da.palm, db.palm));
    for (int f = 0; f < b.numFingers(); ++f) {
      auto& fa = da.finger[std::size_t(f)];
      auto& fb = db.finger[std::size_t(f)];
      worst = std::max(worst, poseDistance(fa.tip, fb.tip));
      for (std::size_t j = 0; j < fb.link.size(); ++j) worst = std::max(worst, poseDistance(fa.link[j], fb.link[j]));
      const auto& sphere = b.fingers[std::size_t(f)].fingertip;
      const Eigen::Vector3d n_local = randomUnitVector(rng);
      const Eigen::Vector3d c_local = sphere.center + sphere.radius * n_local;
      const Eigen::Vector3d c = fb.link.back().act(c_local);
      const Eigen::Vector3d n = fb.link.back().rotation * n_local;
      EXPECT_EQ(inhand::setContact(a, da, f, c, n), Status::kOk);
      EXPECT_EQ(inhand::setContact(b, db, f, c, n), Status::kOk);
    }
    EXPECT_EQ(inhand::computeContactJacobians(a, da), Status::kOk);
    EXPECT_EQ(inhand::computeContactJacobians(b, db), Status::kOk);
    inhand::computeHandJacobian(a, da);
    inhand::computeHandJacobian(b, db);
    for (int f = 0; f < b.numFingers(); ++f) {
      const auto& fa = da.finger[std::size_t(f)];
      const auto& fb = db.finger[std::size_t(f)];
      EXPECT_GT(fb.jacobian.cwiseAbs().maxCoeff(), 1e-3);  // a real Jacobian, not zeros
      worst = std::max(worst, (fa.frame_jacobian - fb.frame_jacobian).cwiseAbs().maxCoeff());
      if (fb.mount_jacobian.size() > 0)
        worst = std::max(worst, (fa.mount_jacobian - fb.mount_jacobian).cwiseAbs().maxCoeff());
    }
    worst = std::max(worst, (da.hand_jacobian - db.hand_jacobian).cwiseAbs().maxCoeff());
  }
  return worst;
}

// --- the shipped URDFs equal the built-in models ------------------------------------

TEST(Urdf, ShadowHandEqualsTheBuiltInModel) {
  const DynModel m = inhand::handModelFromUrdfFile(kShadowPath, inhand::shadowHandUrdfSpec());
  const auto ref = inhand::shadowHand<double>();
  EXPECT_EQ(m.validate(), "");
  expectSameData(m, ref, 1e-15);
  EXPECT_LT(maxKinematicsDifference(m, ref, 200, 1), 1e-12);
  // The J1-mimics-J2 joints became the four J0 = J2 + J1 couplings, indices into q.
  ASSERT_EQ(m.couplings.size(), 4u);
  EXPECT_EQ(m.couplings[1].name, "MFJ0");
  EXPECT_EQ(m.couplings[1].joints, (std::vector<int>{ref.jointIndex("MFJ2"), ref.jointIndex("MFJ1")}));
  EXPECT_EQ(m.couplings[1].coefficients, (std::vector<double>{1.0, 1.0}));
}

TEST(Urdf, ShadowHandWithWristEqualsTheBuiltInModel) {
  const DynModel m = inhand::handModelFromUrdfFile(kShadowPath, inhand::shadowHandUrdfSpec(true));
  const auto ref = inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf});
  EXPECT_EQ(m.numMountJoints(), 2);
  EXPECT_EQ(m.root_name, "rh_forearm");
  expectSameData(m, ref, 1e-15);
  EXPECT_LT(maxKinematicsDifference(m, ref, 200, 2), 1e-12);
}

TEST(Urdf, AllegroHandEqualsTheBuiltInModel) {
  const DynModel m = inhand::handModelFromUrdfFile(kAllegroPath, inhand::allegroHandUrdfSpec());
  const auto ref = inhand::allegroHand<double>();
  EXPECT_EQ(m.validate(), "");
  // The thumb base rotation went through rpy: equal to the quaternion's to round-off.
  expectSameData(m, ref, 1e-15);
  EXPECT_LT(maxKinematicsDifference(m, ref, 200, 3), 1e-12);
  EXPECT_TRUE(m.couplings.empty());
  EXPECT_EQ(m.velocityLimits()[0], std::numeric_limits<double>::infinity());  // velocity="0": unknown
}

TEST(Urdf, ThreeFingerHandEqualsTheBuiltInModel) {
  const DynModel m = inhand::handModelFromUrdfFile(kThreeFingerPath, inhand::threeFingerHandUrdfSpec());
  const auto ref = inhand::threeFingerHand<double>();
  EXPECT_EQ(m.validate(), "");
  // The thumb base rotation went through rpy: equal to the quaternion's to round-off.
  expectSameData(m, ref, 1e-15);
  EXPECT_LT(maxKinematicsDifference(m, ref, 200, 10), 1e-12);
  EXPECT_TRUE(m.couplings.empty());
  // Limits and masses are data (the <inertial> masses, effort 3 N m at the thumb base).
  EXPECT_EQ(m.velocityLimits()[0], 2.0);
  EXPECT_EQ(m.fingers[inhand::kThreeFingerTH].joints[0].effort_limit, 3.0);
  EXPECT_EQ(m.fingers[inhand::kThreeFingerF1].joints[1].link_mass, 0.030);
}

TEST(Urdf, TheComparisonSeesATenthOfAMillimetre) {
  // The same check on a URDF with FFJ2 moved by 0.1 mm must fail.
  const std::string text =
      replaceOnce(readFile(kShadowPath), "<child link=\"rh_ffmiddle\"/>\n    <origin xyz=\"0 0 0.045\"/>",
                  "<child link=\"rh_ffmiddle\"/>\n    <origin xyz=\"0 0 0.0451\"/>");
  const auto spec = inhand::shadowHandUrdfSpec();
  const DynModel m = inhand::handModelFromUrdf(text, spec.fingertips, spec.options);
  const double d = maxKinematicsDifference(m, inhand::shadowHand<double>(), 20, 4);
  EXPECT_GT(d, 1e-5);
  EXPECT_LT(d, 1e-3);
}

TEST(Urdf, FromAStringAndInFloat) {
  const auto spec = inhand::allegroHandUrdfSpec();
  const auto m = inhand::handModelFromUrdf<float>(readFile(kAllegroPath), spec.fingertips, spec.options);
  EXPECT_EQ(m.validate(), "");
  EXPECT_LT(maxKinematicsDifference(m.cast<double>(), inhand::allegroHand<double>(), 20, 5), 1e-6);
}

TEST(Urdf, DefaultsWithoutASpec) {
  // Only fingertips: finger names are the link names, the root is the URDF's
  // (rh_forearm), and the palm is the root, so the wrist would be shared:
  expectUrdfError(
      [] {
        (void)inhand::handModelFromUrdfFile(kShadowPath, {"rh_fftip", "rh_thtip"});
      },
      UrdfErrorCode::kSharedJoint, {"WRJ2", "rh_fftip", "rh_thtip"});
  inhand::UrdfOptions o;
  o.root_link = "rh_palm";
  const DynModel m = inhand::handModelFromUrdfFile(kShadowPath, {"rh_fftip", "rh_thtip"}, o);
  EXPECT_EQ(m.name, "shadow_hand_e3m5_right");
  EXPECT_EQ(m.fingers[0].name, "rh_fftip");
  EXPECT_EQ(m.fingers[1].name, "rh_thtip");
  EXPECT_EQ(m.nq(), 9);
  // Coupling without a name or range given: "<leader>_coupling" over the joints' ranges.
  ASSERT_EQ(m.couplings.size(), 1u);
  EXPECT_EQ(m.couplings[0].name, "FFJ2_coupling");
  EXPECT_EQ(m.couplings[0].joints, (std::vector<int>{2, 3}));
  EXPECT_DOUBLE_EQ(m.couplings[0].upper, 2 * 1.5708);
  EXPECT_EQ(m.couplings[0].lower, 0.0);
  // The contact spheres come from the distal links' collision spheres.
  EXPECT_EQ(m.fingers[1].fingertip.radius, 0.010);
  EXPECT_EQ(m.fingers[1].fingertip.center, Eigen::Vector3d(0, 0, 0.025));
}

TEST(Urdf, MimicMultiplierAndOffset) {
  std::string text = readFile(kShadowPath);
  text = replaceOnce(text, "<mimic joint=\"FFJ2\" multiplier=\"1\" offset=\"0\"/>",
                     "<mimic joint=\"FFJ2\" multiplier=\"-0.5\" offset=\"0.2\"/>");
  inhand::UrdfOptions o;
  o.root_link = "rh_palm";
  const DynModel m = inhand::handModelFromUrdf(text, {"rh_fftip"}, o);
  ASSERT_EQ(m.couplings.size(), 1u);
  EXPECT_EQ(m.couplings[0].coefficients, (std::vector<double>{1.0, -0.5}));
  // Range of q2 - 0.5 q1 over q2, q1 in [0, 1.5708].
  EXPECT_DOUBLE_EQ(m.couplings[0].lower, -0.5 * 1.5708);
  EXPECT_DOUBLE_EQ(m.couplings[0].upper, 1.5708);
}

TEST(Urdf, FixedJointsAreFoldedAndTheirMassesAdded) {
  // A spacer link fixed 20 mm up the FF proximal link, FFJ2 hung from it 25 mm
  // further: the same kinematics as FFJ2 at 45 mm, and the spacer's mass joins
  // the proximal link's.
  std::string text = readFile(kShadowPath);
  text = replaceOnce(
      text, "<parent link=\"rh_ffproximal\"/>\n    <child link=\"rh_ffmiddle\"/>\n    <origin xyz=\"0 0 0.045\"/>",
      "<parent link=\"rh_ffspacer\"/>\n    <child link=\"rh_ffmiddle\"/>\n    <origin xyz=\"0 0 0.025\"/>");
  text =
      replaceOnce(text, "</robot>",
                  "  <link name=\"rh_ffspacer\"><inertial><mass value=\"0.005\"/>"
                  "<inertia ixx=\"1e-7\" ixy=\"0\" ixz=\"0\" iyy=\"1e-7\" iyz=\"0\" izz=\"1e-7\"/></inertial></link>\n"
                  "  <joint name=\"spacer\" type=\"fixed\"><parent link=\"rh_ffproximal\"/>"
                  "<child link=\"rh_ffspacer\"/><origin xyz=\"0 0 0.02\"/></joint>\n</robot>");
  const auto spec = inhand::shadowHandUrdfSpec();
  const DynModel m = inhand::handModelFromUrdf(text, spec.fingertips, spec.options);
  const auto ref = inhand::shadowHand<double>();
  EXPECT_LT(maxKinematicsDifference(m, ref, 100, 6), 1e-12);
  EXPECT_DOUBLE_EQ(m.fingers[0].joints[1].link_mass, 0.030 + 0.005);
  EXPECT_EQ(m.fingers[0].joints[2].link_mass, 0.017);
}

TEST(Urdf, FingertipSphereFromTheOptions) {
  auto spec = inhand::shadowHandUrdfSpec();
  // In the fingertip link frame: 2.5 mm below rh_fftip (26 mm) is 23.5 mm up the distal link.
  spec.options.fingertip_spheres["rh_fftip"] = {Eigen::Vector3d(0.001, 0, -0.0025), 0.007};
  const DynModel m = inhand::handModelFromUrdfFile(kShadowPath, spec);
  EXPECT_LT((m.fingers[0].fingertip.center - Eigen::Vector3d(0.001, 0, 0.0235)).norm(), 1e-15);
  EXPECT_EQ(m.fingers[0].fingertip.radius, 0.007);
  EXPECT_EQ(m.fingers[1].fingertip.radius, 0.0085);  // the others still from the URDF
}

// A two-joint finger on a base link, for the small cases below.
std::string tinyUrdf(const std::string& joint2_type, const std::string& extra = "") {
  return "<robot name=\"tiny\"><link name=\"base\"/><link name=\"a\"/><link name=\"b\">"
         "<collision><geometry><box size=\"0.01 0.01 0.01\"/></geometry></collision></link><link "
         "name=\"tip\"/>"
         "<joint name=\"j1\" type=\"revolute\"><parent link=\"base\"/><child link=\"a\"/><axis xyz=\"0 0 "
         "2\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
         "<joint name=\"j2\" type=\"" +
         joint2_type +
         "\"><parent link=\"a\"/><child link=\"b\"/>"
         "<origin xyz=\"0.1 0 0\"/><axis xyz=\"0 1 0\"/>"
         "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint>"
         "<joint name=\"jt\" type=\"fixed\"><parent link=\"b\"/><child link=\"tip\"/><origin xyz=\"0.05 0 "
         "0\"/></joint>" +
         extra + "</robot>";
}

TEST(Urdf, ContinuousJointsAreRevoluteWithinOptionsLimit) {
  const DynModel m = inhand::handModelFromUrdf(tinyUrdf("continuous"), {"tip"});
  ASSERT_EQ(m.nq(), 2);
  EXPECT_EQ(m.fingers[0].joints[1].lower, -3.14159265358979323846);
  EXPECT_EQ(m.fingers[0].joints[1].upper, 3.14159265358979323846);
  EXPECT_EQ(m.fingers[0].joints[0].axis, Eigen::Vector3d(0, 0, 1));  // normalised
  EXPECT_EQ(m.fingers[0].tip.translation, Eigen::Vector3d(0.05, 0, 0));
  EXPECT_EQ(m.fingers[0].fingertip.radius, 0.0);  // no collision sphere: not modelled
  inhand::UrdfOptions o;
  o.continuous_limit = 2.0;
  EXPECT_EQ(inhand::handModelFromUrdf(tinyUrdf("continuous"), {"tip"}, o).upperLimits()[1], 2.0);
  o.allow_continuous = false;
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(tinyUrdf("continuous"), {"tip"}, o); },
                  UrdfErrorCode::kUnsupportedJoint, {"'j2'", "continuous", "allow_continuous"});
}

// --- every error names its link or joint ----------------------------------------------

TEST(UrdfErrors, MissingLinks) {
  const auto spec = inhand::shadowHandUrdfSpec();
  auto tips = spec.fingertips;
  tips[2] = "rh_rftipp";
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, tips, spec.options); },
                  UrdfErrorCode::kMissingLink, {"fingertip link 'rh_rftipp'", kShadowPath});
  auto o = spec.options;
  o.root_link = "rh_arm";
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, spec.fingertips, o); },
                  UrdfErrorCode::kMissingLink, {"root link 'rh_arm'"});
  o = spec.options;
  o.palm_link = "rh_hand";
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, spec.fingertips, o); },
                  UrdfErrorCode::kMissingLink, {"palm link 'rh_hand'"});
}

TEST(UrdfErrors, NonRevoluteMovingJoints) {
  const auto spec = inhand::shadowHandUrdfSpec();
  const std::string text = readFile(kShadowPath);
  for (const std::string type : {"prismatic", "floating", "planar"}) {
    const std::string bad =
        replaceOnce(text, "<joint name=\"MFJ3\" type=\"revolute\">", "<joint name=\"MFJ3\" type=\"" + type + "\">");
    expectUrdfError([&] { (void)inhand::handModelFromUrdf(bad, spec.fingertips, spec.options); },
                    UrdfErrorCode::kUnsupportedJoint, {"'MFJ3'", type});
  }
  // A prismatic joint off the chains does not matter.
  const std::string off_chain =
      replaceOnce(text, "</robot>",
                  "<link name=\"slider\"/><joint name=\"slide\" type=\"prismatic\">"
                  "<parent link=\"rh_palm\"/><child link=\"slider\"/>"
                  "<limit lower=\"0\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint></robot>");
  EXPECT_EQ(inhand::handModelFromUrdf(off_chain, spec.fingertips, spec.options).nq(), 22);
}

TEST(UrdfErrors, Loops) {
  // A link with two parents (a closed chain).
  const std::string diamond =
      tinyUrdf("revolute", "<joint name=\"close\" type=\"fixed\"><parent link=\"base\"/><child link=\"b\"/></joint>");
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(diamond, {"tip"}); }, UrdfErrorCode::kLoop,
                  {"link 'b'", "'j2'", "'close'"});
  // A cycle of parents beside the real root.
  const std::string cycle =
      "<robot name=\"c\"><link name=\"root\"/><link name=\"x\"/><link name=\"y\"/><link name=\"z\"/>"
      "<joint name=\"r\" type=\"fixed\"><parent link=\"root\"/><child link=\"z\"/></joint>"
      "<joint name=\"xy\" type=\"fixed\"><parent link=\"x\"/><child link=\"y\"/></joint>"
      "<joint name=\"yx\" type=\"fixed\"><parent link=\"y\"/><child link=\"x\"/></joint></robot>";
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(cycle, {"y"}); }, UrdfErrorCode::kLoop,
                  {"fingertip link 'y'", "cycle"});
}

TEST(UrdfErrors, FingertipsSharingAMovingJoint) {
  const auto spec = inhand::shadowHandUrdfSpec();
  auto tips = spec.fingertips;
  tips[1] = "rh_ffmiddle";  // above rh_fftip: shares FFJ4, FFJ3, FFJ2
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, tips, spec.options); },
                  UrdfErrorCode::kSharedJoint, {"'FFJ4'", "'rh_fftip'", "'rh_ffmiddle'"});
  auto twice = spec.fingertips;
  twice[1] = "rh_fftip";
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, twice, spec.options); },
                  UrdfErrorCode::kInvalidOptions, {"'rh_fftip'", "twice"});
}

TEST(UrdfErrors, FingertipNotBelowTheRoot) {
  inhand::UrdfOptions o;
  o.root_link = "rh_ffknuckle";
  expectUrdfError(
      [&] {
        (void)inhand::handModelFromUrdfFile(kShadowPath, {"rh_fftip", "rh_mftip"}, o);
      },
      UrdfErrorCode::kNotBelowRoot, {"fingertip link 'rh_mftip'", "'rh_ffknuckle'"});
  o.root_link = "rh_palm";
  o.palm_link = "rh_wrist";  // the palm above the root
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, {"rh_fftip"}, o); },
                  UrdfErrorCode::kNotBelowRoot, {"palm link 'rh_wrist'", "'rh_palm'"});
  o.palm_link = "rh_palm";
  expectUrdfError(
      [&] {
        (void)inhand::handModelFromUrdfFile(kShadowPath, {"rh_fftip", "rh_palm"}, o);
      },
      UrdfErrorCode::kNotBelowRoot, {"'rh_palm'"});
}

TEST(UrdfErrors, FingertipWithoutMovingJoints) {
  const std::string text = tinyUrdf("revolute",
                                    "<link name=\"mark\"/><joint name=\"m\" type=\"fixed\"><parent link=\"base\"/>"
                                    "<child link=\"mark\"/></joint>");
  expectUrdfError(
      [&] {
        (void)inhand::handModelFromUrdf(text, {"tip", "mark"});
      },
      UrdfErrorCode::kEmptyChain, {"'mark'"});
}

TEST(UrdfErrors, MalformedUrdf) {
  expectUrdfError([] { (void)inhand::handModelFromUrdf("<robot name=\"x\"><link name=\"a\"></robot>", {"a"}); },
                  UrdfErrorCode::kMalformed, {"urdfdom"});
  expectUrdfError([] { (void)inhand::handModelFromUrdf("", {"a"}); }, UrdfErrorCode::kMalformed, {"urdfdom"});
  // urdfdom's own message names the joint.
  const std::string text = replaceOnce(
      readFile(kShadowPath), "<limit lower=\"-0.261799\" upper=\"1.5708\" effort=\"1.0\" velocity=\"4.0\"/>", "");
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(text, {"rh_thtip"}); }, UrdfErrorCode::kMalformed,
                  {"THJ1", "limits"});
  std::string zero_axis = replaceOnce(tinyUrdf("revolute"), "<axis xyz=\"0 0 2\"/>", "<axis xyz=\"0 0 0\"/>");
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(zero_axis, {"tip"}); }, UrdfErrorCode::kMalformed,
                  {"'j1'", "zero axis"});
}

TEST(UrdfErrors, FilesThatCannotBeRead) {
  const std::string missing = std::string(INHAND_URDF_DIR) + "/no_such_hand.urdf";
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(missing, {"tip"}); }, UrdfErrorCode::kFileUnreadable,
                  {missing});
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(INHAND_URDF_DIR, {"tip"}); },
                  UrdfErrorCode::kFileUnreadable, {INHAND_URDF_DIR, "directory"});
}

TEST(UrdfErrors, BadMimics) {
  const auto spec = inhand::shadowHandUrdfSpec();
  const std::string text = readFile(kShadowPath);
  const std::string mimic = "<mimic joint=\"RFJ2\" multiplier=\"1\" offset=\"0\"/>";
  expectUrdfError(
      [&] {
        (void)inhand::handModelFromUrdf(replaceOnce(text, mimic, "<mimic joint=\"RFJ9\"/>"), spec.fingertips,
                                        spec.options);
      },
      UrdfErrorCode::kInvalidMimic, {"'RFJ1'", "'RFJ9'"});
  // Following the wrist, which is not in a palm-rooted model.
  auto o = spec.options;
  o.couplings.erase("RFJ2");
  expectUrdfError(
      [&] { (void)inhand::handModelFromUrdf(replaceOnce(text, mimic, "<mimic joint=\"WRJ1\"/>"), spec.fingertips, o); },
      UrdfErrorCode::kInvalidMimic, {"'RFJ1'", "'WRJ1'"});
  const std::string cycle =
      replaceOnce(replaceOnce(text, mimic, "<mimic joint=\"RFJ2\"/>"), "<joint name=\"RFJ2\" type=\"revolute\">",
                  "<joint name=\"RFJ2\" type=\"revolute\"><mimic joint=\"RFJ1\"/>");
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(cycle, spec.fingertips, spec.options); },
                  UrdfErrorCode::kInvalidMimic, {"cycle"});
}

TEST(UrdfErrors, InconsistentOptions) {
  const auto spec = inhand::shadowHandUrdfSpec();
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, {}, spec.options); },
                  UrdfErrorCode::kInvalidOptions, {"no fingertip"});
  auto o = spec.options;
  o.finger_names.pop_back();
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, spec.fingertips, o); },
                  UrdfErrorCode::kInvalidOptions, {"finger_names"});
  o = spec.options;
  o.fingertip_spheres["rh_ffdistal"] = {};
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, spec.fingertips, o); },
                  UrdfErrorCode::kInvalidOptions, {"'rh_ffdistal'"});
  o = spec.options;
  o.couplings["THJ2"] = {"THJ0", 0, 1};
  expectUrdfError([&] { (void)inhand::handModelFromUrdfFile(kShadowPath, spec.fingertips, o); },
                  UrdfErrorCode::kInvalidOptions, {"'THJ2'"});
}

TEST(UrdfErrors, InvalidModel) {
  const std::string text = replaceOnce(
      tinyUrdf("revolute"), "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/></joint><joint name=\"jt\"",
      "<limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/></joint><joint name=\"jt\"");
  expectUrdfError([&] { (void)inhand::handModelFromUrdf(text, {"tip"}); }, UrdfErrorCode::kInvalidModel,
                  {"'j2'", "lower <= upper"});
}

TEST(UrdfErrors, UrdfdomMessagesAreCapturedThenPassedOn) {
  struct Recorder : console_bridge::OutputHandler {
    void log(const std::string& text, console_bridge::LogLevel, const char*, int) override { texts.push_back(text); }
    std::vector<std::string> texts;
  } recorder;
  console_bridge::OutputHandler* const before = console_bridge::getOutputHandler();
  console_bridge::useOutputHandler(&recorder);
  // A failure: urdfdom's messages are in the error, not on the console.
  expectUrdfError([] { (void)inhand::handModelFromUrdf(tinyUrdf("spinning"), {"tip"}); }, UrdfErrorCode::kMalformed,
                  {"Joint [j2] has no known type [spinning]"});
  EXPECT_TRUE(recorder.texts.empty());
  EXPECT_EQ(console_bridge::getOutputHandler(), &recorder);
  // A success with a complaint (urdfdom drops the capsule): passed on.
  const std::string capsule =
      replaceOnce(tinyUrdf("revolute"), "<box size=\"0.01 0.01 0.01\"/>", "<capsule radius=\"0.01\" length=\"0.02\"/>");
  EXPECT_EQ(inhand::handModelFromUrdf(capsule, {"tip"}).nq(), 2);
  ASSERT_FALSE(recorder.texts.empty());
  EXPECT_NE(recorder.texts.front().find("capsule"), std::string::npos) << recorder.texts.front();
  EXPECT_EQ(console_bridge::getOutputHandler(), &recorder);
  console_bridge::useOutputHandler(before);
}

// --- run-time sizes to compile-time sizes -----------------------------------------------

TEST(UrdfSizes, RunTimeModelToCompileTimeSizes) {
  const DynModel dyn = inhand::handModelFromUrdfFile(kShadowPath, inhand::shadowHandUrdfSpec(true));
  EXPECT_TRUE((dyn.fits<5, 5>()));
  EXPECT_TRUE((dyn.fits<Dynamic, 5>()));
  const inhand::HandModel<double, 5, 5> fixed = dyn.resized<5, 5>();
  const auto ref = inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf});
  expectSameData(fixed, ref, 1e-15);
  EXPECT_LT(maxKinematicsDifference(fixed, ref, 100, 7), 1e-12);
  // A larger bound fits as well.
  EXPECT_LT(maxKinematicsDifference(dyn.resized<5, 8>(), ref, 20, 8), 1e-12);

  // Too few joints per chain: LF is the first 5-joint finger (the 2-joint mount fits).
  EXPECT_FALSE((dyn.fits<5, 4>()));
  EXPECT_NE((dyn.sizeMismatch<5, 4>().find("finger 'LF' has 5 joints")), std::string::npos) << dyn.sizeMismatch<5, 4>();
  try {
    (void)dyn.resized<5, 4>();
    ADD_FAILURE() << "resized<5, 4> did not throw";
  } catch (const std::length_error& e) {
    EXPECT_NE(std::string(e.what()).find("'LF'"), std::string::npos) << e.what();
  }
  // Wrong finger count.
  EXPECT_FALSE((dyn.fits<4, 5>()));
  EXPECT_NE((dyn.sizeMismatch<4, 5>().find("5 fingers")), std::string::npos) << dyn.sizeMismatch<4, 5>();
  EXPECT_THROW((dyn.resized<4, 5>()), std::length_error);
  // The mount counts against the bound too.
  EXPECT_NE((dyn.sizeMismatch<5, 1>().find("mount has 2 joints")), std::string::npos) << dyn.sizeMismatch<5, 1>();
  EXPECT_THROW((dyn.resized<5, 1>()), std::length_error);

  // Allegro: 4 x 4 fits exactly.
  const DynModel allegro = inhand::handModelFromUrdfFile(kAllegroPath, inhand::allegroHandUrdfSpec());
  const inhand::HandModel<double, 4, 4> a44 = allegro.resized<4, 4>();
  EXPECT_LT(maxKinematicsDifference(a44, inhand::allegroHand<double>(), 100, 9), 1e-12);
  EXPECT_THROW((allegro.resized<4, 3>()), std::length_error);
  EXPECT_THROW((allegro.resized<5, 4>()), std::length_error);

  // Three-finger hand: 3 x 4 fits exactly.
  const DynModel three = inhand::handModelFromUrdfFile(kThreeFingerPath, inhand::threeFingerHandUrdfSpec());
  const inhand::HandModel<double, 3, 4> t34 = three.resized<3, 4>();
  EXPECT_LT(maxKinematicsDifference(t34, inhand::threeFingerHand<double>(), 100, 11), 1e-12);
  EXPECT_THROW((three.resized<3, 3>()), std::length_error);
  EXPECT_THROW((three.resized<2, 4>()), std::length_error);
}

}  // namespace
