// Kinematics cross-check against Simbody, code nobody here wrote: the Shadow
// hand built in Simbody from the same model data must give the same link
// frames and contact Jacobians as inhand.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include "inhand_sim/geometry_log.hpp"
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
// The geometry log's link frames (the library's forward kinematics of the
// measured angles) are where the simulated hand's links are: what the
// pictures of a run show is the hand that ran.
TEST(GeometryLog, LoggedLinkFramesAreTheSimulatedHands) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.with_object = false;
  inhand_sim::HandSimulation sim(model, config);
  char dir[] = "/tmp/inhand_geometry_XXXXXX";
  ASSERT_NE(mkdtemp(dir), nullptr);
  std::mt19937 rng(7);
  std::vector<Eigen::VectorXd> angles;
  {
    inhand_sim::GeometryLog log(dir, model, config, 1);
    ASSERT_TRUE(log.ok()) << log.error();
    for (int k = 0; k < 5; ++k) {
      inhand_sim::Cycle c;
      c.time = 0.001 * k;
      c.q = randomConfiguration(model, rng);
      angles.push_back(c.q);
      log.write(c);
    }
    EXPECT_EQ(log.rows(), 5);
  }
  std::ifstream csv(std::string(dir) + "/geometry.csv");
  std::string line;
  ASSERT_TRUE(std::getline(csv, line));
  std::vector<std::string> header;
  for (std::stringstream ss(line); std::getline(ss, line, ',');) header.push_back(line);
  double worst = 0;
  for (const Eigen::VectorXd& q : angles) {
    ASSERT_TRUE(std::getline(csv, line));
    std::vector<double> row;
    for (std::stringstream ss(line); std::getline(ss, line, ',');) row.push_back(std::strtod(line.c_str(), nullptr));
    ASSERT_EQ(row.size(), header.size());
    const auto column = [&](const std::string& name) {
      for (std::size_t i = 0; i < header.size(); ++i)
        if (header[i] == name) return row[i];
      ADD_FAILURE() << "no column " << name;
      return 0.0;
    };
    sim.setJointAngles(q);
    for (int f = 0; f < model.numFingers(); ++f) {
      const int n = model.fingers[std::size_t(f)].numJoints();
      for (int j = 0; j <= n + 1; ++j) {
        const std::string p = "f" + std::to_string(f) + "_p" + std::to_string(j) + "_";
        const Eigen::Vector3d logged(column(p + "x"), column(p + "y"), column(p + "z"));
        const inhand::Pose<double> distal = sim.linkPose(f, n - 1);
        const auto& tip = model.fingers[std::size_t(f)];
        const Eigen::Vector3d simulated = j < n    ? sim.linkPose(f, j).translation
                                          : j == n ? distal.act(tip.tip.translation)
                                                   : distal.act(tip.fingertip.center);
        worst = std::max(worst, (logged - simulated).norm());
      }
    }
  }
  EXPECT_LT(worst, 1e-6) << "largest distance of a logged frame from the simulated link's [m]";
  std::remove((std::string(dir) + "/geometry.csv").c_str());
  std::remove((std::string(dir) + "/geometry.json").c_str());
  rmdir(dir);
}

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

  inhand_sim::SimActuation::JointVector a;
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
