// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The composite position/force law on each of the hand's contacts: from the
/// object's correction and the force targets to contact velocities.
#pragma once

#include "inhand/control/composite_controller.hpp"
#include "inhand/control/controller_types.hpp"
#include "inhand/control/finger_motion.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// For each active finger of @p out: the contact target c* (the contact point
/// of @p data carried by out.object_step from the measured object pose
/// @p pose; the point itself without a valid pose, @p pose_ok false), and the
/// composite law (compositeControl(), gains ControllerOptions::gains, force
/// target FingerOutput::force_target, with ControllerOptions::velocity_feedforward
/// the contact's motion under out.planned_step as feed-forward) over @p dt [s].
/// Writes FingerOutput::contact_target, velocity and force_integral; a
/// non-finite velocity (non-finite gains) is zeroed and its state reset.
/// @p state holds per finger the force integral, updated in place.
template <typename Scalar, int Fingers, int MaxJoints>
void contactVelocities(const ControllerOptions<Scalar, Fingers, MaxJoints>& options,
                       const HandData<Scalar, Fingers, MaxJoints>& data, const Pose<Scalar>& pose, bool pose_ok,
                       const Scalar& dt, FixedOrDynamicArray<CompositeState<Scalar>, Fingers>& state,
                       ControllerOutput<Scalar, Fingers, MaxJoints>& out) {
  for (std::size_t f = 0; f < out.finger.size(); ++f) {
    FingerOutput<Scalar>& fo = out.finger[f];
    if (!fo.active) continue;
    const auto& fd = data.finger[f];
    fo.contact_target = pose_ok ? contactTarget(fd.contact_point, pose, out.object_step) : fd.contact_point;
    const Vector3<Scalar> feedforward =
        pose_ok && options.velocity_feedforward
            ? Vector3<Scalar>((contactTarget(fd.contact_point, pose, out.planned_step) - fd.contact_point) / dt)
            : Vector3<Scalar>::Zero();
    fo.velocity = compositeControl(options.gains[f], fd.contact_point, fo.contact_target, fd.contact_normal,
                                   fo.force_target, fo.force_measured, dt, state[f], feedforward);
    fo.force_integral = state[f].integral;
    if (!allFinite(fo.velocity.total)) {  // only reachable through non-finite gains
      fo.velocity = ContactVelocity<Scalar>();
      state[f].reset();
    }
  }
}

}  // namespace inhand
