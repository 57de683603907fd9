// The WDLS block solver: the formula, its limits (lambda -> 0, singularities),
// the damping, joint-limit and velocity-limit schemes and bad input. Typed over
// float and double.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <type_traits>
#include <vector>

#include <Eigen/LU>

#include "test_support.hpp"

namespace {

using inhand::Status;
using namespace inhand_test;

template <typename Scalar>
class WdlsTest : public ::testing::Test {
 protected:
  using J = inhand::BoundedColsMatrix<Scalar, 3, 5>;
  using V = inhand::BoundedVector<Scalar, 5>;
  using U = Eigen::Matrix<Scalar, 3, 1>;

  static inhand::WdlsJoints<Scalar, 5> joints(int n, Scalar weight = Scalar(1)) {
    inhand::WdlsJoints<Scalar, 5> j;
    j.q.setZero(n);
    j.lower.setConstant(n, Scalar(-3));
    j.upper.setConstant(n, Scalar(3));
    j.velocity_limit.setConstant(n, Scalar(std::numeric_limits<double>::infinity()));
    j.weight.setConstant(n, weight);
    return j;
  }
  static inhand::WdlsOptions<Scalar> constant(double lambda) {
    inhand::WdlsOptions<Scalar> o;
    o.damping = inhand::DampingMode::kConstant;
    o.lambda = Scalar(lambda);
    o.joint_limit_weighting = false;
    o.velocity_limits = false;
    return o;
  }
  static J randomJacobian(std::mt19937& rng, int n) {
    std::uniform_real_distribution<double> d(-0.1, 0.1);
    J j(3, n);
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < 3; ++r) j(r, c) = Scalar(d(rng));
    return j;
  }
  static U randomVelocity(std::mt19937& rng) { return (randomUnitVector(rng) * 0.01).cast<Scalar>(); }

  /// The Shadow first finger's contact Jacobian at its pad for joint vector q_f.
  static J shadowFingerJacobian(const Eigen::Vector4d& q_f) {
    const auto model = inhand::shadowHand<double>();
    inhand::HandData<double, 5, 5> data(model);
    Eigen::VectorXd q = Eigen::VectorXd::Zero(model.nq());
    q.head<4>() = q_f;
    EXPECT_EQ(inhand::forwardKinematics(model, data, q), Status::kOk);
    const auto& c = model.fingers[0];
    EXPECT_EQ(inhand::setContact(model, data, 0, data.finger[0].link.back().act(c.tip.translation)), Status::kOk);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(model, data)));
    return data.finger[0].jacobian.template cast<Scalar>();
  }
};
using Scalars = ::testing::Types<float, double>;
TYPED_TEST_SUITE(WdlsTest, Scalars);

template <typename S>
double tolRel() {
  return std::is_same<S, float>::value ? 2e-4 : 1e-10;
}

TYPED_TEST(WdlsTest, EqualsTheClosedFormWithWeightsAndDamping) {
  using S = TypeParam;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> w(0.2, 5.0), lam(0.0, 0.05);
  for (int trial = 0; trial < 500; ++trial) {
    const int n = 2 + trial % 4;  // 2..5 joints
    const auto jac = this->randomJacobian(rng, n);
    const auto u = this->randomVelocity(rng);
    auto joints = this->joints(n);
    for (int j = 0; j < n; ++j) joints.weight[j] = S(w(rng));
    const Eigen::Matrix<S, 3, 1> wx(S(w(rng)), S(w(rng)), S(w(rng)));
    const double lambda = lam(rng) + 1e-3;
    for (auto method : {inhand::WdlsMethod::kCholesky, inhand::WdlsMethod::kSvd}) {
      auto opt = this->constant(lambda);
      opt.method = method;
      typename TestFixture::V qdot;
      inhand::WdlsResult<S, 3> rep;
      ASSERT_EQ(inhand::solveWdls(jac, u, joints, wx, opt, qdot, rep), Status::kOk);
      // q_dot = W^-1 J^T (J W^-1 J^T + lambda^2 Wx^-1)^-1 u, in double with dense inverses.
      const Eigen::MatrixXd jd = toDouble(jac);
      const Eigen::MatrixXd winv = toDouble(joints.weight).cwiseInverse().asDiagonal();
      const Eigen::Matrix3d wxinv = toDouble(wx).cwiseInverse().asDiagonal();
      const Eigen::VectorXd expected =
          winv * jd.transpose() * (jd * winv * jd.transpose() + lambda * lambda * wxinv).inverse() * toDouble(u);
      // Tolerance: a few eps times the condition number of the damped system.
      const Eigen::JacobiSVD<Eigen::MatrixXd> sv(toDouble(wx).cwiseSqrt().asDiagonal() * jd * winv.cwiseSqrt());
      const double l2 = lambda * lambda, smax = sv.singularValues()[0];
      const double smin = n >= 3 ? sv.singularValues()[2] : 0.0;
      const double cond = (smax * smax + l2) / (smin * smin + l2);
      const double tol = 50 * double(Eigen::NumTraits<S>::epsilon()) * cond;
      EXPECT_LT((toDouble(qdot) - expected).norm(), tol * expected.norm()) << "trial " << trial << " cond " << cond;
    }
  }
}

