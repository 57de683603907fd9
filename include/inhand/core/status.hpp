// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The status values inhand's kernels (kinematics, IK, force planning) return.
/// One control cycle's outcome is a ControllerStatus
/// (inhand/control/controller_flags.hpp).
#pragma once

namespace inhand {

/// Outcome of an inhand computation. Convention (as KDL's error codes):
/// 0 is success, positive values mean the result is usable but degraded or
/// modified, negative values mean the input was rejected and a safe fallback
/// output was produced (documented per function).
enum class Status : int {
  kOk = 0,                 ///< Computed as asked.
  kInactive = 1,           ///< Nothing to do for this part (e.g. a finger without contact).
  kInvalidNormal = 2,      ///< Contact point accepted, its normal rejected (zero, NaN).
  kDamped = 3,             ///< Solved with singularity damping active (near a singular configuration).
  kVelocityLimited = 4,    ///< Solved, then scaled down uniformly to respect joint velocity limits.
  kNonFiniteInput = -1,    ///< NaN or Inf in an input; output left safe (see function).
  kSizeMismatch = -2,      ///< A vector or matrix argument has the wrong size.
  kInvalidIndex = -3,      ///< A finger or joint index is out of range.
  kInvalidParameter = -4,  ///< A parameter is out of its domain (zero weight, negative damping, dt <= 0).
  kNumericalFailure = -5,  ///< The computation itself produced NaN/Inf; a safe fallback was output.
};

/// True for kOk and the degraded (positive) values.
constexpr bool isUsable(Status s) { return static_cast<int>(s) >= 0; }
/// True for the failure (negative) values.
constexpr bool isFailure(Status s) { return static_cast<int>(s) < 0; }

/// Human-readable name of a status value (static string, never null).
constexpr const char* toString(Status s) {
  switch (s) {
    case Status::kOk:
      return "ok";
    case Status::kInactive:
      return "inactive";
    case Status::kInvalidNormal:
      return "invalid normal";
    case Status::kNonFiniteInput:
      return "non-finite input";
    case Status::kSizeMismatch:
      return "size mismatch";
    case Status::kInvalidIndex:
      return "invalid index";
    case Status::kDamped:
      return "damped";
    case Status::kVelocityLimited:
      return "velocity limited";
    case Status::kInvalidParameter:
      return "invalid parameter";
    case Status::kNumericalFailure:
      return "numerical failure";
  }
  return "unknown status";
}

}  // namespace inhand
