// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Unpivoted LDL^T solve of a small, fixed-size symmetric positive definite system.
#pragma once

#include <Eigen/Core>

#include "inhand/core/scalar.hpp"

namespace inhand {

/// Solves m x = b for a small symmetric positive definite @p m by an unpivoted
/// LDL^T factorisation (no square roots; the loops unroll for fixed sizes).
/// Only the lower triangle of @p m is read. Returns false, leaving @p x alone,
/// when a pivot is not positive; @p det is the product of the pivots, det(m)
/// (on failure: of the pivots before the first non-positive one).
template <typename Scalar, int N, typename DerivedM, typename DerivedB>
INHAND_ALWAYS_INLINE bool ldltSolve(const Eigen::MatrixBase<DerivedM>& m, const Eigen::MatrixBase<DerivedB>& b,
                                    Eigen::Matrix<Scalar, N, 1>& x, Scalar& det) {
  Eigen::Matrix<Scalar, N, N> l;  // strictly lower part used
  Eigen::Matrix<Scalar, N, 1> d, inv_d;
  det = Scalar(1);
  for (int j = 0; j < N; ++j) {
    Scalar dj = m(j, j);
    for (int k = 0; k < j; ++k) dj -= l(j, k) * l(j, k) * d[k];
    if (!(dj > Scalar(0))) return false;
    d[j] = dj;
    inv_d[j] = Scalar(1) / dj;
    det *= dj;
    for (int i = j + 1; i < N; ++i) {
      Scalar v = m(i, j);
      for (int k = 0; k < j; ++k) v -= l(i, k) * l(j, k) * d[k];
      l(i, j) = v * inv_d[j];
    }
  }
  Eigen::Matrix<Scalar, N, 1> y;
  for (int i = 0; i < N; ++i) {  // L y = b
    Scalar v = b[i];
    for (int k = 0; k < i; ++k) v -= l(i, k) * y[k];
    y[i] = v;
  }
  for (int i = N - 1; i >= 0; --i) {  // D L^T x = y
    Scalar v = y[i] * inv_d[i];
    for (int k = i + 1; k < N; ++k) v -= l(k, i) * x[k];
    x[i] = v;
  }
  return true;
}

}  // namespace inhand