TYPED_TEST(WdlsTest, ApproachesThePseudoInverseAsDampingVanishes) {
  using S = TypeParam;
  std::mt19937 rng(2);
  for (int trial = 0; trial < 200; ++trial) {
    const int n = 3 + trial % 3;
    const auto jac = this->randomJacobian(rng, n);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(toDouble(jac), Eigen::ComputeThinU | Eigen::ComputeThinV);
    if (svd.singularValues()[2] < 0.02) continue;  // well-conditioned blocks only
    const auto u = this->randomVelocity(rng);
    const Eigen::VectorXd pinv = svd.solve(toDouble(u));  // minimum-norm solution
    typename TestFixture::V qdot;
    inhand::WdlsResult<S, 3> rep;
    ASSERT_TRUE(inhand::isUsable(inhand::solveWdls(jac, u, this->joints(n), Eigen::Matrix<S, 3, 1>::Ones().eval(),
                                                   this->constant(1e-7), qdot, rep)));
    EXPECT_LT((toDouble(qdot) - pinv).norm(), tolRel<S>() * 10 * pinv.norm());
    EXPECT_LT(double(rep.residual), 1e-5 * toDouble(u).norm() + (std::is_same<S, float>::value ? 1e-8 : 0));
  }
}

TYPED_TEST(WdlsTest, ResidualShrinksMonotonicallyAsDampingShrinks) {
  using S = TypeParam;
  std::mt19937 rng(3);
  // Float stops where its round-off (eps * condition number) would hide the trend.
  const std::vector<double> lambdas = std::is_same<S, float>::value
                                          ? std::vector<double>{0.3, 0.1, 0.03, 0.01, 3e-3}
                                          : std::vector<double>{0.3, 0.1, 0.03, 0.01, 3e-3, 1e-3, 3e-4, 1e-4, 0.0};
  const double slack = std::is_same<S, float>::value ? 1e-4 : 1e-9;
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 2 + trial % 4;
    const auto jac = this->randomJacobian(rng, n);
    const auto u = this->randomVelocity(rng);
    double previous = std::numeric_limits<double>::infinity();
    for (double lambda : lambdas) {
      typename TestFixture::V qdot;
      inhand::WdlsResult<S, 3> rep;
      ASSERT_EQ(inhand::solveWdls(jac, u, this->joints(n), Eigen::Matrix<S, 3, 1>::Ones().eval(),
                                  this->constant(lambda), qdot, rep),
                Status::kOk);
      const double r = double(rep.residual);
      EXPECT_LE(r, previous * (1 + slack) + 1e-12) << "trial " << trial << " lambda " << lambda;
      previous = r;
    }
  }
}

