// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Object pose error: translation difference and the rotation vector of
/// R_d R_o^T, both in the reference frame.
#pragma once

#include "inhand/core/so3.hpp"

namespace inhand {

/// The error from the measured object pose to the desired one, in R.
template <typename Scalar>
struct PoseError {
  Vector3<Scalar> translation = Vector3<Scalar>::Zero();  ///< p_d - p_o [m].
  Vector3<Scalar> rotation = Vector3<Scalar>::Zero();     ///< log(R_d R_o^T) [rad], axis in R.
};

/// Pose error of @p measured with respect to @p desired (both object poses in R).
/// The rotation part is the rotation vector that turns R_o into R_d about axes
/// of the reference frame: R_d = Exp(rotation) R_o.
template <typename Scalar>
PoseError<Scalar> poseError(const Pose<Scalar>& desired, const Pose<Scalar>& measured) {
  PoseError<Scalar> e;
  e.translation = desired.translation - measured.translation;
  e.rotation = logSO3<Scalar>(desired.rotation * measured.rotation.transpose());
  return e;
}

}  // namespace inhand
