// The hierarchical controller: closed loop on a quasi-static spring grasp
// (force targets and the paper's trajectories), and every kind of bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <random>
#include <set>
#include <string>

#include "spring_grasp.hpp"
#include "test_support.hpp"

namespace {

using inhand::ControllerStatus;
using inhand::Status;
using namespace inhand_test;
using Controller = inhand::HierarchicalController<double, 5, 5>;

struct ClosedLoop {
  inhand::ShadowHandModel<double> model = inhand::shadowHand<double>();
  SpringGrasp grasp{model, shadowGraspPose(model), {0, 1, 2, 4}, 0.5};
  Controller::Options config{model};
  std::unique_ptr<Controller> controller;
  Controller::Input in{model};
  Controller::Output out{model};
  double t = 0;
  const double dt = 0.001;

  explicit ClosedLoop(inhand::ForcePlannerType planner = inhand::ForcePlannerType::kGeneral,
                      const std::function<void(inhand::ShadowHandModel<double>&)>& change_model = {}) {
    if (change_model) change_model(model);
    config.planner.type = planner;
    controller = std::make_unique<Controller>(model, config);
  }
  std::function<void(Controller::Input&)> corrupt;  // applied to each measurement, if set
  ControllerStatus cycle() {
    grasp.measure(in, t);
    if (corrupt) corrupt(in);
    const ControllerStatus s = controller->step(in, out);
    grasp.apply(out.q_target);
    t += dt;
    return s;
  }
  double forceError() const {
    double worst = 0;
    for (int f : grasp.fingers) {
      const auto& fo = out.finger[std::size_t(f)];
      worst = std::max(worst, std::abs(fo.force_measured - fo.force_target) / fo.force_target);
    }
    return worst;
  }
};

// Each ControllerFlag bit has its own name, and kControllerFlagCount covers
// them all: the bit above it, no bit and a combination are "unknown flag".
TEST(ControllerFlags, EveryBitHasItsOwnName) {
  std::set<std::string> names;
  for (int i = 0; i < inhand::kControllerFlagCount; ++i) {
    const std::string name = inhand::toString(inhand::ControllerFlag(1u << i));
    EXPECT_NE(name, "unknown flag") << i;
    names.insert(name);
  }
  EXPECT_EQ(names.size(), std::size_t(inhand::kControllerFlagCount));
  EXPECT_STREQ(inhand::toString(inhand::ControllerFlag(1u << inhand::kControllerFlagCount)), "unknown flag");
  EXPECT_STREQ(inhand::toString(inhand::ControllerFlag(0)), "unknown flag");
  EXPECT_STREQ(inhand::toString(inhand::ControllerFlag(inhand::kFlagSlip | inhand::kFlagNoGrasp)), "unknown flag");
  EXPECT_STREQ(inhand::toString(inhand::kFlagStaleInput), "stale input");
  static_assert(inhand::toString(inhand::kFlagContactLost)[0] == 'c', "usable at compile time");
}

// With the defaults, and with the general planner's balance near exact
// (balance_weight 1e4): the forces reach their targets and the pose is held;
// the default weight, 100, leaves a resultant of about 1 % of the targets.
TEST(ControllerClosedLoop, ReachesForceTargetsAndHoldsThePose) {
  for (const double weight : {0.0, 1e4}) {
    ClosedLoop loop;
    if (weight > 0) loop.controller->options().planner.balance_weight = weight;
    for (int k = 0; k < 3000; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle())) << k;
    EXPECT_LT(loop.forceError(), 0.02) << weight;
    double targets = 0;
    for (int f : loop.grasp.fingers) targets += loop.out.finger[std::size_t(f)].force_target;
    EXPECT_LT(loop.out.residual_force.norm(), weight > 0 ? 0.01 : 0.015 * targets) << weight;
    const auto& hold = loop.controller->trajectory().evaluate(loop.t);
    EXPECT_LT((loop.grasp.object.translation - hold.pose.translation).norm(), 0.2e-3) << weight;
    EXPECT_LT(inhand::logSO3<double>(loop.grasp.object.rotation * hold.pose.rotation.transpose()).norm(), 0.005)
        << weight;
  }
}

