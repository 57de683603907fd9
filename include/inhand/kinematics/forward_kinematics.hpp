// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Forward kinematics of every link frame of a hand.
#pragma once

#include "inhand/core/status.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {
namespace detail {

/// Pose of a joint's child link given its parent link pose and angle; also
/// returns the joint axis in the reference frame. Fast paths (same result):
/// an identity origin rotation skips a 3x3 product, and an axis along +-x, y
/// or z turns Rot(axis, q) into a rotation of two columns.
template <typename Scalar>
void jointStep(const Pose<Scalar>& parent, const RevoluteJoint<Scalar>& joint, const Scalar& q, Pose<Scalar>& child,
               Vector3<Scalar>& axis_out) {
  using std::abs;
  using std::cos;
  using std::sin;
  const Matrix3<Scalar>& ro = joint.origin.rotation;
  child.translation.noalias() = parent.rotation * joint.origin.translation;
  child.translation += parent.translation;
  Matrix3<Scalar> r0;  // child frame at q = 0
  // A rotation with a unit diagonal is the identity (its columns are unit vectors).
  if (ro(0, 0) == Scalar(1) && ro(1, 1) == Scalar(1) && ro(2, 2) == Scalar(1)) {
    r0 = parent.rotation;
  } else {
    r0.noalias() = parent.rotation * ro;
  }
  const Vector3<Scalar>& a = joint.axis;
  int k = -1;  // index of the coordinate axis the joint axis lies on, if any
  if (a.y() == Scalar(0) && a.z() == Scalar(0))
    k = 0;
  else if (a.x() == Scalar(0) && a.z() == Scalar(0))
    k = 1;
  else if (a.x() == Scalar(0) && a.y() == Scalar(0))
    k = 2;
  if (k >= 0 && abs(a[k]) == Scalar(1)) {
    // Rot(+-e_k, q): e_i -> c e_i + s e_j, e_j -> c e_j - s e_i, (k, i, j) cyclic.
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    const Scalar c = cos(q);
    const Scalar s = a[k] > Scalar(0) ? Scalar(sin(q)) : Scalar(-sin(q));
    child.rotation.col(k) = r0.col(k);
    child.rotation.col(i) = c * r0.col(i) + s * r0.col(j);
    child.rotation.col(j) = c * r0.col(j) - s * r0.col(i);
    axis_out = a[k] > Scalar(0) ? Vector3<Scalar>(r0.col(k)) : Vector3<Scalar>(-r0.col(k));
  } else {
    child.rotation.noalias() = r0 * rotationAboutAxis(a, q);
    axis_out.noalias() = r0 * a;
  }
}

}  // namespace detail

/// Forward kinematics: fills every link pose, joint axis and tip frame of
/// @p data for the joint vector @p q (model order, [rad]), and moves the
/// attached contact frames with their distal links.
///
/// Joints outside their limits are evaluated as given (kinematics are defined
/// everywhere). Never allocates for compile-time sizes.
/// @return kOk; kSizeMismatch when q.size() != model.nq(); kNonFiniteInput when
///         q holds NaN or Inf. On failure @p data is left unchanged.
template <typename Scalar, int Fingers, int MaxJoints, typename Derived>
[[nodiscard]] Status forwardKinematics(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                       HandData<Scalar, Fingers, MaxJoints>& data,
                                       const Eigen::MatrixBase<Derived>& q) {
  static_assert(std::is_same<typename Derived::Scalar, Scalar>::value,
                "forwardKinematics: q must have the model's scalar type");
  if (q.size() != model.nq()) return Status::kSizeMismatch;
  if (!allFinite(q)) return Status::kNonFiniteInput;

  Eigen::Index i = 0;
  Pose<Scalar> parent;  // the root frame
  for (std::size_t j = 0; j < model.mount.size(); ++j, ++i) {
    detail::jointStep(parent, model.mount[j], Scalar(q[i]), data.mount_link[j], data.mount_axis[j]);
    parent = data.mount_link[j];
  }
  data.palm = parent;

  for (std::size_t f = 0; f < model.fingers.size(); ++f) {
    const auto& chain = model.fingers[f];
    auto& fd = data.finger[f];
    const Pose<Scalar>* prev = &data.palm;
    for (std::size_t j = 0; j < chain.joints.size(); ++j, ++i) {
      detail::jointStep(*prev, chain.joints[j], Scalar(q[i]), fd.link[j], fd.axis[j]);
      prev = &fd.link[j];
    }
    fd.tip = *prev * chain.tip;
    if (fd.in_contact) {
      fd.contact_frame = *prev * fd.contact_local;
      fd.contact_point = fd.contact_frame.translation;
      if (fd.normal_valid) fd.contact_normal = fd.contact_frame.rotation.col(2);
    }
  }
  return Status::kOk;
}

}  // namespace inhand
