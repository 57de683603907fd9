// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Validation of one cycle's measurements before any control: the time step
/// and the age of the data, the joint angles, each contact, the object pose.
/// Every check returns the ControllerFlag bits of what it found.
#pragma once

#include <cmath>
#include <cstdint>

#include "inhand/control/controller_types.hpp"
#include "inhand/core/so3.hpp"
#include "inhand/kinematics/contact_jacobian.hpp"

namespace inhand {

/// The controller's clock: the time of the last accepted cycle.
template <typename Scalar>
struct MeasurementClock {
  Scalar last_time = Scalar(0);  ///< Time of the last accepted cycle [s].
  bool initialized = false;      ///< A cycle has been accepted since the reset.
};

/// The time step of a cycle at @p time and the age of its measurements
/// (stamped at @p sensor_time; NaN: not stamped, no check), against
/// ControllerOptions::min_period, max_period and max_sensor_age. @p dt is
/// time - clock.last_time, or ControllerOptions::period before the first
/// accepted cycle. A rejected cycle re-anchors the clock at @p time after a
/// pause (dt > max_period) or for stale data, so that the next cycle's dt is
/// measured from now; an accepted one leaves the clock to the caller.
/// @return 0, kFlagInvalidTimeStep (time not finite, dt out of range) or
///         kFlagStaleInput (time - sensor_time > max_sensor_age, or NaN).
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] std::uint32_t validateTiming(const ControllerOptions<Scalar, Fingers, MaxJoints>& options,
                                           const Scalar& time, const Scalar& sensor_time,
                                           MeasurementClock<Scalar>& clock, Scalar& dt) {
  const bool time_ok = isFinite(time);
  dt = clock.initialized ? Scalar(time - clock.last_time) : options.period;
  if (!time_ok || !(dt >= options.min_period) || dt > options.max_period) {
    if (time_ok && clock.initialized && dt > options.max_period) clock.last_time = time;  // re-anchor after a pause
    return kFlagInvalidTimeStep;
  }
  // Staleness (only for stamped measurements): the clock is fine, the data old.
  if (isFinite(sensor_time) && !(time - sensor_time <= options.max_sensor_age)) {
    if (clock.initialized) clock.last_time = time;
    return kFlagStaleInput;
  }
  return 0;
}

/// Measured joint angles @p q into @p q_out, clamped into [@p lower, @p upper]
/// [rad]. Servos resting on a limit overshoot it by a hair: only a violation
/// beyond @p tolerance [rad] is reported (the value is clamped either way).
/// @return kFlagNonFiniteJoints (a NaN/Inf in q; @p q_out untouched), else
///         kFlagJointsOutOfLimits or 0.
template <typename Scalar, typename DerivedQ, typename Vector>
[[nodiscard]] std::uint32_t validateJoints(const Eigen::MatrixBase<DerivedQ>& q, const Vector& lower,
                                           const Vector& upper, const Scalar& tolerance, Vector& q_out) {
  if (!allFinite(q)) return kFlagNonFiniteJoints;
  std::uint32_t flags = 0;
  q_out = q;
  for (Eigen::Index i = 0; i < q_out.size(); ++i) {
    const Scalar c = clamp(Scalar(q_out[i]), Scalar(lower[i]), Scalar(upper[i]));
    if (q_out[i] < lower[i] - tolerance || q_out[i] > upper[i] + tolerance) flags |= kFlagJointsOutOfLimits;
    q_out[i] = c;
  }
  return flags;
}