// A stretched Shadow finger is singular (its three flexion axes are parallel).
// With adaptive damping the solution stays bounded and varies smoothly as the
// finger passes through the singularity. Bounds (unit weights): at sigma = 0,
// |q_dot| <= |u| / (2 lambda_max); with the default epsilon = lambda_max, the
// gain sigma / (sigma^2 + lambda^2(sigma)) = sigma / epsilon^2 inside the region,
// so |q_dot| <= |u| / epsilon everywhere.
TYPED_TEST(WdlsTest, BoundedAndSmoothThroughASingularity) {
  using S = TypeParam;
  inhand::WdlsOptions<S> opt;
  opt.joint_limit_weighting = false;
  opt.velocity_limits = false;
  opt.lambda_max = S(0.01);
  opt.singular_region = S(0.01);
  // Push the fingertip along the finger (z), the direction a stretched finger cannot move.
  const Eigen::Matrix<S, 3, 1> u(S(0), S(0), S(0.01));
  const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();

  typename TestFixture::V qdot;
  inhand::WdlsResult<S, 3> rep;
  const auto j0 = this->shadowFingerJacobian(Eigen::Vector4d::Zero());
  ASSERT_EQ(inhand::solveWdls(j0, u, this->joints(4), ones, opt, qdot, rep), Status::kDamped);
  EXPECT_TRUE(rep.damped);
  EXPECT_LT(double(rep.singular_values[2]), 1e-6);
  EXPECT_NEAR(double(rep.lambda), 0.01, 1e-6);
  EXPECT_LT(double(rep.manipulability), 1e-8);
  EXPECT_TRUE(toDouble(qdot).allFinite());
  EXPECT_LE(toDouble(qdot).norm(), 0.01 / (2 * 0.01) * 1.0001);

  // Sweep the middle joint through 0 (the stretched pose): no jumps in q_dot.
  Eigen::VectorXd prev;
  double max_jump = 0, max_norm = 0;
  for (int k = -100; k <= 100; ++k) {
    const double a = 0.002 * k;
    const auto jac = this->shadowFingerJacobian(Eigen::Vector4d(0, 0.3, a, a));
    auto joints = this->joints(4);
    ASSERT_TRUE(inhand::isUsable(inhand::solveWdls(jac, u, joints, ones, opt, qdot, rep)));
    const Eigen::VectorXd v = toDouble(qdot);
    if (prev.size()) max_jump = std::max(max_jump, (v - prev).norm());
    max_norm = std::max(max_norm, v.norm());
    prev = v;
  }
  EXPECT_LE(max_norm, 1.0 * 1.0001);     // |u| / epsilon
  EXPECT_LT(max_jump, 0.05 * max_norm);  // 201 samples over 0.4 rad: smooth, no spikes

  // Without damping, the exact singularity gives the minimum-norm pseudo-inverse: finite.
  ASSERT_TRUE(inhand::isUsable(inhand::solveWdls(j0, u, this->joints(4), ones, this->constant(0.0), qdot, rep)));
  EXPECT_TRUE(toDouble(qdot).allFinite());
}

TYPED_TEST(WdlsTest, VelocityLimitScalesUniformlyAndKeepsDirection) {
  using S = TypeParam;
  std::mt19937 rng(4);
  for (int trial = 0; trial < 100; ++trial) {
    const int n = 3 + trial % 3;
    const auto jac = this->randomJacobian(rng, n);
    const Eigen::Matrix<S, 3, 1> u = this->randomVelocity(rng) * S(100);  // 1 m/s: far too fast
    auto joints = this->joints(n);
    joints.velocity_limit.setConstant(n, S(2.0));
    joints.velocity_limit[0] = S(0.5);
    auto opt = this->constant(1e-3);
    typename TestFixture::V free_qdot, qdot;
    inhand::WdlsResult<S, 3> rep;
    ASSERT_EQ(inhand::solveWdls(jac, u, joints, Eigen::Matrix<S, 3, 1>::Ones().eval(), opt, free_qdot, rep),
              Status::kOk);
    opt.velocity_limits = true;
    const Status s = inhand::solveWdls(jac, u, joints, Eigen::Matrix<S, 3, 1>::Ones().eval(), opt, qdot, rep);
    const Eigen::VectorXd a = toDouble(free_qdot), b = toDouble(qdot);
    const double ratio = (a.cwiseAbs().array() / toDouble(joints.velocity_limit).array()).maxCoeff();
    if (ratio <= 1) {
      EXPECT_EQ(s, Status::kOk);
      continue;
    }
    EXPECT_EQ(s, Status::kVelocityLimited);
    EXPECT_TRUE(rep.velocity_limited);
    EXPECT_NEAR(double(rep.velocity_scale), 1 / ratio, 1e-5 / ratio);
    EXPECT_NEAR(a.normalized().dot(b.normalized()), 1.0, 1e-5);
    EXPECT_NEAR((b.cwiseAbs().array() / toDouble(joints.velocity_limit).array()).maxCoeff(), 1.0, 1e-5);
  }
}

