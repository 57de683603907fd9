// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Rigid-motion rejection: removes from the force loop's contact velocities
/// the share that moves the object as a rigid body (ControllerOptions::force_rigid_rejection).
#pragma once

#include <cmath>

#include "inhand/control/controller_types.hpp"
#include "inhand/core/so3.hpp"
#include "inhand/kinematics/hand_data.hpp"
#include "inhand/math/ldlt.hpp"

namespace inhand {

/// Subtracts @p share (clamped into [0, 1]; NaN or <= 0: nothing) of the
/// least-squares object twist (v, w) of the force parts u_i of the active
/// fingers (FingerOutput::velocity.force_part, contact points c_i from
/// @p data), u_i ~ v + w x (c_i - p) about the point @p p [m] in R, from those
/// force parts, and updates each velocity's total. Normal equations:
/// sum J_i^T J_i (v, w) = sum J_i^T u_i, J_i = [I, -[r_i]x], with the lever
/// arms r_i = c_i - p scaled by their RMS length (the 6x6 matrix is then of
/// order one); a small damping keeps the rotation about the line of two
/// contacts (unobservable) at zero. Nothing changes with fewer than two active
/// fingers or when the fit is not finite.
template <typename Scalar, int Fingers, int MaxJoints>
void rejectRigidForceMotion(Scalar share, const HandData<Scalar, Fingers, MaxJoints>& data, const Vector3<Scalar>& p,
                            FixedOrDynamicArray<FingerOutput<Scalar>, Fingers>& finger) {
  using std::sqrt;
  if (!(share > Scalar(0))) return;  // also NaN
  if (share > Scalar(1)) share = Scalar(1);
  const std::size_t nf = finger.size();
  int n = 0;
  Scalar length2 = Scalar(0);
  for (std::size_t f = 0; f < nf; ++f) {
    if (!finger[f].active) continue;
    length2 += (data.finger[f].contact_point - p).squaredNorm();
    ++n;
  }
  if (n < 2) return;
  const Scalar length = sqrt(length2 / Scalar(n));
  if (!(length > Scalar(0)) || !isFinite(length)) return;
  const Scalar inv_length = Scalar(1) / length;
  Eigen::Matrix<Scalar, 6, 6> a = Eigen::Matrix<Scalar, 6, 6>::Zero();
  Eigen::Matrix<Scalar, 6, 1> b = Eigen::Matrix<Scalar, 6, 1>::Zero();
  for (std::size_t f = 0; f < nf; ++f) {
    if (!finger[f].active) continue;
    const Matrix3<Scalar> k = skew(Vector3<Scalar>((data.finger[f].contact_point - p) * inv_length));
    const Vector3<Scalar>& u = finger[f].velocity.force_part;
    a.template topLeftCorner<3, 3>() += Matrix3<Scalar>::Identity();
    a.template topRightCorner<3, 3>() -= k;
    a.template bottomLeftCorner<3, 3>() += k;
    a.template bottomRightCorner<3, 3>() -= k * k;
    b.template head<3>() += u;
    b.template tail<3>() += k * u;
  }
  for (int i = 0; i < 6; ++i) a(i, i) += Scalar(1e-9) * Scalar(n);
  Eigen::Matrix<Scalar, 6, 1> twist;
  Scalar det;
  if (!ldltSolve<Scalar, 6>(a, b, twist, det) || !allFinite(twist)) return;
  const Vector3<Scalar> v = twist.template head<3>(), w = twist.template tail<3>();  // w scaled by length
  for (std::size_t f = 0; f < nf; ++f) {
    FingerOutput<Scalar>& fo = finger[f];
    if (!fo.active) continue;
    const Vector3<Scalar> r = (data.finger[f].contact_point - p) * inv_length;
    fo.velocity.force_part -= share * (v + w.cross(r));
    fo.velocity.total = fo.velocity.position_part + fo.velocity.force_part;
  }
}

}  // namespace inhand
