// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Bounds on the joint command after the inverse kinematics: within a lead of
/// the measured angles, inside the joint limits, finite.
#pragma once

#include <cstdint>

#include "inhand/control/controller_flags.hpp"
#include "inhand/core/scalar.hpp"

namespace inhand {

/// The command sent to the servos from the IK's targets @p ik_target and
/// velocities @p ik_qdot: each target kept within @p max_lead [rad] of the
/// measured angle @p q (kFlagCommandLeadLimited when that clamps), then into
/// [@p lower, @p upper]; a non-finite target keeps the previous command
/// @p q_previous (clamped). Non-finite velocities become 0. All vectors are
/// in q order and sized alike; @p q_target and @p qdot are written.
/// @return kFlagCommandLeadLimited or 0.
template <typename Scalar, typename Vector>
[[nodiscard]] std::uint32_t limitCommand(const Vector& ik_target, const Vector& ik_qdot, const Vector& q,
                                         const Vector& q_previous, const Vector& lower, const Vector& upper,
                                         const Scalar& max_lead, Vector& q_target, Vector& qdot) {
  std::uint32_t flags = 0;
  for (Eigen::Index i = 0; i < q.size(); ++i) {
    const Scalar lead = max_lead;
    Scalar t = ik_target[i];
    if (t > q[i] + lead || t < q[i] - lead) {
      t = clamp(t, Scalar(q[i] - lead), Scalar(q[i] + lead));
      flags |= kFlagCommandLeadLimited;
    }
    t = clamp(t, Scalar(lower[i]), Scalar(upper[i]));
    if (!isFinite(t)) t = clamp(Scalar(q_previous[i]), Scalar(lower[i]), Scalar(upper[i]));
    q_target[i] = t;
    qdot[i] = isFinite(ik_qdot[i]) ? Scalar(ik_qdot[i]) : Scalar(0);
  }
  return flags;
}

}  // namespace inhand
