// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Exponential and logarithm of rotations (rotation vectors = axis * angle),
/// with the small-angle and near-pi branches done carefully.
#pragma once

#include <cmath>

#include "inhand/core/pose.hpp"

namespace inhand {

/// Rotation matrix of the rotation vector @p w (axis * angle [rad]).
template <typename Scalar>
Matrix3<Scalar> expSO3(const Vector3<Scalar>& w) {
  using std::cos;
  using std::sin;
  using std::sqrt;
  const Scalar t2 = w.squaredNorm();
  Scalar a, b;  // R = I + a [w]x + b [w]x^2
  if (t2 < Scalar(1e-8)) {
    a = Scalar(1) - t2 / Scalar(6);
    b = Scalar(0.5) - t2 / Scalar(24);
  } else {
    const Scalar t = sqrt(t2);
    a = sin(t) / t;
    b = (Scalar(1) - cos(t)) / t2;
  }
  const Matrix3<Scalar> k = skew(w);
  return Matrix3<Scalar>::Identity() + a * k + b * (k * k);
}

/// Rotation vector (axis * angle, angle in [0, pi]) of the rotation matrix
/// @p r. Exact near 0 (series) and near pi (axis from the symmetric part).
template <typename Scalar>
Vector3<Scalar> logSO3(const Matrix3<Scalar>& r) {
  using std::acos;
  using std::atan2;
  using std::sqrt;
  const Vector3<Scalar> v(r(2, 1) - r(1, 2), r(0, 2) - r(2, 0), r(1, 0) - r(0, 1));              // 2 sin(t) axis
  const Scalar s = Scalar(0.5) * v.norm();                                                       // sin(t)
  const Scalar c = clamp(Scalar(Scalar(0.5) * (r.trace() - Scalar(1))), Scalar(-1), Scalar(1));  // cos(t)
  const Scalar t = atan2(s, c);
  if (c > Scalar(0)) {
    // t < pi/2: t / sin(t) is well conditioned; series for tiny angles.
    const Scalar f = s < Scalar(1e-6) ? Scalar(Scalar(0.5) + t * t / Scalar(12)) : Scalar(Scalar(0.5) * t / s);
    return f * v;
  }
  // t >= pi/2: take the axis from R + R^T = 2 cos(t) I + 2 (1 - cos(t)) a a^T.
  const Scalar one_minus_c = Scalar(1) - c;
  Vector3<Scalar> a;
  int k = 0;
  for (int i = 1; i < 3; ++i)
    if (r(i, i) > r(k, k)) k = i;
  a[k] = sqrt(clamp(Scalar((r(k, k) - c) / one_minus_c), Scalar(0), Scalar(1)));
  for (int i = 0; i < 3; ++i)
    if (i != k) a[i] = Scalar(0.5) * (r(i, k) + r(k, i)) / (one_minus_c * a[k]);
  // Sign from the antisymmetric part (v = 2 sin(t) a); at exactly pi either sign is right.
  if (a.dot(v) < Scalar(0)) a = -a;
  return t * a.normalized();
}

/// The default tolerance of isRotation() on |R^T R - I| (max coefficient):
/// max(1e-5, 1000 eps) of the scalar type. In double that is 1e-5: a matrix
/// scaled by 1 + 1e-4 (2e-4 off) is rejected, a rotation rounded through float
/// (~1e-7 off) passes. In float it is ~1.2e-4, well above the rounding of a
/// chain of float rotation products.
template <typename Scalar>
Scalar rotationTolerance() {
  const Scalar floor = Scalar(1e-5);
  const Scalar rounding = Scalar(1000) * Scalar(Eigen::NumTraits<Scalar>::epsilon());
  return rounding > floor ? rounding : floor;
}

/// True when @p r is a finite rotation: |R^T R - I| <= tol (max coefficient)
/// and det(R) > 0.
template <typename Scalar>
bool isRotation(const Matrix3<Scalar>& r, const Scalar& tol = rotationTolerance<Scalar>()) {
  if (!allFinite(r)) return false;
  const Matrix3<Scalar> e = r.transpose() * r - Matrix3<Scalar>::Identity();
  return e.cwiseAbs().maxCoeff() <= tol && r.determinant() > Scalar(0);
}

}  // namespace inhand
