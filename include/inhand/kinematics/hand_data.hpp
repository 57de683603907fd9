// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The per-cycle workspace of the kinematics: every link frame, the contact
/// frames attached to the fingertips and their Jacobians.
#pragma once

#include "inhand/kinematics/hand_model.hpp"

namespace inhand {

/// All results of forward kinematics and of the contact Jacobians for one hand.
/// Sized once from a model (allocates only for run-time sizes); the kinematics
/// functions then write into it without allocating. All vectors are in the
/// model's reference frame R unless named `_local`.
template <typename Scalar, int Fingers, int MaxJoints>
struct HandData {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  /// 3 x n translational Jacobian of a point on one finger.
  using FingerJacobian = BoundedColsMatrix<Scalar, 3, MaxJoints>;
  /// 6 x n Jacobian (linear rows first, then angular) of a frame on one finger.
  using FingerFrameJacobian = BoundedColsMatrix<Scalar, 6, MaxJoints>;
  /// Stacked translational contact Jacobian of the whole hand, (3 F) x nq.
  using HandJacobian = BoundedMatrix<Scalar, Model::kMaxContactRows, Model::kMaxDofs>;

  /// What is known about one finger after forward kinematics.
  struct Finger {
    /// Pose of the child link of each joint (link j moves with joint j).
    BoundedArray<Pose<Scalar>, MaxJoints> link;
    /// Each joint's unit axis in R.
    BoundedArray<Vector3<Scalar>, MaxJoints> axis;
    Pose<Scalar> tip;  ///< The chain's tip frame.

    /// True while a contact is attached to this finger (see setContact()).
    bool in_contact = false;
    /// True when the attached contact has a usable unit normal.
    bool normal_valid = false;
    /// Contact frame in the distal link frame: origin at the contact point, z
    /// along the contact normal when one was given (else the distal link's axes).
    Pose<Scalar> contact_local;
    /// Contact frame in R (moves with the distal link).
    Pose<Scalar> contact_frame;
    /// Contact point c_i in R [m] (the contact frame's origin).
    Vector3<Scalar> contact_point = Vector3<Scalar>::Zero();
    /// Unit contact normal n_i in R, pointing from the fingertip into the
    /// object; zero when normal_valid is false.
    Vector3<Scalar> contact_normal = Vector3<Scalar>::Zero();

    /// 3 x n_i translational Jacobian of the contact point w.r.t. this finger's
    /// joints: column j = axis_j x (c_i - o_j). Zero when not in contact.
    FingerJacobian jacobian;
    /// 6 x n_i Jacobian of the contact frame: rows 0-2 as `jacobian`, rows 3-5
    /// the joint axes (angular velocity). Zero when not in contact.
    FingerFrameJacobian frame_jacobian;
    /// 3 x n_mount translational Jacobian of the contact point w.r.t. the mount
    /// joints (empty without a mount). Zero when not in contact.
    FingerJacobian mount_jacobian;
  };

  /// Pose of each mount joint's child link in R.
  BoundedArray<Pose<Scalar>, MaxJoints> mount_link;
  /// Each mount joint's unit axis in R.
  BoundedArray<Vector3<Scalar>, MaxJoints> mount_axis;
  /// Palm pose in R (identity without a mount).
  Pose<Scalar> palm;
  /// Per-finger results.
  FixedOrDynamicArray<Finger, Fingers> finger;
  /// Block-diagonal hand Jacobian (3 F) x nq filled by computeHandJacobian();
  /// rows 3f..3f+2 belong to finger f and are zero when it has no contact.
  HandJacobian hand_jacobian;

  /// Sizes every member for @p model (link frames at the identity until
  /// forwardKinematics() runs; no contacts).
  explicit HandData(const Model& model) {
    const std::size_t nm = static_cast<std::size_t>(model.numMountJoints());
    mount_link.resize(nm, Pose<Scalar>());
    mount_axis.resize(nm, Vector3<Scalar>::Zero());
    if constexpr (Fingers == Dynamic) finger.resize(model.fingers.size());
    for (std::size_t f = 0; f < model.fingers.size(); ++f) {
      const int n = model.fingers[f].numJoints();
      Finger& fd = finger[f];
      fd.link.resize(static_cast<std::size_t>(n), Pose<Scalar>());
      fd.axis.resize(static_cast<std::size_t>(n), Vector3<Scalar>::Zero());
      fd.jacobian.setZero(3, n);
      fd.frame_jacobian.setZero(6, n);
      fd.mount_jacobian.setZero(3, static_cast<Eigen::Index>(nm));
    }
    hand_jacobian.setZero(3 * model.numFingers(), model.nq());
  }
};

}  // namespace inhand
