// The hand-level IK: per-finger WDLS over the contact Jacobians, inactive
// fingers, joint targets clamped into the limits, statuses, bad input.
#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "spring_grasp.hpp"
#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

/// Finger @p f's joints as solveHandIk() gives them to its WDLS solve: the
/// angles in @p q, unit weights and the model's limits.
template <typename Model, typename Derived>
inhand::WdlsJoints<typename Derived::Scalar, 5> fingerJoints(const Model& model, int f,
                                                             const Eigen::MatrixBase<Derived>& q) {
  const auto& chain = model.fingers[std::size_t(f)];
  const int off = model.fingerOffset(f), n = chain.numJoints();
  inhand::WdlsJoints<typename Derived::Scalar, 5> joints;
  joints.q = q.segment(off, n);
  joints.weight.setOnes(n);
  joints.lower.resize(n);
  joints.upper.resize(n);
  joints.velocity_limit.resize(n);
  for (int j = 0; j < n; ++j) {
    joints.lower[j] = chain.joints[std::size_t(j)].lower;
    joints.upper[j] = chain.joints[std::size_t(j)].upper;
    joints.velocity_limit[j] = chain.joints[std::size_t(j)].velocity_limit;
  }
  return joints;
}

template <typename Scalar>
class HandIkTest : public ::testing::Test {
 protected:
  using Model = inhand::ShadowHandModel<Scalar>;
  HandIkTest() : model(inhand::shadowHand<Scalar>()), data(model), params(model), result(model) {}

  /// The tests' grasp-like pose with contacts at the pads of FF, MF, RF and TH (LF free).
  Eigen::Matrix<Scalar, Eigen::Dynamic, 1> setUpGrasp() {
    const Eigen::VectorXd q = shadowGraspPose(inhand::shadowHand<double>());
    const auto qs = castVector<Scalar>(q);
    EXPECT_EQ(inhand::forwardKinematics(model, data, qs), Status::kOk);
    for (int f : {0, 1, 2, 4}) {
      const auto& c = model.fingers[std::size_t(f)];
      const auto& distal = data.finger[std::size_t(f)].link.back();
      const inhand::Vector3<Scalar> local = c.fingertip.center - c.fingertip.radius * inhand::Vector3<Scalar>::UnitY();
      EXPECT_EQ(inhand::setContact(model, data, f, distal.act(local), (-distal.rotation.col(1)).eval()), Status::kOk);
    }
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
    return qs;
  }

