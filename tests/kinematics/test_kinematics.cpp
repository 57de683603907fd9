// Typed property suite of the kinematics (forward kinematics, contact frames,
// contact Jacobians), run for the Shadow, the Allegro and the three-finger hand, for float,
// double and an autodiff scalar, compile-time and run-time sized.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include <Eigen/SVD>

#include "test_support.hpp"

namespace {

using inhand::Dynamic;
using inhand::Status;
using namespace inhand_test;

template <typename Config>
class KinematicsTest : public ::testing::Test {
 protected:
  using Scalar = typename Config::Scalar;
  using Model = typename Config::Model;
  using Data = typename Config::Data;
  using V3 = inhand::Vector3<Scalar>;

  KinematicsTest() : model(Config::make()), ref(Config::makeDouble()), data(model), ref_data(ref) {}

  /// Runs forward kinematics in the scalar under test and in double.
  void fk(const Eigen::VectorXd& q) {
    ASSERT_EQ(inhand::forwardKinematics(model, data, castVector<Scalar>(q)), Status::kOk);
    ASSERT_EQ(inhand::forwardKinematics(ref, ref_data, q), Status::kOk);
  }

  /// Point fixed to finger f's distal link (distal-frame coordinates) in R, double model.
  Eigen::Vector3d refPoint(const Eigen::VectorXd& q, int f, const Eigen::Vector3d& local) {
    inhand::HandData<double, Config::Model::kFingers, Config::Model::kMaxJoints> d(ref);
    EXPECT_EQ(inhand::forwardKinematics(ref, d, q), Status::kOk);
    return d.finger[std::size_t(f)].link.back().act(local);
  }

  /// Central-difference Jacobian of a point fixed to finger f's distal link.
  Eigen::MatrixXd finiteDifferenceJacobian(const Eigen::VectorXd& q, int f, const Eigen::Vector3d& local) {
    const int n = ref.fingers[std::size_t(f)].numJoints();
    const int off = ref.fingerOffset(f);
    const double h = 1e-6;
    Eigen::MatrixXd j(3, n);
    for (int k = 0; k < n; ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[off + k] += h;
      qm[off + k] -= h;
      j.col(k) = (refPoint(qp, f, local) - refPoint(qm, f, local)) / (2 * h);
    }
    return j;
  }

  /// Exact Jacobian by automatic differentiation of forward kinematics.
  Eigen::MatrixXd autodiffJacobian(const Eigen::VectorXd& q, int f, const Eigen::Vector3d& local) {
    const auto ad_model = ref.template cast<AD>();
    inhand::HandData<AD, Config::Model::kFingers, Config::Model::kMaxJoints> d(ad_model);
    Eigen::Matrix<AD, Eigen::Dynamic, 1> qa(q.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) qa[i] = AD(q[i], q.size(), i);
    EXPECT_EQ(inhand::forwardKinematics(ad_model, d, qa), Status::kOk);
    const inhand::Vector3<AD> p = d.finger[std::size_t(f)].link.back().act(local.cast<AD>());
    const int n = ref.fingers[std::size_t(f)].numJoints();
    const int off = ref.fingerOffset(f);
    Eigen::MatrixXd j(3, n);
    for (int r = 0; r < 3; ++r)
      for (int k = 0; k < n; ++k) j(r, k) = p[r].derivatives()[off + k];
    return j;
  }

  /// Attaches a contact at a random point of finger f's fingertip sphere
  /// (normal = outward sphere normal); returns the point in the distal frame.
  Eigen::Vector3d attachRandomContact(int f, std::mt19937& rng) {
    const auto& tipsphere = ref.fingers[std::size_t(f)].fingertip;
    const Eigen::Vector3d dir = randomUnitVector(rng);
    const Eigen::Vector3d local = tipsphere.center + tipsphere.radius * dir;
    const auto& distal = ref_data.finger[std::size_t(f)].link.back();
    const Eigen::Vector3d point = distal.act(local);
    const Eigen::Vector3d normal = distal.rotation * dir;
    EXPECT_EQ(inhand::setContact(model, data, f, point.cast<Scalar>().eval(), normal.cast<Scalar>().eval()),
              Status::kOk);
    return local;
  }

