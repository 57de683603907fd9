// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Contact frames attached online to the distal links at measured contact
/// points, and their Jacobians (per finger and for the whole hand).
#pragma once

#include <cmath>

#include "inhand/core/status.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// Smallest accepted norm of a contact normal before normalisation (1e-6).
template <typename Scalar>
Scalar minNormalNorm() {
  return Scalar(1e-6);
}

namespace detail {

/// Rotation whose third column is the unit vector @p z and whose first column
/// is as close as possible to @p hint_x.
template <typename Scalar>
Matrix3<Scalar> frameFromNormal(const Vector3<Scalar>& z, const Vector3<Scalar>& hint_x,
                                const Vector3<Scalar>& hint_y) {
  using std::abs;
  const Vector3<Scalar>& hint = abs(hint_x.dot(z)) < Scalar(0.9) ? hint_x : hint_y;
  Vector3<Scalar> x = hint - hint.dot(z) * z;
  x.normalize();
  Matrix3<Scalar> r;
  r.col(0) = x;
  r.col(1) = z.cross(x);
  r.col(2) = z;
  return r;
}

}  // namespace detail

/// Detaches the contact of finger @p finger (it becomes inactive; its Jacobians
/// are zeroed by the next computeContactJacobians()).
template <typename Scalar, int Fingers, int MaxJoints>
void clearContact(HandData<Scalar, Fingers, MaxJoints>& data, int finger) {
  if (finger < 0 || finger >= static_cast<int>(data.finger.size())) return;
  auto& fd = data.finger[static_cast<std::size_t>(finger)];
  fd.in_contact = false;
  fd.normal_valid = false;
  fd.contact_normal.setZero();
}

/// Attaches a contact frame to the distal link of finger @p finger at the
/// measured contact point @p point (in R [m]), with the contact normal
/// @p normal (in R, pointing from the fingertip into the object; normalised
/// here). Call after forwardKinematics(): the point is fixed to the distal link
/// as it is now and then moves with it.
///
/// @return kOk; kInvalidNormal when the normal is non-finite or shorter than
///         minNormalNorm() (the contact is attached without a normal);
///         kNonFiniteInput when the point is not finite and kInvalidIndex for a
///         bad finger index (the contact is then detached / nothing changes).
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] Status setContact(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                HandData<Scalar, Fingers, MaxJoints>& data, int finger, const Vector3<Scalar>& point,
                                const Vector3<Scalar>& normal) {
  if (finger < 0 || finger >= model.numFingers()) return Status::kInvalidIndex;
  auto& fd = data.finger[static_cast<std::size_t>(finger)];
  if (!allFinite(point)) {
    clearContact(data, finger);
    return Status::kNonFiniteInput;
  }
  const Pose<Scalar>& distal = fd.link.back();
  const Scalar norm = normal.norm();
  const bool normal_ok = allFinite(normal) && isFinite(norm) && norm >= minNormalNorm<Scalar>();
  fd.in_contact = true;
  fd.normal_valid = normal_ok;
  fd.contact_local.translation = distal.actInverse(point);
  if (normal_ok) {
    const Vector3<Scalar> n_local = distal.rotation.transpose() * (normal / norm);
    fd.contact_local.rotation =
        detail::frameFromNormal<Scalar>(n_local, Vector3<Scalar>::UnitX(), Vector3<Scalar>::UnitY());
  } else {
    fd.contact_local.rotation.setIdentity();
  }
  fd.contact_frame = distal * fd.contact_local;
  fd.contact_point = fd.contact_frame.translation;
  if (normal_ok) {
    fd.contact_normal = fd.contact_frame.rotation.col(2);
  } else {
    fd.contact_normal.setZero();
  }
  return normal_ok ? Status::kOk : Status::kInvalidNormal;
}