  Model model;
  inhand::HandData<Scalar, 5, 5> data;
  inhand::HandIkOptions<Scalar, 5, 5> params;
  inhand::HandIkResult<Scalar, 5, 5> result;
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(HandIkTest, Scalars);

TYPED_TEST(HandIkTest, SolvesEachActiveFingerAndHoldsTheOthers) {
  using S = TypeParam;
  const auto q = this->setUpGrasp();
  std::mt19937 rng(1);
  Eigen::Matrix<S, Eigen::Dynamic, 1> u(15);
  for (int f = 0; f < 5; ++f) u.template segment<3>(3 * f) = (randomUnitVector(rng) * 0.005).cast<S>();
  const S dt = S(0.001);
  ASSERT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, this->result), Status::kOk);
  EXPECT_EQ(this->result.finger[inhand::kShadowLF].status, Status::kInactive);
  EXPECT_EQ(toDouble(this->result.qdot.segment(this->model.fingerOffset(3), 5)).cwiseAbs().maxCoeff(), 0.0);
  for (int f : {0, 1, 2, 4}) {
    const auto& rep = this->result.finger[std::size_t(f)];
    EXPECT_TRUE(rep.status == Status::kOk || rep.status == Status::kDamped) << inhand::toString(rep.status);
    const int off = this->model.fingerOffset(f), n = this->model.fingers[std::size_t(f)].numJoints();
    // The block's own solve gives the same q_dot.
    const inhand::WdlsJoints<S, 5> joints = fingerJoints(this->model, f, q);
    inhand::BoundedVector<S, 5> qdot;
    inhand::WdlsResult<S, 3> r;
    const inhand::Vector3<S> uf = u.template segment<3>(3 * f);
    (void)inhand::solveWdls(this->data.finger[std::size_t(f)].jacobian, uf, joints, inhand::Vector3<S>::Ones().eval(),
                            this->params.options, qdot, r);
    EXPECT_EQ(toDouble(qdot), toDouble(this->result.qdot.segment(off, n)));
    if (rep.status == Status::kOk)  // undamped: u is met
      EXPECT_LT(double(rep.residual), 1e-4 * 0.005) << "finger " << f;
    else  // damped near a singularity: u is approached
      EXPECT_LT(double(rep.residual), 0.005) << "finger " << f;
  }
  // Moving by q_dot dt moves each contact by J q_dot dt (to first order).
  inhand::HandData<S, 5, 5> moved(this->model);
  moved.finger = this->data.finger;
  ASSERT_EQ(inhand::forwardKinematics(this->model, moved, this->result.q_target), Status::kOk);
  for (int f : {0, 1, 2, 4}) {
    const Eigen::Vector3d dc =
        toDouble(moved.finger[std::size_t(f)].contact_point - this->data.finger[std::size_t(f)].contact_point);
    const Eigen::Vector3d expected =
        toDouble(this->data.finger[std::size_t(f)].jacobian) *
        toDouble(
            this->result.qdot.segment(this->model.fingerOffset(f), this->model.fingers[std::size_t(f)].numJoints())) *
        0.001;
    EXPECT_LT((dc - expected).norm(), 1e-3 * expected.norm() + (std::is_same<S, float>::value ? 1e-7 : 1e-12));
  }
}

// The hand IK solves its fingers together (the fixed-size kernel phase by
// phase across them); each finger's answer must be its own solveWdls()'s, to
// the bit, for compile-time and run-time sizes, over grasps near their
// limits and singular, with velocity limits binding and every finger in contact.
template <int Fingers, int MaxJoints, typename S>
void compareFingersWithTheirOwnSolves() {
  const auto shadow = inhand::shadowHand<S>();
  const auto model = shadow.template resized<Fingers, MaxJoints>();
  inhand::HandData<S, Fingers, MaxJoints> data(model);
  inhand::HandIkOptions<S, Fingers, MaxJoints> params(model);
  inhand::HandIkResult<S, Fingers, MaxJoints> result(model);
  params.options.singular_region = S(0.02);  // damped in some draws
  const Eigen::VectorXd q0 = shadowGraspPose(inhand::shadowHand<double>());
  std::mt19937 rng(17);
  std::uniform_real_distribution<double> d(-0.4, 0.4), speed(0.001, 2.0);
  int damped = 0, limited = 0, compared = 0;
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd qd = q0;
    for (int i = 0; i < qd.size(); ++i) qd[i] += d(rng);
    qd = qd.cwiseMax(toDouble(model.lowerLimits())).cwiseMin(toDouble(model.upperLimits()));
    const auto q = castVector<S>(qd);
    ASSERT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
    for (int f = 0; f < 5; ++f) {
      const auto& c = model.fingers[std::size_t(f)];
      const auto& distal = data.finger[std::size_t(f)].link.back();
      const inhand::Vector3<S> local = c.fingertip.center - c.fingertip.radius * inhand::Vector3<S>::UnitY();
      ASSERT_EQ(inhand::setContact(model, data, f, distal.act(local), (-distal.rotation.col(1)).eval()), Status::kOk);
    }
    ASSERT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
    Eigen::Matrix<S, Eigen::Dynamic, 1> u(15);
    for (int f = 0; f < 5; ++f) u.template segment<3>(3 * f) = (randomUnitVector(rng) * speed(rng) * 0.05).cast<S>();
    ASSERT_TRUE(inhand::isUsable(inhand::solveHandIk(model, data, u, q, S(0.001), params, result)));
    for (int f = 0; f < 5; ++f) {
      const auto fs = std::size_t(f);
      const int off = model.fingerOffset(f), n = model.fingers[fs].numJoints();
      const inhand::WdlsJoints<S, 5> joints = fingerJoints(model, f, q);
      const Eigen::Matrix<S, 3, Eigen::Dynamic, 0, 3, 5> jac = data.finger[fs].jacobian;
      inhand::BoundedVector<S, 5> qdot;
      inhand::WdlsResult<S, 3> own;
      const inhand::Vector3<S> uf = u.template segment<3>(3 * f);
      const Status s = inhand::solveWdls(jac, uf, joints, inhand::Vector3<S>::Ones().eval(), params.options, qdot, own);
      const auto& rep = result.finger[fs];
      ASSERT_EQ(rep.status, s) << "trial " << trial << " finger " << f;
      EXPECT_EQ(toDouble(qdot), toDouble(result.qdot.segment(off, n))) << "trial " << trial << " finger " << f;
      EXPECT_EQ(toDouble(rep.singular_values), toDouble(own.singular_values));
      EXPECT_EQ(double(rep.lambda), double(own.lambda));
      EXPECT_EQ(double(rep.velocity_scale), double(own.velocity_scale));
      EXPECT_EQ(double(rep.residual), double(own.residual));
      damped += rep.damped;
      limited += rep.velocity_limited;
      compared += 1;
    }
  }
  EXPECT_EQ(compared, 1000);
  EXPECT_GT(damped, 10);
  EXPECT_GT(limited, 10);
}