// Rigid-motion rejection in the loop: a new grip (FF 1 -> 2 N), measured
// along a normal 0.3 rad off FF's true one, makes the force loop push the
// object along the wrong direction, off its pose and turning it, while the
// position loop (kPp 0.3, as in the Simbody experiments) pulls it back;
// without that push the object stays closer to its pose, and the forces still
// reach their targets.
TEST(ControllerClosedLoop, RigidRejectionKeepsTheObjectStillWhileTheGripChanges) {
  double peak_position[2] = {0, 0}, peak_angle[2] = {0, 0}, force_error[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    ClosedLoop loop;
    auto& config = loop.controller->options();
    for (auto& g : config.gains) g.kPp = 0.3;
    config.force_rigid_rejection = on;
    loop.corrupt = [](Controller::Input& in) {
      auto& n = in.contact[inhand::kShadowFF].normal;
      n = Eigen::AngleAxisd(0.3, n.unitOrthogonal()) * n;
    };
    for (int k = 0; k < 500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const inhand::Pose<double> hold = loop.grasp.object;
    config.desired_force[inhand::kShadowFF] = 2.0;
    for (int k = 0; k < 2000; ++k) {
      ASSERT_TRUE(inhand::isUsable(loop.cycle())) << k;
      peak_position[on] = std::max(peak_position[on], (loop.grasp.object.translation - hold.translation).norm());
      peak_angle[on] = std::max(peak_angle[on],
                                inhand::logSO3<double>(loop.grasp.object.rotation * hold.rotation.transpose()).norm());
    }
    force_error[on] = loop.forceError();
  }
  RecordProperty("peak_position_without_um", std::to_string(1e6 * peak_position[0]));
  RecordProperty("peak_position_with_um", std::to_string(1e6 * peak_position[1]));
  RecordProperty("peak_angle_without_mrad", std::to_string(1e3 * peak_angle[0]));
  RecordProperty("peak_angle_with_mrad", std::to_string(1e3 * peak_angle[1]));
  // Measured: peak 3.9 um and 0.40 mrad without, 0.007 um and 0.010 mrad with;
  // the forces within 0.1 % of their targets either way.
  EXPECT_GT(peak_position[0], 1e-6) << "the push moves the object without rejection";
  EXPECT_GT(peak_angle[0], 1e-4);
  EXPECT_LT(peak_position[1], 0.1 * peak_position[0]);
  EXPECT_LT(peak_angle[1], 0.1 * peak_angle[0]);
  EXPECT_LT(force_error[0], 0.02);
  EXPECT_LT(force_error[1], 0.02);
}

TEST(ControllerClosedLoop, FollowsThePapersTranslation) {
  ClosedLoop loop;
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  const inhand::Pose<double> start = loop.grasp.object;
  const auto traj = inhand::reciprocatingTranslation<double>(start, loop.t, Eigen::Vector3d::UnitY(), 0.005, 1.0, 0.5);
  ASSERT_TRUE(loop.controller->setTrajectory(traj));
  double worst_p = 0, worst_r = 0, worst_f = 0;
  while (loop.t < traj.startTime() + traj.duration() + 0.5) {
    ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const auto want = traj.evaluate(loop.t);
    worst_p = std::max(worst_p, (loop.grasp.object.translation - want.pose.translation).norm());
    worst_r =
        std::max(worst_r, inhand::logSO3<double>(loop.grasp.object.rotation * want.pose.rotation.transpose()).norm());
    worst_f = std::max(worst_f, loop.forceError());
  }
  EXPECT_LT(worst_p, 0.2e-3);
  EXPECT_LT(worst_r, 0.005);
  EXPECT_LT(loop.forceError(), 0.02);
  RecordProperty("worst_position_error_m", std::to_string(worst_p));
}

TEST(ControllerClosedLoop, FollowsThePapersRotation) {
  ClosedLoop loop;
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  const inhand::Pose<double> start = loop.grasp.object;
  const auto traj =
      inhand::rotateAndReturn<double>(start, loop.t, Eigen::Vector3d::UnitX(), start.translation, -0.2, 1.0, 0.5);
  ASSERT_TRUE(loop.controller->setTrajectory(traj));
  double worst_p = 0, worst_r = 0;
  while (loop.t < traj.startTime() + traj.duration() + 0.5) {
    ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const auto want = traj.evaluate(loop.t);
    worst_p = std::max(worst_p, (loop.grasp.object.translation - want.pose.translation).norm());
    worst_r =
        std::max(worst_r, inhand::logSO3<double>(loop.grasp.object.rotation * want.pose.rotation.transpose()).norm());
  }
  EXPECT_LT(worst_p, 0.2e-3);
  EXPECT_LT(worst_r, 0.005);
  EXPECT_LT(loop.forceError(), 0.02);
}

// The paper's translation and rotation with a camera instead of the exact
// pose: a frame every 33 cycles (30 Hz), captured 50 ms before it arrives,
// and no pose in between. The estimator carries each frame to now by the
// contacts' motion and propagates between frames. Measured (worst over the
// run): translation 0.08 um / 0.34 urad off the plan, the estimate 3e-11 m /
// 3e-8 rad off the truth (the springs keep their deflections: the contacts
// move rigidly); rotation 8 um / 3.3 urad off the plan, the estimate 7.5 um /
// 3.2 urad (the deflections change as the object turns). Bounds: about three
// times those.
TEST(ControllerClosedLoop, TracksWithADelayedCameraEvery33Cycles) {
  for (const bool rotate : {false, true}) {
    ClosedLoop loop;
    for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const inhand::Pose<double> start = loop.grasp.object;
    const auto traj =
        rotate ? inhand::rotateAndReturn<double>(start, loop.t, Eigen::Vector3d::UnitX(), start.translation, -0.2, 1.0,
                                                 0.5)
               : inhand::reciprocatingTranslation<double>(start, loop.t, Eigen::Vector3d::UnitY(), 0.005, 1.0, 0.5);
    ASSERT_TRUE(loop.controller->setTrajectory(traj));
    std::vector<std::pair<double, inhand::Pose<double>>> seen;  // (time, true pose) of every cycle
    int frames = 0;
    loop.corrupt = [&](Controller::Input& in) {
      seen.emplace_back(in.time, in.object_pose);
      const std::size_t k = seen.size() - 1;
      in.object_pose_valid = k % 33 == 0 && k >= 50;
      if (!in.object_pose_valid) return;
      in.object_pose = seen[k - 50].second;
      in.object_pose_time = seen[k - 50].first;
      ++frames;
    };
    double worst_p = 0, worst_r = 0, estimate_p = 0, estimate_r = 0;
    while (loop.t < traj.startTime() + traj.duration() + 0.5) {
      ASSERT_TRUE(inhand::isUsable(loop.cycle()));
      ASSERT_EQ(loop.out.flags & (inhand::kFlagPoseFrameStale | inhand::kFlagPoseFrameRejected), 0u);
      ASSERT_TRUE(loop.out.estimate_valid);
      const auto want = traj.evaluate(loop.t);
      const auto& truth = seen.back().second;  // the pose the controller acted on
      worst_p = std::max(worst_p, (loop.grasp.object.translation - want.pose.translation).norm());
      worst_r =
          std::max(worst_r, inhand::logSO3<double>(loop.grasp.object.rotation * want.pose.rotation.transpose()).norm());
      estimate_p = std::max(estimate_p, (loop.out.estimated_pose.translation - truth.translation).norm());
      estimate_r = std::max(
          estimate_r, inhand::logSO3<double>(loop.out.estimated_pose.rotation * truth.rotation.transpose()).norm());
    }
    EXPECT_GT(frames, 60);
    EXPECT_LT(worst_p, rotate ? 25e-6 : 0.25e-6);
    EXPECT_LT(worst_r, rotate ? 20e-6 : 1e-6);
    EXPECT_LT(estimate_p, rotate ? 25e-6 : 1e-9);
    EXPECT_LT(estimate_r, rotate ? 20e-6 : 0.1e-6);
    EXPECT_LT(loop.forceError(), 0.02);
    const std::string motion = rotate ? "rotate" : "translate";
    RecordProperty(motion + "_tracking_error_m", std::to_string(worst_p));
    RecordProperty(motion + "_estimate_error_m", std::to_string(estimate_p));
  }
}

// Velocity feed-forward (ControllerOptions::velocity_feedforward) on the
// paper's rotation with a low position gain: the paper's law asks each cycle
// for kPp of the step to the plan at t + dt and lags behind a moving plan;
// with feed-forward the plan's own motion moves the contacts at gain 1 and the
// lag is gone. With it off, planned_step stays zero (the paper's law exactly).
TEST(ControllerClosedLoop, FeedForwardRemovesTheLagOfALowPositionGain) {
  double worst[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    ClosedLoop loop;
    auto& config = loop.controller->options();
    for (auto& g : config.gains) g.kPp = 0.01;
    config.velocity_feedforward = on;
    for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const inhand::Pose<double> start = loop.grasp.object;
    const auto traj =
        inhand::rotateAndReturn<double>(start, loop.t, Eigen::Vector3d::UnitX(), start.translation, -0.2, 1.0, 0.5);
    ASSERT_TRUE(loop.controller->setTrajectory(traj));
    double planned = 0;
    while (loop.t < traj.startTime() + traj.duration() + 0.5) {
      ASSERT_TRUE(inhand::isUsable(loop.cycle()));
      const auto want = traj.evaluate(loop.t);
      worst[on] = std::max(worst[on],
                           inhand::logSO3<double>(loop.grasp.object.rotation * want.pose.rotation.transpose()).norm());
      planned = std::max(planned, loop.out.planned_step.rotation.norm());
    }
    if (on) {
      // The plan's peak speed, 1.875 * 0.2 rad/s (quintic), over one cycle.
      EXPECT_NEAR(planned, 1.875 * 0.2 * loop.dt, 0.05 * 1.875 * 0.2 * loop.dt);
    } else {
      EXPECT_EQ(planned, 0.0);
    }
    EXPECT_LT(loop.forceError(), 0.02);
  }
  RecordProperty("worst_angle_without_mrad", std::to_string(1e3 * worst[0]));
  RecordProperty("worst_angle_with_mrad", std::to_string(1e3 * worst[1]));
  EXPECT_GT(worst[0], 0.02) << "kPp 0.01 lags the plan";
  EXPECT_LT(worst[1], 0.2 * worst[0]);
  EXPECT_LT(worst[1], 0.005);
}

// The plan's motion is clipped to the speed limits too: a rotation planned
// faster than max_angular_speed raises kFlagMotionClipped and moves the
// contacts no faster than the limit allows.
TEST(ControllerClosedLoop, FeedForwardIsClippedToTheSpeedLimits) {
  ClosedLoop loop;
  auto& config = loop.controller->options();
  config.velocity_feedforward = true;
  config.motion.max_angular_speed = 0.1;  // the plan peaks at 0.375 rad/s
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  const inhand::Pose<double> start = loop.grasp.object;
  ASSERT_TRUE(loop.controller->setTrajectory(
      inhand::rotateAndReturn<double>(start, loop.t, Eigen::Vector3d::UnitX(), start.translation, -0.2, 1.0, 0.5)));
  bool clipped = false;
  double planned = 0;
  for (int k = 0; k < 600; ++k) {
    ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    clipped = clipped || (loop.out.flags & inhand::kFlagMotionClipped);
    planned = std::max(planned, loop.out.planned_step.rotation.norm());
  }
  EXPECT_TRUE(clipped);
  EXPECT_NEAR(planned, 0.1 * loop.dt, 1e-9);
}

// The coupled Shadow hand (one actuator per J1 + J2, rigid split J1 = J2):
// the IK in actuated coordinates tracks the paper's translation and rotation on
// the spring grasp as well as the uncoupled hand, and commands the coupled
// joints in their ratio; actuator_target holds the 18 actuated coordinates.
TEST(ControllerClosedLoop, CoupledHandTracksThePapersTrajectories) {
  for (const bool rotate : {false, true}) {
    inhand::ShadowHandModel<double> model = inhand::shadowHand<double>();
    const inhand::Actuation<double, 5, 5> act(model);
    inhand::Actuation<double, 5, 5>::JointVector q0 = shadowGraspPose(model);
    ASSERT_TRUE(act.project(q0));
    SpringGrasp grasp{model, q0, {0, 1, 2, 4}, 0.5};
    Controller::Options config{model};
    config.planner.type = inhand::ForcePlannerType::kGeneral;
    config.ik.use_couplings = true;
    Controller controller(model, config);
    Controller::Input in{model};
    Controller::Output out{model};
    double t = 0;
    const auto cycle = [&] {
      grasp.measure(in, t);
      const ControllerStatus s = controller.step(in, out);
      grasp.apply(out.q_target);
      t += 0.001;
      return s;
    };
    for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(cycle()));
    const inhand::Pose<double> start = grasp.object;
    const auto traj =
        rotate ? inhand::rotateAndReturn<double>(start, t, Eigen::Vector3d::UnitX(), start.translation, -0.2, 1.0, 0.5)
               : inhand::reciprocatingTranslation<double>(start, t, Eigen::Vector3d::UnitY(), 0.005, 1.0, 0.5);
    ASSERT_TRUE(controller.setTrajectory(traj));
    double worst_p = 0, worst_r = 0, worst_ratio = 0, worst_a = 0;
    while (t < traj.startTime() + traj.duration() + 0.5) {
      ASSERT_TRUE(inhand::isUsable(cycle()));
      const auto want = traj.evaluate(t);
      worst_p = std::max(worst_p, (grasp.object.translation - want.pose.translation).norm());
      worst_r =
          std::max(worst_r, inhand::logSO3<double>(grasp.object.rotation * want.pose.rotation.transpose()).norm());
      for (const char* f : {"FF", "MF", "RF", "LF"}) {
        const int j1 = model.jointIndex(std::string(f) + "J1"), j2 = model.jointIndex(std::string(f) + "J2");
        worst_ratio = std::max(worst_ratio, std::abs(out.q_target[j1] - out.q_target[j2]));
        const int a = act.actuatorOf(j1);
        worst_a = std::max(worst_a, std::abs(out.actuator_target[a] - out.q_target[j1] - out.q_target[j2]));
      }
    }
    ASSERT_EQ(out.actuator_target.size(), model.nq() - 4);
    EXPECT_LT(worst_p, 0.2e-3) << (rotate ? "rotate" : "translate");
    EXPECT_LT(worst_r, 0.005) << (rotate ? "rotate" : "translate");
    EXPECT_LT(worst_ratio, 1e-12);
    EXPECT_LT(worst_a, 1e-15);
    for (int f : grasp.fingers) {
      const auto& fo = out.finger[std::size_t(f)];
      EXPECT_LT(std::abs(fo.force_measured - fo.force_target), 0.02 * fo.force_target) << f;
    }
    RecordProperty(rotate ? "coupled_rotate_worst_m" : "coupled_translate_worst_m", std::to_string(worst_p));
  }
}

