// Phase 0 in the Simbody harness: the grasp planner, closing and squeezing on
// the frozen object, release, and the hold under constant joint targets; the
// palm's collision face; the contact force's convergence in the mesh size.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <utility>
#include <vector>

#include "inhand_sim/grasp.hpp"
#include "inhand_sim/simulation.hpp"
#include "test_support.hpp"

namespace {

using inhand_sim::ObjectShape;

inhand_sim::ObjectOptions objectOf(ObjectShape shape) {
  inhand_sim::ObjectOptions o;
  o.shape = shape;
  return o;
}

// The simulated hand with the object placed for @p plan (@p offset off its
// planned pose, reference frame), exact sensing, the default control period.
struct GraspRig {
  GraspRig(const inhand::ShadowHandModel<double>& model, inhand_sim::SimOptions c, const inhand_sim::GraspPlan& plan,
           const inhand::Pose<double>& offset = {})
      : config(placed(std::move(c), plan, offset)),
        sim(model, config),
        sensors(model, inhand_sim::NoiseOptions{}),
        loop(sim, sensors) {}
  static inhand_sim::SimOptions placed(inhand_sim::SimOptions c, const inhand_sim::GraspPlan& plan,
                                       const inhand::Pose<double>& offset) {
    inhand_sim::placeForGrasp(c, plan, offset);
    return c;
  }
  inhand_sim::SimOptions config;
  inhand_sim::HandSimulation sim;
  inhand_sim::SensorModel sensors;
  inhand_sim::ControlLoop loop;
};

class GraspEachObject : public ::testing::TestWithParam<ObjectShape> {};

TEST_P(GraspEachObject, PlanOpposesTheThumbToThreeFingersWithTheLinksClear) {
  const auto model = inhand::shadowHand<double>();
  const auto object = objectOf(GetParam());
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object);
  ASSERT_TRUE(plan.ok) << plan.message;
  ASSERT_EQ(plan.fingers.size(), 4u);
  EXPECT_GE(plan.clearance, 0.002);
  EXPECT_GT(plan.joint_margin, 0.02);
  EXPECT_TRUE(inhand::isRotation(plan.reference, 1e-12));
  const Eigen::Vector3d y_r = plan.reference.col(1);
  inhand_sim::ObjectOptions placed = object;
  placed.pose = plan.object_pose;
  inhand::HandData<double, 5, 5> data(model);
  ASSERT_EQ(inhand::forwardKinematics(model, data, plan.q_contact), inhand::Status::kOk);
  for (int f : plan.fingers) {
    const std::size_t i = std::size_t(f);
    // The planned point is on the surface, its normal along +-y_r (the
    // fingers on the +y_r side, the thumb opposite) ...
    EXPECT_NEAR(inhand_sim::objectSignedDistance(placed, plan.contact_point[i]), 0.0, 1e-9) << f;
    const double along = plan.contact_normal[i].dot(y_r);
    if (f == inhand::kShadowTH) {
      EXPECT_LT(along, -0.75) << f;
    } else {
      EXPECT_GT(along, 0.75) << f;
    }
    // ... and the fingertip sphere touches it there.
    const auto& tip = model.fingers[i].fingertip;
    const Eigen::Vector3d centre = data.finger[i].link.back().act(tip.center);
    EXPECT_LT((centre - (plan.contact_point[i] + tip.radius * plan.contact_normal[i])).norm(), 3e-4) << f;
  }
  // Inside the joint limits.
  EXPECT_TRUE(((plan.q_contact - model.lowerLimits()).array() >= 0).all());
  EXPECT_TRUE(((model.upperLimits() - plan.q_contact).array() >= 0).all());
  // The pre-grasp posture is off the surface by the approach distance.
  ASSERT_EQ(inhand::forwardKinematics(model, data, plan.q_pregrasp), inhand::Status::kOk);
  for (int f : plan.fingers) {
    const auto& tip = model.fingers[std::size_t(f)].fingertip;
    const Eigen::Vector3d centre = data.finger[std::size_t(f)].link.back().act(tip.center);
    EXPECT_NEAR(inhand_sim::objectSignedDistance(placed, centre) - tip.radius, plan.approach, 1e-3) << f;
  }
  // Where closing ends (q_through): inside the limits; for a finger whose
  // joint-space line pre-grasp -> contact, continued as far again, stays inside
  // them, that line's end.
  ASSERT_EQ(plan.q_through.size(), plan.q_contact.size());
  EXPECT_TRUE(((plan.q_through - model.lowerLimits()).array() >= 0).all());
  EXPECT_TRUE(((model.upperLimits() - plan.q_through).array() >= 0).all());
  const Eigen::VectorXd line = 2 * plan.q_contact - plan.q_pregrasp;
  for (int f : plan.fingers) {
    const int o = model.fingerOffset(f), n = model.fingers[std::size_t(f)].numJoints();
    const auto seg = line.segment(o, n);
    if (((seg - model.lowerLimits().segment(o, n)).array() >= 0).all() &&
        ((model.upperLimits().segment(o, n) - seg).array() >= 0).all()) {
      EXPECT_TRUE(plan.q_through.segment(o, n).isApprox(seg, 1e-12)) << f;
    }
  }
}

