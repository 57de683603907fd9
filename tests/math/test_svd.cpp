// hestenesSvd and singularValuesFromGram against Eigen's JacobiSVD.
#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include <Eigen/SVD>
#include <inhand/math/svd.hpp>

namespace inhand {
template void hestenesSvd<float, 3, 5>(BoundedColsMatrix<float, 3, 5>&, Eigen::Matrix<float, 3, 3>&,
                                       Eigen::Matrix<float, 3, 1>&);
template void hestenesSvd<double, 3, 5>(BoundedColsMatrix<double, 3, 5>&, Eigen::Matrix<double, 3, 3>&,
                                        Eigen::Matrix<double, 3, 1>&);
template Eigen::Matrix<float, 3, 1> singularValuesFromGram<float, 3>(const Eigen::Matrix<float, 3, 3>&);
template Eigen::Matrix<double, 3, 1> singularValuesFromGram<double, 3>(const Eigen::Matrix<double, 3, 3>&);
template Eigen::Matrix<double, 2, 1> singularValuesFromGram<double, 2>(const Eigen::Matrix<double, 2, 2>&);
}  // namespace inhand

namespace {

TEST(Svd, HestenesMatchesJacobiSvdAndReconstructs) {
  std::mt19937 rng(11);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int cols = 1; cols <= 5; ++cols) {
    for (int trial = 0; trial < 50; ++trial) {
      inhand::BoundedColsMatrix<double, 3, 5> b(3, cols);
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < cols; ++j) b(i, j) = g(rng);
      inhand::BoundedColsMatrix<double, 3, 5> m = b;
      Eigen::Matrix3d u;
      Eigen::Vector3d sigma;
      inhand::hestenesSvd<double, 3, 5>(m, u, sigma);
      EXPECT_LT((u * u.transpose() - Eigen::Matrix3d::Identity()).norm(), 1e-12);
      EXPECT_LT((u * m - b).norm(), 1e-12 * (1 + b.norm()));  // m = u^T b
      for (int i = 0; i < 3; ++i)
        for (int k = i + 1; k < 3; ++k) EXPECT_NEAR(m.row(i).dot(m.row(k)), 0.0, 1e-12 * (1 + b.squaredNorm()));
      Eigen::Vector3d sorted = sigma;
      std::sort(sorted.data(), sorted.data() + 3, [](double a, double c) { return a > c; });
      const Eigen::VectorXd ref = Eigen::JacobiSVD<Eigen::MatrixXd>(Eigen::MatrixXd(b)).singularValues();
      for (Eigen::Index i = 0; i < ref.size(); ++i) EXPECT_NEAR(sorted[i], ref[i], 1e-12 * (1 + ref[0]));
    }
  }
}

TEST(Svd, SingularValuesFromGramMatchJacobiSvd) {
  std::mt19937 rng(13);
  std::normal_distribution<double> g(0.0, 1.0);
  for (int trial = 0; trial < 100; ++trial) {
    Eigen::Matrix<double, 3, 4> b;
    for (int i = 0; i < 12; ++i) b(i) = g(rng);
    const Eigen::Vector3d s = inhand::singularValuesFromGram<double, 3>(b * b.transpose());
    const Eigen::Vector3d ref = Eigen::JacobiSVD<Eigen::Matrix<double, 3, 4>>(b).singularValues();
    EXPECT_LT((s - ref).norm(), 1e-7 * ref[0]);
    EXPECT_GE(s[0], s[1]);
    EXPECT_GE(s[1], s[2]);
  }
  // A rank-1 Gram matrix takes the closed form: one value, the rest zero.
  const Eigen::Vector3d v(0, 3, 4);
  const Eigen::Vector3d s = inhand::singularValuesFromGram<double, 3>(v * v.transpose());
  EXPECT_NEAR(s[0], 5.0, 1e-12);
  EXPECT_NEAR(s[1], 0.0, 1e-6);
  EXPECT_NEAR(s[2], 0.0, 1e-6);
  const Eigen::Vector2d s2 = inhand::singularValuesFromGram<double, 2>(Eigen::Vector2d(4, 9).asDiagonal());
  EXPECT_NEAR(s2[0], 3.0, 1e-12);
  EXPECT_NEAR(s2[1], 2.0, 1e-12);
}

TEST(Svd, FloatHestenes) {
  inhand::BoundedColsMatrix<float, 3, 5> m(3, 2);
  m << 3, 0, 0, 2, 0, 0;
  Eigen::Matrix3f u;
  Eigen::Vector3f sigma;
  inhand::hestenesSvd<float, 3, 5>(m, u, sigma);
  EXPECT_NEAR(sigma[0], 3.0f, 1e-6f);
  EXPECT_NEAR(sigma[1], 2.0f, 1e-6f);
  EXPECT_NEAR(sigma[2], 0.0f, 1e-6f);
}

}  // namespace