// The same controller template in float and run-time sized, on the same grasp.
template <typename Scalar, int F, int M>
void closedLoopHold(double* force_error, double* position_error) {
  using C = inhand::HierarchicalController<Scalar, F, M>;
  const auto model_d = inhand::shadowHand<double>();
  const auto model = inhand::shadowHand<double>().resized<F, M>().template cast<Scalar>();
  SpringGrasp grasp(model_d, shadowGraspPose(model_d), {0, 1, 2, 4}, 0.5);
  typename C::Options config(model);
  config.planner.type = inhand::ForcePlannerType::kGeneral;
  C controller(model, config);
  Controller::Input in_d(model_d);
  typename C::Input in(model);
  typename C::Output out(model);
  for (int k = 0; k < 3000; ++k) {
    grasp.measure(in_d, 0.001 * k);
    in.q = in_d.q.cast<Scalar>();
    for (std::size_t f = 0; f < 5; ++f) {
      in.contact[f].valid = in_d.contact[f].valid;
      in.contact[f].point = in_d.contact[f].point.cast<Scalar>();
      in.contact[f].normal = in_d.contact[f].normal.cast<Scalar>();
      in.contact[f].force = Scalar(in_d.contact[f].force);
    }
    in.object_pose = in_d.object_pose.cast<Scalar>();
    in.time = Scalar(in_d.time);
    ASSERT_TRUE(inhand::isUsable(controller.step(in, out)));
    grasp.apply(out.q_target.template cast<double>());
  }
  *force_error = 0;
  for (int f : grasp.fingers) {
    const auto& fo = out.finger[std::size_t(f)];
    *force_error =
        std::max(*force_error, std::abs(double(fo.force_measured - fo.force_target) / double(fo.force_target)));
  }
  *position_error =
      (grasp.object.translation - controller.trajectory().evaluate(Scalar(3)).pose.translation.template cast<double>())
          .norm();
}

// Load compensation, closed loop: a 300 g object whose weight presses it onto
// the thumb, along the grasp axis, where friction cannot carry it. Without
// compensation the force loop keeps the thumb's force at its target and the
// object sinks away from its pose; with it the planned resultant learns the
// weight and the pose is held.
TEST(ControllerClosedLoop, LoadCompensationCarriesAWeightAlongTheGraspAxis) {
  double error[2] = {0, 0}, thumb[2] = {0, 0}, load[2] = {0, 0}, force_error[2] = {0, 0};
  for (int on = 0; on < 2; ++on) {
    ClosedLoop loop;
    auto& lc = loop.controller->options().load;
    lc.enabled = on == 1;
    // Faster than the defaults (100 N/m, 1000 N/(m s), 5 N, which did not
    // disturb the Simbody campaign, docs/reliability_history.md): these springs give
    // way within a second, and the quasi-static world has no dynamics to excite.
    lc.stiffness = 500;
    lc.integral_gain = 2e4;
    lc.max_force = 10;
    loop.grasp.tangential_ratio = 0.02;  // (10 N/m): the normals carry the weight, not the springs' shear
    loop.grasp.measure(loop.in, 0);
    const Eigen::Vector3d n_thumb = loop.in.contact[inhand::kShadowTH].normal;
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
    const inhand::Pose<double> hold = loop.controller->trajectory().evaluate(loop.t).pose;
    loop.grasp.mass = 0.3;
    loop.grasp.gravity = -9.81 * n_thumb;
    loop.grasp.settle();
    for (int k = 0; k < 3000; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle())) << k;
    error[on] = (loop.grasp.object.translation - hold.translation).norm();
    thumb[on] = loop.out.finger[inhand::kShadowTH].force_target;
    load[on] = loop.out.load_force.dot(n_thumb);
    force_error[on] = loop.forceError();
  }
  RecordProperty("error_without_m", std::to_string(error[0]));
  RecordProperty("error_with_m", std::to_string(error[1]));
  // Without: the weight pushes the object off (7.6 mm), and away from a
  // finger, whose force is lost. With: the pose is held (12 um) and the forces
  // are near their targets (8 %).
  EXPECT_GT(error[0], 2e-3);
  EXPECT_GT(force_error[0], 0.5);
  EXPECT_LT(error[1], 0.05e-3);
  EXPECT_LT(force_error[1], 0.15);
  EXPECT_EQ(load[0], 0.0);
  // The thumb pushes the weight (2.94 N) more than without.
  EXPECT_GT(thumb[1] - thumb[0], 0.5 * 0.3 * 9.81);
  EXPECT_GT(load[1], 0.5 * 0.3 * 9.81);
}

TEST(ControllerClosedLoop, FloatAndRuntimeSizedControllersHoldToo) {
  double fe = 1, pe = 1;
  closedLoopHold<float, 5, 5>(&fe, &pe);
  EXPECT_LT(fe, 0.02);
  EXPECT_LT(pe, 0.2e-3);
  closedLoopHold<double, inhand::Dynamic, inhand::Dynamic>(&fe, &pe);
  EXPECT_LT(fe, 0.02);
  EXPECT_LT(pe, 0.2e-3);
}

// ---------------------------------------------------------------------------
// Bad input: a safe output and a status that names the problem.

class ControllerBadInput : public ::testing::Test {
 protected:
  ClosedLoop loop;
  void SetUp() override {
    for (int k = 0; k < 200; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  }
  ControllerStatus stepWith(const std::function<void(Controller::Input&)>& corrupt) {
    loop.grasp.measure(loop.in, loop.t);
    corrupt(loop.in);
    const ControllerStatus s = loop.controller->step(loop.in, loop.out);
    loop.t += loop.dt;
    expectSafe();
    return s;
  }
  void expectSafe() const {
    const auto lo = loop.model.lowerLimits(), hi = loop.model.upperLimits();
    ASSERT_EQ(loop.out.q_target.size(), loop.model.nq());
    for (int i = 0; i < loop.model.nq(); ++i) {
      ASSERT_TRUE(std::isfinite(loop.out.q_target[i]));
      ASSERT_TRUE(std::isfinite(loop.out.qdot[i]));
      ASSERT_GE(loop.out.q_target[i], lo[i]);
      ASSERT_LE(loop.out.q_target[i], hi[i]);
    }
    for (const auto& f : loop.out.finger) {
      ASSERT_TRUE(f.velocity.total.allFinite());
      ASSERT_TRUE(std::isfinite(f.force_target));
    }
  }
};

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();
constexpr double kInf = std::numeric_limits<double>::infinity();

TEST_F(ControllerBadInput, NonFiniteJointsHoldTheCommand) {
  const Eigen::VectorXd before = loop.out.q_target;
  EXPECT_EQ(stepWith([](auto& in) { in.q[3] = kNaN; }), ControllerStatus::kNonFiniteInput);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagNonFiniteJoints);
  EXPECT_EQ(loop.out.q_target, before);
  EXPECT_EQ(stepWith([](auto& in) { in.q[0] = kInf; }), ControllerStatus::kNonFiniteInput);
}