// The planner's coarse grid misses the narrow band of feasible postures of
// some thin cylinders (these two radii of the campaign failed with "no
// posture"); the half-step grid it then searches finds them.
TEST(GraspPlanner, FindsAPostureForThinCylindersBetweenTheCoarseGridsSteps) {
  const auto model = inhand::shadowHand<double>();
  for (double radius : {0.0112, 0.0126}) {
    inhand_sim::ObjectOptions object = objectOf(ObjectShape::kCylinder);
    object.radius = radius;
    const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object);
    ASSERT_TRUE(plan.ok) << radius << ": " << plan.message;
    EXPECT_GE(plan.clearance, 0.002) << radius;
    EXPECT_GT(plan.joint_margin, 0.02) << radius;
  }
}

// The planner's task check (GraspPlanOptions::task) on campaign 1's trial 14,
// a box to be turned by -0.2 rad about x_r, which lagged (0.028 rad RMS) with
// the plan made without it and followed within 0.011 rad with the plan made
// for it (apps/paper_experiment --task-grasp).
TEST(GraspPlanner, APlanForTheTaskKeepsMoreOfTheJointsRangeThroughIt) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::ObjectOptions box = objectOf(ObjectShape::kBox);
  box.box_size = Eigen::Vector3d(0.065677, 0.0427288, 0.235148);
  inhand::Pose<double> turn;
  turn.rotation = inhand::rotationAboutAxis<double>(Eigen::Vector3d::UnitX(), -0.2);
  const std::vector<inhand::Pose<double>> task{turn};
  const auto plain = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), box);
  inhand_sim::GraspPlanOptions options;
  options.task = task;
  const auto aware = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), box, options);
  ASSERT_TRUE(plain.ok) << plain.message;
  ASSERT_TRUE(aware.ok) << aware.message;
  // Without a task there is nothing to fall short of.
  EXPECT_EQ(plain.task_margin, plain.joint_margin);
  EXPECT_EQ(plain.task_shortfall, 0.0);
  // The plan's numbers are taskReach()'s for its own postures.
  const auto reach_plain = inhand_sim::taskReach(inhand_sim::shadowSimHand(), plain, task);
  const auto reach_aware = inhand_sim::taskReach(inhand_sim::shadowSimHand(), aware, task);
  EXPECT_NEAR(aware.task_margin, reach_aware.margin, 1e-12);
  EXPECT_NEAR(aware.task_shortfall, reach_aware.shortfall, 1e-12);
  EXPECT_LE(reach_aware.margin, aware.joint_margin);
  // Carried rigidly to -0.2 rad, the plain plan's fingertips fall 3.7 mm short
  // and the task-aware one's 1.2 mm, with more of the joints' range left.
  std::printf("joint margin %.4f / %.4f rad, over the task %.4f / %.4f rad, shortfall %.2f / %.2f mm (plain / aware)\n",
              plain.joint_margin, aware.joint_margin, reach_plain.margin, reach_aware.margin,
              1e3 * reach_plain.shortfall, 1e3 * reach_aware.shortfall);
  EXPECT_GT(reach_plain.shortfall, 0.003);
  EXPECT_LT(reach_aware.shortfall, reach_plain.shortfall - 0.002);
  EXPECT_GE(reach_aware.margin, reach_plain.margin);
}