  Model model;
  inhand::HandModel<double, Config::Model::kFingers, Config::Model::kMaxJoints> ref;
  Data data;
  inhand::HandData<double, Config::Model::kFingers, Config::Model::kMaxJoints> ref_data;
};

using Configs =
    ::testing::Types<HandConfig<double, Hand::kShadow, 5, 5>, HandConfig<float, Hand::kShadow, 5, 5>,
                     HandConfig<AD, Hand::kShadow, 5, 5>, HandConfig<double, Hand::kShadow, Dynamic, Dynamic>,
                     HandConfig<double, Hand::kAllegro, 4, 4>, HandConfig<float, Hand::kAllegro, 4, 4>,
                     HandConfig<AD, Hand::kAllegro, 4, 4>, HandConfig<double, Hand::kAllegro, Dynamic, Dynamic>,
                     HandConfig<double, Hand::kThreeFinger, 3, 4>, HandConfig<float, Hand::kThreeFinger, 3, 4>,
                     HandConfig<AD, Hand::kThreeFinger, 3, 4>,
                     HandConfig<double, Hand::kThreeFinger, Dynamic, Dynamic>>;

class ConfigNames {
 public:
  template <typename T>
  static std::string GetName(int) {
    std::string s = T::hand == Hand::kShadow ? "Shadow" : T::hand == Hand::kAllegro ? "Allegro" : "ThreeFinger";
    if (std::is_same<typename T::Scalar, double>::value) s += "_double";
    if (std::is_same<typename T::Scalar, float>::value) s += "_float";
    if (std::is_same<typename T::Scalar, AD>::value) s += "_autodiff";
    if (T::Model::kFingers == Dynamic) s += "_runtime_sized";
    return s;
  }
};
TYPED_TEST_SUITE(KinematicsTest, Configs, ConfigNames);

constexpr int kRandomConfigurations = 1000;

TYPED_TEST(KinematicsTest, ModelIsValid) {
  EXPECT_EQ(this->model.validate(), "");
  EXPECT_EQ(this->model.nq(), TypeParam::hand == Hand::kShadow ? 22 : TypeParam::hand == Hand::kAllegro ? 16 : 12);
}

// Fixture values of shared/reference/hand_kinematics.md (given to 0.01 mm).
TYPED_TEST(KinematicsTest, FingertipsMatchReferenceFixtures) {
  using Scalar = typename TestFixture::Scalar;
  const double tol = 1e-5;
  auto tipAt = [&](const Eigen::VectorXd& q, int f) {
    EXPECT_EQ(inhand::forwardKinematics(this->model, this->data, castVector<Scalar>(q)), Status::kOk);
    return toDouble(this->data.finger[std::size_t(f)].tip.translation).eval();
  };
  Eigen::VectorXd q0 = Eigen::VectorXd::Zero(this->model.nq());
  if constexpr (TypeParam::hand == Hand::kShadow) {
    const Eigen::Vector3d expected[5] = {
        {0.033, 0, 0.191}, {0.011, 0, 0.195}, {-0.011, 0, 0.191}, {-0.033, 0, 0.1825}, {0.10294, -0.00858, 0.09794}};
    for (int f = 0; f < 5; ++f) EXPECT_LT((tipAt(q0, f) - expected[f]).norm(), tol) << "finger " << f;
    Eigen::VectorXd q = q0;
    q.segment(this->model.fingerOffset(inhand::kShadowTH), 5) << 0.3, 0.5, 0.1, 0.4, 0.6;
    EXPECT_LT((tipAt(q, inhand::kShadowTH) - Eigen::Vector3d(0.05037, -0.03938, 0.11154)).norm(), tol);
    q = q0;
    q.segment(this->model.fingerOffset(inhand::kShadowLF), 5) << 0.5, 0.2, 0.7, 0.4, 0.3;
    EXPECT_LT((tipAt(q, inhand::kShadowLF) - Eigen::Vector3d(0.01296, -0.09518, 0.11048)).norm(), tol);
  } else if constexpr (TypeParam::hand == Hand::kAllegro) {
    const Eigen::Vector3d expected[3] = {{0, 0.05531, 0.13344}, {0, 0, 0.1362}, {0, -0.05531, 0.13344}};
    for (int f = 0; f < 3; ++f) EXPECT_LT((tipAt(q0, f) - expected[f]).norm(), tol) << "finger " << f;
    // Thumb at q = 0 (outside the thj0 range, but kinematics are defined there).
    EXPECT_LT((tipAt(q0, inhand::kAllegroTH) - Eigen::Vector3d(-0.0132, 0.1677, -0.08607)).norm(), 1e-4);
  } else {
    // The design's numbers by hand: straight fingers end 80 + 45 + 25 + 26 mm up; the
    // thumb (base (70, -20, 72) mm, 32 + 30 + 27.5 mm) points along -y at q = 0.
    EXPECT_LT((tipAt(q0, inhand::kThreeFingerF1) - Eigen::Vector3d(0.011, 0, 0.176)).norm(), tol);
    EXPECT_LT((tipAt(q0, inhand::kThreeFingerF2) - Eigen::Vector3d(-0.011, 0, 0.176)).norm(), tol);
    EXPECT_LT((tipAt(q0, inhand::kThreeFingerTH) - Eigen::Vector3d(0.07, -0.1095, 0.072)).norm(), tol);
    // Spread 0.3 rad: F1 toward +x, F2 toward -x, 96 mm from the knuckle.
    Eigen::VectorXd q = q0;
    q[this->model.fingerOffset(inhand::kThreeFingerF1)] = 0.3;
    q[this->model.fingerOffset(inhand::kThreeFingerF2)] = 0.3;
    EXPECT_LT((tipAt(q, inhand::kThreeFingerF1) - Eigen::Vector3d(0.039370, 0, 0.171712)).norm(), tol);
    EXPECT_LT((tipAt(q, inhand::kThreeFingerF2) - Eigen::Vector3d(-0.039370, 0, 0.171712)).norm(), tol);
    // Flexion curls toward -y: F1J1 = pi/2 points the finger along -y.
    q = q0;
    q[this->model.fingerOffset(inhand::kThreeFingerF1) + 1] = M_PI / 2;
    EXPECT_LT((tipAt(q, inhand::kThreeFingerF1) - Eigen::Vector3d(0.011, -0.096, 0.08)).norm(), tol);
    // THJ0 = pi/2 swings the thumb across the palm (-x); THJ1 = pi/2 lifts it to +z.
    q = q0;
    q[this->model.fingerOffset(inhand::kThreeFingerTH)] = M_PI / 2;
    EXPECT_LT((tipAt(q, inhand::kThreeFingerTH) - Eigen::Vector3d(-0.0195, -0.02, 0.072)).norm(), tol);
    q = q0;
    q[this->model.fingerOffset(inhand::kThreeFingerTH) + 1] = M_PI / 2;
    EXPECT_LT((tipAt(q, inhand::kThreeFingerTH) - Eigen::Vector3d(0.07, -0.02, 0.1615)).norm(), tol);
  }
}

TYPED_TEST(KinematicsTest, ContactJacobianMatchesFiniteDifferencesAndAutodiff) {
  using Scalar = typename TestFixture::Scalar;
  std::mt19937 rng(20261214);
  double worst_fd = 0, worst_ad = 0;
  for (int trial = 0; trial < kRandomConfigurations; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(this->ref, rng);
    this->fk(q);
    const int f = trial % this->model.numFingers();
    const Eigen::Vector3d local = this->attachRandomContact(f, rng);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(this->model, this->data)));
    const Eigen::MatrixXd jac = toDouble(this->data.finger[std::size_t(f)].jacobian);
    ASSERT_EQ(jac.cols(), this->ref.fingers[std::size_t(f)].numJoints());
    worst_fd = std::max(worst_fd, (jac - this->finiteDifferenceJacobian(q, f, local)).cwiseAbs().maxCoeff());
    worst_ad = std::max(worst_ad, (jac - this->autodiffJacobian(q, f, local)).cwiseAbs().maxCoeff());
  }
  EXPECT_LT(worst_fd, Tol<Scalar>::kFiniteDiff);
  EXPECT_LT(worst_ad, Tol<Scalar>::kExact);
}

