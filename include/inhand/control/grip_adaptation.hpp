// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Grip adaptation: a factor on the desired grip forces that grows while a
/// contact slips or the object is off its target, and may relax toward 1.
#pragma once

#include <limits>

#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// Grip adaptation (off by default): the object's mass and friction are
/// unknown, so a fixed desired grip lets a heavy or slippery object slide
/// out. Two triggers scale the desired
/// forces up, up to `max_scale`, and by default the scale never shrinks until
/// a reset (resetGripAdaptation(); a grip that once slipped stays firm;
/// relaxation, below, lets it):
/// - slip: a contact's slip speed (FingerOutput::slip_speed: the fingertip's
///   material point at the contact moving over the object's, tangentially —
///   sliding, not rolling — from the tip and object poses of consecutive
///   cycles, low-pass filtered over `slip_filter`) above `slip_speed` raises
///   the scale at `slip_rate` per second. The slip is evaluated at the contact
///   point low-passed in its fingertip's frame over `contact_filter`: a point
///   measured e off the true one turns the fingertip's rolling (angular
///   velocity w) into a false slip w x e, and tactile noise of millimetres
///   would trip the trigger on rolling alone;
/// - position: the object farther than `position_error` from its target
///   (a slow creep, a push) raises it at `rate` per second.
///
/// Relaxation (off by default): the scale starts at `start_scale` instead of 1
/// (a firm grip for the moment an object of unknown weight is handed to the
/// fingers, before any trigger could act), and once neither trigger has fired
/// for `relax_delay` seconds it falls toward 1 at `relax_rate` per second; a
/// trigger raises it again and restarts the delay, and with `relax_once` (the
/// default) a trigger once the fall has begun ends the relaxation. A light
/// object then ends at the desired forces, a heavy or slippery one where it
/// stops slipping.
template <typename Scalar>
struct GripAdaptationOptions {
  bool enabled = false;                   ///< Off: the desired forces are used as given.
  Scalar position_error = Scalar(0.002);  ///< Object position error that raises the grip [m], > 0.
  Scalar rate = Scalar(2);                ///< Growth of the scale while above it [1/s], >= 0.
  /// Slip speed that raises the grip [m/s], > 0 (and also sets kFlagSlip,
  /// adaptation on or off); infinity: the slip trigger is off.
  Scalar slip_speed = Scalar(0.004);
  Scalar slip_rate = Scalar(20);       ///< Growth of the scale while a contact slips [1/s], >= 0.
  Scalar slip_filter = Scalar(0.005);  ///< Time constant of the slip-speed low-pass [s], >= 0.
  /// Time constant of the low-pass of each contact point, in its fingertip's
  /// frame, where the slip is evaluated [s], >= 0 (0: the point as measured).
  Scalar contact_filter = Scalar(0.02);
  Scalar max_scale = Scalar(3);  ///< Largest scale of the desired forces, >= 1.
  /// Scale after a reset (resetGripAdaptation()), in [1, max_scale] (outside: clamped; NaN: 1;
  /// infinity: the ceiling, gripCeiling()).
  Scalar start_scale = Scalar(1);
  /// Time without a trigger before the scale falls [s], >= 0; infinity (the
  /// default) or NaN: it never falls.
  Scalar relax_delay = std::numeric_limits<Scalar>::infinity();
  Scalar relax_rate = Scalar(1);  ///< Fall of the scale toward 1 [1/s], >= 0.
  /// A trigger once the fall has begun ends the relaxation until a reset: the
  /// scale then only grows (false: each quiet spell of relax_delay falls again).
  bool relax_once = true;
  /// Per-finger maximum of the grip [N], > 0: the scale never lifts a desired
  /// force above it (gripCeiling()), and HierarchicalController bounds every
  /// force target by it while the adaptation is on. Infinity (the default),
  /// NaN or not positive: no maximum but max_scale (and the planner's max_force).
  Scalar max_finger_force = std::numeric_limits<Scalar>::infinity();
};

/// State of the grip adaptation (see GripAdaptationOptions).
template <typename Scalar>
struct GripAdaptationState {
  /// Factor on the desired forces, in [1, max_scale] (in [c, 1] below a ceiling c < 1, gripCeiling()).
  Scalar scale = Scalar(1);
  Scalar quiet = Scalar(0);  ///< Time since a trigger last fired [s].
  bool fell = false;         ///< The relaxation has begun since the reset (relax_once).
  bool relaxed = false;      ///< A trigger ended the relaxation (relax_once).
};

