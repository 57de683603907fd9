// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A small box-constrained quadratic program, solved exactly by a primal
/// active-set method.
#pragma once

#include <cmath>

#include "inhand/core/bounded_array.hpp"
#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

namespace detail {

/// Solves the system of the rows and columns @p idx[0..m) of @p h: @p rhs in,
/// the solution out, by a Cholesky factorisation into the lower triangle of
/// @p l (plain loops over m <= Max, no blocking). @return false when a pivot
/// is not positive (@p rhs is then unspecified).
template <typename Scalar, int Max, typename DerivedH>
bool reducedCholeskySolve(const Eigen::MatrixBase<DerivedH>& h, const Eigen::Index* idx, Eigen::Index m,
                          BoundedMatrix<Scalar, Max, Max>& l, BoundedVector<Scalar, Max>& rhs) {
  using std::sqrt;
  for (Eigen::Index j = 0; j < m; ++j) {
    Scalar d = h(idx[j], idx[j]);
    for (Eigen::Index k = 0; k < j; ++k) d -= l(j, k) * l(j, k);
    if (!(d > Scalar(0))) return false;
    const Scalar ljj = sqrt(d), inv = Scalar(1) / ljj;
    l(j, j) = ljj;
    for (Eigen::Index i = j + 1; i < m; ++i) {
      Scalar v = h(idx[i], idx[j]);
      for (Eigen::Index k = 0; k < j; ++k) v -= l(i, k) * l(j, k);
      l(i, j) = v * inv;
    }
  }
  for (Eigen::Index i = 0; i < m; ++i) {  // L z = rhs
    Scalar v = rhs[i];
    for (Eigen::Index k = 0; k < i; ++k) v -= l(i, k) * rhs[k];
    rhs[i] = v / l(i, i);
  }
  for (Eigen::Index i = m - 1; i >= 0; --i) {  // L^T y = z
    Scalar v = rhs[i];
    for (Eigen::Index k = i + 1; k < m; ++k) v -= l(k, i) * rhs[k];
    rhs[i] = v / l(i, i);
  }
  return true;
}

}  // namespace detail

/// Per variable of a box QP: -1 held at its lower bound, +1 held at its upper
/// bound, 0 free (boxQp()'s warm start and its answer's active set).
template <int Max>
using BoxQpActiveSet = Eigen::Matrix<int, Eigen::Dynamic, 1, 0, Max, 1>;

/// min 1/2 x^T H x + c^T x  s.t.  lo <= x <= hi  (H positive definite, n <= Max)
/// by a primal active-set method; exact, allocation-free, at most 4n + 4
/// iterations, each a Cholesky solve of the free variables' system. Only the
/// lower triangle of @p h is read by the solves. @p h (n x n), @p c, @p lo and
/// @p hi (n each) may be any Eigen expressions of the scalar type; @p x is
/// resized to n. A non-positive pivot (H not positive definite) stops the
/// iteration at the last feasible point.
///
/// @p state is the warm start: in, the active set to start from (e.g. the
/// answer's of a similar problem solved before: a problem whose solution has
/// that active set takes one solve); a size other than n or an entry other
/// than -1, 0, +1 starts with every variable free. Out, the active set of the
/// answer. The answer is the solve of its active set's system, whichever set
/// the iteration started from.
/// @return the number of solves the iteration took (0 when the first failed).
template <typename Scalar, int Max, typename DerivedH, typename DerivedC, typename DerivedLo, typename DerivedHi>
int boxQp(const Eigen::MatrixBase<DerivedH>& h, const Eigen::MatrixBase<DerivedC>& c,
          const Eigen::MatrixBase<DerivedLo>& lo, const Eigen::MatrixBase<DerivedHi>& hi, BoundedVector<Scalar, Max>& x,
          BoxQpActiveSet<Max>& state) {
  const Eigen::Index n = c.size();
  bool warm = state.size() == n;
  for (Eigen::Index i = 0; warm && i < n; ++i) warm = state[i] >= -1 && state[i] <= 1;
  if (!warm) state.setZero(n);
  Eigen::Matrix<Eigen::Index, Eigen::Dynamic, 1, 0, Max, 1> free_idx(n);
  BoundedMatrix<Scalar, Max, Max> l(n, n);
  BoundedVector<Scalar, Max> rhs(n), y(n);
  x.resize(n);
  for (Eigen::Index i = 0; i < n; ++i)  // a feasible start: held variables on their bounds
    x[i] = state[i] < 0 ? Scalar(lo[i]) : state[i] > 0 ? Scalar(hi[i]) : clamp(Scalar(0), lo[i], hi[i]);
  int solves = 0;
  for (int iter = 0; iter < 4 * int(n) + 4; ++iter) {
    // Solve for the free variables with the bound ones fixed.
    Eigen::Index m = 0;
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[i] != 0) {
        y[i] = state[i] < 0 ? lo[i] : hi[i];
      } else {
        free_idx[m++] = i;
      }
    }
    for (Eigen::Index r = 0; r < m; ++r) {
      const Eigen::Index fr = free_idx[r];
      Scalar v = -c[fr];
      for (Eigen::Index i = 0; i < n; ++i)
        if (state[i] != 0) v -= h(fr, i) * y[i];
      rhs[r] = v;
    }
    if (!detail::reducedCholeskySolve<Scalar, Max>(h, free_idx.data(), m, l, rhs)) return solves;
    ++solves;
    for (Eigen::Index r = 0; r < m; ++r) y[free_idx[r]] = rhs[r];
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
    if (blocking >= 0) {
      for (Eigen::Index i = 0; i < n; ++i) x[i] += alpha * (y[i] - x[i]);
      state[blocking] = side;
      x[blocking] = side < 0 ? lo[blocking] : hi[blocking];
      continue;
    }
    x = y;  // the full step: the active set's solution itself
    // Optimal on this active set: release the bound variable whose multiplier has the wrong sign.
    Eigen::Index release = -1;
    Scalar worst = Scalar(0);
    for (Eigen::Index i = 0; i < n; ++i) {
      if (state[i] == 0) continue;
      Scalar g = c[i];
      for (Eigen::Index k = 0; k < n; ++k) g += h(i, k) * x[k];
      const Scalar mult = state[i] < 0 ? -g : g;
      if (mult > worst) {
        worst = mult;
        release = i;
      }
    }
    if (release < 0) return solves;
    state[release] = 0;
  }
  return solves;
}

/// boxQp() from a cold start (every variable free). @return the number of solves.
template <typename Scalar, int Max, typename DerivedH, typename DerivedC, typename DerivedLo, typename DerivedHi>
int boxQp(const Eigen::MatrixBase<DerivedH>& h, const Eigen::MatrixBase<DerivedC>& c,
          const Eigen::MatrixBase<DerivedLo>& lo, const Eigen::MatrixBase<DerivedHi>& hi,
          BoundedVector<Scalar, Max>& x) {
  BoxQpActiveSet<Max> state;
  return boxQp<Scalar, Max>(h, c, lo, hi, x, state);
}

}  // namespace inhand
