// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small box-constrained quadratic program, solved exactly by a primal
/// active-set method.
#pragma once

#include <Eigen/Cholesky>

#include "inhand/core/bounded_array.hpp"
#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// min 1/2 x^T H x + c^T x  s.t.  lo <= x <= hi  (H positive definite, n <= Max)
/// by a primal active-set method; exact, allocation-free, at most 4n iterations.
/// @p h (n x n), @p c, @p lo and @p hi (n each) may be any Eigen expressions of
/// the scalar type; @p x is resized to n.
template <typename Scalar, int Max, typename DerivedH, typename DerivedC, typename DerivedLo, typename DerivedHi>
void boxQp(const Eigen::MatrixBase<DerivedH>& h, const Eigen::MatrixBase<DerivedC>& c,
           const Eigen::MatrixBase<DerivedLo>& lo, const Eigen::MatrixBase<DerivedHi>& hi,
           BoundedVector<Scalar, Max>& x) {
  const Eigen::Index n = c.size();
  // state: 0 free, -1 at lower, +1 at upper
  Eigen::Matrix<int, Eigen::Dynamic, 1, 0, Max, 1> state = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, Max, 1>::Zero(n);
  x.resize(n);
  for (Eigen::Index i = 0; i < n; ++i) x[i] = clamp(Scalar(0), lo[i], hi[i]);  // a feasible start
  for (int iter = 0; iter < 4 * int(n) + 4; ++iter) {
    // Solve for the free variables with the bound ones fixed.
    BoundedMatrix<Scalar, Max, Max> hr = h;
    BoundedVector<Scalar, Max> rhs = -c;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[i] != 0) {
        const Scalar xi = state[i] < 0 ? lo[i] : hi[i];
        for (Eigen::Index r = 0; r < n; ++r)
          if (state[r] == 0) rhs[r] -= h(r, i) * xi;
        hr.row(i).setZero();
        hr.col(i).setZero();
        hr(i, i) = Scalar(1);
        rhs[i] = xi;
      }
    }
    const Eigen::LLT<BoundedMatrix<Scalar, Max, Max>> llt(hr);
    const BoundedVector<Scalar, Max> y = llt.solve(rhs);
    // Step from x toward y until the first free variable hits a bound.
    Scalar alpha = Scalar(1);
    Eigen::Index blocking = -1;
    int side = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[i] != 0) continue;
      if (y[i] < lo[i] && y[i] < x[i]) {
        const Scalar a = (lo[i] - x[i]) / (y[i] - x[i]);
        if (a < alpha) {
          alpha = a;
          blocking = i;
          side = -1;
        }
      } else if (y[i] > hi[i] && y[i] > x[i]) {
        const Scalar a = (hi[i] - x[i]) / (y[i] - x[i]);
        if (a < alpha) {
          alpha = a;
          blocking = i;
          side = +1;
        }
      }
    }
    x += alpha * (y - x);
    if (blocking >= 0) {
      state[blocking] = side;
      x[blocking] = side < 0 ? lo[blocking] : hi[blocking];
      continue;
    }
    // Optimal on this active set: release the bound variable whose multiplier has the wrong sign.
    const BoundedVector<Scalar, Max> g = h * x + c;
    Eigen::Index release = -1;
    Scalar worst = Scalar(0);
    for (Eigen::Index i = 0; i < n; ++i) {
      const Scalar m = state[i] < 0 ? -g[i] : (state[i] > 0 ? g[i] : Scalar(0));
      if (m > worst) {
        worst = m;
        release = i;
      }
    }
    if (release < 0) return;
    state[release] = 0;
  }
}

}  // namespace inhand