TEST_F(ControllerBadInput, JointsPastTheirLimitsAreClamped) {
  EXPECT_EQ(stepWith([](auto& in) { in.q[0] = 5.0; }), ControllerStatus::kJointOutOfLimits);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagJointsOutOfLimits);
  // LF (no contact) resting on its limit overshoots by a hair: within the
  // tolerance that is no fault; beyond it, it is.
  const int lf = loop.model.fingerOffset(inhand::kShadowLF);
  const double lower = loop.model.lowerLimits()[lf];
  const double tol = loop.controller->options().joint_limit_tolerance;
  EXPECT_FALSE(inhand::isFailure(stepWith([&](auto& in) { in.q[lf] = lower - 0.5 * tol; })));
  EXPECT_FALSE(loop.out.flags & inhand::kFlagJointsOutOfLimits);
  EXPECT_GE(loop.out.q_target[lf], lower);
  EXPECT_EQ(stepWith([&](auto& in) { in.q[lf] = lower - 2 * tol; }), ControllerStatus::kJointOutOfLimits);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagJointsOutOfLimits);
  EXPECT_GE(loop.out.q_target[lf], lower);
}

TEST_F(ControllerBadInput, BadTimeStepsHold) {
  const Eigen::VectorXd before = loop.out.q_target;
  const double last_valid = loop.t - loop.dt;
  EXPECT_EQ(stepWith([&](auto& in) { in.time = last_valid - 0.01; }), ControllerStatus::kInvalidTimeStep);  // backwards
  EXPECT_EQ(loop.out.q_target, before);
  EXPECT_EQ(stepWith([&](auto& in) { in.time = last_valid; }), ControllerStatus::kInvalidTimeStep);  // dt = 0
  // dt far below min_period (found by the fuzzer: position corrections divide by
  // dt, the IK residual overflowed); just above it the cycle runs.
  EXPECT_EQ(stepWith([&](auto& in) { in.time = last_valid + 1e-300; }), ControllerStatus::kInvalidTimeStep);
  EXPECT_EQ(stepWith([&](auto& in) { in.time = last_valid + 1e-7; }), ControllerStatus::kInvalidTimeStep);
  EXPECT_EQ(loop.out.q_target, before);
  EXPECT_EQ(stepWith([](auto& in) { in.time = kNaN; }), ControllerStatus::kInvalidTimeStep);
  EXPECT_EQ(stepWith([&](auto& in) { in.time = loop.t + 10.0; }), ControllerStatus::kInvalidTimeStep);  // huge
  loop.t += 10.0;  // the controller re-anchored at the huge time: the next regular cycle works
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
}

TEST_F(ControllerBadInput, BadObjectPoseSkipsPoseFeedbackOnly) {
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.translation.x() = kNaN; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.rotation(0, 0) = 3.0; }), ControllerStatus::kInvalidObjectPose);
  // A rotation scaled by 1 + 1e-4 (R^T R - I is 2e-4 off) is not a rotation.
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.rotation *= 1.0001; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.rotation *= 1.0004; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.rotation = -in.object_pose.rotation; }),
            ControllerStatus::kInvalidObjectPose);  // det = -1
  // Finite but absurd: metres away from the contacts (found by the fuzzer).
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.translation.z() += 2.0; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.translation.z() = 1.7e308; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_TRUE(loop.out.finger[0].active) << "force control goes on";
  EXPECT_GT(loop.out.finger[4].force_target, 0.0);
}

// The hand-over from a squeezing hand: with setStartCommand() the first step
// integrates from the servo targets (which hold the preload), not from the
// measured angles; bad commands are refused.
TEST(ControllerStartCommand, FirstStepIntegratesFromTheGivenCommand) {
  ClosedLoop loop;
  const Eigen::VectorXd q_meas = loop.grasp.q;
  Eigen::VectorXd q_cmd = q_meas;
  q_cmd[loop.model.jointIndex("FFJ3")] += 0.02;  // the servo target sits 0.02 rad into the object
  Controller fresh(loop.model, loop.config);
  EXPECT_FALSE(fresh.setStartCommand(Eigen::VectorXd::Zero(3)));
  Eigen::VectorXd nan_cmd = q_cmd;
  nan_cmd[0] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(fresh.setStartCommand(nan_cmd));
  ASSERT_TRUE(fresh.setStartCommand(q_cmd));
  loop.grasp.measure(loop.in, 0.0);
  ASSERT_TRUE(inhand::isUsable(fresh.step(loop.in, loop.out)));
  const int j = loop.model.jointIndex("FFJ3");
  // q_target = q_cmd + qdot dt: within one cycle's motion of the given command, not of q.
  EXPECT_NEAR(loop.out.q_target[j], q_cmd[j], 2.5 * 0.001);
  EXPECT_GT(std::abs(loop.out.q_target[j] - q_meas[j]), 0.015);
  // Without it (or after reset()) the first step starts from the measured angles.
  fresh.reset();
  ASSERT_TRUE(inhand::isUsable(fresh.step(loop.in, loop.out)));
  EXPECT_NEAR(loop.out.q_target[j], q_meas[j], 2.5 * 0.001);
}

// Grip adaptation: an object off its target (a slip) scales the desired forces
// up at the configured rate, never down, up to max_scale; off by default.
TEST_F(ControllerBadInput, GripAdaptationRaisesTheGripWhileTheObjectIsOffTarget) {
  const auto off_target = [](auto& in) { in.object_pose.translation.z() -= 0.005; };  // 5 mm: slipping
  const auto target_sum = [&] {
    double sum = 0;
    for (int f : loop.grasp.fingers) sum += loop.out.finger[std::size_t(f)].force_target;
    return sum;
  };
  EXPECT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_EQ(loop.out.grip_scale, 1.0) << "off by default";
  EXPECT_FALSE(loop.out.flags & inhand::kFlagGripRaised);
  const double unscaled = target_sum();

  auto& grip = loop.controller->options().grip;
  grip.enabled = true;
  grip.rate = 2.0;
  grip.max_scale = 1.5;
  // The measured pose jumps by 5 mm here and back below: the slip trigger
  // (tested on its own below) would see that as sliding; only the position
  // trigger is tested here.
  grip.slip_speed = std::numeric_limits<double>::infinity();
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_NEAR(loop.out.grip_scale, 1.0 + 2.0 * 100 * loop.dt, 1e-9);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagGripRaised);
  // The planner is asked for the scaled grip: the fingers' targets grow with it.
  EXPECT_NEAR(target_sum() / unscaled, loop.out.grip_scale, 0.05);
  // Back on target: kept, not raised.
  const double kept = loop.out.grip_scale;
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_EQ(loop.out.grip_scale, kept);
  EXPECT_FALSE(loop.out.flags & inhand::kFlagGripRaised);
  // Capped at max_scale; reset() forgets it.
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_EQ(loop.out.grip_scale, 1.5);
  EXPECT_FALSE(loop.out.flags & inhand::kFlagGripRaised);
  loop.controller->reset();
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_EQ(loop.out.grip_scale, 1.0);
  // Nonsense options do nothing (and no NaN).
  grip.rate = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_EQ(loop.out.grip_scale, 1.0);
}

