// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Singular values and vectors of small blocks with a fixed number of rows:
/// a one-sided (Hestenes) Jacobi SVD, and the singular values from the
/// eigenvalues of the Gram matrix B B^T.
///
/// The Jacobi SVD is one-sided rather than Eigen's JacobiSVD: a JacobiSVD of a
/// non-square matrix compiles two QR preconditioners, most of the compile time
/// of a controller, and a two-sided SVD of a padded square is slower at run time.
#pragma once

#include <cmath>

#include <Eigen/Eigenvalues>

#include "inhand/core/types.hpp"
#include "inhand/math/eigen3x3.hpp"

namespace inhand {

/// One-sided Jacobi SVD of B (Rows x n), in place: plane rotations J of the
/// rows of @p m (B on entry) make them orthogonal, so that on return
/// m = J^T B with row i = sigma_i w_i^T, and @p u = J holds the left singular
/// vectors as columns (B = u diag(sigma) W^T). @p sigma: the row norms, in
/// row order (not sorted). Sweeps until every pair is orthogonal to machine
/// precision, at most 30 (converges in a handful for any input).
template <typename Scalar, int Rows, int MaxCols>
void hestenesSvd(BoundedColsMatrix<Scalar, Rows, MaxCols>& m, Eigen::Matrix<Scalar, Rows, Rows>& u,
                 Eigen::Matrix<Scalar, Rows, 1>& sigma) {
  using std::abs;
  using std::sqrt;
  const Scalar eps = Eigen::NumTraits<Scalar>::epsilon();
  u.setIdentity();
  for (int sweep = 0; sweep < 30; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < Rows - 1; ++p) {
      for (int q = p + 1; q < Rows; ++q) {
        const Scalar alpha = m.row(p).squaredNorm();
        const Scalar beta = m.row(q).squaredNorm();
        const Scalar gamma = m.row(p).dot(m.row(q));
        if (!(abs(gamma) > eps * sqrt(alpha) * sqrt(beta))) continue;  // orthogonal (or not finite)
        // The rotation that zeroes the pair's inner product (the smaller angle).
        const Scalar zeta = (beta - alpha) / (Scalar(2) * gamma);
        const Scalar az = abs(zeta);
        const Scalar root =
            az > Scalar(1) ? Scalar(az * sqrt(Scalar(1) + Scalar(1) / (az * az))) : Scalar(sqrt(Scalar(1) + az * az));
        const Scalar t = (zeta < Scalar(0) ? Scalar(-1) : Scalar(1)) / (az + root);
        const Scalar c = Scalar(1) / sqrt(Scalar(1) + t * t);
        const Scalar s = c * t;
        for (Eigen::Index j = 0; j < m.cols(); ++j) {
          const Scalar mp = m(p, j), mq = m(q, j);
          m(p, j) = c * mp - s * mq;
          m(q, j) = s * mp + c * mq;
        }
        for (int i = 0; i < Rows; ++i) {
          const Scalar up = u(i, p), uq = u(i, q);
          u(i, p) = c * up - s * uq;
          u(i, q) = s * up + c * uq;
        }
        rotated = true;
      }
    }
    if (!rotated) break;
  }
  for (int i = 0; i < Rows; ++i) sigma[i] = m.row(i).norm();
}

namespace detail {

/// singularValuesFromGram() given whether psdEigenvalues3() gave @p e.
template <typename Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, 1> singularValuesFromEigenvalues(const Eigen::Matrix<Scalar, Rows, Rows>& a,
                                                             Eigen::Matrix<Scalar, Rows, 1> e, bool done) {
  using std::sqrt;
  if (!done) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix<Scalar, Rows, Rows>> eig;
    if constexpr (Rows == 2 || Rows == 3) {
      eig.computeDirect(a, Eigen::EigenvaluesOnly);
    } else {
      eig.compute(a, Eigen::EigenvaluesOnly);
    }
    e = eig.eigenvalues();
  }
  Eigen::Matrix<Scalar, Rows, 1> s;
  for (int i = 0; i < Rows; ++i) {  // eigenvalues ascending -> singular values descending
    const Scalar v = e[Rows - 1 - i];
    s[i] = v > Scalar(0) ? Scalar(sqrt(v)) : Scalar(0);
  }
  return s;
}

}  // namespace detail

/// Singular values (descending, padded with zeros) of B from the eigenvalues
/// of A = B B^T (closed form for 2x2, psdEigenvalues3() for 3x3).
template <typename Scalar, int Rows>
Eigen::Matrix<Scalar, Rows, 1> singularValuesFromGram(const Eigen::Matrix<Scalar, Rows, Rows>& a) {
  Eigen::Matrix<Scalar, Rows, 1> e;
  bool done = false;
  if constexpr (Rows == 3) done = psdEigenvalues3<Scalar>(a, e);
  return detail::singularValuesFromEigenvalues<Scalar, Rows>(a, e, done);
}

/// singularValuesFromGram() of @p count 3x3 Gram matrices (at most 16) at
/// once (psdEigenvalues3Batch()): the same values as one by one.
template <typename Scalar>
void singularValuesFromGram3Batch(const Matrix3<Scalar>* const* a, int count, Vector3<Scalar>* sv) {
  Vector3<Scalar> e[16];
  bool done[16];
  const int n = count < 16 ? count : 16;
  psdEigenvalues3Batch<Scalar>(a, n, e, done);
  for (int i = 0; i < n; ++i) sv[i] = detail::singularValuesFromEigenvalues<Scalar, 3>(*a[i], e[i], done[i]);
  for (int i = n; i < count; ++i) sv[i] = singularValuesFromGram<Scalar, 3>(*a[i]);
}

}  // namespace inhand
