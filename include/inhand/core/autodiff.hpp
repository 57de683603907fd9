// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Support for Eigen::AutoDiffScalar as an inhand scalar (Eigen's unsupported
/// AutoDiff module; still Eigen only). Include it where you instantiate inhand
/// templates with an autodiff scalar.
#pragma once

#include <Eigen/Core>
#include <unsupported/Eigen/AutoDiff>

#include "inhand/core/scalar.hpp"

namespace inhand {

/// Plain value of an autodiff scalar (recursively for nested autodiff).
template <typename DerType>
struct ScalarTraits<Eigen::AutoDiffScalar<DerType>> {
  /// The underlying floating-point value.
  static auto value(const Eigen::AutoDiffScalar<DerType>& x) {
    using Inner = typename Eigen::AutoDiffScalar<DerType>::Real;
    return ScalarTraits<Inner>::value(x.value());
  }
};

}  // namespace inhand
