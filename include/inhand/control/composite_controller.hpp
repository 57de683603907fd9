// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The composite position/force controller of one contact (paper, sec. V):
///   u_i = kPp (c_i* - c_i)/dt + n_i (kPf e_i + kIf int e_i dt),  e_i = f_i^t - f_i,
/// a velocity command for the contact point, realised by the IK on top of the
/// joint position servos; the compliant contact turns the normal motion into force.
#pragma once

#include "inhand/core/scalar.hpp"
#include "inhand/core/types.hpp"

namespace inhand {

/// Gains of one contact. Units: kPp dimensionless (1 follows the micro-step
/// exactly in one cycle); kPf [m/(s N)]: contact speed per newton of force
/// error; kIf [m/(s^2 N)]: per newton-second of integrated error.
/// The defaults are the gains the closed-loop experiments run with
/// (docs/results.md): kPp 0.1 on the pose error beside the velocity
/// feed-forward (ControllerOptions::velocity_feedforward), and no force
/// integral: on a position-controlled hand the IK integrates the force
/// part's velocity into the servo target, so kPf alone already integrates
/// the force error.
template <typename Scalar>
struct CompositeGains {
  Scalar kPp = Scalar(0.1);   ///< Position gain [-].
  Scalar kPf = Scalar(0.02);  ///< Force proportional gain [m/(s N)].
  Scalar kIf = Scalar(0);     ///< Force integral gain [m/(s^2 N)].
  /// Bound on the force part |kPf e + kIf I| [m/s]; the integral stops growing
  /// (anti-windup) while the bound is hit, and |kIf I| is kept below it.
  Scalar max_force_speed = Scalar(0.05);
};

/// Controller state of one contact (the force integral).
template <typename Scalar>
struct CompositeState {
  Scalar integral = Scalar(0);  ///< int e dt [N s].
  /// Forget the integral (contact lost or re-acquired).
  void reset() { integral = Scalar(0); }
};

/// The velocity command of one contact, split as the paper's Fig. 8 plots it.
template <typename Scalar>
struct ContactVelocity {
  /// kPp (c* - c) / dt, plus the feed-forward velocity when one is given [m/s].
  Vector3<Scalar> position_part = Vector3<Scalar>::Zero();
  Vector3<Scalar> force_part = Vector3<Scalar>::Zero();  ///< n (kPf e + kIf I) [m/s].
  Vector3<Scalar> total = Vector3<Scalar>::Zero();       ///< Their sum [m/s].
  Scalar force_error = Scalar(0);                        ///< e = f^t - f [N].
  bool saturated = false;                                ///< The force part hit max_force_speed.
};

/// One cycle of the composite controller for one contact.
/// @param g              gains kPp, kPf, kIf and the anti-windup bound.
/// @param contact        measured contact point c [m], in R.
/// @param target         contact target c* from the finger motion solver [m], in R.
/// @param normal         unit contact normal n, pointing from the fingertip into
///                       the object: a force deficit (e > 0) moves the contact along +n.
/// @param target_force   f^t [N];  @param force  measured f [N];  @param dt  [s] > 0.
/// @param state          the contact's force integral, updated in place.
/// @param feedforward    velocity the contact has anyway [m/s], in R: the
///                       planned object motion carried to the contact (added
///                       to the position part at gain 1; zero: none).
/// @return the contact velocity u and its parts [m/s].
template <typename Scalar>
ContactVelocity<Scalar> compositeControl(const CompositeGains<Scalar>& g, const Vector3<Scalar>& contact,
                                         const Vector3<Scalar>& target, const Vector3<Scalar>& normal,
                                         const Scalar& target_force, const Scalar& force, const Scalar& dt,
                                         CompositeState<Scalar>& state,
                                         const Vector3<Scalar>& feedforward = Vector3<Scalar>::Zero()) {
  using std::abs;
  ContactVelocity<Scalar> out;
  out.position_part = feedforward + g.kPp * (target - contact) / dt;
  const Scalar e = target_force - force;
  out.force_error = e;
  const Scalar vmax = g.max_force_speed;
  // Conditional integration: integrate, then undo if that drives the saturated output further out.
  Scalar integral = state.integral + e * dt;
  if (g.kIf > Scalar(0)) {
    const Scalar limit = vmax / g.kIf;  // |kIf I| <= vmax
    integral = clamp(integral, -limit, limit);
  }
  Scalar v = g.kPf * e + g.kIf * integral;
  if (abs(v) > vmax) {
    out.saturated = true;
    if (abs(g.kPf * e + g.kIf * state.integral) <= abs(v)) integral = state.integral;  // no windup
    v = clamp(Scalar(g.kPf * e + g.kIf * integral), -vmax, vmax);
  }
  state.integral = integral;
  out.force_part = v * normal;
  out.total = out.position_part + out.force_part;
  return out;
}

}  // namespace inhand
