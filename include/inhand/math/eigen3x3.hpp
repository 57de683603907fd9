// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Eigenvalues of a symmetric positive semi-definite 3x3 matrix without
/// trigonometry, and the coefficients of its characteristic polynomial.
#pragma once

#include <cmath>

#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// Sum of the principal 2x2 minors of a symmetric 3x3 matrix: the coefficient
/// c1 of its characteristic polynomial (the sum of the eigenvalue pair products).
template <typename Scalar>
Scalar principalMinorSum3(const Matrix3<Scalar>& a) {
  return a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1) + a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2) + a(1, 1) * a(2, 2) -
         a(1, 2) * a(1, 2);
}

namespace detail {

/// psdEigenvalues3()'s state between its Newton steps.
template <typename Scalar>
struct PsdEigen3 {
  Scalar c2, c1, c0;  ///< Coefficients of the characteristic polynomial.
  Scalar tol, bound;  ///< Convergence tolerance; upper bound of the smallest root.
  Scalar x;           ///< The iterate: the smallest root from below.
  int it = 0;         ///< Steps taken.
  int state = 0;      ///< 0 iterating, 1 converged, -1 refused (the caller uses the closed form).
};

/// The coefficients and Newton's first step from 0; @p ev is set (zero) when
/// the matrix is zero or not PSD (state 1 or -1 then).
template <typename Scalar>
INHAND_ALWAYS_INLINE void psdEigen3Start(const Matrix3<Scalar>& a, PsdEigen3<Scalar>& e, Vector3<Scalar>& ev) {
  e.c2 = a(0, 0) + a(1, 1) + a(2, 2);
  const Scalar m12 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  e.c1 = principalMinorSum3(a);
  e.c0 = a(0, 0) * m12 - a(0, 1) * (a(0, 1) * a(2, 2) - a(0, 2) * a(1, 2)) +
         a(0, 2) * (a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1));
  e.it = 0;
  if (!(e.c2 > Scalar(0))) {  // the zero matrix (or not PSD)
    ev.setZero();
    e.state = e.c2 == Scalar(0) ? 1 : -1;
    e.x = Scalar(0);
    return;
  }
  // Near rank 2 or lower the coefficients are dominated by rounding (c1 and c0
  // carry absolute errors ~eps c2^2 and ~eps c2^3): leave those to the closed form.
  const Scalar eps = Eigen::NumTraits<Scalar>::epsilon();
  if (!(e.c1 > Scalar(1000) * eps * e.c2 * e.c2) || !(e.c0 > Scalar(1000) * eps * e.c2 * e.c2 * e.c2)) {
    e.state = -1;
    return;
  }
  e.tol = Scalar(4) * eps * e.c2;
  e.bound = e.c2 / Scalar(3);  // the smallest root is <= c2 / 3
  // Newton's first step from 0 lands on c0 / c1 (a lower bound of the root).
  e.x = e.c0 / e.c1;
  e.it = 1;
  e.state = !(e.x <= e.bound) ? -1 : (e.x <= e.tol ? 1 : 0);
}

/// One more Newton step (state 0 only); at most 15 in all.
template <typename Scalar>
INHAND_ALWAYS_INLINE void psdEigen3Step(PsdEigen3<Scalar>& e) {
  const Scalar x = e.x;
  const Scalar p = ((x - e.c2) * x + e.c1) * x - e.c0;
  const Scalar dp = (Scalar(3) * x - Scalar(2) * e.c2) * x + e.c1;
  ++e.it;
  if (!(p < Scalar(0))) {  // at the root to rounding
    e.state = 1;
    return;
  }
  if (!(dp > Scalar(0))) {
    e.state = -1;
    return;
  }
  const Scalar dx = -p / dp;
  e.x = x + dx;
  if (!(e.x <= e.bound))
    e.state = -1;
  else if (dx <= e.tol)
    e.state = 1;
  else if (e.it >= 16)
    e.state = -1;  // not converged
}

/// The other two eigenvalues from the deflated quadratic (state 1, c2 > 0).
template <typename Scalar>
INHAND_ALWAYS_INLINE void psdEigen3Finish(const PsdEigen3<Scalar>& e, Vector3<Scalar>& ev) {
  using std::sqrt;
  const Scalar x = e.x;
  const Scalar s = e.c2 - x;      // sum of the other two
  const Scalar q = e.c1 - x * s;  // their product
  const Scalar disc = s * s - Scalar(4) * q;
  const Scalar hi = (s + (disc > Scalar(0) ? Scalar(sqrt(disc)) : Scalar(0))) / Scalar(2);
  const Scalar mid = hi > Scalar(0) && q > Scalar(0) ? Scalar(q / hi) : Scalar(0);
  ev = Vector3<Scalar>(x, mid < x ? x : mid, hi);
}

}  // namespace detail

/// Eigenvalues (ascending) of a symmetric positive semi-definite 3x3 matrix
/// without trigonometry: Newton's method on the characteristic polynomial
/// p(x) = x^3 - c2 x^2 + c1 x - c0 from x = 0, which lies left of every root and
/// so climbs monotonically to the smallest one (quadratically once it is
/// separated from the others), then the other two from the deflated quadratic.
/// Returns false when the answer would not be accurate — a spectrum of rank
/// two or less to rounding, or nearly equal eigenvalues (Newton slow) — and the
/// caller then uses Eigen's closed form. Accuracy otherwise: ~1e-14 of the
/// largest eigenvalue in double (measured on Shadow fingertip Jacobians).
template <typename Scalar>
bool psdEigenvalues3(const Matrix3<Scalar>& a, Vector3<Scalar>& ev) {
  detail::PsdEigen3<Scalar> e;
  detail::psdEigen3Start(a, e, ev);
  while (e.state == 0) detail::psdEigen3Step(e);
  if (e.state < 0) return false;
  if (e.c2 > Scalar(0)) detail::psdEigen3Finish(e, ev);
  return true;
}

/// psdEigenvalues3() of @p count matrices (at most 16) at once: their Newton
/// steps interleave, so that the matrices' chains of divisions overlap
/// instead of following each other. Each matrix gets the same operations as
/// alone, so the same eigenvalues. @p ok[i] is the i-th call's return value.
template <typename Scalar>
void psdEigenvalues3Batch(const Matrix3<Scalar>* const* a, int count, Vector3<Scalar>* ev, bool* ok) {
  detail::PsdEigen3<Scalar> e[16];
  const int n = count < 16 ? count : 16;
  for (int i = 0; i < n; ++i) detail::psdEigen3Start(*a[i], e[i], ev[i]);
  for (bool running = true; running;) {
    running = false;
    for (int i = 0; i < n; ++i) {
      if (e[i].state != 0) continue;
      detail::psdEigen3Step(e[i]);
      running = running || e[i].state == 0;
    }
  }
  for (int i = 0; i < n; ++i) {
    ok[i] = e[i].state > 0;
    if (ok[i] && e[i].c2 > Scalar(0)) detail::psdEigen3Finish(e[i], ev[i]);
  }
  for (int i = n; i < count; ++i) ok[i] = psdEigenvalues3(*a[i], ev[i]);
}

}  // namespace inhand