TYPED_TEST(HandIkTest, TheFingersSolvedTogetherGiveTheirOwnSolvesAnswers) {
  compareFingersWithTheirOwnSolves<5, 5, TypeParam>();
  compareFingersWithTheirOwnSolves<inhand::Dynamic, inhand::Dynamic, TypeParam>();
}

TYPED_TEST(HandIkTest, TargetsAreClampedIntoTheLimits) {
  using S = TypeParam;
  auto q = this->setUpGrasp();
  Eigen::Matrix<S, Eigen::Dynamic, 1> u = Eigen::Matrix<S, Eigen::Dynamic, 1>::Zero(15);
  u.template segment<3>(0) = inhand::Vector3<S>(S(0), S(-0.5), S(0));  // FF toward the palm, fast
  this->params.options.joint_limit_weighting = false;
  this->params.options.velocity_limits = false;
  const S dt = S(0.5);  // a huge step: targets would leave the limits
  ASSERT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, this->result), Status::kOk);
  EXPECT_TRUE(this->result.finger[0].joint_limited);
  const auto lo = this->model.lowerLimits(), hi = this->model.upperLimits();
  for (int i = 0; i < this->model.nq(); ++i) {
    EXPECT_GE(this->result.q_target[i], lo[i]);
    EXPECT_LE(this->result.q_target[i], hi[i]);
  }
}

