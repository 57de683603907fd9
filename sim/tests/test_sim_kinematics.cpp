// Kinematics cross-check against Simbody, code nobody here wrote: the Shadow
// hand built in Simbody from the same model data must give the same link
// frames and contact Jacobians as inhand.
#include <gtest/gtest.h>

#include <random>

#include "inhand_sim/simulation.hpp"
#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

TEST(SimbodyKinematics, LinkFramesAndStationJacobiansEqualInhands) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.with_object = false;
  inhand_sim::HandSimulation sim(model, config);
  inhand::HandData<double, 5, 5> data(model);
  std::mt19937 rng(31);
  double worst_p = 0, worst_r = 0, worst_j = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(model, rng);
    sim.setJointAngles(q);
    ASSERT_LT((sim.jointAngles() - q).norm(), 1e-15);
    ASSERT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
    for (int f = 0; f < model.numFingers(); ++f) {
      for (int j = 0; j < model.fingers[std::size_t(f)].numJoints(); ++j) {
        const inhand::Pose<double> a = data.finger[std::size_t(f)].link[std::size_t(j)];
        const inhand::Pose<double> b = sim.linkPose(f, j);
        worst_p = std::max(worst_p, (a.translation - b.translation).norm());
        worst_r = std::max(worst_r, (a.rotation - b.rotation).cwiseAbs().maxCoeff());
      }
      const auto& c = model.fingers[std::size_t(f)].fingertip;
      const Eigen::Vector3d local = c.center + c.radius * randomUnitVector(rng);
      ASSERT_EQ(inhand::setContact(model, data, f, data.finger[std::size_t(f)].link.back().act(local)), Status::kOk);
      EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
      const Eigen::MatrixXd js = sim.stationJacobian(f, local);
      const int off = model.fingerOffset(f), n = model.fingers[std::size_t(f)].numJoints();
      worst_j = std::max(worst_j, (js.middleCols(off, n) - data.finger[std::size_t(f)].jacobian).cwiseAbs().maxCoeff());
      // The finger's point does not depend on the other fingers' joints.
      Eigen::MatrixXd others = js;
      others.middleCols(off, n).setZero();
      worst_j = std::max(worst_j, others.cwiseAbs().maxCoeff());
      inhand::clearContact(data, f);
    }
  }
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_r, 1e-12);
  EXPECT_LT(worst_j, 1e-12);
}

// The coupled hand (SimOptions::coupled_joints): a CoordinateCoupler per J0
// keeps J1 = J2 while the servos move the fingers, and the actuator's servo
// reaches its target a = J1 + J2 (gravity off: no load on the servos).
TEST(SimbodyCoupledHand, CouplingConstraintHoldsAndActuatorTargetsAreReached) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.with_object = false;
  config.gravity = false;
  config.coupled_joints = true;
  inhand_sim::HandSimulation sim(model, config);
  ASSERT_TRUE(sim.coupled());
  const auto& act = sim.actuation();
  ASSERT_EQ(act.numActuators(), model.nq() - 4);
  Eigen::VectorXd q0 = model.neutralConfiguration();
  q0[model.jointIndex("FFJ2")] = 0.9;  // J1 = 0: projected to 0.45 / 0.45
  sim.setJointAngles(q0);
  const Eigen::VectorXd q = sim.jointAngles();
  EXPECT_NEAR(q[model.jointIndex("FFJ2")], 0.45, 1e-12);
  EXPECT_NEAR(q[model.jointIndex("FFJ1")], 0.45, 1e-12);

  inhand::Actuation<double, 5, 5>::JointVector a;
  ASSERT_TRUE(act.toActuators(q, a));
  const int ff0 = act.actuatorOf(model.jointIndex("FFJ1")), mf0 = act.actuatorOf(model.jointIndex("MFJ1"));
  a[ff0] = 1.6;
  a[mf0] = 0.4;
  a[act.actuatorOf(model.jointIndex("FFJ3"))] = 0.5;
  sim.setActuatorTargets(a);
  double worst_split = 0;
  for (int k = 1; k <= 60; ++k) {
    EXPECT_TRUE(sim.advanceTo(0.01 * k)) << sim.error();
    const Eigen::VectorXd qk = sim.jointAngles();
    for (const char* f : {"FF", "MF", "RF", "LF"})
      worst_split = std::max(worst_split, std::abs(qk[model.jointIndex(std::string(f) + "J1")] -
                                                   qk[model.jointIndex(std::string(f) + "J2")]));
  }
  EXPECT_LT(worst_split, 1e-5);
  const Eigen::VectorXd qe = sim.jointAngles();
  EXPECT_NEAR(qe[model.jointIndex("FFJ1")] + qe[model.jointIndex("FFJ2")], 1.6, 2e-3);
  EXPECT_NEAR(qe[model.jointIndex("MFJ1")] + qe[model.jointIndex("MFJ2")], 0.4, 2e-3);
  EXPECT_NEAR(qe[model.jointIndex("FFJ3")], 0.5, 2e-3);
  EXPECT_THROW(sim.setActuatorTargets(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

}  // namespace