// The thumb's position along the fingers' line, from their mean, in the
// object's frame (its z is the cylinder's axis, the box's long edge).
double thumbAlongTheFingers(const inhand_sim::GraspPlan& plan) {
  const Eigen::Matrix3d r = plan.object_pose.rotation;
  double fingers = 0;
  int n = 0;
  for (int f : plan.fingers)
    if (f != plan.thumb) {
      fingers += (r.transpose() * (plan.contact_point[std::size_t(f)] - plan.object_pose.translation)).z();
      ++n;
    }
  const double thumb =
      (r.transpose() * (plan.contact_point[std::size_t(plan.thumb)] - plan.object_pose.translation)).z();
  return thumb - fingers / n;
}

// GraspPlanOptions::thumb_midline on the Shadow's cylinder and box: without
// it the planner shifts the thumb 10 and 5 mm along the fingers (their
// tactile-only drift 0.075 and 0.026 rad, docs/results.md); with it the
// thumb's contact is on the fingers' midline, the plan otherwise as feasible.
TEST(GraspPlanner, TheThumbOnTheMidlinePutsItsContactOppositeTheFingersMean) {
  for (ObjectShape shape : {ObjectShape::kCylinder, ObjectShape::kBox}) {
    const auto object = objectOf(shape);
    const auto searched = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object);
    inhand_sim::GraspPlanOptions options;
    options.thumb_midline = true;
    const auto midline = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object, options);
    ASSERT_TRUE(searched.ok) << searched.message;
    ASSERT_TRUE(midline.ok) << midline.message;
    EXPECT_GE(searched.thumb_shift, 0.005) << inhand_sim::toString(shape);
    EXPECT_GT(std::abs(thumbAlongTheFingers(searched)), 0.004) << inhand_sim::toString(shape);
    EXPECT_EQ(midline.thumb_shift, 0.0) << inhand_sim::toString(shape);
    EXPECT_LT(std::abs(thumbAlongTheFingers(midline)), 0.5e-3) << inhand_sim::toString(shape);
    EXPECT_GE(midline.clearance, 0.002);
    EXPECT_GT(midline.joint_margin, 0.02);
  }
}

// A thin cylinder 3 mm off toward the fingers (campaign 1's trial 8): closing
// past the planned contact in joint space ran the thumb into THJ5's and
// THJ1's limits short of the object; closing on to q_through reaches it.
TEST(GraspClosing, AThumbClosingPastItsContactReachesAnOffsetThinCylinder) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.object = objectOf(ObjectShape::kCylinder);
  config.object.radius = 0.0117354;
  config.object.height = 0.077806;
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), config.object);
  ASSERT_TRUE(plan.ok) << plan.message;
  inhand::Pose<double> offset;
  offset.translation = Eigen::Vector3d(-0.00120352, 0.00284241, -0.00246293);
  offset.rotation = inhand::expSO3<double>(Eigen::Vector3d(-0.0207614, -0.0441223, -0.0575444));
  GraspRig rig(model, config, plan, offset);
  auto& sim = rig.sim;
  const auto grasp = inhand_sim::runGrasp(sim, rig.loop, inhand_sim::shadowSimHand(), plan);
  ASSERT_TRUE(grasp.ok) << grasp.message;
  EXPECT_GT(grasp.contact_time, 0.0);
  const auto q = sim.jointAngles();
  EXPECT_TRUE(((q - model.lowerLimits()).array() >= -0.005).all()) << "no finger pressed into a joint stop";
  EXPECT_TRUE(((model.upperLimits() - q).array() >= -0.005).all()) << "no finger pressed into a joint stop";
}