TYPED_TEST(KinematicsTest, FrameJacobianAngularRowsMatchFiniteDifferences) {
  using Scalar = typename TestFixture::Scalar;
  std::mt19937 rng(7);
  double worst = 0, worst_lin = 0;
  for (int trial = 0; trial < 200; ++trial) {
    const Eigen::VectorXd q = randomConfiguration(this->ref, rng);
    this->fk(q);
    const int f = trial % this->model.numFingers();
    this->attachRandomContact(f, rng);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(this->model, this->data)));
    const auto& fd = this->data.finger[std::size_t(f)];
    const Eigen::MatrixXd j6 = toDouble(fd.frame_jacobian);
    worst_lin = std::max(worst_lin, (j6.topRows(3) - toDouble(fd.jacobian)).cwiseAbs().maxCoeff());
    const int off = this->ref.fingerOffset(f);
    const double h = 1e-6;
    for (int k = 0; k < j6.cols(); ++k) {
      Eigen::VectorXd qp = q, qm = q;
      qp[off + k] += h;
      qm[off + k] -= h;
      inhand::HandData<double, TypeParam::Model::kFingers, TypeParam::Model::kMaxJoints> dp(this->ref), dm(this->ref);
      ASSERT_EQ(inhand::forwardKinematics(this->ref, dp, qp), Status::kOk);
      ASSERT_EQ(inhand::forwardKinematics(this->ref, dm, qm), Status::kOk);
      const Eigen::Matrix3d w =
          (dp.finger[std::size_t(f)].link.back().rotation - dm.finger[std::size_t(f)].link.back().rotation) / (2 * h) *
          this->ref_data.finger[std::size_t(f)].link.back().rotation.transpose();
      const Eigen::Vector3d omega(w(2, 1) - w(1, 2), w(0, 2) - w(2, 0), w(1, 0) - w(0, 1));
      worst = std::max(worst, (j6.col(k).tail<3>() - omega / 2).cwiseAbs().maxCoeff());
    }
  }
  EXPECT_LT(worst, Tol<Scalar>::kFiniteDiff);
  EXPECT_EQ(worst_lin, 0.0);
}

