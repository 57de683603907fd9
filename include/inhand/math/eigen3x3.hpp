// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Eigenvalues of a symmetric positive semi-definite 3x3 matrix without
/// trigonometry, and the coefficients of its characteristic polynomial.
#pragma once

#include <cmath>

#include "inhand/core/types.hpp"

namespace inhand {

/// Sum of the principal 2x2 minors of a symmetric 3x3 matrix: the coefficient
/// c1 of its characteristic polynomial (the sum of the eigenvalue pair products).
template <typename Scalar>
Scalar principalMinorSum3(const Matrix3<Scalar>& a) {
  return a(0, 0) * a(1, 1) - a(0, 1) * a(0, 1) + a(0, 0) * a(2, 2) - a(0, 2) * a(0, 2) + a(1, 1) * a(2, 2) -
         a(1, 2) * a(1, 2);
}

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
  using std::sqrt;
  const Scalar c2 = a(0, 0) + a(1, 1) + a(2, 2);
  const Scalar m12 = a(1, 1) * a(2, 2) - a(1, 2) * a(1, 2);
  const Scalar c1 = principalMinorSum3(a);
  const Scalar c0 = a(0, 0) * m12 - a(0, 1) * (a(0, 1) * a(2, 2) - a(0, 2) * a(1, 2)) +
                    a(0, 2) * (a(0, 1) * a(1, 2) - a(0, 2) * a(1, 1));
  if (!(c2 > Scalar(0))) {  // the zero matrix (or not PSD)
    ev.setZero();
    return c2 == Scalar(0);
  }
  // Near rank 2 or lower the coefficients are dominated by rounding (c1 and c0
  // carry absolute errors ~eps c2^2 and ~eps c2^3): leave those to the closed form.
  const Scalar eps = Eigen::NumTraits<Scalar>::epsilon();
  if (!(c1 > Scalar(1000) * eps * c2 * c2) || !(c0 > Scalar(1000) * eps * c2 * c2 * c2)) return false;
  const Scalar tol = Scalar(4) * eps * c2, bound = c2 / Scalar(3);  // the smallest root is <= c2 / 3
  Scalar x = Scalar(0);
  bool converged = false;
  for (int it = 0; it < 16 && !converged; ++it) {
    const Scalar p = ((x - c2) * x + c1) * x - c0;
    const Scalar dp = (Scalar(3) * x - Scalar(2) * c2) * x + c1;
    if (!(p < Scalar(0))) {  // at the root to rounding
      converged = true;
      break;
    }
    if (!(dp > Scalar(0))) return false;
    const Scalar dx = -p / dp;
    x += dx;
    if (!(x <= bound)) return false;
    converged = dx <= tol;
  }
  if (!converged) return false;
  const Scalar s = c2 - x;      // sum of the other two
  const Scalar q = c1 - x * s;  // their product
  const Scalar disc = s * s - Scalar(4) * q;
  const Scalar hi = (s + (disc > Scalar(0) ? Scalar(sqrt(disc)) : Scalar(0))) / Scalar(2);
  const Scalar mid = hi > Scalar(0) && q > Scalar(0) ? Scalar(q / hi) : Scalar(0);
  ev = Vector3<Scalar>(x, mid < x ? x : mid, hi);
  return true;
}

}  // namespace inhand