TYPED_TEST(WdlsTest, HugeFiniteTaskVelocityGivesFiniteReport) {
  // Found by the fuzzer on step(): a finite u so large that |J qdot - u|
  // overflowed to Inf in the report. The solve must stay finite and usable.
  using S = TypeParam;
  std::mt19937 rng(11);
  const auto jac = this->randomJacobian(rng, 4);
  const double huge = std::is_same<S, float>::value ? 1e30 : 1e300;
  const Eigen::Matrix<S, 3, 1> u = (this->randomVelocity(rng).normalized() * S(huge)).eval();
  auto joints = this->joints(4);
  joints.velocity_limit.setConstant(4, S(2.0));
  auto opt = this->constant(1e-3);
  opt.velocity_limits = true;
  typename TestFixture::V qdot;
  inhand::WdlsResult<S, 3> rep;
  EXPECT_EQ(inhand::solveWdls(jac, u, joints, Eigen::Matrix<S, 3, 1>::Ones().eval(), opt, qdot, rep),
            Status::kVelocityLimited);
  EXPECT_TRUE(toDouble(qdot).allFinite());
  EXPECT_LE(toDouble(qdot).cwiseAbs().maxCoeff(), 2.0 * 1.0001);
  EXPECT_TRUE(std::isfinite(double(rep.residual)));
  EXPECT_GT(double(rep.residual), 0.5 * huge);  // the velocity limit leaves almost all of u unmet
}

TYPED_TEST(WdlsTest, JointLimitWeightsSlowJointsApproachingALimitOnly) {
  using S = TypeParam;
  std::mt19937 rng(5);
  int slowed = 0;
  std::vector<double> factors;
  for (int trial = 0; trial < 100; ++trial) {
    const auto jac = this->randomJacobian(rng, 4);
    const auto u = this->randomVelocity(rng);
    auto joints = this->joints(4);
    joints.lower.setConstant(4, S(-1));
    joints.upper.setConstant(4, S(1));
    auto opt = this->constant(1e-3);
    typename TestFixture::V free_qdot, qdot;
    inhand::WdlsResult<S, 3> rep;
    const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();
    ASSERT_EQ(inhand::solveWdls(jac, u, joints, ones, opt, free_qdot, rep), Status::kOk);
    // Put joint 0 close to the limit it is moving toward, joint 1 close to the other one.
    const double s0 = free_qdot[0] > 0 ? 1 : -1, s1 = free_qdot[1] > 0 ? 1 : -1;
    joints.q[0] = S(0.98 * s0);
    joints.q[1] = S(-0.98 * s1);
    opt.joint_limit_weighting = true;
    ASSERT_EQ(inhand::solveWdls(jac, u, joints, ones, opt, qdot, rep), Status::kOk);
    // The damped solve trades joint 0's motion against the residual, so how
    // much it is slowed depends on how well the other joints can do its work.
    slowed += std::abs(double(qdot[0])) < std::abs(double(free_qdot[0]));
    factors.push_back(std::abs(double(qdot[0])) / std::abs(double(free_qdot[0])));
  }
  EXPECT_EQ(slowed, 100) << "a joint moving toward a near limit is always slowed";
  std::nth_element(factors.begin(), factors.begin() + 50, factors.end());
  EXPECT_LT(factors[50], 0.2) << "and typically by more than 5x";
  // Mid-range joints: the weights are ~1 and change nothing noticeable.
  const auto jac = this->randomJacobian(rng, 4);
  const auto u = this->randomVelocity(rng);
  auto opt = this->constant(1e-3);
  typename TestFixture::V a, b;
  inhand::WdlsResult<S, 3> rep;
  const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();
  auto joints = this->joints(4);
  joints.lower.setConstant(4, S(-1));
  joints.upper.setConstant(4, S(1));
  ASSERT_EQ(inhand::solveWdls(jac, u, joints, ones, opt, a, rep), Status::kOk);
  opt.joint_limit_weighting = true;
  ASSERT_EQ(inhand::solveWdls(jac, u, joints, ones, opt, b, rep), Status::kOk);
  EXPECT_LT((toDouble(a) - toDouble(b)).norm(), 1e-5 * toDouble(a).norm());
}