/// The largest scale: max_scale, and no more than lifts the largest desired
/// force @p largest_desired [N] to max_finger_force. Below 1 when a desired
/// force is above the maximum: the scale then stays at this ceiling (the
/// maximum wins over the desired forces). 1 for a max_scale that is not
/// finite or below 1.
template <typename Scalar>
Scalar gripCeiling(const GripAdaptationOptions<Scalar>& grip,
                   const Scalar& largest_desired = std::numeric_limits<Scalar>::quiet_NaN()) {
  if (!isFinite(grip.max_scale) || !(grip.max_scale >= Scalar(1))) return Scalar(1);
  // (largest_desired NaN or not positive: max_scale alone)
  Scalar ceiling = grip.max_scale;
  if (isFinite(grip.max_finger_force) && grip.max_finger_force > Scalar(0) && isFinite(largest_desired) &&
      largest_desired > Scalar(0) && grip.max_finger_force < ceiling * largest_desired)
    ceiling = grip.max_finger_force / largest_desired;
  return ceiling;
}

/// gripCeiling() for the desired forces @p desired (a range of Scalar, per finger [N]).
template <typename Scalar, typename Forces>
Scalar gripCeilingFor(const GripAdaptationOptions<Scalar>& grip, const Forces& desired) {
  Scalar largest = Scalar(0);
  for (const auto& d : desired)
    if (d > largest) largest = d;
  return gripCeiling(grip, largest);
}

/// GripAdaptationOptions::start_scale, clamped into [min(1, c), c] for the
/// ceiling c = @p ceiling (gripCeiling(); NaN: gripCeiling() without desired
/// forces); infinity: c; NaN: min(1, c).
template <typename Scalar>
Scalar gripStartScale(const GripAdaptationOptions<Scalar>& grip,
                      const Scalar& ceiling = std::numeric_limits<Scalar>::quiet_NaN()) {
  const Scalar top = isFinite(ceiling) && ceiling > Scalar(0) ? ceiling : gripCeiling(grip);
  const Scalar bottom = top < Scalar(1) ? top : Scalar(1);
  if (!isFinite(grip.start_scale) && !(grip.start_scale > Scalar(0))) return bottom;  // NaN, -inf
  return clamp(grip.start_scale, bottom, top);
}

/// Restarts the adaptation of @p state: the start scale (at most @p ceiling,
/// gripCeiling()), no relaxation yet.
template <typename Scalar>
void resetGripAdaptation(const GripAdaptationOptions<Scalar>& grip, GripAdaptationState<Scalar>& state,
                         const Scalar& ceiling = std::numeric_limits<Scalar>::quiet_NaN()) {
  state.scale = gripStartScale(grip, ceiling);
  state.quiet = Scalar(0);
  state.fell = state.relaxed = false;
}

/// The factor on the desired forces: the state's scale when enabled, else 1.
template <typename Scalar>
Scalar gripScale(const GripAdaptationOptions<Scalar>& grip, const GripAdaptationState<Scalar>& state) {
  return grip.enabled ? state.scale : Scalar(1);
}

/// One cycle of grip adaptation: a contact slips (@p slipping), or the object
/// is farther than GripAdaptationOptions::position_error from its target
/// (@p position_error, desired minus measured [m]; only with @p feedback, a
/// valid pose and a target) -> the scale grows; neither for relax_delay ->
/// it falls toward 1. The scale stays in [min(1, c), c] for the ceiling
/// c = @p ceiling (gripCeiling(); NaN: max_scale). Nothing changes when the
/// adaptation is off or max_scale is not finite or below 1. @p dt: the
/// cycle's time step [s], > 0.
/// @return true when the scale grew.
template <typename Scalar>
bool updateGripAdaptation(const GripAdaptationOptions<Scalar>& grip, bool slipping, bool feedback,
                          const Vector3<Scalar>& position_error, const Scalar& dt, GripAdaptationState<Scalar>& state,
                          const Scalar& ceiling = std::numeric_limits<Scalar>::quiet_NaN()) {
  if (!grip.enabled || !isFinite(grip.max_scale) || !(grip.max_scale >= Scalar(1))) return false;
  const Scalar top = isFinite(ceiling) && ceiling > Scalar(0) ? ceiling : grip.max_scale;
  const Scalar bottom = top < Scalar(1) ? top : Scalar(1);
  Scalar rate = Scalar(0);
  bool triggered = false;
  if (slipping && isFinite(grip.slip_rate) && grip.slip_rate >= Scalar(0)) {
    rate = grip.slip_rate;
    triggered = true;
  }
  if (feedback && position_error.norm() > grip.position_error && isFinite(grip.rate) && grip.rate >= Scalar(0)) {
    if (grip.rate > rate) rate = grip.rate;
    triggered = true;
  }
  if (triggered && state.fell && grip.relax_once) state.relaxed = true;
  state.quiet = triggered ? Scalar(0) : Scalar(state.quiet + dt);
  const bool falling = !triggered && !state.relaxed && state.quiet > grip.relax_delay && isFinite(grip.relax_rate) &&
                       grip.relax_rate > Scalar(0) && state.scale > bottom;
  if (falling) {
    rate = -grip.relax_rate;
    state.fell = true;
  }
  const Scalar scaled = clamp(Scalar(state.scale + rate * dt), bottom, top);
  const bool raised = scaled > state.scale;
  state.scale = scaled;
  return raised;
}

}  // namespace inhand
