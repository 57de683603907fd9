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
  inhand_sim::SimConfig config;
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
      inhand::computeContactJacobians(model, data);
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

}  // namespace