// Relaxation: the scale starts at start_scale, falls toward 1 at relax_rate
// once no trigger has fired for relax_delay, and a trigger raises it and
// restarts the delay.
TEST_F(ControllerBadInput, GripAdaptationRelaxesFromItsStartScale) {
  const auto off_target = [](auto& in) { in.object_pose.translation.z() -= 0.005; };
  const auto on_target = [](auto&) {};
  auto& grip = loop.controller->options().grip;
  grip.enabled = true;
  grip.slip_speed = std::numeric_limits<double>::infinity();  // the position trigger alone (as above)
  grip.rate = 2.0;
  grip.max_scale = 3.0;
  grip.start_scale = 2.0;
  grip.relax_delay = 0.1;
  grip.relax_rate = 2.0;
  grip.relax_once = false;  // relax_once below
  loop.controller->reset();
  const double dt = loop.dt;
  ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, 2.0) << "starts firm";
  for (int k = 1; k < 100; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_NEAR(loop.out.grip_scale, 2.0, 2 * grip.relax_rate * dt) << "held for relax_delay";
  for (int k = 0; k < 50; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_NEAR(loop.out.grip_scale, 2.0 - 2.0 * 0.05, 2 * grip.relax_rate * dt) << "then falls at relax_rate";
  EXPECT_FALSE(loop.out.flags & inhand::kFlagGripRaised);
  // A trigger raises it again and restarts the delay.
  const double before = loop.out.grip_scale;
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_NEAR(loop.out.grip_scale, before + 2.0 * 10 * dt, 1e-9);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagGripRaised);
  const double raised = loop.out.grip_scale;
  for (int k = 0; k < 90; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, raised) << "within relax_delay of the trigger";
  // Down to the desired forces, never below.
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, 1.0);
  // relax_once: a trigger during the fall ends it; the scale then only grows.
  grip.relax_once = true;
  loop.controller->reset();
  for (int k = 0; k < 150; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(off_target)));
  const double held = loop.out.grip_scale;
  EXPECT_LT(held, 2.0);
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, held);
  // ... and a trigger after the fall has reached 1 too.
  loop.controller->reset();
  for (int k = 0; k < 700; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  ASSERT_EQ(loop.out.grip_scale, 1.0);
  for (int k = 0; k < 10; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(off_target)));
  const double regrown = loop.out.grip_scale;
  EXPECT_NEAR(regrown, 1.0 + 2.0 * 10 * dt, 1e-9);
  for (int k = 0; k < 1500; ++k) ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, regrown);
  // The start scale is clamped into [1, max_scale]; NaN is 1.
  grip.start_scale = 5.0;
  loop.controller->reset();
  ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, 3.0);
  grip.start_scale = std::numeric_limits<double>::quiet_NaN();
  loop.controller->reset();
  ASSERT_TRUE(inhand::isUsable(stepWith(on_target)));
  EXPECT_EQ(loop.out.grip_scale, 1.0);
}

// The per-finger maximum: the scale never lifts a desired force above
// max_finger_force, a start scale of infinity starts at that ceiling, and no
// force target (the thumb's balancing one too) exceeds it.
TEST_F(ControllerBadInput, GripAdaptationKeepsEveryTargetWithinTheFingerMaximum) {
  auto& options = loop.controller->options();
  auto& grip = options.grip;
  grip.enabled = true;
  grip.slip_speed = std::numeric_limits<double>::infinity();
  grip.position_error = 1e-4;  // every cycle raises (the pose is off below)
  grip.max_scale = 10.0;
  grip.max_finger_force = 2.0;
  grip.start_scale = std::numeric_limits<double>::infinity();
  double largest = 0;
  for (double d : options.desired_force) largest = std::max(largest, d);
  ASSERT_GT(largest, 0.0);
  loop.controller->reset();
  const auto off_target = [](auto& in) { in.object_pose.translation.z() -= 0.005; };
  ASSERT_TRUE(inhand::isUsable(stepWith(off_target)));
  EXPECT_DOUBLE_EQ(loop.out.grip_scale, 2.0 / largest) << "starts at the ceiling";
  double top = 0;
  for (int k = 0; k < 300; ++k) {
    ASSERT_TRUE(inhand::isUsable(stepWith(off_target)));
    EXPECT_LE(loop.out.grip_scale, 2.0 / largest + 1e-12);
    for (const auto& f : loop.out.finger)
      if (f.active) top = std::max(top, f.force_target);
  }
  EXPECT_LE(top, 2.0 + 1e-12);
  EXPECT_GT(top, 1.9) << "the thumb balances at the maximum";
  // Without the adaptation the maximum does not bound the targets.
  grip.enabled = false;
  grip.max_finger_force = 0.5;
  loop.controller->reset();
  ASSERT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  top = 0;
  for (const auto& f : loop.out.finger)
    if (f.active) top = std::max(top, f.force_target);
  EXPECT_GT(top, 0.5);
}

// Load compensation, open loop (stepWith does not apply the command): the
// resultant asked of the planner is stiffness e + integral_gain int e dt,
// bounded by max_force, held while the data are stale, and forgotten with the
// grasp; off by default.
// A finger whose joints cannot move as fast as the task asks: its IK is
// scaled down to the velocity limits, and step() says so (kVelocityLimited,
// kFlagIkVelocityLimited) while the hand goes on moving the object.
TEST(ControllerClosedLoop, AVelocityLimitedFingerIsNamed) {
  ClosedLoop loop(inhand::ForcePlannerType::kGeneral, [](inhand::ShadowHandModel<double>& model) {
    for (auto& j : model.fingers[inhand::kShadowFF].joints) j.velocity_limit = 1e-3;  // [rad/s]
  });
  for (int k = 0; k < 300; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  const inhand::Pose<double> start = loop.grasp.object;
  ASSERT_TRUE(loop.controller->setTrajectory(
      inhand::reciprocatingTranslation<double>(start, loop.t, Eigen::Vector3d::UnitY(), 0.005, 0.5, 0.0)));
  int limited = 0;
  for (int k = 0; k < 300; ++k) {
    const ControllerStatus s = loop.cycle();
    ASSERT_TRUE(inhand::isUsable(s)) << k;
    if (s == ControllerStatus::kVelocityLimited) {
      ++limited;
      EXPECT_TRUE(loop.out.flags & inhand::kFlagIkVelocityLimited);
      EXPECT_TRUE(loop.out.flags & inhand::kFlagIkDegraded);
      EXPECT_EQ(loop.out.finger[inhand::kShadowFF].ik.status, Status::kVelocityLimited);
    }
  }
  EXPECT_GT(limited, 100);
}

// FingerMotionOptions::derivative_time T_d: the correction is taken on the
// error plus T_d/dt times its change from the last cycle
// (ControllerOutput::error_change); a cycle without a usable pose in between
// restarts the change at zero.
TEST_F(ControllerBadInput, TheDerivativeTimeAddsTheErrorsChangeToTheCorrection) {
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));
  const auto low = [](double dz) { return [dz](auto& in) { in.object_pose.translation.z() -= dz; }; };
  EXPECT_TRUE(inhand::isUsable(stepWith(low(20e-6))));
  EXPECT_TRUE(inhand::isUsable(stepWith(low(10e-6))));
  EXPECT_EQ(loop.out.error_change.translation, Eigen::Vector3d::Zero()) << "T_d = 0: not taken";
  EXPECT_LT((loop.out.object_step.translation - loop.out.object_error.translation).norm(), 1e-15);
  loop.controller->options().motion.derivative_time = 0.002;  // 2 cycles
  EXPECT_TRUE(inhand::isUsable(stepWith(low(20e-6))));
  Eigen::Vector3d before = loop.out.object_error.translation;
  EXPECT_TRUE(inhand::isUsable(stepWith(low(10e-6))));
  const Eigen::Vector3d change = loop.out.object_error.translation - before;
  EXPECT_LT((loop.out.error_change.translation - change).norm(), 1e-12);
  EXPECT_NEAR(change.z(), -10e-6, 1e-7);
  EXPECT_LT((loop.out.object_step.translation - (loop.out.object_error.translation + 2.0 * change)).norm(), 1e-12);
  EXPECT_EQ(stepWith([](auto& in) { in.object_pose.translation.x() = kNaN; }), ControllerStatus::kInvalidObjectPose);
  EXPECT_TRUE(inhand::isUsable(stepWith(low(30e-6))));
  EXPECT_EQ(loop.out.error_change.translation, Eigen::Vector3d::Zero()) << "restarted after the bad pose";
  before = loop.out.object_error.translation;
  EXPECT_TRUE(inhand::isUsable(stepWith(low(0))));
  EXPECT_LT((loop.out.error_change.translation - (loop.out.object_error.translation - before)).norm(), 1e-12);
}