// Fully stretched fingers (q = 0 clamped into the limits) are singular: the
// flexion joints are parallel. The Jacobian there is still exact and shows the
// rank loss in its singular values.
TYPED_TEST(KinematicsTest, StretchedFingersAreExactAndSingular) {
  using Scalar = typename TestFixture::Scalar;
  const Eigen::VectorXd q = toDouble(this->ref.neutralConfiguration());
  this->fk(q);
  const int fingers = TypeParam::hand == Hand::kShadow ? 4 : TypeParam::hand == Hand::kAllegro ? 3 : 2;  // non-thumb
  for (int f = 0; f < fingers; ++f) {
    const Eigen::Vector3d local = this->ref.fingers[std::size_t(f)].tip.translation;
    const Eigen::Vector3d point = this->ref_data.finger[std::size_t(f)].link.back().act(local);
    ASSERT_EQ(inhand::setContact(this->model, this->data, f, point.cast<Scalar>().eval()), Status::kOk);
    EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(this->model, this->data)));
    const Eigen::MatrixXd jac = toDouble(this->data.finger[std::size_t(f)].jacobian);
    EXPECT_LT((jac - this->finiteDifferenceJacobian(q, f, local)).cwiseAbs().maxCoeff(), Tol<Scalar>::kFiniteDiff);
    const Eigen::JacobiSVD<Eigen::MatrixXd> svd(jac);
    const Eigen::VectorXd s = svd.singularValues();
    EXPECT_GT(s[0], 0.05) << "finger " << f;
    EXPECT_LT(s[2], 1e-5 * s[0]) << "finger " << f << " should be rank deficient when stretched";
  }
}

TYPED_TEST(KinematicsTest, ContactMovesWithItsDistalLinkAndKeepsItsNormal) {
  using Scalar = typename TestFixture::Scalar;
  std::mt19937 rng(99);
  const Eigen::VectorXd q1 = randomConfiguration(this->ref, rng);
  this->fk(q1);
  const int f = this->model.numFingers() - 1;
  const Eigen::Vector3d local = this->attachRandomContact(f, rng);
  const auto& fd = this->data.finger[std::size_t(f)];
  const Eigen::Vector3d n_local =
      this->ref_data.finger[std::size_t(f)].link.back().rotation.transpose() * toDouble(fd.contact_normal);
  const Eigen::VectorXd q2 = randomConfiguration(this->ref, rng);
  this->fk(q2);
  const auto& distal = this->ref_data.finger[std::size_t(f)].link.back();
  EXPECT_LT((toDouble(fd.contact_point) - distal.act(local)).norm(), Tol<Scalar>::kExact);
  EXPECT_LT((toDouble(fd.contact_normal) - distal.rotation * n_local).norm(), Tol<Scalar>::kExact * 10);
  EXPECT_NEAR(double(inhand::scalarValue(fd.contact_normal.norm())), 1.0, Tol<Scalar>::kExact);
  // The contact frame's z axis is the normal; its origin the contact point.
  EXPECT_LT((toDouble(fd.contact_frame.rotation.col(2)) - toDouble(fd.contact_normal)).norm(), Tol<Scalar>::kExact);
}

