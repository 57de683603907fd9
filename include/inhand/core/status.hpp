// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The status values every inhand hot-path function returns.
#pragma once

namespace inhand {

/// Outcome of an inhand computation. Convention (as KDL's error codes):
/// 0 is success, positive values mean the result is usable but degraded or
/// modified, negative values mean the input was rejected and a safe fallback
/// output was produced (documented per function).
enum class Status : int {
  kOk = 0,                ///< Computed as asked.
  kInactive = 1,          ///< Nothing to do for this part (e.g. a finger without contact).
  kInvalidNormal = 2,     ///< Contact point accepted, its normal rejected (zero, NaN).
  kNonFiniteInput = -1,   ///< NaN or Inf in an input; output left safe (see function).
  kSizeMismatch = -2,     ///< A vector or matrix argument has the wrong size.
  kInvalidIndex = -3,     ///< A finger or joint index is out of range.
};

/// True for kOk and the degraded (positive) values.
constexpr bool isUsable(Status s) { return static_cast<int>(s) >= 0; }
/// True for the failure (negative) values.
constexpr bool isFailure(Status s) { return static_cast<int>(s) < 0; }

/// Human-readable name of a status value (static string, never null).
constexpr const char* toString(Status s) {
  switch (s) {
    case Status::kOk: return "ok";
    case Status::kInactive: return "inactive";
    case Status::kInvalidNormal: return "invalid normal";
    case Status::kNonFiniteInput: return "non-finite input";
    case Status::kSizeMismatch: return "size mismatch";
    case Status::kInvalidIndex: return "invalid index";
  }
  return "unknown status";
}

}  // namespace inhand