// A grasp re-planned for the object where it is (replanGrasp): off the
// planned pose by an offset it touches the object with the fingertip spheres,
// inside the limits and clear of the links, and opposes the thumb to the
// fingers at least as well as the planner's tolerance; at the planned pose it
// finds an opposition as good as the plan's.
TEST_P(GraspEachObject, ReplanForTheObjectWhereItIsTouchesItAndKeepsTheThumbOpposed) {
  const auto model = inhand::shadowHand<double>();
  const auto object = objectOf(GetParam());
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object);
  ASSERT_TRUE(plan.ok) << plan.message;
  inhand_sim::ObjectOptions placed = object;
  placed.pose = plan.object_pose;
  const auto same = inhand_sim::replanGrasp(inhand_sim::shadowSimHand(), plan, placed);
  ASSERT_TRUE(same.ok) << same.message;
  EXPECT_LE(same.imbalance, plan.imbalance + 0.02);
  // 4 mm and 0.08 rad off, in the reference frame.
  placed.pose.translation += plan.reference * Eigen::Vector3d(0.003, -0.002, 0.0025);
  placed.pose.rotation = plan.reference * inhand::expSO3<double>(Eigen::Vector3d(0.05, -0.04, 0.05)) *
                         plan.reference.transpose() * placed.pose.rotation;
  const auto re = inhand_sim::replanGrasp(inhand_sim::shadowSimHand(), plan, placed);
  ASSERT_TRUE(re.ok) << re.message;
  EXPECT_EQ(re.object_pose.translation, placed.pose.translation);
  EXPECT_TRUE(re.reference.isApprox(plan.reference, 0.0)) << "gravity stays along -z_r";
  EXPECT_LT(re.imbalance, 0.5);
  EXPECT_GE(re.clearance, 0.002);
  EXPECT_TRUE(((re.q_contact - model.lowerLimits()).array() >= 0).all());
  EXPECT_TRUE(((model.upperLimits() - re.q_contact).array() >= 0).all());
  inhand::HandData<double, 5, 5> data(model);
  ASSERT_EQ(inhand::forwardKinematics(model, data, re.q_contact), inhand::Status::kOk);
  for (int f : re.fingers) {
    const std::size_t i = std::size_t(f);
    EXPECT_NEAR(inhand_sim::objectSignedDistance(placed, re.contact_point[i]), 0.0, 1e-9) << f;
    const auto& tip = model.fingers[i].fingertip;
    const Eigen::Vector3d centre = data.finger[i].link.back().act(tip.center);
    EXPECT_LT((centre - (re.contact_point[i] + tip.radius * re.contact_normal[i])).norm(), 3e-4) << f;
  }
  ::testing::Test::RecordProperty("replanned_imbalance", std::to_string(re.imbalance));
}

// Phase 0 then release: each object stays within 2 mm of its release pose for
// 2 s under constant joint targets (no inhand controller), gravity along the
// reference frame's -z (across the contact normals: friction carries the weight).
TEST_P(GraspEachObject, GraspedObjectIsHeldTwoSecondsAfterReleaseUnderConstantTargets) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.object = objectOf(GetParam());
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), config.object);
  ASSERT_TRUE(plan.ok) << plan.message;
  GraspRig rig(model, config, plan);
  auto& sim = rig.sim;
  auto& loop = rig.loop;
  const auto grasp = inhand_sim::runGrasp(sim, loop, inhand_sim::shadowSimHand(), plan);
  ASSERT_TRUE(grasp.ok) << grasp.message;
  EXPECT_TRUE(sim.objectFrozen());
  EXPECT_EQ((sim.objectPose().translation - plan.object_pose.translation).norm(), 0.0) << "frozen while grasping";
  double finger_sum = 0;
  for (int f : plan.fingers) {
    const std::size_t i = std::size_t(f);
    EXPECT_NEAR(grasp.force[i], grasp.force_target[i], 0.2 * grasp.force_target[i]) << f;
    if (f != inhand::kShadowTH) {
      EXPECT_GE(grasp.force_target[i], 0.25 - 1e-12) << f;  // GraspOptions::min_share
      finger_sum += grasp.force_target[i];
    }
  }
  EXPECT_NEAR(finger_sum / 3, 1.0, 1e-9) << "the fingers grip with 1 N on average";
  EXPECT_GT(grasp.force_target[inhand::kShadowTH], 2.0) << "the thumb balances three fingers";
  EXPECT_GT(grasp.contact_time, 0.0);

  sim.unfreezeObject();
  const auto release = sim.objectPose();
  const double t0 = sim.time();
  double worst = 0;
  loop.runUntil(
      t0 + 2.0,
      [&](inhand_sim::Cycle& c) {
        c.q_target = grasp.q_target;
        worst = std::max(worst, (c.object_pose.translation - release.translation).norm());
      },
      1);
  EXPECT_LT(worst, 2e-3) << "drift from the release pose [m]";
  const auto contacts = sim.contacts();
  for (int f : plan.fingers) EXPECT_TRUE(contacts[std::size_t(f)].in_contact) << f;
  // The fingers carry the weight: the summed contact force balances gravity.
  EXPECT_LT((sim.totalContactForce() + config.object.mass * rig.config.gravity_vector).norm(), 0.05);
  ::testing::Test::RecordProperty("drift_mm", std::to_string(worst * 1e3));
}