TEST_F(ControllerBadInput, LoadCompensationIsAPiLawOnThePositionError) {
  for (int k = 0; k < 1000; ++k) ASSERT_TRUE(inhand::isUsable(loop.cycle()));  // settled to < 10 um
  // A near-exact balance, so that the planner meets the resultant it is asked for.
  loop.controller->options().planner.balance_weight = 1e4;
  const Eigen::Vector3d e(0, 0, 0.001);  // the object 1 mm below its target
  const auto low = [&](auto& in) { in.object_pose.translation -= e; };
  EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  EXPECT_EQ(loop.out.load_force, Eigen::Vector3d::Zero()) << "off by default";
  auto& lc = loop.controller->options().load;
  lc.enabled = true;
  lc.stiffness = 500;
  lc.integral_gain = 2e4;
  lc.max_force = 3;
  const int n = 50;
  for (int k = 0; k < n; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  const Eigen::Vector3d err = loop.out.object_error.translation;
  EXPECT_LT((err - e).norm(), 1e-5);
  // The error is constant (the command is not applied): r = K e + Ki e n dt.
  EXPECT_LT((loop.out.load_force - (500 + 2e4 * n * loop.dt) * err).norm(), 1e-9);
  // The planner is asked for it: sum f n - r, its residual, is small.
  EXPECT_LT(loop.out.residual_force.norm(), 0.05 * loop.out.load_force.norm());
  // Stale data: held, not integrated.
  const Eigen::Vector3d before = loop.out.load_force;
  const Eigen::Vector3d integral_before = before - 500 * err;
  EXPECT_EQ(stepWith([&](auto& in) {
              low(in);
              in.sensor_time = in.time - 1.0;
            }),
            ControllerStatus::kStaleInput);
  loop.in.sensor_time = kNaN;  // unstamped again
  EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  EXPECT_LT((loop.out.load_force - (integral_before + (2e4 * loop.dt + 500) * err)).norm(), 1e-9);
  // Bounded, with the integral (no wind-up): back on target it is the integral alone.
  for (int k = 0; k < 300; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  EXPECT_NEAR(loop.out.load_force.norm(), 3.0, 1e-9);
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_NEAR(loop.out.load_force.norm(), 3.0, 1e-6);
  const auto up = [&](auto& in) { in.object_pose.translation += e; };
  for (int k = 0; k < 150; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(up)));  // unwinds at 20 N/s
  EXPECT_LT(loop.out.load_force.norm(), 0.5 + 1e-9);
  EXPECT_LT(loop.out.load_force.z(), 0.0);
  // The grasp lost: forgotten.
  EXPECT_EQ(stepWith([](auto& in) {
              for (auto& c : in.contact) c.valid = false;
            }),
            ControllerStatus::kNoGrasp);
  EXPECT_EQ(loop.out.load_force, Eigen::Vector3d::Zero());
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_LT(loop.out.load_force.norm(), 500 * 1e-5) << "the integral starts from zero";
  // Nonsense gains: no compensation, and no NaN.
  lc.integral_gain = std::numeric_limits<double>::quiet_NaN();
  EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  EXPECT_EQ(loop.out.load_force, Eigen::Vector3d::Zero());
  lc.integral_gain = 2e4;
  lc.max_force = -1;
  EXPECT_TRUE(inhand::isUsable(stepWith(low)));
  EXPECT_EQ(loop.out.load_force, Eigen::Vector3d::Zero());
}

// Rigid-motion rejection: the force parts keep no least-squares object twist,
// sum u_i = 0 and sum (c_i - p) x u_i = 0; half a share halves that twist.
TEST_F(ControllerBadInput, RigidRejectionLeavesTheForcePartsNoObjectTwist) {
  // Forces off their targets, unequally: the force parts push and turn the object.
  const auto uneven = [](auto& in) {
    in.contact[inhand::kShadowFF].force *= 0.4;
    in.contact[inhand::kShadowRF].force *= 1.5;
  };
  struct Twist {
    Eigen::Vector3d force = Eigen::Vector3d::Zero(), moment = Eigen::Vector3d::Zero();
  };
  const auto twistOf = [&]() {
    Twist t;
    const Eigen::Vector3d p = loop.in.object_pose.translation;
    for (int f : loop.grasp.fingers) {
      const auto& fo = loop.out.finger[std::size_t(f)];
      EXPECT_TRUE(fo.active);
      EXPECT_LT((fo.velocity.total - fo.velocity.position_part - fo.velocity.force_part).norm(), 1e-15);
      t.force += fo.velocity.force_part;
      t.moment += (loop.in.contact[std::size_t(f)].point - p).cross(fo.velocity.force_part);
    }
    return t;
  };
  auto& config = loop.controller->options();
  std::vector<Twist> twist;
  std::vector<double> force_norm;
  for (double share : {0.0, 1.0, 0.5, kNaN, 7.0}) {
    config.force_rigid_rejection = share;
    loop.controller->reset();
    for (int k = 0; k < 20; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(uneven)));
    twist.push_back(twistOf());
    double norm = 0;
    for (int f : loop.grasp.fingers) norm += loop.out.finger[std::size_t(f)].velocity.force_part.norm();
    force_norm.push_back(norm);
  }
  const Twist& off = twist[0];
  EXPECT_GT(off.force.norm(), 1e-3) << "the uneven forces move the object without rejection";
  EXPECT_GT(off.moment.norm(), 1e-6);
  EXPECT_LT(twist[1].force.norm(), 1e-6 * off.force.norm());
  EXPECT_LT(twist[1].moment.norm(), 1e-6 * off.moment.norm());
  EXPECT_GT(force_norm[1], 0.1 * force_norm[0]) << "the squeeze stays";
  // The force parts are linear in the share (the integrals run the same way).
  EXPECT_LT((twist[2].force - 0.5 * off.force).norm(), 1e-6 * off.force.norm());
  EXPECT_LT((twist[2].moment - 0.5 * off.moment).norm(), 1e-6 * off.moment.norm());
  EXPECT_EQ(twist[3].force, off.force) << "NaN acts as 0";
  EXPECT_LT(twist[4].force.norm(), 1e-6 * off.force.norm()) << "clamped to 1";
}

// Slip: the object's material point at a contact moving over the fingertip's,
// tangentially. The tips stand still here (stepWith does not apply the
// command), so a measured object motion is a slip at every contact, less its
// normal part; a turn about a contact point is no slip at that contact.
TEST_F(ControllerBadInput, SlipSpeedIsTheTangentialMotionOfTheObjectOverTheTips) {
  const std::vector<int>& fingers = loop.grasp.fingers;
  // Where the contacts are (the measurement does not depend on the object pose's motion below).
  Controller::Input probe(loop.model);
  loop.grasp.measure(probe, loop.t);
  const auto expected = [&](const Eigen::Vector3d& v_of_point, int f) {
    const Eigen::Vector3d n = probe.contact[std::size_t(f)].normal;
    return (v_of_point - n * n.dot(v_of_point)).norm();
  };
  // Each motion starts where the one before would be now (no jump between them).
  inhand::Pose<double> base = loop.grasp.object;
  double t0 = loop.t;
  std::function<inhand::Pose<double>(double)> motion = [&](double) { return base; };
  const auto run = [&](int cycles) {
    for (int k = 0; k < cycles; ++k)
      EXPECT_TRUE(inhand::isUsable(stepWith([&](auto& in) { in.object_pose = motion(in.time - t0); })));
  };
  const auto next = [&](std::function<inhand::Pose<double>(double)> m) {
    base = motion(loop.t - t0);
    t0 = loop.t;
    motion = std::move(m);
  };
  // 1. A translation at 10 mm/s along palm x.
  const Eigen::Vector3d v(0.01, 0, 0);
  next([&](double t) {
    inhand::Pose<double> p = base;
    p.translation += v * t;
    return p;
  });
  run(60);
  for (int f : fingers) EXPECT_NEAR(loop.out.finger[std::size_t(f)].slip_speed, expected(v, f), 1e-5) << "finger " << f;
  EXPECT_TRUE(loop.out.flags & inhand::kFlagSlip);
  EXPECT_FALSE(loop.out.flags & inhand::kFlagGripRaised) << "grip adaptation is off: flagged, not acted on";
  EXPECT_EQ(loop.out.grip_scale, 1.0);
  // 2. Along the first finger's normal: no slip there, the tangential part elsewhere.
  const int f0 = fingers.front();
  const Eigen::Vector3d n0 = probe.contact[std::size_t(f0)].normal;
  next([&](double t) {
    inhand::Pose<double> p = base;
    p.translation += 0.01 * n0 * t;
    return p;
  });
  run(60);
  EXPECT_LT(loop.out.finger[std::size_t(f0)].slip_speed, 1e-5);
  for (int f : fingers)
    EXPECT_NEAR(loop.out.finger[std::size_t(f)].slip_speed, expected(0.01 * n0, f), 1e-5) << "finger " << f;
  // 3. A turn at 0.5 rad/s about an axis through the first contact point: it
  // pivots there (no slip), the others slide by w x (p - p0).
  const Eigen::Vector3d p0 = probe.contact[std::size_t(f0)].point, w(0, 0.5, 0);
  next([&](double t) {
    const Eigen::Matrix3d r = inhand::expSO3<double>(Eigen::Vector3d(w * t));
    inhand::Pose<double> p;
    p.rotation = r * base.rotation;
    p.translation = p0 + r * (base.translation - p0);
    return p;
  });
  run(60);
  EXPECT_LT(loop.out.finger[std::size_t(f0)].slip_speed, 1e-5);
  for (int f : fingers) {
    if (f == f0) continue;
    const Eigen::Vector3d p = probe.contact[std::size_t(f)].point;
    EXPECT_NEAR(loop.out.finger[std::size_t(f)].slip_speed, expected(w.cross(p - p0), f), 1e-5) << "finger " << f;
  }
  // 4. Standing still: the filtered speed decays below the threshold, no flag.
  next([&](double) { return base; });
  run(100);
  EXPECT_FALSE(loop.out.flags & inhand::kFlagSlip);
  for (int f : fingers) EXPECT_LT(loop.out.finger[std::size_t(f)].slip_speed, 1e-6);
}

