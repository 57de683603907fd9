// Forward kinematics, contact attachment, the contact Jacobians and the hand IK
// (WDLS, both methods) do not touch
// the heap for compile-time-sized hands: Eigen's run-time malloc check
// (EIGEN_RUNTIME_NO_MALLOC, set for this program) and a counting global
// operator new both watch the loop.
#include <gtest/gtest.h>

#include <cmath>

#include <random>

#include "allocation_counter.hpp"
#include "spring_grasp.hpp"
#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

template <typename Model>
long allocationsInKinematicsLoop(const Model& model, int cycles) {
  using Scalar = typename Model::Scalar;
  using Data = inhand::HandData<Scalar, Model::kFingers, Model::kMaxJoints>;
  Data data(model);
  std::mt19937 rng(1);
  std::vector<typename Model::JointVector> qs;
  for (int i = 0; i < 16; ++i) qs.push_back(randomConfiguration(model, rng).template cast<Scalar>());
  const inhand::Vector3<Scalar> normal(Scalar(0), Scalar(-1), Scalar(0));

  inhand::HandIkOptions<Scalar, Model::kFingers, Model::kMaxJoints> ik_params(model);
  inhand::HandIkResult<Scalar, Model::kFingers, Model::kMaxJoints> ik(model);
  typename Model::JointVector u = Model::JointVector::Zero(3 * model.numFingers());
  for (int i = 0; i < u.size(); ++i) u[i] = Scalar(0.001 * (i % 5) - 0.002);

  CountAllocations guard;
  Eigen::internal::set_is_malloc_allowed(false);
  int ok = 0;
  for (int c = 0; c < cycles; ++c) {
    const auto& q = qs[std::size_t(c % 16)];
    ok += inhand::forwardKinematics(model, data, q) == Status::kOk;
    for (int f = 0; f < model.numFingers(); ++f) {
      const auto& chain = model.fingers[std::size_t(f)];
      const inhand::Vector3<Scalar> p = data.finger[std::size_t(f)].link.back().act(chain.fingertip.center);
      ok += inhand::setContact(model, data, f, p, normal) == Status::kOk;
    }
    ok += inhand::computeContactJacobians(model, data) == Status::kOk;
    inhand::computeHandJacobian(model, data);
    ik_params.options.method = c % 2 ? inhand::WdlsMethod::kCholesky : inhand::WdlsMethod::kSvd;
    ok += inhand::isUsable(inhand::solveHandIk(model, data, u, q, Scalar(0.001), ik_params, ik));
    if (c % 7 == 0) inhand::clearContact(data, c % model.numFingers());
  }
  Eigen::internal::set_is_malloc_allowed(true);
  EXPECT_EQ(ok, cycles * (3 + model.numFingers()));
  return guard.allocations();
}

TEST(NoAllocation, ShadowHandDouble) { EXPECT_EQ(allocationsInKinematicsLoop(inhand::shadowHand<double>(), 10000), 0); }
TEST(NoAllocation, ShadowHandFloat) { EXPECT_EQ(allocationsInKinematicsLoop(inhand::shadowHand<float>(), 10000), 0); }
TEST(NoAllocation, ShadowHandWithWrist) {
  EXPECT_EQ(allocationsInKinematicsLoop(inhand::shadowHand<double>({true, inhand::ShadowTipFrame::kUrdf}), 10000), 0);
}
TEST(NoAllocation, AllegroHandDouble) {
  EXPECT_EQ(allocationsInKinematicsLoop(inhand::allegroHand<double>(), 10000), 0);
}
TEST(NoAllocation, ThreeFingerHandDouble) {
  EXPECT_EQ(allocationsInKinematicsLoop(inhand::threeFingerHand<double>(), 10000), 0);
}