/// Checks one contact measurement @p m of a finger whose tip frame is at
/// @p tip_position [m] in R. Rejected (kFlagInvalidContact): a NaN/Inf, a
/// (near) zero normal, a force whose magnitude is above
/// ControllerOptions::max_contact_force (either sign) or a point farther than
/// max_contact_offset from the tip. Otherwise @p normal is the unit normal
/// (kFlagNonUnitNormal when |n| was off 1 by more than 0.1) and @p force the
/// force, negative ones (sensor noise about zero) as 0 (kFlagNegativeForce).
/// @p accepted is set to whether the measurement is valid and usable.
/// @return the flags found (0 for no contact, m.valid false).
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] std::uint32_t validateContact(const ContactMeasurement<Scalar>& m, const Vector3<Scalar>& tip_position,
                                            const ControllerOptions<Scalar, Fingers, MaxJoints>& options,
                                            bool& accepted, Vector3<Scalar>& normal, Scalar& force) {
  accepted = m.valid;
  force = m.force;
  normal = m.normal;
  if (!accepted) return 0;
  const Scalar nn = normal.norm();
  if (!allFinite(m.point) || !allFinite(normal) || !isFinite(nn) || !(nn > minNormalNorm<Scalar>()) ||
      !isFinite(force) || force > options.max_contact_force || force < -options.max_contact_force ||
      !((m.point - tip_position).norm() <= options.max_contact_offset)) {
    accepted = false;
    return kFlagInvalidContact;
  }
  using std::abs;
  std::uint32_t flags = 0;
  if (abs(nn - Scalar(1)) > Scalar(0.1)) flags |= kFlagNonUnitNormal;
  normal /= nn;
  if (force < Scalar(0)) {
    flags |= kFlagNegativeForce;
    force = Scalar(0);
  }
  return flags;
}

/// Validates every finger's measurement (validateContact(), against the tip
/// frames of @p data from this cycle's forward kinematics) and attaches the
/// accepted contacts to @p data (setContact()), clearing the others. Each
/// FingerOutput of @p finger starts afresh with `active` and `force_measured`.
/// @return the flags found.
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] std::uint32_t updateContacts(const HandModel<Scalar, Fingers, MaxJoints>& model,
                                           HandData<Scalar, Fingers, MaxJoints>& data,
                                           const FixedOrDynamicArray<ContactMeasurement<Scalar>, Fingers>& contacts,
                                           const ControllerOptions<Scalar, Fingers, MaxJoints>& options,
                                           FixedOrDynamicArray<FingerOutput<Scalar>, Fingers>& finger) {
  std::uint32_t flags = 0;
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto fu = std::size_t(f);
    const ContactMeasurement<Scalar>& m = contacts[fu];
    bool ok = false;
    Scalar force;
    Vector3<Scalar> normal;
    flags |= validateContact(m, Vector3<Scalar>(data.finger[fu].tip.translation), options, ok, normal, force);
    if (ok && setContact(model, data, f, m.point, normal) != Status::kOk) ok = false;
    if (!ok) clearContact(data, f);
    FingerOutput<Scalar>& fo = finger[fu];
    fo = FingerOutput<Scalar>();
    fo.active = ok;
    fo.force_measured = ok ? force : Scalar(0);
  }
  return flags;
}

/// Checks the measured object pose @p pose (in R): finite, a rotation, and
/// within ControllerOptions::max_object_distance of @p centroid, the centroid
/// of the contact points of @p data (written here; zero without contacts).
/// @return kFlagInvalidObjectPose or 0.
template <typename Scalar, int Fingers, int MaxJoints>
[[nodiscard]] std::uint32_t validateObjectPose(const Pose<Scalar>& pose,
                                               const HandData<Scalar, Fingers, MaxJoints>& data,
                                               const Scalar& max_object_distance, Vector3<Scalar>& centroid) {
  bool pose_ok = allFinite(pose.translation) && isRotation<Scalar>(pose.rotation);
  int active = 0;
  centroid.setZero();
  for (const auto& fd : data.finger) {
    if (!fd.in_contact) continue;
    centroid += fd.contact_point;
    ++active;
  }
  if (active > 0) centroid /= Scalar(active);
  if (pose_ok && active > 0 && !((pose.translation - centroid).norm() <= max_object_distance)) pose_ok = false;
  return pose_ok ? 0u : std::uint32_t(kFlagInvalidObjectPose);
}

}  // namespace inhand