// Noise in the measured contact point: an object turning about a contact (no
// slip there) seen through a point e off the true one moves by w x e there, a
// false slip. The slip is evaluated at the point low-passed in the tip's frame
// (contact_filter), which averages the noise out; unfiltered, the same run
// trips the 4 mm/s trigger.
TEST_F(ControllerBadInput, SlipSpeedAtANoisyContactPointIsFilteredInTheTipFrame) {
  const int f0 = loop.grasp.fingers.front();
  Controller::Input probe(loop.model);
  loop.grasp.measure(probe, loop.t);
  const Eigen::Vector3d p0 = probe.contact[std::size_t(f0)].point, w(0, 1.0, 0);
  auto& grip = loop.controller->options().grip;
  const inhand::Pose<double> start = loop.grasp.object;
  const auto peakSlip = [&](double contact_filter) {
    grip.contact_filter = contact_filter;
    loop.controller->reset();
    std::mt19937 rng(7);
    std::normal_distribution<double> noise(0.0, 0.005);  // the paper's 0.5 cm
    const double t0 = loop.t;
    double peak = 0;
    for (int k = 0; k < 300; ++k) {
      EXPECT_TRUE(inhand::isUsable(stepWith([&](auto& in) {
        const Eigen::Matrix3d r = inhand::expSO3<double>(Eigen::Vector3d(w * (in.time - t0)));
        in.object_pose.rotation = r * start.rotation;
        in.object_pose.translation = p0 + r * (start.translation - p0);
        in.contact[std::size_t(f0)].point += Eigen::Vector3d(noise(rng), noise(rng), noise(rng));
      })));
      if (k >= 100) peak = std::max(peak, loop.out.finger[std::size_t(f0)].slip_speed);
    }
    return peak;
  };
  EXPECT_EQ(grip.contact_filter, 0.02) << "on by default";
  const double unfiltered = peakSlip(0.0);
  const double filtered = peakSlip(0.02);
  EXPECT_GT(unfiltered, grip.slip_speed) << "the noise alone trips the trigger unfiltered";
  EXPECT_LT(filtered, 0.5 * grip.slip_speed) << "unfiltered " << unfiltered;
  // Nonsense time constants act as 0 (the point as measured), no NaN.
  EXPECT_NEAR(peakSlip(std::numeric_limits<double>::quiet_NaN()), unfiltered, 1e-12);
  EXPECT_NEAR(peakSlip(-1.0), unfiltered, 1e-12);
}

// The slip trigger of grip adaptation: while a contact slips, the grip grows
// at slip_rate; it stops growing when the slip stops.
TEST_F(ControllerBadInput, GripAdaptationRaisesTheGripWhileAContactSlips) {
  auto& grip = loop.controller->options().grip;
  grip.enabled = true;
  grip.position_error = std::numeric_limits<double>::infinity();  // the slip trigger alone
  grip.slip_rate = 10.0;
  grip.max_scale = 3.0;
  for (int k = 0; k < 20; ++k) EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_EQ(loop.out.grip_scale, 1.0) << "still: nothing raised";
  const inhand::Pose<double> start = loop.grasp.object;
  const double t0 = loop.t;
  const auto falling = [&](auto& in) {  // sliding down at 2 cm/s
    in.object_pose.translation = start.translation + Eigen::Vector3d(0, 0, -0.02) * (in.time - t0);
  };
  int raised = 0;
  for (int k = 0; k < 100; ++k) {
    EXPECT_TRUE(inhand::isUsable(stepWith(falling)));
    raised += (loop.out.flags & inhand::kFlagGripRaised) ? 1 : 0;
  }
  // The filter (5 ms) crosses 4 mm/s within two cycles; then 10/s.
  EXPECT_GE(raised, 97);
  EXPECT_NEAR(loop.out.grip_scale, 1.0 + 10.0 * raised * loop.dt, 1e-9);
  const double kept = loop.out.grip_scale;
  const double t1 = loop.t;  // stopped where it was going to be now
  const auto held = [&](auto& in) {
    in.object_pose.translation = start.translation + Eigen::Vector3d(0, 0, -0.02) * (t1 - t0);
  };
  for (int k = 0; k < 100; ++k) EXPECT_TRUE(inhand::isUsable(stepWith(held)));
  EXPECT_FALSE(loop.out.flags & inhand::kFlagSlip);
  EXPECT_LT(loop.out.grip_scale, kept + 10.0 * 0.05) << "stops growing within tens of ms";
  EXPECT_GT(loop.out.grip_scale, kept - 1e-12) << "never shrinks";
}

TEST_F(ControllerBadInput, StaleMeasurementsHoldTheCommand) {
  const double age = loop.controller->options().max_sensor_age;
  // Fresh stamps (and unstamped input, the default) run as usual.
  EXPECT_TRUE(inhand::isUsable(stepWith([&](auto& in) { in.sensor_time = loop.t - 0.5 * age; })));
  EXPECT_FALSE(loop.out.flags & inhand::kFlagStaleInput);
  const Eigen::VectorXd fresh = loop.out.q_target;
  EXPECT_EQ(stepWith([&](auto& in) { in.sensor_time = loop.t - 2 * age; }), ControllerStatus::kStaleInput);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagStaleInput);
  EXPECT_EQ(loop.out.q_target, fresh) << "holds the last command";
  EXPECT_EQ(loop.out.qdot.cwiseAbs().maxCoeff(), 0.0);
  // Back to fresh data: the clock was kept, the next cycle runs.
  EXPECT_TRUE(inhand::isUsable(stepWith([&](auto& in) { in.sensor_time = loop.t; })));
  EXPECT_FALSE(loop.out.flags & inhand::kFlagStaleInput);
}

TEST_F(ControllerBadInput, LimitNearIsFlaggedForFingersInContactOnly) {
  const int lf = loop.model.fingerOffset(inhand::kShadowLF);
  const double lower = loop.model.lowerLimits()[lf];
  // LF has no contact in the spring grasp: at its limit it is reported, not flagged.
  ASSERT_TRUE(inhand::isUsable(stepWith([&](auto& in) { in.q[lf] = lower; })));
  ASSERT_FALSE(loop.out.finger[inhand::kShadowLF].active);
  EXPECT_TRUE(loop.out.finger[inhand::kShadowLF].monitor.limit_near);
  bool active_near = false;
  for (const auto& f : loop.out.finger) active_near = active_near || (f.active && f.monitor.limit_near);
  ASSERT_FALSE(active_near) << "precondition: no finger in contact is near a limit in the spring grasp";
  EXPECT_FALSE(loop.out.flags & inhand::kFlagLimitNear);
  // A finger in contact pushed onto its limit raises the flag.
  const int ff = loop.model.fingerOffset(inhand::kShadowFF);
  const double ff_lower = loop.model.lowerLimits()[ff];
  ASSERT_TRUE(inhand::isUsable(stepWith([&](auto& in) { in.q[ff] = ff_lower; })));
  ASSERT_TRUE(loop.out.finger[inhand::kShadowFF].active);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagLimitNear);
}

TEST_F(ControllerBadInput, InvalidTrajectoriesAreRefused) {
  // A NaN amplitude or a negative duration would have made the desired pose NaN.
  const auto& before = loop.controller->trajectory();
  const int segments = before.numSegments();
  inhand::Pose<double> start = loop.in.object_pose;
  EXPECT_FALSE(loop.controller->setTrajectory(
      inhand::reciprocatingTranslation<double>(start, loop.t, Eigen::Vector3d::UnitY(), kNaN, 1.0, 0.5)));
  EXPECT_FALSE(loop.controller->setTrajectory(
      inhand::reciprocatingTranslation<double>(start, loop.t, Eigen::Vector3d::UnitY(), 0.005, -1.0, 0.5)));
  start.rotation(0, 0) = 2.0;
  EXPECT_FALSE(loop.controller->holdPose(start));
  EXPECT_EQ(loop.controller->trajectory().numSegments(), segments) << "the previous trajectory stays";
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_TRUE(loop.controller->setTrajectory(inhand::reciprocatingTranslation<double>(
      loop.in.object_pose, loop.t, Eigen::Vector3d::UnitY(), 0.005, 1.0, 0.5)));
}