// 10 000 controller cycles: inputs recorded from a closed loop on the spring
// grasp (so the controller sees real, changing contacts), replayed while both
// allocation checks watch.
// With @p coupled, the IK runs in actuated coordinates (J1 + J2 one actuator).
// With @p camera, the object pose comes as a camera would send it: a frame
// every 33 cycles, stamped 50 cycles earlier, and none in between; now and
// then a stale frame and a NaN one (the estimator's every path).
// Fingers and MaxJoints: the controller's sizes (Dynamic: the run-time-sized one).
template <int Fingers = 5, int MaxJoints = 5>
void controllerAllocations(bool coupled, bool camera = false) {
  using Controller = inhand::HierarchicalController<double, Fingers, MaxJoints>;
  const auto shadow = inhand::shadowHand<double>();
  const auto model = shadow.template resized<Fingers, MaxJoints>();
  SpringGrasp grasp(shadow, shadowGraspPose(shadow), {0, 1, 2, 4}, 0.5);
  typename Controller::Options config(model);
  config.ik.use_couplings = coupled;
  config.grip.enabled = true;  // the extensions' paths too
  config.load.enabled = true;
  Controller controller(model, config);
  std::vector<typename Controller::Input> inputs;
  std::vector<inhand::Pose<double>> poses;  // the recorded object poses
  typename Controller::Output out(model);
  for (int k = 0; k < 500; ++k) {
    typename Controller::Input in(model);
    grasp.measure(in, 0.001 * k);
    inputs.push_back(in);
    poses.push_back(in.object_pose);
    ASSERT_TRUE(inhand::isUsable(controller.step(in, out)));
    grasp.apply(out.q_target);
  }
  const auto traj =
      inhand::reciprocatingTranslation<double>(grasp.object, 0.0, Eigen::Vector3d::UnitY(), 0.005, 1.0, 0.5);
  ASSERT_TRUE(controller.setTrajectory(traj));
  controller.reset();
  ASSERT_TRUE(controller.setTrajectory(traj));
  int usable = 0;
  long allocations = 0;
  {
    CountAllocations guard;
    Eigen::internal::set_is_malloc_allowed(false);
    for (int k = 0; k < 10000; ++k) {
      typename Controller::Input& in = inputs[std::size_t(k % 500)];
      in.time = 0.001 * k;
      if (k % 1000 == 999) in.contact[1].valid = !in.contact[1].valid;  // losses and re-acquisitions too
      if (camera) {
        const int late = k % 1000 == 660 ? 200 : 50;  // once in a while older than the history
        in.object_pose_valid = k % 33 == 0 && k >= late;
        in.object_pose = poses[std::size_t((k - (in.object_pose_valid ? late : 0)) % 500)];
        in.object_pose_time = 0.001 * (k - late);
        if (k % 1000 == 990) in.object_pose.translation.x() = std::nan("");  // rejected
      }
      usable += inhand::isUsable(controller.step(in, out));
    }
    Eigen::internal::set_is_malloc_allowed(true);
    allocations = guard.allocations();
  }
  EXPECT_EQ(allocations, 0);
  EXPECT_EQ(usable, 10000);
  // A fresh controller's first cycles as well: nothing is sized on first use.
  Controller fresh(model, config);
  typename Controller::Output fresh_out(model);
  long first = 0;
  {
    CountAllocations guard;
    Eigen::internal::set_is_malloc_allowed(false);
    for (std::size_t k = 0; k < 10; ++k) {
      inputs[k].time = 0.001 * double(k);
      (void)fresh.step(inputs[k], fresh_out);
    }
    Eigen::internal::set_is_malloc_allowed(true);
    first = guard.allocations();
  }
  EXPECT_EQ(first, 0);
}
TEST(NoAllocation, HierarchicalControllerStep) { controllerAllocations(false); }
TEST(NoAllocation, HierarchicalControllerStepCoupled) { controllerAllocations(true); }
TEST(NoAllocation, HierarchicalControllerStepWithCameraFrames) { controllerAllocations(false, true); }
// Run-time sizes: step() works in inline storage too (chains of up to 16
// joints, up to 16 contacts), once the model, the options, the input and the
// output are built.
TEST(NoAllocation, RuntimeSizedControllerStep) { controllerAllocations<inhand::Dynamic, inhand::Dynamic>(false); }
TEST(NoAllocation, RuntimeSizedControllerStepCoupled) { controllerAllocations<inhand::Dynamic, inhand::Dynamic>(true); }
TEST(NoAllocation, RuntimeSizedControllerStepWithCameraFrames) {
  controllerAllocations<inhand::Dynamic, inhand::Dynamic>(false, true);
}

// The counter itself works: a std::vector allocation is seen.
TEST(NoAllocation, CounterSeesAllocations) {
  CountAllocations guard;
  std::vector<int> v(100);
  v[0] = 1;
  EXPECT_GE(guard.allocations(), 1);
}

// ... and so is a dynamic Eigen vector's (through malloc), once.
TEST(NoAllocation, CounterSeesEigensHeap) {
#if INHAND_TEST_COUNTS_MALLOC
  long allocations = 0;
  {
    CountAllocations guard;
    Eigen::VectorXd v = Eigen::VectorXd::Zero(100);
    v[0] = 1;
    allocations = guard.allocations();
    EXPECT_EQ(v.sum(), 1.0);
  }
  EXPECT_EQ(allocations, 1);
#else
  GTEST_SKIP() << "a sanitizer owns malloc in this build: only operator new is counted";
#endif
}

}  // namespace