TYPED_TEST(WdlsTest, CholeskyAndSvdAgreeIncludingSingularValues) {
  using S = TypeParam;
  std::mt19937 rng(6);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 5;
    const auto jac = this->randomJacobian(rng, n);
    const auto u = this->randomVelocity(rng);
    inhand::WdlsOptions<S> opt;  // adaptive damping, joint-limit weights, velocity limits
    opt.singular_region = S(0.05);
    auto joints = this->joints(n);
    typename TestFixture::V a, b;
    inhand::WdlsResult<S, 3> ra, rb;
    const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();
    const Status sa = inhand::solveWdls(jac, u, joints, ones, opt, a, ra);
    opt.method = inhand::WdlsMethod::kSvd;
    const Status sb = inhand::solveWdls(jac, u, joints, ones, opt, b, rb);
    EXPECT_EQ(sa, sb);
    EXPECT_LT((toDouble(a) - toDouble(b)).norm(), 100 * tolRel<S>() * toDouble(b).norm() + 1e-12) << "n " << n;
    EXPECT_LT((toDouble(ra.singular_values) - toDouble(rb.singular_values)).norm(),
              (std::is_same<S, float>::value ? 1e-4 : 1e-9));
  }
}

TYPED_TEST(WdlsTest, TheFixedSizeKernelGivesTheGeneralPathsAnswer) {
  // A compile-time joint bound runs the fixed-size Cholesky kernel; a
  // run-time bound runs the general path.
  // Both must agree on every report field for blocks of 1 to 8 joints, with
  // the damping, joint-limit and velocity-limit schemes all taking part.
  using S = TypeParam;
  std::mt19937 rng(21);
  std::uniform_real_distribution<double> unit(0, 1);
  int damped = 0, limited = 0, raised = 0;
  for (int trial = 0; trial < 400; ++trial) {
    const int n = 1 + trial % 8;
    std::uniform_real_distribution<double> d(-0.1, 0.1);
    Eigen::Matrix<S, 3, Eigen::Dynamic> jac(3, n);
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < 3; ++r) jac(r, c) = S(d(rng));
    if (trial % 4 == 0) jac.col(0) = jac.col(n - 1) * S(0.999);  // near rank-deficient
    const Eigen::Matrix<S, 3, 1> u = (randomUnitVector(rng) * (0.01 + 0.5 * unit(rng))).cast<S>();
    const Eigen::Matrix<S, 3, 1> wx(S(1), S(trial % 3 == 0 ? 4 : 1), S(1));
    inhand::WdlsJoints<S, 8> fixed;
    inhand::WdlsJoints<S, Eigen::Dynamic> general;
    for (auto* j : {&fixed.q, &fixed.lower, &fixed.upper, &fixed.velocity_limit, &fixed.weight}) j->resize(n);
    for (auto* j : {&general.q, &general.lower, &general.upper, &general.velocity_limit, &general.weight}) j->resize(n);
    for (int c = 0; c < n; ++c) {
      fixed.lower[c] = S(-1);
      fixed.upper[c] = S(1);
      fixed.q[c] = S(1.9 * unit(rng) - 0.95);
      fixed.velocity_limit[c] = S(0.5 + 2 * unit(rng));
      fixed.weight[c] = S(c % 2 == 0 ? 1.0 : 0.5 + unit(rng));
    }
    general.q = fixed.q;
    general.lower = fixed.lower;
    general.upper = fixed.upper;
    general.velocity_limit = fixed.velocity_limit;
    general.weight = fixed.weight;
    inhand::WdlsOptions<S> opt;  // adaptive damping, joint-limit weights, velocity limits
    opt.singular_region = S(0.02);
    inhand::BoundedVector<S, 8> a;
    Eigen::Matrix<S, Eigen::Dynamic, 1> b;
    inhand::WdlsResult<S, 3> ra, rb;
    const Status sa = inhand::solveWdls(jac, u, fixed, wx, opt, a, ra);
    const Status sb = inhand::solveWdls(jac, u, general, wx, opt, b, rb);
    ASSERT_EQ(sa, sb) << "n " << n << " trial " << trial;
    ASSERT_EQ(a.size(), n);
    const double scale = toDouble(b).norm() + 1e-12;
    EXPECT_LE((toDouble(a) - toDouble(b)).norm(), tolRel<S>() * scale) << "n " << n << " trial " << trial;
    EXPECT_EQ(ra.damped, rb.damped);
    EXPECT_EQ(ra.velocity_limited, rb.velocity_limited);
    EXPECT_NEAR(double(ra.lambda), double(rb.lambda), 1e-6 * opt.lambda_max);
    EXPECT_NEAR(double(ra.velocity_scale), double(rb.velocity_scale), tolRel<S>());
    EXPECT_LE((toDouble(ra.singular_values) - toDouble(rb.singular_values)).norm(),
              tolRel<S>() * toDouble(rb.singular_values).norm());
    EXPECT_NEAR(double(ra.manipulability), double(rb.manipulability), tolRel<S>() * 1e-3);
    EXPECT_NEAR(double(ra.residual), double(rb.residual), tolRel<S>() * (u.norm() + 1e-6));
    damped += ra.damped;
    limited += ra.velocity_limited;
    for (int c = 0; c < n; ++c) raised += double(fixed.q[c]) * double(a[c]) > 0 ? 1 : 0;
  }
  // The draws exercise every scheme.
  EXPECT_GT(damped, 20);
  EXPECT_GT(limited, 20);
  EXPECT_GT(raised, 200);
}