// IK options out of their domain (changed between cycles): every finger's
// solve rejects them, the cycle says kIkFailure and the IK's reason, and the
// fingers hold their command.
TEST_F(ControllerBadInput, AnIkFailureIsNamedAndTheFingersHold) {
  const Eigen::VectorXd before = loop.out.q_target;
  loop.controller->options().ik.options.lambda_max = -1.0;
  EXPECT_EQ(stepWith([](auto&) {}), ControllerStatus::kIkFailure);
  EXPECT_EQ(loop.out.status, ControllerStatus::kIkFailure);
  EXPECT_EQ(loop.out.ik_status, Status::kInvalidParameter);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagIkFailure);
  EXPECT_EQ(loop.out.qdot.cwiseAbs().maxCoeff(), 0.0);
  EXPECT_LT((loop.out.q_target - before).cwiseAbs().maxCoeff(), 1e-12);
  loop.controller->options().ik.options.lambda_max = 0.005;
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto&) {})));
  EXPECT_TRUE(inhand::isUsable(loop.out.ik_status));
}

TEST_F(ControllerBadInput, ContactLossAndReappearance) {
  EXPECT_EQ(stepWith([](auto& in) { in.contact[1].valid = false; }), ControllerStatus::kContactLost);
  EXPECT_TRUE(loop.out.flags & inhand::kFlagContactLost);
  EXPECT_FALSE(loop.out.finger[1].active);
  EXPECT_EQ(loop.out.finger[1].force_integral, 0.0);
  EXPECT_EQ(loop.out.qdot.segment(loop.model.fingerOffset(1), 4).cwiseAbs().maxCoeff(), 0.0);
  const ControllerStatus back = stepWith([](auto&) {});
  EXPECT_TRUE(inhand::isUsable(back));
  EXPECT_TRUE(loop.out.flags & inhand::kFlagContactAcquired);
  EXPECT_TRUE(loop.out.finger[1].active);
}

TEST_F(ControllerBadInput, BadContactMeasurementsAreRejected) {
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].point.y() = kNaN; }), ControllerStatus::kInvalidContact);
  EXPECT_FALSE(loop.out.finger[0].active);
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].normal.setZero(); }), ControllerStatus::kInvalidContact);
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].force = kInf; }), ControllerStatus::kInvalidContact);
  // Finite but absurd (found by the fuzzer: the contact target overflowed).
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].point.x() += 0.5; }), ControllerStatus::kInvalidContact);
  EXPECT_FALSE(loop.out.finger[0].active);
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].point.x() = 1e300; }), ControllerStatus::kInvalidContact);
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].force = 1e6; }), ControllerStatus::kInvalidContact);    // absurd
  EXPECT_EQ(stepWith([](auto& in) { in.contact[0].force = -1e30; }), ControllerStatus::kInvalidContact);  // both signs
  EXPECT_FALSE(loop.out.finger[0].active);
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto& in) { in.contact[0].force = -0.2; })));  // noise: used as 0
  EXPECT_TRUE(loop.out.flags & inhand::kFlagNegativeForce);
  EXPECT_TRUE(inhand::isUsable(stepWith([](auto& in) { in.contact[0].normal *= 3.0; })));
  EXPECT_TRUE(loop.out.flags & inhand::kFlagNonUnitNormal);
}

TEST_F(ControllerBadInput, FewerThanTwoContactsIsNoGrasp) {
  const Eigen::VectorXd before = loop.out.q_target;
  EXPECT_EQ(stepWith([](auto& in) {
              for (int f : {0, 1, 2}) in.contact[std::size_t(f)].valid = false;
            }),
            ControllerStatus::kNoGrasp);
  EXPECT_EQ(loop.out.q_target, before);
  EXPECT_EQ(stepWith([](auto& in) {
              for (auto& c : in.contact) c.valid = false;
            }),
            ControllerStatus::kNoGrasp);
}

TEST(ControllerBadInput2, FirstStepWithGarbageStillGivesAnInLimitCommand) {
  const auto model = inhand::shadowHand<double>();
  Controller c(model, Controller::Options(model));
  Controller::Input in(model);
  Controller::Output out(model);
  in.q.setConstant(kNaN);
  EXPECT_EQ(c.step(in, out), ControllerStatus::kNonFiniteInput);
  EXPECT_EQ(out.q_target, model.neutralConfiguration());
  Controller::Input wrong(model);
  wrong.q.resize(3);
  EXPECT_EQ(c.step(wrong, out), ControllerStatus::kSizeMismatch);
  EXPECT_TRUE(out.q_target.allFinite());
}

// >= 100 000 random inputs, including NaN, Inf, huge and degenerate values:
// the output is always finite, inside the joint limits, with a status.
TEST(ControllerFuzz, RandomInputsGiveFiniteInLimitOutputs) {
  const auto model = inhand::shadowHand<double>();
  Controller c(model, Controller::Options(model));
  Controller::Input in(model);
  Controller::Output out(model);
  std::mt19937 rng(12345);
  std::uniform_real_distribution<double> u(0, 1);
  const double specials[] = {kNaN, kInf, -kInf, 1e300, -1e300, 0.0, 1e-300, -0.0};
  auto value = [&](double typical) {
    const double r = u(rng);
    if (r < 0.03) return specials[std::size_t(u(rng) * 8) % 8];
    if (r < 0.06) return typical * 1e6 * (u(rng) - 0.5);
    return typical * (2 * u(rng) - 1);
  };
  const auto lo = model.lowerLimits(), hi = model.upperLimits();
  inhand::HandData<double, 5, 5> fk(model);  // contact points near the tips (else most are rejected as absurd)
  double time = 0;
  int statuses[32] = {};
  for (int k = 0; k < 100000; ++k) {
    for (int i = 0; i < model.nq(); ++i) in.q[i] = u(rng) < 0.9 ? lo[i] + (hi[i] - lo[i]) * u(rng) : value(3.0);
    Eigen::VectorXd q_fk = in.q;
    for (int i = 0; i < model.nq(); ++i) q_fk[i] = std::isfinite(q_fk[i]) ? std::clamp(q_fk[i], lo[i], hi[i]) : 0.0;
    ASSERT_EQ(inhand::forwardKinematics(model, fk, q_fk), Status::kOk);
    for (std::size_t f = 0; f < in.contact.size(); ++f) {
      auto& ct = in.contact[f];
      ct.valid = u(rng) < 0.8;
      ct.point = fk.finger[f].tip.translation + Eigen::Vector3d(value(0.02), value(0.02), value(0.02));
      ct.normal = u(rng) < 0.1 ? Eigen::Vector3d::Zero() : Eigen::Vector3d(value(1), value(1), value(1));
      ct.force = value(3.0);
    }
    in.object_pose.translation = Eigen::Vector3d(value(0.1), value(0.1), value(0.2));
    in.object_pose.rotation = u(rng) < 0.8 ? inhand::expSO3<double>(Eigen::Vector3d(value(3), value(3), value(3)))
                                           : Eigen::Matrix3d::Random() * value(2);
    const double r = u(rng);
    time = r < 0.9 ? time + 0.001 : (r < 0.95 ? value(1.0) : time + value(0.1));
    in.time = time;
    const ControllerStatus s = c.step(in, out);
    ++statuses[(static_cast<int>(s) + 16) & 31];
    ASSERT_EQ(s, out.status);
    for (int i = 0; i < model.nq(); ++i) {
      ASSERT_TRUE(std::isfinite(out.q_target[i])) << "cycle " << k;
      ASSERT_TRUE(std::isfinite(out.qdot[i])) << "cycle " << k;
      ASSERT_GE(out.q_target[i], lo[i]) << "cycle " << k;
      ASSERT_LE(out.q_target[i], hi[i]) << "cycle " << k;
    }
    for (const auto& f : out.finger) {
      ASSERT_TRUE(f.velocity.total.allFinite()) << "cycle " << k;
      ASSERT_TRUE(std::isfinite(f.force_target)) << "cycle " << k;
    }
  }
  int kinds = 0;
  for (int n : statuses) kinds += n > 0;
  EXPECT_GE(kinds, 5) << "the fuzzer should reach many different statuses";
}

}  // namespace
