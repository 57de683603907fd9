// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Rigid transforms (rotation matrix + translation) and rotation helpers,
/// scalar-generic.
#pragma once

#include <cmath>

#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// Skew-symmetric matrix [v]x such that [v]x w = v x w.
template <typename Scalar>
Matrix3<Scalar> skew(const Vector3<Scalar>& v) {
  Matrix3<Scalar> m;
  m << Scalar(0), -v.z(), v.y(), v.z(), Scalar(0), -v.x(), -v.y(), v.x(), Scalar(0);
  return m;
}

/// Rotation by @p angle [rad] about the unit @p axis (Rodrigues' formula).
template <typename Scalar>
Matrix3<Scalar> rotationAboutAxis(const Vector3<Scalar>& axis, const Scalar& angle) {
  using std::cos;
  using std::sin;
  const Scalar s = sin(angle);
  const Scalar c = cos(angle);
  const Scalar t = Scalar(1) - c;
  const Scalar x = axis.x(), y = axis.y(), z = axis.z();
  Matrix3<Scalar> r;
  r << t * x * x + c, t * x * y - s * z, t * x * z + s * y,  //
      t * x * y + s * z, t * y * y + c, t * y * z - s * x,   //
      t * x * z - s * y, t * y * z + s * x, t * z * z + c;
  return r;
}

/// Rotation matrix of the quaternion (w, x, y, z); the quaternion need not be
/// normalised (it is normalised here, as MJCF does).
template <typename Scalar>
Matrix3<Scalar> rotationFromQuaternion(const Scalar& w, const Scalar& x, const Scalar& y, const Scalar& z) {
  using std::sqrt;
  const Scalar n = sqrt(w * w + x * x + y * y + z * z);
  const Scalar qw = w / n, qx = x / n, qy = y / n, qz = z / n;
  Matrix3<Scalar> r;
  r << Scalar(1) - Scalar(2) * (qy * qy + qz * qz), Scalar(2) * (qx * qy - qz * qw),
      Scalar(2) * (qx * qz + qy * qw),  //
      Scalar(2) * (qx * qy + qz * qw), Scalar(1) - Scalar(2) * (qx * qx + qz * qz),
      Scalar(2) * (qy * qz - qx * qw),  //
      Scalar(2) * (qx * qz - qy * qw), Scalar(2) * (qy * qz + qx * qw), Scalar(1) - Scalar(2) * (qx * qx + qy * qy);
  return r;
}

/// A rigid transform x -> R x + p. Used as "pose of frame B in frame A": R maps
/// B coordinates to A coordinates, p is B's origin in A [m].
template <typename Scalar>
struct Pose {
  Matrix3<Scalar> rotation = Matrix3<Scalar>::Identity();  ///< Orientation (orthonormal).
  Vector3<Scalar> translation = Vector3<Scalar>::Zero();   ///< Origin [m].

  /// The identity transform.
  static Pose Identity() { return Pose(); }

  /// Composition: (this * other)(x) = this(other(x)).
  Pose operator*(const Pose& other) const {
    Pose out;
    out.rotation.noalias() = rotation * other.rotation;
    out.translation.noalias() = rotation * other.translation;
    out.translation += translation;
    return out;
  }
  /// Applies the transform to a point.
  Vector3<Scalar> act(const Vector3<Scalar>& x) const { return rotation * x + translation; }
  /// Applies the inverse transform to a point.
  Vector3<Scalar> actInverse(const Vector3<Scalar>& x) const { return rotation.transpose() * (x - translation); }
  /// The inverse transform.
  Pose inverse() const {
    Pose out;
    out.rotation = rotation.transpose();
    out.translation.noalias() = -(out.rotation * translation);
    return out;
  }
  /// The same pose in another scalar type.
  template <typename NewScalar>
  Pose<NewScalar> cast() const {
    Pose<NewScalar> out;
    out.rotation = rotation.template cast<NewScalar>();
    out.translation = translation.template cast<NewScalar>();
    return out;
  }
};

/// Builds a pose from a translation and a (w, x, y, z) quaternion (normalised here).
template <typename Scalar>
Pose<Scalar> poseFromQuaternion(const Vector3<Scalar>& translation, const Scalar& w, const Scalar& x, const Scalar& y,
                                const Scalar& z) {
  Pose<Scalar> out;
  out.rotation = rotationFromQuaternion(w, x, y, z);
  out.translation = translation;
  return out;
}

}  // namespace inhand
