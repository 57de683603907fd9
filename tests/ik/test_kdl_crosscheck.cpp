// Cross-check against KDL (Debian liborocos-kdl-dev 1.5.1), code nobody here
// wrote: the same hand built in KDL from the same model data must give the
// same forward kinematics, tip Jacobians and WDLS joint velocities.
#include <gtest/gtest.h>

#include <cmath>
#include <map>
#include <random>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treeiksolvervel_wdls.hpp>

#include "kdl_hand.hpp"
#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

template <typename Model>
class KdlCrossCheck : public ::testing::Test {};

struct ShadowHand {
  static inhand::ShadowHandModel<double> make() { return inhand::shadowHand<double>(); }
};
struct AllegroHand {
  static inhand::AllegroHandModel<double> make() { return inhand::allegroHand<double>(); }
};
struct ThreeFingerHand {
  static inhand::ThreeFingerHandModel<double> make() { return inhand::threeFingerHand<double>(); }
};
using Hands = ::testing::Types<ShadowHand, AllegroHand, ThreeFingerHand>;
TYPED_TEST_SUITE(KdlCrossCheck, Hands);

/// Random contact point on each fingertip sphere (distal link frame).
template <typename Model>
std::vector<Eigen::Vector3d> randomContacts(const Model& model, std::mt19937& rng) {
  std::vector<Eigen::Vector3d> out;
  for (const auto& c : model.fingers) out.push_back(c.fingertip.center + c.fingertip.radius * randomUnitVector(rng));
  return out;
}

/// A random configuration; every fourth one is nearly stretched (singular).
template <typename Model>
Eigen::VectorXd sampleConfiguration(const Model& model, std::mt19937& rng, int trial) {
  Eigen::VectorXd q = randomConfiguration(model, rng);
  if (trial % 4 == 0) {
    const auto lo = model.lowerLimits(), hi = model.upperLimits();
    std::uniform_real_distribution<double> small(-1e-3, 1e-3);
    for (int i = 0; i < q.size(); ++i) q[i] = inhand::clamp(small(rng), lo[i], hi[i]);
  }
  return q;
}

TYPED_TEST(KdlCrossCheck, ChainForwardKinematicsAndJacobiansAgree) {
  const auto model = TypeParam::make();
  using Model = std::decay_t<decltype(model)>;
  inhand::HandData<double, Model::kFingers, Model::kMaxJoints> data(model);
  std::mt19937 rng(2026);
  double worst_p = 0, worst_r = 0, worst_j = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto contacts = randomContacts(model, rng);
    const KDL::Tree tree = kdlTree(model, contacts);
    const Eigen::VectorXd q = sampleConfiguration(model, rng, trial);
    ASSERT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
    const int f = trial % model.numFingers();
    KDL::Chain chain;
    ASSERT_TRUE(tree.getChain(model.root_name, kdlContactName(f), chain));
    const int n = model.fingers[std::size_t(f)].numJoints();
    ASSERT_EQ(int(chain.getNrOfJoints()), n);
    KDL::JntArray qk(n);
    for (int j = 0; j < n; ++j) qk(j) = q[model.fingerOffset(f) + j];
    KDL::Frame frame;
    ASSERT_GE(KDL::ChainFkSolverPos_recursive(chain).JntToCart(qk, frame), 0);
    const auto& distal = data.finger[std::size_t(f)].link.back();
    const Eigen::Vector3d p = distal.act(contacts[std::size_t(f)]);
    worst_p = std::max(worst_p, (p - Eigen::Vector3d(frame.p.x(), frame.p.y(), frame.p.z())).norm());
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) worst_r = std::max(worst_r, std::abs(distal.rotation(r, c) - frame.M(r, c)));
    KDL::Jacobian jk(n);
    ASSERT_GE(KDL::ChainJntToJacSolver(chain).JntToJac(qk, jk), 0);
    ASSERT_EQ(inhand::setContact(model, data, f, p), Status::kOk);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
    const auto& fd = data.finger[std::size_t(f)];
    worst_j = std::max(worst_j, (fd.frame_jacobian - jk.data).cwiseAbs().maxCoeff());
    inhand::clearContact(data, f);
  }
  EXPECT_LT(worst_p, 1e-12);
  EXPECT_LT(worst_r, 1e-12);
  EXPECT_LT(worst_j, 1e-12);  // linear rows (contact point) and angular rows
}

