// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// One control cycle's outcome: ControllerStatus (the most severe problem),
/// the bits of ControllerOutput::flags (everything the cycle noticed), their
/// names, and the rule that picks the status from the flags.
#pragma once

#include <cstdint>

namespace inhand {

/// Outcome of one HierarchicalController::step(): the most severe problem of
/// the cycle. As for the kernels' Status, 0 is success, positive values mean a
/// usable command (degraded, or held with a reason), negative values mean the
/// input was rejected and the hand holds its command. The values are stable
/// (logs record them as integers); severity is not their numeric order but:
///
///  1. a rejected cycle, checked in this order, holds the command:
///     kSizeMismatch, kInvalidTimeStep, kStaleInput, kNonFiniteInput (q),
///     kNoGrasp (fewer than two contacts);
///  2. a cycle that ran returns the first of kInvalidObjectPose,
///     kInvalidContact, kContactLost, kJointOutOfLimits, kIkFailure,
///     kVelocityLimited, kDamped that applies (mostSevereStatus()), else kOk.
enum class ControllerStatus : int {
  kOk = 0,                 ///< The cycle ran as asked.
  kDamped = 3,             ///< Some finger's IK was damped near a singularity.
  kVelocityLimited = 4,    ///< Some finger's IK was scaled down to its joint velocity limits.
  kInvalidObjectPose = 5,  ///< Object pose NaN, not a rotation or absurd: no pose feedback, forces still controlled.
  kContactLost = 6,        ///< A finger lost (or had rejected) its contact; it holds its command.
  kNoGrasp = 7,            ///< Fewer than two contacts: no grasp to control; the hand holds its command.
  kJointOutOfLimits = 8,   ///< Measured joint angles past their limits were clamped before use.
  kInvalidContact = 9,     ///< A contact measurement was rejected (NaN, zero normal, absurd force or point).
  kStaleInput = 10,        ///< The measurements are older than allowed: the hand holds its command.
  kNonFiniteInput = -1,    ///< NaN or Inf in the joint angles: the hand holds its command.
  kSizeMismatch = -2,      ///< The input or output is sized for another model: the hand holds its command.
  kInvalidTimeStep = -6,   ///< dt <= 0, not finite or larger than allowed: the hand holds its command.
  kIkFailure = -7,         ///< The hand IK rejected its input (ControllerOutput::ik_status says why); fingers held.
};

/// True for kOk and the positive values (a command that may be used).
constexpr bool isUsable(ControllerStatus s) { return static_cast<int>(s) >= 0; }
/// True for the negative values (input rejected, command held).
constexpr bool isFailure(ControllerStatus s) { return static_cast<int>(s) < 0; }

/// Human-readable name of a controller status (static string, never null).
constexpr const char* toString(ControllerStatus s) {
  switch (s) {
    case ControllerStatus::kOk:
      return "ok";
    case ControllerStatus::kDamped:
      return "damped";
    case ControllerStatus::kVelocityLimited:
      return "velocity limited";
    case ControllerStatus::kInvalidObjectPose:
      return "invalid object pose";
    case ControllerStatus::kContactLost:
      return "contact lost";
    case ControllerStatus::kNoGrasp:
      return "no grasp";
    case ControllerStatus::kJointOutOfLimits:
      return "joint out of limits";
    case ControllerStatus::kInvalidContact:
      return "invalid contact";
    case ControllerStatus::kStaleInput:
      return "stale input";
    case ControllerStatus::kNonFiniteInput:
      return "non-finite input";
    case ControllerStatus::kSizeMismatch:
      return "size mismatch";
    case ControllerStatus::kInvalidTimeStep:
      return "invalid time step";
    case ControllerStatus::kIkFailure:
      return "IK failure";
  }
  return "unknown status";
}

/// Bits of ControllerOutput::flags: everything step() noticed this cycle.
enum ControllerFlag : std::uint32_t {
  kFlagNonFiniteJoints = 1u << 0,    ///< q had NaN/Inf: held the command.
  kFlagJointsOutOfLimits = 1u << 1,  ///< q past a limit: clamped before use.
  kFlagInvalidTimeStep = 1u << 2,    ///< dt <= 0, not finite or too large: held the command.
  kFlagInvalidObjectPose = 1u << 3,  ///< Object pose rejected: no pose feedback this cycle.
  kFlagContactLost = 1u << 4,        ///< A finger's contact disappeared (or was rejected).
  kFlagContactAcquired = 1u << 5,    ///< A finger's contact (re)appeared.
  kFlagInvalidContact = 1u << 6,     ///< A contact measurement was rejected (NaN, zero normal, absurd force or point).
  kFlagNonUnitNormal = 1u << 7,      ///< A normal was not unit length (normalised).
  kFlagNegativeForce = 1u << 8,      ///< A measured force was negative (used as 0).
  kFlagNoGrasp = 1u << 9,            ///< Fewer than two contacts.
  kFlagIkDegraded = 1u << 10,        ///< Some finger's IK was damped or velocity limited.
  kFlagIkFailure = 1u << 11,         ///< Some finger's IK rejected its input (that finger held).
  kFlagMotionClipped = 1u << 12,     ///< The object correction was clipped to the speed limits.
  kFlagLimitNear = 1u << 13,         ///< The state monitor reports a limit near for a finger in contact.
  kFlagCommandLeadLimited = 1u << 14,  ///< A joint command was held within max_command_lead of the measurement.
  kFlagForcePlanner = 1u << 15,        ///< The force planner rejected its input (desired forces used).
  kFlagStaleInput = 1u << 16,          ///< The measurements are older than max_sensor_age: held the command.
  kFlagGripRaised = 1u << 17,          ///< Grip adaptation raised the grip (slip, or the object off its target).
  kFlagSlip = 1u << 18,                ///< A contact slides faster than GripAdaptationOptions::slip_speed.
  kFlagIkVelocityLimited = 1u << 19,   ///< Some finger's IK was scaled down to the joint velocity limits.
  /// A time-stamped object pose older than the estimator's history (or than
  /// the last exact pose): ignored.
  kFlagPoseFrameStale = 1u << 20,
  /// A time-stamped object pose was rejected (NaN, not a rotation, a stamp in
  /// the future, or too far from the estimate at its stamp): ignored.
  kFlagPoseFrameRejected = 1u << 21,
};

/// Number of ControllerFlag bits: the flags are 1u << i for 0 <= i < this.
constexpr int kControllerFlagCount = 22;

/// Name of one ControllerFlag bit (static string, never null); "unknown flag"
/// for 0, a combination of bits or an unused bit. To name every flag of
/// ControllerOutput::flags, test each ControllerFlag(1u << i), i <
/// kControllerFlagCount.
constexpr const char* toString(ControllerFlag f) {
  switch (f) {
    case kFlagNonFiniteJoints:
      return "non-finite joints";
    case kFlagJointsOutOfLimits:
      return "joints out of limits";
    case kFlagInvalidTimeStep:
      return "invalid time step";
    case kFlagInvalidObjectPose:
      return "invalid object pose";
    case kFlagContactLost:
      return "contact lost";
    case kFlagContactAcquired:
      return "contact acquired";
    case kFlagInvalidContact:
      return "invalid contact";
    case kFlagNonUnitNormal:
      return "non-unit normal";
    case kFlagNegativeForce:
      return "negative force";
    case kFlagNoGrasp:
      return "no grasp";
    case kFlagIkDegraded:
      return "IK degraded";
    case kFlagIkFailure:
      return "IK failure";
    case kFlagMotionClipped:
      return "motion clipped";
    case kFlagLimitNear:
      return "limit near";
    case kFlagCommandLeadLimited:
      return "command lead limited";
    case kFlagForcePlanner:
      return "force planner";
    case kFlagStaleInput:
      return "stale input";
    case kFlagGripRaised:
      return "grip raised";
    case kFlagSlip:
      return "slip";
    case kFlagIkVelocityLimited:
      return "IK velocity limited";
    case kFlagPoseFrameStale:
      return "pose frame stale";
    case kFlagPoseFrameRejected:
      return "pose frame rejected";
  }
  return "unknown flag";
}

/// The most severe problem among @p flags (ControllerFlag bits) of a cycle that
/// ran to the end, in this order of severity: kInvalidObjectPose,
/// kInvalidContact, kContactLost, kJointOutOfLimits, kIkFailure
/// (kFlagIkFailure), kVelocityLimited (kFlagIkVelocityLimited: the motion was
/// slowed), kDamped (kFlagIkDegraded alone); else kOk.
[[nodiscard]] constexpr ControllerStatus mostSevereStatus(std::uint32_t flags) {
  if (flags & kFlagInvalidObjectPose) return ControllerStatus::kInvalidObjectPose;
  if (flags & kFlagInvalidContact) return ControllerStatus::kInvalidContact;
  if (flags & kFlagContactLost) return ControllerStatus::kContactLost;
  if (flags & kFlagJointsOutOfLimits) return ControllerStatus::kJointOutOfLimits;
  if (flags & kFlagIkFailure) return ControllerStatus::kIkFailure;
  if (flags & kFlagIkVelocityLimited) return ControllerStatus::kVelocityLimited;
  if (flags & kFlagIkDegraded) return ControllerStatus::kDamped;
  return ControllerStatus::kOk;
}

}  // namespace inhand
