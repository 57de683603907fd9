// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Scalar helpers that work for float, double and automatic-differentiation
/// scalars alike (see inhand/core/autodiff.hpp for Eigen::AutoDiffScalar).
#pragma once

#include <cmath>

#include <Eigen/Core>

/// Asks the compiler to inline a small hot function into each caller (GCC,
/// Clang); plain `inline` elsewhere.
#if defined(__GNUC__)
#define INHAND_ALWAYS_INLINE inline __attribute__((always_inline))
#else
#define INHAND_ALWAYS_INLINE inline
#endif

namespace inhand {

/// Customisation point: the plain floating-point value of a scalar. The primary
/// template covers arithmetic types; inhand/core/autodiff.hpp specialises it for
/// Eigen::AutoDiffScalar.
template <typename Scalar>
struct ScalarTraits {
  /// The underlying floating-point value.
  static Scalar value(const Scalar& x) { return x; }
};

/// Plain value of @p x (drops derivatives of an autodiff scalar).
template <typename Scalar>
auto scalarValue(const Scalar& x) {
  return ScalarTraits<Scalar>::value(x);
}

/// True when @p x is neither NaN nor infinite.
template <typename Scalar>
bool isFinite(const Scalar& x) {
  using std::isfinite;
  return isfinite(scalarValue(x));
}

/// True when every coefficient of @p m is finite.
template <typename Derived>
bool allFinite(const Eigen::MatrixBase<Derived>& m) {
  for (Eigen::Index j = 0; j < m.cols(); ++j)
    for (Eigen::Index i = 0; i < m.rows(); ++i)
      if (!isFinite(m.coeff(i, j))) return false;
  return true;
}

/// Clamps @p x into [lo, hi] (assumes lo <= hi).
template <typename Scalar>
Scalar clamp(const Scalar& x, const Scalar& lo, const Scalar& hi) {
  return x < lo ? lo : (hi < x ? hi : x);
}

}  // namespace inhand