// The squeeze's shares (GraspOptions::balance_moment) balance the moment of
// the normal forces about the object's centre as well as their net force. The
// cylinder's plan puts the thumb 1 cm off the fingers' mean along x_r: the
// paper's squeeze (every finger 1 N) then leaves a moment that the frozen
// object carries; the shares leave a fraction of it, the fingers still grip
// with 1 N on average, and the net force stays as small.
// The default cylinder's planned grasp squeezed on the frozen object with
// @p options: the grasp, and the moment of the true normal forces about the
// object's centre at the end of the squeeze [N m].
struct SqueezedCylinder {
  inhand_sim::GraspResult grasp;
  double moment = 0;
};
SqueezedCylinder squeezeCylinder(const inhand::ShadowHandModel<double>& model,
                                 const inhand_sim::GraspOptions& options) {
  SqueezedCylinder out;
  inhand_sim::SimOptions config;
  config.object = objectOf(ObjectShape::kCylinder);
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), config.object);
  if (!plan.ok) {
    out.grasp.message = "no plan: " + plan.message;
    return out;
  }
  GraspRig rig(model, config, plan);
  out.grasp = inhand_sim::runGrasp(rig.sim, rig.loop, inhand_sim::shadowSimHand(), plan, options);
  const Eigen::Vector3d centre = rig.sim.objectPose().translation;
  Eigen::Vector3d m = Eigen::Vector3d::Zero();
  for (const auto& c : rig.sim.contacts())
    if (c.in_contact) m += (c.point - centre).cross(c.normal_force * c.normal);
  out.moment = m.norm();
  return out;
}

TEST(GraspSqueeze, BalancedSharesLeaveTheCylinderLessMomentThanUniformOnes) {
  const auto model = inhand::shadowHand<double>();
  double moment[2] = {0, 0}, net[2] = {0, 0};
  for (int balanced : {0, 1}) {
    inhand_sim::GraspOptions options;
    options.balance_moment = balanced == 1;
    const auto squeezed = squeezeCylinder(model, options);
    const auto& grasp = squeezed.grasp;
    ASSERT_TRUE(grasp.ok) << grasp.message;
    moment[balanced] = squeezed.moment;
    net[balanced] = grasp.net_normal_force;
    if (!balanced) {
      for (int f : {inhand::kShadowFF, inhand::kShadowMF, inhand::kShadowRF})
        EXPECT_NEAR(grasp.force_target[std::size_t(f)], 1.0, 1e-12) << f;
    }
  }
  ::testing::Test::RecordProperty("moment_uniform_mNm", std::to_string(moment[0] * 1e3));
  ::testing::Test::RecordProperty("moment_balanced_mNm", std::to_string(moment[1] * 1e3));
  EXPECT_LT(moment[1], 0.5 * moment[0]) << moment[0] << " -> " << moment[1] << " N m";
  EXPECT_LT(net[1], net[0] + 0.15) << net[0] << " -> " << net[1] << " N";
}