TYPED_TEST(HandIkTest, DisabledFingersAndBadInputs) {
  using S = TypeParam;
  auto q = this->setUpGrasp();
  Eigen::Matrix<S, Eigen::Dynamic, 1> u = Eigen::Matrix<S, Eigen::Dynamic, 1>::Constant(15, S(0.001));
  const S dt = S(0.001);
  this->params.enabled[1] = false;
  ASSERT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, this->result), Status::kOk);
  EXPECT_EQ(this->result.finger[1].status, Status::kInactive);
  EXPECT_EQ(toDouble(this->result.qdot.segment(4, 4)).cwiseAbs().maxCoeff(), 0.0);

  const S nan = std::numeric_limits<S>::quiet_NaN();
  auto u_bad = u;
  u_bad[3 * 2 + 1] = nan;  // RF
  EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u_bad, q, dt, this->params, this->result),
            Status::kNonFiniteInput);
  EXPECT_EQ(this->result.finger[2].status, Status::kNonFiniteInput);
  EXPECT_TRUE(inhand::isUsable(this->result.finger[0].status));
  EXPECT_TRUE(toDouble(this->result.qdot).allFinite());
  EXPECT_TRUE(toDouble(this->result.q_target).allFinite());

  for (S bad_dt : {S(0), S(-0.001), nan, std::numeric_limits<S>::infinity()}) {
    EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u, q, bad_dt, this->params, this->result),
              Status::kInvalidParameter);
    EXPECT_EQ(toDouble(this->result.qdot).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ(toDouble(this->result.q_target), toDouble(q)) << "hold the current (in-limit) pose";
  }
  auto q_bad = q;
  q_bad[5] = nan;
  q_bad[0] = S(10);  // also past its limit
  EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u, q_bad, dt, this->params, this->result),
            Status::kNonFiniteInput);
  EXPECT_TRUE(toDouble(this->result.q_target).allFinite());
  EXPECT_EQ(this->result.q_target[0], this->model.fingers[0].joints[0].upper);
  EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u.head(12), q, dt, this->params, this->result),
            Status::kSizeMismatch);
  EXPECT_EQ(this->result.qdot.size(), this->model.nq());

  this->params.joint_weights[0] = S(0);
  EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, this->result),
            Status::kInvalidParameter);
  EXPECT_EQ(this->result.finger[0].status, Status::kInvalidParameter);
}

// Actuated coordinates (the Shadow J0 = J1 + J2): the solve equals the inverse
// of the actuated Jacobian J S taken by finite differences of the forward
// kinematics along the split, the coupled joints keep their ratio, the
// uncoupled thumb is solved as before.
TEST(HandIkCoupled, SolvesInActuatedCoordinates) {
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  inhand::HandIkOptions<double, 5, 5> params(model);
  params.options.joint_limit_weighting = false;
  params.options.velocity_limits = false;
  params.options.lambda_max = 0;  // undamped: the exact inverse
  inhand::HandIkResult<double, 5, 5> coupled(model), plain(model);
  Eigen::VectorXd q = shadowGraspPose(model);
  const auto pad = [&](int f, const Eigen::VectorXd& qq) {
    inhand::HandData<double, 5, 5> d(model);
    EXPECT_EQ(inhand::forwardKinematics(model, d, qq), Status::kOk);
    const auto& c = model.fingers[std::size_t(f)];
    return Eigen::Vector3d(
        d.finger[std::size_t(f)].link.back().act(c.fingertip.center - c.fingertip.radius * Eigen::Vector3d::UnitY()));
  };
  ASSERT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
  for (int f : {0, 1, 2, 4}) ASSERT_EQ(inhand::setContact(model, data, f, pad(f, q)), Status::kOk);
  ASSERT_EQ(inhand::computeContactJacobians(model, data), Status::kOk);
  std::mt19937 rng(5);
  Eigen::VectorXd u(15);
  for (int f = 0; f < 5; ++f) u.segment<3>(3 * f) = randomUnitVector(rng) * 0.003;
  params.use_couplings = true;
  ASSERT_TRUE(inhand::isUsable(inhand::solveHandIk(model, data, u, q, 0.001, params, coupled)));
  params.use_couplings = false;
  ASSERT_TRUE(inhand::isUsable(inhand::solveHandIk(model, data, u, q, 0.001, params, plain)));

  const auto& act = params.actuation;
  for (int f : {0, 1, 2}) {
    const int off = model.fingerOffset(f);
    // FF/MF/RF: actuators J4, J3, J0 -> a square 3 x 3 actuated Jacobian.
    Eigen::Matrix3d jact;
    const int a0 = act.actuatorOf(off);
    for (int c = 0; c < 3; ++c) {
      Eigen::VectorXd dir = Eigen::VectorXd::Zero(model.nq());
      for (int j = off; j < off + 4; ++j)
        if (act.actuatorOf(j) == a0 + c) dir[j] = act.split(j);
      const double h = 1e-6;
      jact.col(c) = (pad(f, q + h * dir) - pad(f, q - h * dir)) / (2 * h);
    }
    const Eigen::Vector3d adot = jact.fullPivLu().solve(Eigen::Vector3d(u.segment<3>(3 * f)));
    const Eigen::Vector4d want(adot[0], adot[1], 0.5 * adot[2], 0.5 * adot[2]);
    EXPECT_LT((coupled.qdot.segment<4>(off) - want).cwiseAbs().maxCoeff(), 1e-6 * want.cwiseAbs().maxCoeff())
        << model.fingers[std::size_t(f)].name;
    EXPECT_EQ(coupled.qdot[off + 2], coupled.qdot[off + 3]);
    EXPECT_LT(coupled.finger[std::size_t(f)].residual, 1e-9);
    // The uncoupled solve moves J1 and J2 differently.
    EXPECT_GT(std::abs(plain.qdot[off + 2] - plain.qdot[off + 3]), 1e-4);
  }
  const int th = model.fingerOffset(4);
  EXPECT_LT((coupled.qdot.segment<5>(th) - plain.qdot.segment<5>(th)).cwiseAbs().maxCoeff(), 1e-15);
  EXPECT_EQ(coupled.qdot.segment<5>(model.fingerOffset(3)).cwiseAbs().maxCoeff(), 0.0);  // LF inactive

  // From a pose in the split ratio, the targets stay in it.
  Eigen::VectorXd qs = q;
  inhand::Actuation<double, 5, 5>::JointVector qv = qs;
  ASSERT_TRUE(act.project(qv));
  params.use_couplings = true;
  ASSERT_TRUE(inhand::isUsable(inhand::solveHandIk(model, data, u, qv, 0.001, params, coupled)));
  for (int f : {0, 1, 2}) {
    const int off = model.fingerOffset(f);
    EXPECT_NEAR(coupled.q_target[off + 2], coupled.q_target[off + 3], 1e-15);
  }
}

