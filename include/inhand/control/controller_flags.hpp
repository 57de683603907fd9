// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The bits of ControllerOutput::flags (everything one control cycle noticed),
/// their names, and the status that names the most severe of them.
#pragma once

#include <cstdint>

#include "inhand/core/status.hpp"

namespace inhand {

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
};

/// Number of ControllerFlag bits: the flags are 1u << i for 0 <= i < this.
constexpr int kControllerFlagCount = 20;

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
  }
  return "unknown flag";
}

/// The most severe problem among @p flags (ControllerFlag bits) of a cycle that
/// ran to the end, in this order of severity: kInvalidObjectPose,
/// kInvalidContact, kContactLost, kJointOutOfLimits, @p ik_status
/// (solveHandIk()'s failure, with kFlagIkFailure), kVelocityLimited
/// (kFlagIkVelocityLimited: the motion was slowed), kDamped
/// (kFlagIkDegraded alone); else kOk.
[[nodiscard]] constexpr Status mostSevereStatus(std::uint32_t flags, Status ik_status) {
  if (flags & kFlagInvalidObjectPose) return Status::kInvalidObjectPose;
  if (flags & kFlagInvalidContact) return Status::kInvalidContact;
  if (flags & kFlagContactLost) return Status::kContactLost;
  if (flags & kFlagJointsOutOfLimits) return Status::kJointOutOfLimits;
  if (flags & kFlagIkFailure) return ik_status;
  if (flags & kFlagIkVelocityLimited) return Status::kVelocityLimited;
  if (flags & kFlagIkDegraded) return Status::kDamped;
  return Status::kOk;
}

}  // namespace inhand
