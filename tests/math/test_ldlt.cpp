// ldltSolve: agrees with Eigen's LDLT on random SPD systems, returns det(m),
// and rejects matrices that are not positive definite.
#include <gtest/gtest.h>

#include <random>

#include <Eigen/LU>
#include <inhand/math/ldlt.hpp>

namespace inhand {
// Every scalar and size the library uses compiles.
template bool ldltSolve<float, 3>(const Eigen::MatrixBase<Eigen::Matrix<float, 3, 3>>&,
                                  const Eigen::MatrixBase<Eigen::Matrix<float, 3, 1>>&, Eigen::Matrix<float, 3, 1>&,
                                  float&);
template bool ldltSolve<double, 6>(const Eigen::MatrixBase<Eigen::Matrix<double, 6, 6>>&,
                                   const Eigen::MatrixBase<Eigen::Matrix<double, 6, 1>>&, Eigen::Matrix<double, 6, 1>&,
                                   double&);
}  // namespace inhand

namespace {

template <int N>
void checkRandomSystems() {
  std::mt19937 rng(7);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::Matrix<double, N, N> a;
    for (int i = 0; i < N; ++i)
      for (int j = 0; j < N; ++j) a(i, j) = g(rng);
    const Eigen::Matrix<double, N, N> m = a * a.transpose() + 0.1 * Eigen::Matrix<double, N, N>::Identity();
    Eigen::Matrix<double, N, 1> b;
    for (int i = 0; i < N; ++i) b[i] = g(rng);
    Eigen::Matrix<double, N, 1> x;
    double det = 0;
    ASSERT_TRUE((inhand::ldltSolve<double, N>(m, b, x, det)));
    EXPECT_LT((m * x - b).norm(), 1e-9 * (1 + b.norm()) * m.norm() / 0.1);
    EXPECT_NEAR(det, m.determinant(), 1e-9 * std::abs(m.determinant()));
  }
}

TEST(Ldlt, SolvesRandomPositiveDefiniteSystems) {
  checkRandomSystems<2>();
  checkRandomSystems<3>();
  checkRandomSystems<6>();
}

TEST(Ldlt, RejectsAMatrixThatIsNotPositiveDefinite) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  m(2, 2) = -1;
  Eigen::Vector3d x = Eigen::Vector3d::Constant(42), b = Eigen::Vector3d::Ones();
  double det = 0;
  EXPECT_FALSE((inhand::ldltSolve<double, 3>(m, b, x, det)));
  EXPECT_EQ(x, Eigen::Vector3d::Constant(42));  // left alone
  m(2, 2) = std::numeric_limits<double>::quiet_NaN();
  EXPECT_FALSE((inhand::ldltSolve<double, 3>(m, b, x, det)));
}

TEST(Ldlt, TakesBlocksAndExpressions) {
  // The top-left block of a larger matrix and an expression right-hand side
  // give the same answer as their copies.
  Eigen::Matrix<double, 5, 5> big = Eigen::Matrix<double, 5, 5>::Identity();
  big.topLeftCorner<3, 3>() << 4, 1, 0, 1, 3, 1, 0, 1, 2;
  const Eigen::Vector3d b(1, 2, 3);
  Eigen::Vector3d x_block, x_copy;
  double det_block = 0, det_copy = 0;
  ASSERT_TRUE((inhand::ldltSolve<double, 3>(big.topLeftCorner<3, 3>(), 2.0 * b, x_block, det_block)));
  const Eigen::Matrix3d m = big.topLeftCorner<3, 3>();
  const Eigen::Vector3d b2 = 2.0 * b;
  ASSERT_TRUE((inhand::ldltSolve<double, 3>(m, b2, x_copy, det_copy)));
  EXPECT_EQ(x_block, x_copy);
  EXPECT_EQ(det_block, det_copy);
  EXPECT_LT((m * x_block - b2).norm(), 1e-12);
}

TEST(Ldlt, FloatSolvesADiagonalSystemExactly) {
  const Eigen::Matrix3f m = Eigen::Vector3f(2, 4, 8).asDiagonal();
  Eigen::Vector3f x;
  float det = 0;
  ASSERT_TRUE((inhand::ldltSolve<float, 3>(m, Eigen::Vector3f(2, 4, 8), x, det)));
  EXPECT_EQ(x, Eigen::Vector3f::Ones());
  EXPECT_EQ(det, 64.0f);
}

}  // namespace
