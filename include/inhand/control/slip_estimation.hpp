// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Slip estimation: the tangential speed of each fingertip's material point at
/// the contact over the object's, from the tip and object poses of
/// consecutive cycles.
#pragma once

#include "inhand/control/grip_adaptation.hpp"
#include "inhand/core/bounded_array.hpp"
#include "inhand/core/pose.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// Slip state of one contact: the tip pose of the last cycle, the filtered
/// slip speed and the filtered contact point (in the tip's frame).
template <typename Scalar>
struct ContactSlip {
  Pose<Scalar> tip;                                 ///< Tip pose of the last cycle, in R.
  Vector3<Scalar> point = Vector3<Scalar>::Zero();  ///< Low-passed contact point in the tip's frame [m].
  Scalar speed = Scalar(0);                         ///< Low-passed slip speed [m/s].
  bool valid = false;                               ///< tip is from an earlier cycle.
  bool point_valid = false;                         ///< point holds this contact's earlier cycles.
};

/// Slip state of a hand: per contact, and the object pose and time of the last cycle.
template <typename Scalar, int Fingers>
struct SlipState {
  FixedOrDynamicArray<ContactSlip<Scalar>, Fingers> finger{};  ///< Per finger.
  Pose<Scalar> object;                                         ///< Object pose of the last cycle, in R.
  Scalar time = Scalar(0);                                     ///< Time of the last cycle [s].
  bool object_valid = false;                                   ///< object is a valid pose of an earlier cycle.

  /// Sized for @p fingers fingers (only needed for a run-time count).
  explicit SlipState(int fingers = Fingers == Dynamic ? 0 : Fingers) {
    if constexpr (Fingers == Dynamic) finger.resize(std::size_t(fingers));
    (void)fingers;
  }
  /// Forgets every contact's history and the object pose.
  void reset() {
    for (auto& s : finger) s = ContactSlip<Scalar>();
    object_valid = false;
  }
};

/// Slip speeds (ContactSlip::speed) from the tip and object poses of the last
/// cycle, then remembers this cycle's. The material point at the contact
/// point p was, a cycle ago, at T_tip' T_tip^-1 p on the finger and at
/// T_obj' T_obj^-1 p on the object: their difference's tangential part over
/// the time between is the slip velocity (rolling moves both alike). p is the
/// measured point low-passed in the tip's frame over
/// GripAdaptationOptions::contact_filter, the speed low-passed over
/// slip_filter. Contacts are the fingers of @p data in contact (contact point
/// and normal in R); a finger without one, or without a valid object pose
/// @p pose (@p pose_ok) now and a cycle ago, has speed 0.
/// @param grip   the filters and the slip threshold slip_speed.
/// @param data   kinematics of this cycle: tip poses and contacts.
/// @param time   this cycle's time [s].
/// @param pose   measured object pose in R;  @param pose_ok  whether it is valid.
/// @param state  the slip state, updated in place.
/// @return true when a contact slips faster than GripAdaptationOptions::slip_speed.
template <typename Scalar, int Fingers, int MaxJoints>
bool updateSlip(const GripAdaptationOptions<Scalar>& grip, const HandData<Scalar, Fingers, MaxJoints>& data,
                const Scalar& time, const Pose<Scalar>& pose, bool pose_ok, SlipState<Scalar, Fingers>& state) {
  const Scalar h = Scalar(time - state.time);
  const bool h_ok = isFinite(h) && h > Scalar(0);
  const bool timed = state.object_valid && pose_ok && h_ok;
  const auto timeConstant = [](Scalar t) { return isFinite(t) && t > Scalar(0) ? t : Scalar(0); };
  const Scalar tau = timeConstant(grip.slip_filter);
  const Scalar tau_point = timeConstant(grip.contact_filter);
  bool slipping = false;
  for (std::size_t f = 0; f < state.finger.size(); ++f) {
    ContactSlip<Scalar>& st = state.finger[f];
    const auto& fd = data.finger[f];
    if (fd.in_contact) {
      const Vector3<Scalar> local = fd.tip.actInverse(fd.contact_point);
      const bool filtered = st.point_valid && h_ok && allFinite(local);
      if (filtered)
        st.point += (local - st.point) * (h / (h + tau_point));
      else
        st.point = local;
      st.point_valid = allFinite(st.point);
    } else {
      st.point_valid = false;
    }
    if (st.point_valid && timed && st.valid) {  // point_valid: in contact
      const Vector3<Scalar> p = fd.tip.act(st.point);
      const Vector3<Scalar> d = state.object.act(pose.actInverse(p)) - st.tip.act(st.point);
      const Vector3<Scalar> tangential = d - fd.contact_normal * fd.contact_normal.dot(d);
      const Scalar v = tangential.norm() / h;
      if (isFinite(v)) st.speed += (v - st.speed) * (h / (h + tau));
    } else {
      st.speed = Scalar(0);
    }
    slipping = slipping || (fd.in_contact && st.speed > grip.slip_speed);
    st.tip = fd.tip;
    st.valid = true;
  }
  state.object_valid = pose_ok;
  if (pose_ok) state.object = pose;
  state.time = time;
  return slipping;
}

}  // namespace inhand
