// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Finger motion solver under the micro-manipulation assumption: the contacts
/// stay fixed on the object during one control cycle, so they must move
/// rigidly with it from its measured to its desired pose.
#pragma once

#include "inhand/control/pose_error.hpp"

namespace inhand {

/// Limits of the object correction requested in one cycle.
template <typename Scalar>
struct FingerMotionOptions {
  /// Largest object translation per cycle, as a speed [m/s]: the pose error
  /// is clipped to max_linear_speed * dt. The composite controller moves the
  /// contacts kPp of the clipped step, so the speed asked for is at most
  /// kPp * max_linear_speed (plus the plan's own, with
  /// ControllerOptions::velocity_feedforward). +inf disables.
  Scalar max_linear_speed = Scalar(0.05);
  /// Largest object rotation per cycle, as a speed [rad/s] (as above: at
  /// most kPp times it is asked for). +inf disables.
  Scalar max_angular_speed = Scalar(3.0);
  /// Derivative time T_d [s]: the correction is taken on the pose error plus
  /// T_d times its rate, e + T_d (e - e_prev)/dt, with e_prev the last
  /// cycle's error, before the clip. The IK integrates the contacts' motion
  /// into the servo targets, so the targets then carry kPp T_d/dt times the
  /// current error on top of its integral: on compliant position servos a
  /// stiffness against the object's pose error beside the servos' own, which
  /// keeps an object that would swing on them from swinging. 0: none (the
  /// paper's law).
  Scalar derivative_time = Scalar(0);
};

/// The rigid object motion for this cycle: the (clipped) pose error.
template <typename Scalar>
struct ObjectStep {
  Vector3<Scalar> translation = Vector3<Scalar>::Zero();          ///< dp [m], in R.
  Vector3<Scalar> rotation = Vector3<Scalar>::Zero();             ///< dR as a rotation vector [rad], in R.
  Matrix3<Scalar> rotation_matrix = Matrix3<Scalar>::Identity();  ///< Exp(dR).
  bool clipped = false;  ///< The error was larger than the speed limits allow in one cycle.
};

/// The object motion for one cycle of period @p dt [s] from the pose error
/// @p e (poseError() of the desired against the measured pose), clipped to
/// the speed limits of @p options.
template <typename Scalar>
ObjectStep<Scalar> objectStep(const PoseError<Scalar>& e, const Scalar& dt,
                              const FingerMotionOptions<Scalar>& options) {
  ObjectStep<Scalar> step;
  if (!allFinite(e.translation) || !allFinite(e.rotation)) {  // poses metres apart beyond overflow
    step.clipped = true;                                      // no motion: nothing sensible to clip to
    return step;
  }
  step.translation = e.translation;
  step.rotation = e.rotation;
  const Scalar max_p = options.max_linear_speed * dt, max_r = options.max_angular_speed * dt;
  Scalar np = step.translation.norm(), nr = step.rotation.norm();
  if (!isFinite(np)) np = step.translation.stableNorm();  // finite parts, overflowing squares
  if (!isFinite(nr)) nr = step.rotation.stableNorm();
  if (isFinite(max_p) && np > max_p) {
    step.translation = (step.translation / np) * max_p;  // (not * (max_p / np): underflows for huge np)
    step.clipped = true;
  }
  if (isFinite(max_r) && nr > max_r) {
    step.rotation = (step.rotation / nr) * max_r;
    step.clipped = true;
  }
  step.rotation_matrix = expSO3<Scalar>(step.rotation);
  return step;
}

/// The object motion for one cycle of period @p dt [s]: from the measured pose
/// to the desired pose, clipped to the speed limits of @p options.
template <typename Scalar>
ObjectStep<Scalar> objectStep(const Pose<Scalar>& desired, const Pose<Scalar>& measured, const Scalar& dt,
                              const FingerMotionOptions<Scalar>& options) {
  return objectStep(poseError(desired, measured), dt, options);
}

/// New target of a contact point @p contact (in R) fixed on the object at its
/// measured pose @p measured: c* = p_o + dp + Exp(dR) (c - p_o).
template <typename Scalar>
Vector3<Scalar> contactTarget(const Vector3<Scalar>& contact, const Pose<Scalar>& measured,
                              const ObjectStep<Scalar>& step) {
  return measured.translation + step.translation + step.rotation_matrix * (contact - measured.translation);
}

}  // namespace inhand