TYPED_TEST(KinematicsTest, FingersWithoutContactAreInactiveAndHandJacobianIsBlockDiagonal) {
  std::mt19937 rng(5);
  const Eigen::VectorXd q = randomConfiguration(this->ref, rng);
  this->fk(q);
  EXPECT_EQ(inhand::computeContactJacobians(this->model, this->data), Status::kInactive);
  for (int f = 0; f < this->model.numFingers(); f += 2) this->attachRandomContact(f, rng);
  EXPECT_EQ(inhand::computeContactJacobians(this->model, this->data), Status::kOk);
  inhand::computeHandJacobian(this->model, this->data);
  const Eigen::MatrixXd h = toDouble(this->data.hand_jacobian);
  ASSERT_EQ(h.rows(), 3 * this->model.numFingers());
  ASSERT_EQ(h.cols(), this->model.nq());
  for (int f = 0; f < this->model.numFingers(); ++f) {
    const auto& fd = this->data.finger[std::size_t(f)];
    const int off = this->model.fingerOffset(f), n = this->model.fingers[std::size_t(f)].numJoints();
    EXPECT_EQ(fd.in_contact, f % 2 == 0);
    Eigen::MatrixXd expected_rows = Eigen::MatrixXd::Zero(3, h.cols());
    if (fd.in_contact)
      expected_rows.middleCols(off, n) = toDouble(fd.jacobian);
    else
      EXPECT_EQ(toDouble(fd.jacobian).cwiseAbs().maxCoeff(), 0.0);
    EXPECT_EQ((h.middleRows(3 * f, 3) - expected_rows).cwiseAbs().maxCoeff(), 0.0) << "finger " << f;
  }
  inhand::clearContact(this->data, 0);
  EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(this->model, this->data)));
  EXPECT_FALSE(this->data.finger[0].in_contact);
  EXPECT_EQ(toDouble(this->data.finger[0].jacobian).cwiseAbs().maxCoeff(), 0.0);
}

TYPED_TEST(KinematicsTest, BadInputsAreRejectedWithANamedStatus) {
  using Scalar = typename TestFixture::Scalar;
  using V3 = typename TestFixture::V3;
  const Eigen::VectorXd q = toDouble(this->ref.neutralConfiguration());
  this->fk(q);
  const auto before = toDouble(this->data.finger[0].tip.translation).eval();

  Eigen::VectorXd bad = q;
  bad[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_EQ(inhand::forwardKinematics(this->model, this->data, castVector<Scalar>(bad)), Status::kNonFiniteInput);
  bad[1] = std::numeric_limits<double>::infinity();
  EXPECT_EQ(inhand::forwardKinematics(this->model, this->data, castVector<Scalar>(bad)), Status::kNonFiniteInput);
  EXPECT_EQ(inhand::forwardKinematics(this->model, this->data, castVector<Scalar>(q.head(q.size() - 1))),
            Status::kSizeMismatch);
  EXPECT_EQ(toDouble(this->data.finger[0].tip.translation), before) << "data must be unchanged on failure";

  const V3 p = this->data.finger[0].tip.translation;
  const Scalar nan = Scalar(std::numeric_limits<double>::quiet_NaN());
  EXPECT_EQ(inhand::setContact(this->model, this->data, 0, p, V3(Scalar(0), Scalar(0), Scalar(0))),
            Status::kInvalidNormal);
  EXPECT_TRUE(this->data.finger[0].in_contact);
  EXPECT_FALSE(this->data.finger[0].normal_valid);
  EXPECT_EQ(toDouble(this->data.finger[0].contact_normal).norm(), 0.0);
  EXPECT_EQ(inhand::setContact(this->model, this->data, 0, p, V3(nan, Scalar(1), Scalar(0))), Status::kInvalidNormal);
  EXPECT_EQ(inhand::setContact(this->model, this->data, 0, V3(nan, Scalar(0), Scalar(0))), Status::kNonFiniteInput);
  EXPECT_FALSE(this->data.finger[0].in_contact);
  EXPECT_EQ(inhand::setContact(this->model, this->data, -1, p), Status::kInvalidIndex);
  EXPECT_EQ(inhand::setContact(this->model, this->data, this->model.numFingers(), p), Status::kInvalidIndex);
  // A non-unit normal is accepted and normalised.
  EXPECT_EQ(inhand::setContact(this->model, this->data, 0, p, V3(Scalar(0), Scalar(-3), Scalar(0))), Status::kOk);
  EXPECT_LT((toDouble(this->data.finger[0].contact_normal) - Eigen::Vector3d(0, -1, 0)).norm(), Tol<Scalar>::kExact);
  EXPECT_TRUE(inhand::isUsable(inhand::computeContactJacobians(this->model, this->data)));
  EXPECT_TRUE(toDouble(this->data.finger[0].jacobian).allFinite());
}

}  // namespace
