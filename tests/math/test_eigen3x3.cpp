// psdEigenvalues3 and principalMinorSum3 against Eigen's self-adjoint solver.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/Eigenvalues>
#include <inhand/math/eigen3x3.hpp>

namespace inhand {
template float principalMinorSum3<float>(const Matrix3<float>&);
template double principalMinorSum3<double>(const Matrix3<double>&);
template bool psdEigenvalues3<float>(const Matrix3<float>&, Vector3<float>&);
template bool psdEigenvalues3<double>(const Matrix3<double>&, Vector3<double>&);
}  // namespace inhand

namespace {

TEST(Eigen3x3, PrincipalMinorSumIsTheSumOfEigenvaluePairProducts) {
  std::mt19937 rng(3);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i) = g(rng);
    const Eigen::Matrix3d m = a * a.transpose();
    const Eigen::Vector3d e = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    EXPECT_NEAR(inhand::principalMinorSum3<double>(m), e[0] * e[1] + e[0] * e[2] + e[1] * e[2],
                1e-10 * (1 + e.squaredNorm()));
  }
}

TEST(Eigen3x3, EigenvaluesOfRandomPositiveDefiniteMatrices) {
  std::mt19937 rng(5);
  std::normal_distribution<double> g(0.0, 1.0);
  int accepted = 0;
  for (int trial = 0; trial < 500; ++trial) {
    Eigen::Matrix3d a;
    for (int i = 0; i < 9; ++i) a(i) = g(rng);
    const Eigen::Matrix3d m = a * a.transpose();
    const Eigen::Vector3d ref = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(m).eigenvalues();
    Eigen::Vector3d ev;
    if (!inhand::psdEigenvalues3<double>(m, ev)) continue;  // the caller's fallback then applies
    ++accepted;
    EXPECT_LT((ev - ref).norm(), 1e-10 * ref[2]) << m;
    EXPECT_LE(ev[0], ev[1]);
    EXPECT_LE(ev[1], ev[2]);
  }
  EXPECT_GT(accepted, 400);
}

TEST(Eigen3x3, HandsRankDeficientAndZeroMatricesBack) {
  Eigen::Vector3d ev;
  EXPECT_TRUE(inhand::psdEigenvalues3<double>(Eigen::Matrix3d::Zero(), ev));
  EXPECT_EQ(ev, Eigen::Vector3d::Zero());
  const Eigen::Vector3d v(1, 2, 3);
  EXPECT_FALSE(inhand::psdEigenvalues3<double>(v * v.transpose(), ev));  // rank 1
  EXPECT_FALSE(inhand::psdEigenvalues3<double>(-Eigen::Matrix3d::Identity(), ev));
}

TEST(Eigen3x3, FloatDiagonal) {
  Eigen::Vector3f ev;
  ASSERT_TRUE(inhand::psdEigenvalues3<float>(Eigen::Vector3f(3, 1, 2).asDiagonal(), ev));
  EXPECT_NEAR(ev[0], 1.0f, 1e-5f);
  EXPECT_NEAR(ev[1], 2.0f, 1e-5f);
  EXPECT_NEAR(ev[2], 3.0f, 1e-5f);
}

}  // namespace
