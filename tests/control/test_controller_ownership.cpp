// The controller owns its per-cycle state: step() reads the settings and
// never writes them, and a finger the settings keep out of the IK stays out.
#include <gtest/gtest.h>

#include "spring_grasp.hpp"
#include "test_support.hpp"

namespace {

using Controller = inhand::HierarchicalController<double, 5, 5>;

TEST(ControllerOwnership, StepNeverWritesTheSettings) {
  const inhand::ShadowHandModel<double> model = inhand::shadowHand<double>();
  inhand_test::SpringGrasp grasp{model, inhand_test::shadowGraspPose(model), {0, 1, 2, 4}, 0.5};
  Controller::Options config(model);
  config.ik.enabled[2] = false;                             // the ring finger touches but is kept out of the IK
  config.ik.actuation = inhand::Actuation<double, 5, 5>();  // not read by the controller
  Controller controller(model, config);
  Controller::Input in(model);
  Controller::Output out(model);
  double t = 0;
  for (int k = 0; k < 200; ++k) {
    grasp.measure(in, t);
    ASSERT_TRUE(inhand::isUsable(controller.step(in, out))) << k;
    grasp.apply(out.q_target);
    t += 0.001;
    ASSERT_TRUE(out.finger[2].active);
    ASSERT_EQ(out.finger[2].ik.status, inhand::Status::kInactive) << k;
    ASSERT_EQ(out.finger[3].ik.status, inhand::Status::kInactive) << k;  // no contact
    ASSERT_NE(out.finger[0].ik.status, inhand::Status::kInactive) << k;
  }
  const Controller& read_only = controller;
  for (std::size_t f = 0; f < 5; ++f) EXPECT_EQ(read_only.options().ik.enabled[f], f != 2) << f;
  EXPECT_EQ(read_only.options().ik.actuation.numJoints(), 0);
}

}  // namespace