TYPED_TEST(WdlsTest, BadInputGivesZeroAndANamedStatus) {
  using S = TypeParam;
  std::mt19937 rng(7);
  const auto jac = this->randomJacobian(rng, 4);
  const auto u = this->randomVelocity(rng);
  const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();
  const S nan = std::numeric_limits<S>::quiet_NaN(), inf = std::numeric_limits<S>::infinity();
  typename TestFixture::V qdot;
  inhand::WdlsResult<S, 3> rep;
  const inhand::WdlsOptions<S> opt;
  auto expectZero = [&](Status got, Status want, const char* what) {
    EXPECT_EQ(got, want) << what;
    EXPECT_EQ(rep.status, want) << what;
    EXPECT_EQ(qdot.size(), 4) << what;
    EXPECT_EQ(toDouble(qdot).cwiseAbs().maxCoeff(), 0.0) << what;
  };
  auto bad_j = jac;
  bad_j(1, 2) = nan;
  expectZero(inhand::solveWdls(bad_j, u, this->joints(4), ones, opt, qdot, rep), Status::kNonFiniteInput, "NaN J");
  auto bad_u = u;
  bad_u[0] = inf;
  expectZero(inhand::solveWdls(jac, bad_u, this->joints(4), ones, opt, qdot, rep), Status::kNonFiniteInput, "Inf u");
  auto j_nanq = this->joints(4);
  j_nanq.q[3] = nan;
  expectZero(inhand::solveWdls(jac, u, j_nanq, ones, opt, qdot, rep), Status::kNonFiniteInput, "NaN q");
  expectZero(inhand::solveWdls(jac, u, this->joints(4, S(0)), ones, opt, qdot, rep), Status::kInvalidParameter,
             "zero joint weight");
  auto j_negw = this->joints(4);
  j_negw.weight[1] = S(-1);
  expectZero(inhand::solveWdls(jac, u, j_negw, ones, opt, qdot, rep), Status::kInvalidParameter, "negative weight");
  expectZero(inhand::solveWdls(jac, u, this->joints(4), Eigen::Matrix<S, 3, 1>(S(1), S(0), S(1)), opt, qdot, rep),
             Status::kInvalidParameter, "zero task weight");
  auto neg = opt;
  neg.damping = inhand::DampingMode::kConstant;
  neg.lambda = S(-0.1);
  expectZero(inhand::solveWdls(jac, u, this->joints(4), ones, neg, qdot, rep), Status::kInvalidParameter,
             "negative damping");
  auto neg_max = opt;
  neg_max.lambda_max = S(-1);
  expectZero(inhand::solveWdls(jac, u, this->joints(4), ones, neg_max, qdot, rep), Status::kInvalidParameter,
             "negative lambda_max");
  auto zero_v = this->joints(4);
  zero_v.velocity_limit[2] = S(0);
  expectZero(inhand::solveWdls(jac, u, zero_v, ones, opt, qdot, rep), Status::kInvalidParameter, "zero velocity limit");
  auto short_w = this->joints(4);
  short_w.weight.resize(3);
  expectZero(inhand::solveWdls(jac, u, short_w, ones, opt, qdot, rep), Status::kInvalidParameter, "size");
  // Zero columns: inactive, empty output.
  const typename TestFixture::J empty(3, 0);
  EXPECT_EQ(inhand::solveWdls(empty, u, this->joints(0), ones, opt, qdot, rep), Status::kInactive);
  EXPECT_EQ(qdot.size(), 0);
  // A zero Jacobian (e.g. a finger touching at a joint axis): damped, finite, zero.
  const typename TestFixture::J zero = TestFixture::J::Zero(3, 4);
  EXPECT_EQ(inhand::solveWdls(zero, u, this->joints(4), ones, opt, qdot, rep), Status::kDamped);
  EXPECT_EQ(toDouble(qdot).cwiseAbs().maxCoeff(), 0.0);
}

