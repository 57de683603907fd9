// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Forward kinematics of every link frame of a hand.
#pragma once

#include "inhand/core/status.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {
namespace detail {

/// Pose of a joint's child link given its parent link pose and angle; also
/// returns the joint axis in the reference frame.
template <typename Scalar>
void jointStep(const Pose<Scalar>& parent, const RevoluteJoint<Scalar>& joint, const Scalar& q,
               Pose<Scalar>& child, Vector3<Scalar>& axis_out) {
  const Pose<Scalar> at_zero = parent * joint.origin;
  child.translation = at_zero.translation;
  child.rotation.noalias() = at_zero.rotation * rotationAboutAxis(joint.axis, q);
  axis_out.noalias() = at_zero.rotation * joint.axis;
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
