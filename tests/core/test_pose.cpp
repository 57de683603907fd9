// Rotation helpers and rigid transforms against Eigen's own geometry module.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Geometry>

#include "test_support.hpp"

namespace {

using namespace inhand_test;

template <typename Scalar>
class PoseTest : public ::testing::Test {};
using Scalars = ::testing::Types<float, double, AD>;
TYPED_TEST_SUITE(PoseTest, Scalars);

TYPED_TEST(PoseTest, RotationAboutAxisMatchesAngleAxis) {
  using S = TypeParam;
  std::mt19937 rng(1);
  std::uniform_real_distribution<double> ang(-4.0, 4.0);
  for (int i = 0; i < 200; ++i) {
    const Eigen::Vector3d axis = randomUnitVector(rng);
    const double a = ang(rng);
    const Eigen::Matrix3d expected = Eigen::AngleAxisd(a, axis).toRotationMatrix();
    const auto r = inhand::rotationAboutAxis<S>(axis.cast<S>(), S(a));
    EXPECT_LT((toDouble(r) - expected).cwiseAbs().maxCoeff(), Tol<S>::kExact);
  }
}

TYPED_TEST(PoseTest, QuaternionMatchesEigenAndIsNormalised) {
  using S = TypeParam;
  std::mt19937 rng(2);
  std::normal_distribution<double> n(0.0, 2.0);
  for (int i = 0; i < 200; ++i) {
    const double w = n(rng), x = n(rng), y = n(rng), z = n(rng);
    const Eigen::Matrix3d expected = Eigen::Quaterniond(w, x, y, z).normalized().toRotationMatrix();
    const auto r = inhand::rotationFromQuaternion<S>(S(w), S(x), S(y), S(z));
    EXPECT_LT((toDouble(r) - expected).cwiseAbs().maxCoeff(), Tol<S>::kExact);
  }
  // The reference's unnormalised "1 0 0 1" is +90 deg about z.
  const auto rz = inhand::rotationFromQuaternion<S>(S(1), S(0), S(0), S(1));
  EXPECT_LT((toDouble(rz * inhand::Vector3<S>::UnitX()) - Eigen::Vector3d::UnitY()).norm(), Tol<S>::kExact);
}

TYPED_TEST(PoseTest, CompositionInverseAndAction) {
  using S = TypeParam;
  std::mt19937 rng(3);
  for (int i = 0; i < 100; ++i) {
    inhand::Pose<S> a, b;
    a.rotation = inhand::rotationAboutAxis<S>(randomUnitVector(rng).cast<S>(), S(0.7));
    a.translation = randomUnitVector(rng).cast<S>();
    b.rotation = inhand::rotationAboutAxis<S>(randomUnitVector(rng).cast<S>(), S(-1.3));
    b.translation = randomUnitVector(rng).cast<S>();
    const inhand::Vector3<S> x = randomUnitVector(rng).cast<S>();
    EXPECT_LT((toDouble((a * b).act(x)) - toDouble(a.act(b.act(x)))).norm(), Tol<S>::kExact);
    EXPECT_LT((toDouble(a.actInverse(a.act(x))) - toDouble(x)).norm(), Tol<S>::kExact);
    const inhand::Pose<S> id = a * a.inverse();
    EXPECT_LT((toDouble(id.rotation) - Eigen::Matrix3d::Identity()).cwiseAbs().maxCoeff(), Tol<S>::kExact);
    EXPECT_LT(toDouble(id.translation).norm(), Tol<S>::kExact);
  }
}

TEST(Skew, CrossProduct) {
  const Eigen::Vector3d v(1, -2, 3), w(0.5, 4, -1);
  EXPECT_LT((inhand::skew(v) * w - v.cross(w)).norm(), 1e-15);
}

TEST(ScalarHelpers, FinitenessAndClamp) {
  EXPECT_TRUE(inhand::isFinite(1.0));
  EXPECT_FALSE(inhand::isFinite(std::numeric_limits<double>::quiet_NaN()));
  EXPECT_FALSE(inhand::isFinite(-std::numeric_limits<float>::infinity()));
  EXPECT_FALSE(inhand::isFinite(AD(std::numeric_limits<double>::infinity())));
  Eigen::Vector3d v(1, 2, 3);
  EXPECT_TRUE(inhand::allFinite(v));
  v[1] = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE(inhand::allFinite(v));
  EXPECT_EQ(inhand::clamp(5.0, -1.0, 2.0), 2.0);
  EXPECT_EQ(inhand::clamp(-5.0, -1.0, 2.0), -1.0);
  EXPECT_EQ(inhand::clamp(0.5, -1.0, 2.0), 0.5);
}

}  // namespace