TEST(HandIkCoupled, AnEmptyActuatorMapIsAnInvalidParameter) {
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  inhand::HandIkOptions<double, 5, 5> params(model);
  inhand::HandIkResult<double, 5, 5> result(model);
  params.actuation = inhand::Actuation<double, 5, 5>();
  params.use_couplings = true;
  const Eigen::VectorXd q = shadowGraspPose(model);
  EXPECT_EQ(inhand::solveHandIk(model, data, Eigen::VectorXd::Zero(15), q, 0.001, params, result),
            Status::kInvalidParameter);
  EXPECT_EQ(result.q_target, q);
}

}  // namespace

namespace {

// The enabled fingers and the actuation may come from the caller instead of
// the parameters: the same answer as with them in the parameters.
TYPED_TEST(HandIkTest, EnabledFingersAndActuationPassedSeparately) {
  using S = TypeParam;
  const auto q = this->setUpGrasp();
  Eigen::Matrix<S, Eigen::Dynamic, 1> u = Eigen::Matrix<S, Eigen::Dynamic, 1>::Constant(15, S(0.002));
  const S dt = S(0.001);
  inhand::FixedOrDynamicArray<bool, 5> enabled{};
  for (std::size_t f = 0; f < 5; ++f) enabled[f] = f != 1;
  const inhand::Actuation<S, 5, 5> actuation(this->model);
  inhand::HandIkResult<S, 5, 5> separate(this->model);
  ASSERT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, enabled, actuation, separate),
            Status::kOk);
  EXPECT_EQ(separate.finger[1].status, Status::kInactive);
  this->params.enabled = enabled;
  ASSERT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, this->result), Status::kOk);
  EXPECT_EQ(toDouble(separate.qdot), toDouble(this->result.qdot));
  EXPECT_EQ(toDouble(separate.q_target), toDouble(this->result.q_target));
  // Couplings with an actuation of the wrong size are rejected.
  this->params.use_couplings = true;
  EXPECT_EQ(inhand::solveHandIk(this->model, this->data, u, q, dt, this->params, enabled, inhand::Actuation<S, 5, 5>(),
                                separate),
            Status::kInvalidParameter);
}

}  // namespace