// GraspOptions::end_share: the balance starts from more force on the two
// outer fingers along x_r (FF and RF) and less between them (MF), whose
// friction then resists a turn about the grasp axis with the longest lever.
// The fingers still grip with 1 N on average, and the moment stays balanced.
TEST(GraspSqueeze, EndSharesRaiseTheOuterFingersAndKeepTheMeanAndTheBalance) {
  const auto model = inhand::shadowHand<double>();
  double mf[2] = {0, 0}, ends[2] = {0, 0}, moment[2] = {0, 0};
  for (int raised : {0, 1}) {
    inhand_sim::GraspOptions options;
    options.end_share = raised ? 0.3 : 0.0;
    const auto squeezed = squeezeCylinder(model, options);
    ASSERT_TRUE(squeezed.grasp.ok) << squeezed.grasp.message;
    const auto& t = squeezed.grasp.force_target;
    EXPECT_NEAR((t[inhand::kShadowFF] + t[inhand::kShadowMF] + t[inhand::kShadowRF]) / 3, 1.0, 1e-9);
    mf[raised] = t[inhand::kShadowMF];
    ends[raised] = std::min(t[inhand::kShadowFF], t[inhand::kShadowRF]);
    moment[raised] = squeezed.moment;
  }
  ::testing::Test::RecordProperty("mf_N", std::to_string(mf[0]) + " -> " + std::to_string(mf[1]));
  EXPECT_LT(mf[1], mf[0] - 0.15) << "less on the middle finger";
  EXPECT_GT(ends[1], ends[0] + 0.15) << "more on the weaker end finger";
  EXPECT_LT(moment[1], 0.02) << "the moment stays balanced [N m]";
}

INSTANTIATE_TEST_SUITE_P(Objects, GraspEachObject,
                         ::testing::Values(ObjectShape::kSphere, ObjectShape::kCylinder, ObjectShape::kBox,
                                           ObjectShape::kEllipsoid),
                         [](const auto& info) { return std::string(inhand_sim::toString(info.param)); });

// placeForGrasp(): the plan keeps the object clear of the palm; an offset
// toward the palm that would put it 3 mm into the palm's face moves it back
// along palm -y to kPalmGap, and one away from the palm is applied as given.
TEST_P(GraspEachObject, AnOffsetIntoThePalmIsMovedBackToTheGap) {
  const auto model = inhand::shadowHand<double>();
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), objectOf(GetParam()));
  ASSERT_TRUE(plan.ok) << plan.message;
  inhand_sim::SimOptions config;
  config.object = objectOf(GetParam());
  EXPECT_EQ(inhand_sim::placeForGrasp(config, plan), 0.0);
  EXPECT_LT((config.object.pose.translation - plan.object_pose.translation).norm(), 1e-15);
  EXPECT_LT(inhand_sim::palmOverlap(config.object, config.palm_face_y), -inhand_sim::kPalmGap);

  // 3 mm past the face (and 1 mm along x, -2 mm along z; palm frame).
  const double clear = -inhand_sim::palmOverlap(config.object, config.palm_face_y);
  inhand::Pose<double> toward;
  toward.translation = plan.reference.transpose() * Eigen::Vector3d(0.001, clear + 0.003, -0.002);
  inhand_sim::SimOptions into = config;
  const double shift = inhand_sim::placeForGrasp(into, plan, toward);
  EXPECT_NEAR(shift, 0.003 + inhand_sim::kPalmGap, 1e-12);
  EXPECT_NEAR(inhand_sim::palmOverlap(into.object, into.palm_face_y), -inhand_sim::kPalmGap, 1e-12);
  // Only y changed: x and z are the offset's.
  const Eigen::Vector3d moved = into.object.pose.translation - plan.object_pose.translation;
  EXPECT_NEAR(moved.x(), 0.001, 1e-12);
  EXPECT_NEAR(moved.z(), -0.002, 1e-12);
  EXPECT_NEAR(moved.y(), clear + 0.003 - shift, 1e-12);

  inhand::Pose<double> away;
  away.translation = plan.reference.transpose() * Eigen::Vector3d(0, -0.005, 0);
  inhand_sim::SimOptions out = config;
  EXPECT_EQ(inhand_sim::placeForGrasp(out, plan, away), 0.0);
  EXPECT_NEAR(out.object.pose.translation.y(), plan.object_pose.translation.y() - 0.005, 1e-12);
}

