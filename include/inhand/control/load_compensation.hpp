// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Load compensation: the resultant of the force targets as a PI law on the
/// object's position error, so that the normal forces carry an unknown load.
#pragma once

#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// Load compensation (off by default):
/// the planner's targets have a zero resultant, so an object's weight (unknown)
/// must be carried by friction alone, and where gravity points along the grasp
/// axis it cannot be: the object sinks onto the opposing finger, whose force
/// the force loop holds at its target. With compensation the resultant of the
/// targets is a PI law on the object's position error e (desired minus
/// measured, in R): r = stiffness e + integral_gain * int e dt, norm at most
/// `max_force` (the integral too: no wind-up). The integral learns the load
/// (weight, a push) without a model; it runs only while the object is grasped
/// and its pose valid, holds on a hold() (stale data), and resets with the
/// grasp (fewer than two contacts) and reset().
template <typename Scalar>
struct LoadCompensationOptions {
  bool enabled = false;                 ///< Off: a zero resultant.
  Scalar stiffness = Scalar(100);       ///< P gain [N/m], >= 0.
  Scalar integral_gain = Scalar(1000);  ///< I gain [N/(m s)], >= 0.
  Scalar max_force = Scalar(5);         ///< Largest resultant [N], >= 0.
};

/// State of the load compensation: the integral term.
template <typename Scalar>
struct LoadCompensationState {
  /// integral_gain * int e dt, bounded to max_force [N], in R.
  Vector3<Scalar> integral = Vector3<Scalar>::Zero();
  /// Forgets the integral (grasp lost, controller reset).
  void reset() { integral.setZero(); }
};

/// One cycle of load compensation: the resultant r = stiffness e + integral
/// (norm at most max_force) for the object's position error @p error
/// (desired minus measured [m], in R) over @p dt [s]. Without @p feedback (no
/// valid pose or target) or with a non-finite error the integral holds and r
/// is the integral alone. Off, or with options out of their domain: r = 0 and
/// the integral is cleared.
/// @return the resultant to ask of the force planner [N], in R.
template <typename Scalar>
Vector3<Scalar> updateLoadCompensation(const LoadCompensationOptions<Scalar>& lc, bool feedback,
                                       const Vector3<Scalar>& error, const Scalar& dt,
                                       LoadCompensationState<Scalar>& state) {
  const bool options_ok = isFinite(lc.stiffness) && lc.stiffness >= Scalar(0) && isFinite(lc.integral_gain) &&
                          lc.integral_gain >= Scalar(0) && isFinite(lc.max_force) && lc.max_force >= Scalar(0);
  if (!lc.enabled || !options_ok) {
    state.integral.setZero();
    return Vector3<Scalar>::Zero();
  }
  const auto bounded = [&](Vector3<Scalar> v) {
    const Scalar norm = v.norm();
    if (!isFinite(norm)) return Vector3<Scalar>(Vector3<Scalar>::Zero());
    if (norm > lc.max_force) v *= lc.max_force / norm;
    return v;
  };
  if (!feedback || !allFinite(error)) return bounded(state.integral);
  state.integral = bounded(state.integral + (lc.integral_gain * dt) * error);
  return bounded(lc.stiffness * error + state.integral);
}

}  // namespace inhand
