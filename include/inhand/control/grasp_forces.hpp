// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The force planner on the hand's contacts: the grip-scaled desired forces
/// and the load's resultant in, each contact's force target out.
#pragma once

#include <cstdint>

#include "inhand/control/controller_types.hpp"
#include "inhand/control/force_planner.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// Plans the force targets of the active fingers of @p out (contacts of
/// @p data): desired forces ControllerOptions::desired_force times
/// out.grip_scale, resultant out.load_force, moments about @p reference [m]
/// in R; with grip adaptation on, every target at most
/// GripAdaptationOptions::max_finger_force. Writes each active
/// FingerOutput::force_target and ControllerOutput::residual_force; @p plan
/// and @p result are the planner's workspace.
/// @return kFlagForcePlanner when the planner rejected its input (the targets
///         are then the clamped desired forces), else 0.
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] std::uint32_t planGraspForces(const ControllerOptions<Scalar, Fingers, MaxJoints>& options,
                                            const HandData<Scalar, Fingers, MaxJoints>& data,
                                            const Vector3<Scalar>& reference, ForcePlanInput<Scalar, Fingers>& plan,
                                            ForcePlanResult<Scalar, Fingers>& result,
                                            ControllerOutput<Scalar, Fingers, MaxJoints>& out) {
  for (std::size_t f = 0; f < out.finger.size(); ++f) {
    plan.active[f] = out.finger[f].active;
    plan.normal[f] = data.finger[f].contact_normal;
    plan.point[f] = data.finger[f].contact_point;
    plan.desired[f] = options.desired_force[f] * out.grip_scale;
  }
  plan.reference_point = reference;
  plan.resultant = out.load_force;
  // With grip adaptation, the targets at most its per-finger maximum.
  ForcePlannerOptions<Scalar> planner = options.planner;
  const Scalar cap = options.grip.max_finger_force;
  if (options.grip.enabled && isFinite(cap) && cap > Scalar(0) && cap < planner.max_force)
    planner.max_force = cap > planner.min_force ? cap : planner.min_force;
  const bool failed = isFailure(planContactForces(planner, plan, result));
  out.residual_force = result.residual_force;
  for (std::size_t f = 0; f < out.finger.size(); ++f)
    if (out.finger[f].active) out.finger[f].force_target = result.target[f];
  return failed ? std::uint32_t(kFlagForcePlanner) : 0u;
}

}  // namespace inhand