// placeForGrasp() with the task: the paper's box as planned keeps 14.5 mm
// from the palm's face, but turned 0.2 rad about y_r either way (a task's
// turns) one end reaches 3.6 mm past it; placed with that task it is moved
// back until the nearest of its task poses is kPalmGap from the face, and
// without the task not at all.
TEST(GraspPlacement, TheTaskPosesKeepTheGapFromThePalm) {
  const auto object = objectOf(ObjectShape::kBox);
  const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), object);
  ASSERT_TRUE(plan.ok) << plan.message;
  std::vector<inhand::Pose<double>> task(2);
  task[0].rotation = inhand::expSO3<double>(Eigen::Vector3d(0, 0.2, 0));
  task[1].rotation = inhand::expSO3<double>(Eigen::Vector3d(0, -0.2, 0));
  inhand_sim::SimOptions config;
  config.object = objectOf(ObjectShape::kBox);
  inhand_sim::SimOptions start = config;
  ASSERT_EQ(inhand_sim::placeForGrasp(start, plan), 0.0);
  const double at_start = inhand_sim::palmOverlap(start.object, start.palm_face_y);
  const double over_task = inhand_sim::taskPalmOverlap(start.object, start.palm_face_y, plan.reference, task);
  EXPECT_EQ(inhand_sim::taskPalmOverlap(start.object, start.palm_face_y, plan.reference, {}), at_start);
  ASSERT_GT(over_task, 0.0) << "the turns press an end of the box into the palm";
  // By hand: the turned box is the start's, its rotation carried into the palm frame.
  for (const auto& move : task) {
    inhand_sim::ObjectOptions turned = start.object;
    turned.pose.rotation = plan.reference * move.rotation * plan.reference.transpose() * start.object.pose.rotation;
    EXPECT_LE(inhand_sim::palmOverlap(turned, start.palm_face_y), over_task);
  }

  inhand_sim::SimOptions roomy = config;
  const double shift = inhand_sim::placeForGrasp(roomy, plan, {}, task);
  EXPECT_NEAR(shift, over_task + inhand_sim::kPalmGap, 1e-12);
  EXPECT_NEAR(inhand_sim::taskPalmOverlap(roomy.object, roomy.palm_face_y, plan.reference, task), -inhand_sim::kPalmGap,
              1e-12);
  const Eigen::Vector3d moved = roomy.object.pose.translation - plan.object_pose.translation;
  EXPECT_NEAR(moved.y(), -shift, 1e-12);
  EXPECT_NEAR(moved.x(), 0.0, 1e-15);
  EXPECT_NEAR(moved.z(), 0.0, 1e-15);
}

// palmOverlap() is the reach of the object's nearest point toward the palm:
// for a turned box its corner, for a turned cylinder a point of a rim (both
// found here by brute force), past the face.
TEST(PalmOverlap, IsTheReachOfTheNearestCornerOrRimPoint) {
  const double face = -0.011;
  inhand_sim::ObjectOptions box = objectOf(ObjectShape::kBox);
  box.pose.translation = Eigen::Vector3d(0.01, -0.05, 0.08);
  box.pose.rotation = inhand::expSO3<double>(Eigen::Vector3d(0.3, -0.7, 0.2));
  double reach = -1;
  for (int k = 0; k < 8; ++k) {
    const Eigen::Vector3d corner((k & 1 ? 0.5 : -0.5) * box.box_size.x(), (k & 2 ? 0.5 : -0.5) * box.box_size.y(),
                                 (k & 4 ? 0.5 : -0.5) * box.box_size.z());
    reach = std::max(reach, (box.pose.translation + box.pose.rotation * corner).y());
  }
  EXPECT_NEAR(inhand_sim::palmOverlap(box, face), reach - face, 1e-12);
  inhand_sim::ObjectOptions cylinder = objectOf(ObjectShape::kCylinder);
  cylinder.pose = box.pose;
  reach = -1;
  const double r = cylinder.effectiveRadius();
  for (int k = 0; k < 36000; ++k) {
    const double a = 2 * std::acos(-1.0) * k / 36000;
    for (double z : {-0.5 * cylinder.height, 0.5 * cylinder.height})
      reach = std::max(reach, (cylinder.pose.translation +
                               cylinder.pose.rotation * Eigen::Vector3d(r * std::cos(a), r * std::sin(a), z))
                                  .y());
  }
  EXPECT_NEAR(inhand_sim::palmOverlap(cylinder, face), reach - face, 1e-8);
}