// J, u and the task weights may be any Eigen expression: a block of a larger
// matrix, a run-time-sized matrix, a scaled vector give the answer of their
// copies; shapes that do not fit the result are rejected.
TYPED_TEST(WdlsTest, TakesExpressionsAndRejectsShapesThatDoNotFit) {
  using S = TypeParam;
  std::mt19937 rng(11);
  const auto jac = this->randomJacobian(rng, 4);
  const auto u = this->randomVelocity(rng);
  const Eigen::Matrix<S, 3, 1> ones = Eigen::Matrix<S, 3, 1>::Ones();
  const inhand::WdlsOptions<S> opt;
  typename TestFixture::V qdot, qdot_expr;
  inhand::WdlsResult<S, 3> rep, rep_expr;
  const Status s = inhand::solveWdls(jac, u, this->joints(4), ones, opt, qdot, rep);
  ASSERT_TRUE(inhand::isUsable(s));

  Eigen::Matrix<S, 6, 8> big = Eigen::Matrix<S, 6, 8>::Zero();
  big.template block<3, 4>(2, 3) = jac;
  const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> dynamic = jac;
  EXPECT_EQ(inhand::solveWdls(big.template block<3, 4>(2, 3), S(2) * (S(0.5) * u), this->joints(4),
                              ones.array().matrix(), opt, qdot_expr, rep_expr),
            s);
  EXPECT_EQ(toDouble(qdot_expr), toDouble(qdot));
  EXPECT_EQ(rep_expr.lambda, rep.lambda);
  EXPECT_EQ(inhand::solveWdls(dynamic, u, this->joints(4), ones, opt, qdot_expr, rep_expr), s);
  EXPECT_EQ(toDouble(qdot_expr), toDouble(qdot));

  const Eigen::Matrix<S, Eigen::Dynamic, Eigen::Dynamic> two_rows = jac.topRows(2);
  EXPECT_EQ(inhand::solveWdls(two_rows, u, this->joints(4), ones, opt, qdot_expr, rep_expr), Status::kInvalidParameter);
  EXPECT_EQ(qdot_expr.size(), 0);
  const Eigen::Matrix<S, 3, Eigen::Dynamic> six_cols = Eigen::Matrix<S, 3, Eigen::Dynamic>::Ones(3, 6);
  EXPECT_EQ(inhand::solveWdls(six_cols, u, this->joints(4), ones, opt, qdot_expr, rep_expr), Status::kInvalidParameter)
      << "6 columns, room for 5";
  const Eigen::Matrix<S, Eigen::Dynamic, 1> short_u = u.head(2);
  EXPECT_EQ(inhand::solveWdls(jac, short_u, this->joints(4), ones, opt, qdot_expr, rep_expr),
            Status::kInvalidParameter);
  EXPECT_EQ(rep_expr.status, Status::kInvalidParameter);
}

}  // namespace
