// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The state monitor over the hand, with each finger's IK report.
#pragma once

#include <cstdint>

#include "inhand/control/controller_types.hpp"
#include "inhand/control/state_monitor.hpp"
#include "inhand/ik/hand_ik.hpp"

namespace inhand {

/// Copies each finger's IK report from @p ik into FingerOutput::ik and fills
/// FingerOutput::monitor (monitorFinger() on the joint angles @p q, q order
/// [rad]). An active finger whose IK failed restarts its force integral
/// (@p state). Only fingers in contact matter for the manipulation (a free
/// finger resting on its limit is no reason to regrasp); the monitor reports all.
/// @return kFlagIkDegraded (some finger damped or velocity limited),
///         kFlagIkVelocityLimited (some finger velocity limited), kFlagLimitNear
///         (a limit near for a finger in contact), or 0.
template <typename Scalar, int Fingers, int MaxJoints, typename DerivedQ>
[[nodiscard]] std::uint32_t monitorHand(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                        const Eigen::MatrixBase<DerivedQ>& q,
                                        const HandIkResult<Scalar, Fingers, MaxJoints>& ik,
                                        const StateMonitorOptions<Scalar>& options,
                                        FixedOrDynamicArray<CompositeState<Scalar>, Fingers>& state,
                                        FixedOrDynamicArray<FingerOutput<Scalar>, Fingers>& finger) {
  std::uint32_t flags = 0;
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto fu = std::size_t(f);
    FingerOutput<Scalar>& fo = finger[fu];
    fo.ik = ik.finger[fu];
    if (fo.active && isFailure(fo.ik.status)) state[fu].reset();
    if (fo.ik.status == Status::kDamped || fo.ik.status == Status::kVelocityLimited) flags |= kFlagIkDegraded;
    if (fo.ik.status == Status::kVelocityLimited) flags |= kFlagIkVelocityLimited;
    monitorFinger(model.fingers[fu], q.segment(model.fingerOffset(f), model.fingers[fu].numJoints()), fo.active, fo.ik,
                  options, fo.monitor);
    if (fo.active && fo.monitor.limit_near) flags |= kFlagLimitNear;
  }
  return flags;
}

}  // namespace inhand