// The palm face stops an object that falls toward it; without it the object
// passes through.
TEST(SimbodyPalm, ObjectFallingOntoThePalmFaceStopsThere) {
  const auto model = inhand::shadowHand<double>();
  for (bool palm : {true, false}) {
    inhand_sim::SimOptions config;
    config.object.shape = ObjectShape::kSphere;
    config.object.pose.translation = Eigen::Vector3d(0.0, -0.045, 0.05);  // below the fingers, in front of the palm
    config.gravity_vector = Eigen::Vector3d(0, 9.81, 0);                  // toward the palm
    config.palm_collision = palm;
    inhand_sim::HandSimulation sim(model, config);
    sim.setJointAngles(model.neutralConfiguration());
    EXPECT_TRUE(sim.advanceTo(0.3)) << sim.error();
    const double y = sim.objectPose().translation.y();
    if (palm) {
      EXPECT_NEAR(y, config.palm_face_y - 0.025, 1.5e-3) << "resting on the face";
    } else {
      EXPECT_GT(y, config.palm_face_y) << "passed through";
    }
  }
}

// The elastic-foundation force of a meshed object depends on its mesh: at
// the default (2 mm mean edge) each finger's force on the frozen object under
// the same joint targets is within 5 % of the converged value (1 mm mesh,
// itself within 2 % of a 1.5 mm one).
TEST(SimbodyMesh, DefaultMeshForceIsWithinFivePercentOfTheConvergedOne) {
  const auto model = inhand::shadowHand<double>();
  for (ObjectShape shape : {ObjectShape::kCylinder, ObjectShape::kBox}) {
    inhand_sim::SimOptions config;
    config.object = objectOf(shape);
    config.gravity = false;
    const auto plan = inhand_sim::planGrasp(inhand_sim::shadowSimHand(), config.object);
    ASSERT_TRUE(plan.ok) << plan.message;
    config.object.pose = plan.object_pose;
    Eigen::VectorXd q_target;
    {
      inhand_sim::HandSimulation sim(model, config);
      inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
      inhand_sim::ControlLoop loop(sim, sensors);
      q_target = inhand_sim::runGrasp(sim, loop, inhand_sim::shadowSimHand(), plan).q_target;
    }
    const auto forces = [&](double edge) {
      inhand_sim::SimOptions c = config;
      c.object.mesh_edge = edge;
      EXPECT_LE(inhand_sim::meshMeanEdge(c.object), edge);
      EXPECT_GT(inhand_sim::meshMeanEdge(c.object), 0.6 * edge);
      inhand_sim::HandSimulation sim(model, c);
      sim.setJointAngles(plan.q_contact);
      sim.freezeObject();
      sim.setJointTargets(q_target);
      EXPECT_TRUE(sim.advanceTo(0.3)) << sim.error();
      std::vector<double> out;
      for (int f : plan.fingers) out.push_back(sim.contacts()[std::size_t(f)].normal_force);
      return out;
    };
    const auto fine = forces(0.001), finer_check = forces(0.0015), standard = forces(0.002);
    for (std::size_t k = 0; k < fine.size(); ++k) {
      ASSERT_GT(fine[k], 0.5) << inhand_sim::toString(shape) << " finger " << k;
      EXPECT_NEAR(finer_check[k] / fine[k], 1.0, 0.02) << inhand_sim::toString(shape) << " finger " << k;
      EXPECT_NEAR(standard[k] / fine[k], 1.0, 0.05) << inhand_sim::toString(shape) << " finger " << k;
    }
  }
}

}  // namespace
