// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// State monitor: how close each finger is to its configuration-space limits
/// (joint limits, singularities) and whether it is in contact. A regrasp
/// planner (out of scope) would act on `limit_near`.
#pragma once

#include "inhand/ik/wdls.hpp"
#include "inhand/kinematics/hand_model.hpp"

namespace inhand {

/// Thresholds of the monitor.
template <typename Scalar>
struct StateMonitorOptions {
  Scalar joint_limit_margin = Scalar(0.05);   ///< limit_near when a joint is closer than this to a limit [rad].
  Scalar min_singular_value = Scalar(0.005);  ///< limit_near when sigma_min falls below this [m].
};

/// Monitor values of one finger.
template <typename Scalar>
struct FingerMonitor {
  Scalar joint_limit_distance = Scalar(0);  ///< min over joints of min(q - lo, hi - q) [rad] (< 0: past a limit).
  int closest_joint = -1;                   ///< Chain index of that joint.
  Scalar min_singular_value = Scalar(0);    ///< Smallest singular value of the weighted contact Jacobian [m].
  Scalar manipulability = Scalar(0);        ///< Product of its singular values.
  bool in_contact = false;                  ///< A contact is attached.
  bool limit_near = false;                  ///< A configuration-space limit is near.
};

/// Fills @p out for one finger from its joint angles @p q (chain order, [rad])
/// and its IK report (singular values; ignored when not in contact).
template <typename Scalar, int MaxJoints, typename DerivedQ>
void monitorFinger(const Chain<Scalar, MaxJoints>& chain, const Eigen::MatrixBase<DerivedQ>& q, bool in_contact,
                   const WdlsResult<Scalar, 3>& ik, const StateMonitorOptions<Scalar>& options,
                   FingerMonitor<Scalar>& out) {
  out.in_contact = in_contact;
  out.closest_joint = -1;
  out.joint_limit_distance = Scalar(0);
  for (int j = 0; j < chain.numJoints(); ++j) {
    const auto& jt = chain.joints[std::size_t(j)];
    const Scalar d0 = q[j] - jt.lower, d1 = jt.upper - q[j];
    const Scalar d = d0 < d1 ? d0 : d1;
    if (out.closest_joint < 0 || d < out.joint_limit_distance) {
      out.joint_limit_distance = d;
      out.closest_joint = j;
    }
  }
  out.min_singular_value = in_contact ? ik.singular_values[2] : Scalar(0);
  out.manipulability = in_contact ? ik.manipulability : Scalar(0);
  out.limit_near = out.joint_limit_distance < options.joint_limit_margin ||
                   (in_contact && out.min_singular_value < options.min_singular_value);
}

}  // namespace inhand
