// boxQp: the KKT conditions of its answer hold, interior and on the bounds;
// a warm start gives the cold start's answer.
#include <gtest/gtest.h>

#include <random>

#include <inhand/math/box_qp.hpp>

namespace inhand {
template int boxQp<float, 5>(const Eigen::MatrixBase<BoundedMatrix<float, 5, 5>>&,
                             const Eigen::MatrixBase<BoundedVector<float, 5>>&,
                             const Eigen::MatrixBase<BoundedVector<float, 5>>&,
                             const Eigen::MatrixBase<BoundedVector<float, 5>>&, BoundedVector<float, 5>&);
template int boxQp<double, 5>(const Eigen::MatrixBase<BoundedMatrix<double, 5, 5>>&,
                              const Eigen::MatrixBase<BoundedVector<double, 5>>&,
                              const Eigen::MatrixBase<BoundedVector<double, 5>>&,
                              const Eigen::MatrixBase<BoundedVector<double, 5>>&, BoundedVector<double, 5>&);
}  // namespace inhand

namespace {

using Mat = inhand::BoundedMatrix<double, 5, 5>;
using Vec = inhand::BoundedVector<double, 5>;

TEST(BoxQp, UnconstrainedMinimumInsideTheBox) {
  Mat h = Mat::Identity(3, 3) * 2.0;
  Vec c(3), lo = Vec::Constant(3, -10), hi = Vec::Constant(3, 10), x;
  c << -2, 4, 0;
  inhand::boxQp<double, 5>(h, c, lo, hi, x);
  ASSERT_EQ(x.size(), 3);
  EXPECT_NEAR(x[0], 1.0, 1e-12);
  EXPECT_NEAR(x[1], -2.0, 1e-12);
  EXPECT_NEAR(x[2], 0.0, 1e-12);
}

TEST(BoxQp, RandomProblemsSatisfyKkt) {
  std::mt19937 rng(17);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 5;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a(i) = g(rng);
    const Mat h = a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
    Vec c(n), lo(n), hi(n), x;
    for (int i = 0; i < n; ++i) {
      c[i] = 3 * g(rng);
      lo[i] = -std::abs(g(rng));
      hi[i] = std::abs(g(rng));
    }
    inhand::boxQp<double, 5>(h, c, lo, hi, x);
    const Vec grad = h * x + c;
    for (int i = 0; i < n; ++i) {
      ASSERT_GE(x[i], lo[i] - 1e-12);
      ASSERT_LE(x[i], hi[i] + 1e-12);
      if (x[i] > lo[i] + 1e-9 && x[i] < hi[i] - 1e-9)
        EXPECT_NEAR(grad[i], 0.0, 1e-8) << trial;
      else if (x[i] <= lo[i] + 1e-9)
        EXPECT_GE(grad[i], -1e-8) << trial;  // pushing against the lower bound
      else
        EXPECT_LE(grad[i], 1e-8) << trial;
    }
  }
}

TEST(BoxQp, TakesExpressions) {
  // H as a block of a larger matrix and c as an expression: the same answer as
  // their copies.
  Eigen::Matrix<double, 6, 6> big = Eigen::Matrix<double, 6, 6>::Identity();
  big.topLeftCorner<2, 2>() << 2, 0.5, 0.5, 1;
  const Eigen::Vector2d c(-3, 1);
  Vec x_expr, x_copy;
  inhand::boxQp<double, 5>(big.topLeftCorner(2, 2), 2.0 * c, Eigen::Vector2d::Constant(-1), Eigen::Vector2d::Ones(),
                           x_expr);
  const Mat h = big.topLeftCorner(2, 2);
  const Vec c2 = 2.0 * c, lo = Vec::Constant(2, -1), hi = Vec::Constant(2, 1);
  inhand::boxQp<double, 5>(h, c2, lo, hi, x_copy);
  ASSERT_EQ(x_expr.size(), 2);
  EXPECT_EQ(x_expr, x_copy);
  EXPECT_EQ(x_expr[0], 1.0);  // the unconstrained minimum lies past the upper bound
}

TEST(BoxQp, FloatClampsToTheBounds) {
  inhand::BoundedMatrix<float, 5, 5> h = inhand::BoundedMatrix<float, 5, 5>::Identity(2, 2);
  inhand::BoundedVector<float, 5> c(2), lo(2), hi(2), x;
  c << -5, 5;
  lo << -1, -1;
  hi << 1, 1;
  inhand::boxQp<float, 5>(h, c, lo, hi, x);
  EXPECT_EQ(x[0], 1.0f);
  EXPECT_EQ(x[1], -1.0f);
}

TEST(BoxQp, AWarmStartGivesTheColdAnswer) {
  // Problems and their neighbours (c moved a little): the neighbour from the
  // first one's active set has the cold answer and active set, in one solve
  // where the active set is the same; a start from every variable held at its
  // upper bound, or from an invalid set, has the cold answer too.
  std::mt19937 rng(29);
  std::normal_distribution<double> g(0.0, 1.0);
  int saved = 0, same_set = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const int n = 1 + trial % 5;
    Eigen::MatrixXd a(n, n);
    for (int i = 0; i < n * n; ++i) a(i) = g(rng);
    const Mat h = a * a.transpose() + 0.5 * Eigen::MatrixXd::Identity(n, n);
    Vec c(n), c2(n), lo(n), hi(n);
    for (int i = 0; i < n; ++i) {
      c[i] = 3 * g(rng);
      c2[i] = c[i] + 0.01 * g(rng);
      lo[i] = -std::abs(g(rng));
      hi[i] = std::abs(g(rng));
    }
    Vec x, x_cold, x_warm;
    inhand::BoxQpActiveSet<5> first, cold, warm;
    inhand::boxQp<double, 5>(h, c, lo, hi, x, first);
    const int cold_solves = inhand::boxQp<double, 5>(h, c2, lo, hi, x_cold, cold);
    warm = first;
    const int warm_solves = inhand::boxQp<double, 5>(h, c2, lo, hi, x_warm, warm);
    ASSERT_GE(cold_solves, 1);
    ASSERT_EQ(warm, cold) << trial;
    for (int i = 0; i < n; ++i) EXPECT_NEAR(x_warm[i], x_cold[i], 1e-12) << trial;
    if (first == cold) {
      ++same_set;
      EXPECT_EQ(warm_solves, 1) << trial;
      saved += cold_solves > 1 ? 1 : 0;  // where the warm start saved solves
    }
    inhand::BoxQpActiveSet<5> upper = inhand::BoxQpActiveSet<5>::Ones(n),
                              invalid = inhand::BoxQpActiveSet<5>::Constant(n, 7);
    Vec x_upper, x_invalid;
    inhand::boxQp<double, 5>(h, c2, lo, hi, x_upper, upper);
    inhand::boxQp<double, 5>(h, c2, lo, hi, x_invalid, invalid);
    EXPECT_EQ(upper, cold) << trial;
    EXPECT_EQ(invalid, cold) << trial;
    for (int i = 0; i < n; ++i) {
      EXPECT_NEAR(x_upper[i], x_cold[i], 1e-12) << trial;
      EXPECT_NEAR(x_invalid[i], x_cold[i], 1e-12) << trial;
    }
  }
  EXPECT_GT(same_set, 200);  // a small change of c mostly keeps the active set
  EXPECT_GT(saved, 100);     // and there the cold start takes more solves than one
}

}  // namespace
