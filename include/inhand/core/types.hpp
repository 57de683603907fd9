// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Scalar-generic Eigen aliases and the compile-time/run-time size helpers used
/// by every inhand template.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>  // cross()

namespace inhand {

/// Marks a size as known only at run time (the same value as Eigen::Dynamic).
inline constexpr int Dynamic = Eigen::Dynamic;

/// 3-vector [m], [m/s], [N] or a unit direction, depending on use.
template <typename Scalar>
using Vector3 = Eigen::Matrix<Scalar, 3, 1>;
/// 6-vector, e.g. a twist ordered (linear; angular).
template <typename Scalar>
using Vector6 = Eigen::Matrix<Scalar, 6, 1>;
/// 3x3 matrix, typically a rotation.
template <typename Scalar>
using Matrix3 = Eigen::Matrix<Scalar, 3, 3>;

/// Column vector with a run-time size of at most @p MaxSize entries, stored
/// inline (no heap) when @p MaxSize is a compile-time number, heap-backed when it
/// is inhand::Dynamic.
template <typename Scalar, int MaxSize>
using BoundedVector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1, Eigen::ColMajor, MaxSize, 1>;

/// Matrix with a fixed number of rows and a run-time number of columns (at most
/// @p MaxCols), stored inline when @p MaxCols is a compile-time number.
template <typename Scalar, int Rows, int MaxCols>
using BoundedColsMatrix = Eigen::Matrix<Scalar, Rows, Eigen::Dynamic, Eigen::ColMajor, Rows, MaxCols>;

/// Matrix with run-time rows and columns, bounded by @p MaxRows x @p MaxCols.
template <typename Scalar, int MaxRows, int MaxCols>
using BoundedMatrix = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, MaxRows, MaxCols>;

namespace detail {

/// a * b, or Dynamic when either is Dynamic.
constexpr int timesOrDynamic(int a, int b) { return (a == Dynamic || b == Dynamic) ? Dynamic : a * b; }
/// a + b, or Dynamic when either is Dynamic.
constexpr int plusOrDynamic(int a, int b) { return (a == Dynamic || b == Dynamic) ? Dynamic : a + b; }

}  // namespace detail
}  // namespace inhand