// KDL's TreeIkSolverVel_wdls over the whole hand (no wrist: the fingers are
// decoupled, so the tree solution is the per-finger one). Mapping of KDL's
// conventions onto ours (docs/inverse_kinematics.md):
//   KDL Mq = W_q^-1/2 (diagonal), KDL Mx = W_x^1/2 on the translation rows and
//   0 on the rotation rows (translation-only task), KDL lambda = our lambda.
TYPED_TEST(KdlCrossCheck, TreeWdlsJointVelocitiesAgree) {
  const auto model = TypeParam::make();
  using Model = std::decay_t<decltype(model)>;
  inhand::HandData<double, Model::kFingers, Model::kMaxJoints> data(model);
  inhand::HandIkOptions<double, Model::kFingers, Model::kMaxJoints> params(model);
  inhand::HandIkResult<double, Model::kFingers, Model::kMaxJoints> result(model);
  params.options.damping = inhand::DampingMode::kConstant;
  params.options.joint_limit_weighting = false;
  params.options.velocity_limits = false;
  const int nq = model.nq(), nf = model.numFingers();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> weight(0.3, 3.0), lambda(1e-3, 2e-2);
  double worst = 0;
  int compared = 0;
  for (int trial = 0; trial < 1000; ++trial) {
    const auto contacts = randomContacts(model, rng);
    const KDL::Tree tree = kdlTree(model, contacts);
    const Eigen::VectorXd q = sampleConfiguration(model, rng, trial);
    for (int i = 0; i < nq; ++i) params.joint_weights[i] = weight(rng);
    for (auto& w : params.task_weights) w = Eigen::Vector3d(weight(rng), weight(rng), weight(rng));
    params.options.lambda = lambda(rng);
    Eigen::VectorXd u(3 * nf);
    for (int f = 0; f < nf; ++f) u.segment<3>(3 * f) = randomUnitVector(rng) * 0.01;

    ASSERT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
    for (int f = 0; f < nf; ++f)
      ASSERT_EQ(
          inhand::setContact(model, data, f, data.finger[std::size_t(f)].link.back().act(contacts[std::size_t(f)])),
          Status::kOk);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
    ASSERT_TRUE(inhand::isUsable(inhand::solveHandIk(model, data, u, q, 1e-3, params, result)));

    std::vector<std::string> endpoints;
    for (int f = 0; f < nf; ++f) endpoints.push_back(kdlContactName(f));
    KDL::TreeIkSolverVel_wdls solver(tree, endpoints);
    // KDL orders the endpoints' rows by name (a std::map); build Mx in that order.
    std::map<std::string, int> order;
    for (int f = 0; f < nf; ++f) order[kdlContactName(f)] = f;
    Eigen::MatrixXd mx = Eigen::MatrixXd::Zero(6 * nf, 6 * nf);
    int k = 0;
    for (const auto& [name, f] : order) {
      for (int r = 0; r < 3; ++r) mx(6 * k + r, 6 * k + r) = std::sqrt(params.task_weights[std::size_t(f)][r]);
      ++k;
    }
    solver.setWeightTS(mx);
    solver.setWeightJS(params.joint_weights.cwiseInverse().cwiseSqrt().asDiagonal().toDenseMatrix());
    solver.setLambda(params.options.lambda);
    KDL::JntArray qk(nq), qdot_k(nq);
    qk.data = q;
    KDL::Twists twists;
    for (int f = 0; f < nf; ++f)
      twists[kdlContactName(f)] = KDL::Twist(toKdl(Eigen::Vector3d(u.segment<3>(3 * f))), KDL::Vector::Zero());
    ASSERT_GE(solver.CartToJnt(qk, twists, qdot_k), 0);
    const double err = (result.qdot - qdot_k.data).norm() / qdot_k.data.norm();
    worst = std::max(worst, err);
    ++compared;
  }
  EXPECT_EQ(compared, 1000);
  EXPECT_LT(worst, 1e-9);
}

}  // namespace