/// Attaches a contact without a normal (see the overload with a normal).
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] Status setContact(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                HandData<Scalar, Fingers, MaxJoints>& data, int finger, const Vector3<Scalar>& point) {
  const Vector3<Scalar> no_normal = Vector3<Scalar>::Zero();
  const Status s = setContact(model, data, finger, point, no_normal);
  return s == Status::kInvalidNormal ? Status::kOk : s;
}

/// Translational Jacobian (3 x n_i) of a point fixed to the distal link of
/// finger @p finger, located at @p point in R now: column j = axis_j x (point -
/// o_j), with o_j the origin of joint j. Needs forwardKinematics() first.
/// @p jacobian must already have 3 rows and n_i columns.
template <typename Scalar, int Fingers, int MaxJoints, typename Derived>
void pointJacobian(const HandModel<Scalar, Fingers, MaxJoints>& model, const HandData<Scalar, Fingers, MaxJoints>& data,
                   int finger, const Vector3<Scalar>& point, const Eigen::MatrixBase<Derived>& jacobian) {
  auto& jac = jacobian.const_cast_derived();
  const auto& fd = data.finger[static_cast<std::size_t>(finger)];
  const int n = model.fingers[static_cast<std::size_t>(finger)].numJoints();
  for (int j = 0; j < n; ++j) {
    const auto ju = static_cast<std::size_t>(j);
    jac.col(j) = fd.axis[ju].cross(point - fd.link[ju].translation);
  }
}

/// Fills the contact Jacobians of every finger (3 x n_i `jacobian`, 6 x n_i
/// `frame_jacobian`, 3 x n_mount `mount_jacobian`). Fingers without contact are
/// inactive: their Jacobians are set to zero. Needs forwardKinematics() first.
/// Never allocates for compile-time sizes.
/// @return kOk, or kInactive when no finger is in contact.
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] Status computeContactJacobians(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                             HandData<Scalar, Fingers, MaxJoints>& data) {
  bool any = false;
  for (int f = 0; f < model.numFingers(); ++f) {
    auto& fd = data.finger[static_cast<std::size_t>(f)];
    if (!fd.in_contact) {
      fd.jacobian.setZero();
      fd.frame_jacobian.setZero();
      fd.mount_jacobian.setZero();
      continue;
    }
    any = true;
    const Vector3<Scalar>& c = fd.contact_point;
    pointJacobian(model, data, f, c, fd.jacobian);
    const int n = fd.jacobian.cols();
    fd.frame_jacobian.topRows(3) = fd.jacobian;
    for (int j = 0; j < n; ++j) fd.frame_jacobian.col(j).template tail<3>() = fd.axis[static_cast<std::size_t>(j)];
    for (std::size_t k = 0; k < data.mount_link.size(); ++k)
      fd.mount_jacobian.col(static_cast<Eigen::Index>(k)) =
          data.mount_axis[k].cross(c - data.mount_link[k].translation);
  }
  return any ? Status::kOk : Status::kInactive;
}

/// Assembles the hand Jacobian `data.hand_jacobian` ((3 F) x nq) from the
/// per-finger contact Jacobians: block diagonal over the finger joints, plus
/// the shared mount columns; the rows of fingers without contact are zero.
/// Needs computeContactJacobians() first.
template <typename Scalar, int Fingers, int MaxJoints>
void computeHandJacobian(const HandModel<Scalar, Fingers, MaxJoints>& model,
                         HandData<Scalar, Fingers, MaxJoints>& data) {
  auto& h = data.hand_jacobian;
  h.setZero();
  const int nm = model.numMountJoints();
  int col = nm;
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& fd = data.finger[static_cast<std::size_t>(f)];
    const int n = model.fingers[static_cast<std::size_t>(f)].numJoints();
    if (fd.in_contact) {
      h.block(3 * f, col, 3, n) = fd.jacobian;
      if (nm > 0) h.block(3 * f, 0, 3, nm) = fd.mount_jacobian;
    }
    col += n;
  }
}

}  // namespace inhand
