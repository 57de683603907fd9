// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Object-state estimation: the object pose between camera frames from the
/// rigid motion of the contacts (the micro-manipulation assumption: the
/// contacts move with the object), and the fusion of delayed, time-stamped
/// frames by re-applying the contact motions since their stamp.
#pragma once

#include <array>
#include <cmath>
#include <cstdint>
#include <limits>

#include "inhand/control/controller_flags.hpp"
#include "inhand/core/bounded_array.hpp"
#include "inhand/core/pose.hpp"
#include "inhand/core/so3.hpp"
#include "inhand/kinematics/hand_data.hpp"

namespace inhand {

/// Which points of a contact are taken to move with the object.
enum class ContactMotionPoints {
  /// The contact points as measured, this cycle's against the last's.
  kContactPoints,
  /// The fingertip's material point at last cycle's contact point, carried by
  /// the distal link's motion: right under rolling without slip, and blind to
  /// the tactile noise of the point (only its lever arm enters).
  kFingertipPoints,
};

/// Settings of the object-state estimator (see updateObjectEstimate()).
template <typename Scalar>
struct ObjectEstimationOptions {
  /// Share of a camera frame's correction taken at its stamp, in (0, 1]: 1
  /// replaces the estimate at the stamp by the frame; less blends toward it
  /// (translation linearly, rotation along the geodesic). The default, 0.1,
  /// averages a 30 Hz camera's noise over ~10 frames while the contacts carry
  /// the motion between them (docs/controller.md). An estimate made of frames
  /// alone starts as their running mean: its n-th frame is taken with share
  /// max(gain, 1/n).
  Scalar gain = Scalar(0.1);
  /// A frame farther than this from the estimate at its stamp is an outlier
  /// (kFlagPoseFrameRejected) [m].
  Scalar max_position_jump = Scalar(0.02);
  /// A frame turned more than this from the estimate at its stamp is an outlier [rad].
  Scalar max_rotation_jump = Scalar(0.35);
  /// After this many outliers in a row the next valid frame replaces the
  /// estimate (it has drifted, not the camera); <= 0: never.
  int outliers_to_reset = 10;
  /// Contacts whose RMS distance from their best-fit line is below this are
  /// taken as collinear [m]: their rotation about that line is unobservable.
  Scalar min_spread = Scalar(0.002);
  /// For collinear contacts (two fingers), the rotation about their line is
  /// the fingertips' (the mean rotation of the distal links about it); false:
  /// none (the smallest rotation that turns the line).
  bool twist_from_fingertips = true;
  /// Points that move with the object: by default the fingertips' material
  /// points (right under rolling, blind to the tactile noise of the point).
  ContactMotionPoints points = ContactMotionPoints::kFingertipPoints;
  /// With kFingertipPoints: the share of each cycle's measured contact point,
  /// in its distal link frame, taken into the point the fingertip carries, in
  /// (0, 1] (1: the point as measured). The contact moves over the fingertip
  /// slowly (rolling) while tactile noise is white, and noise in the lever
  /// arms shrinks the rotation the fit sees (errors in variables: 16 % about
  /// one axis with the paper's 5 mm on the cylinder); the default, 0.05,
  /// averages it over ~40 cycles.
  Scalar point_smoothing = Scalar(0.05);
};

/// One cycle's object motion in R, x -> motion x, and the cycle's time.
template <typename Scalar>
struct ObjectMotionSample {
  Pose<Scalar> motion;      ///< Rigid motion of the contacts over the cycle.
  Scalar time = Scalar(0);  ///< Time at the end of the cycle [s].
};

/// A finger's contact of the last cycle.
template <typename Scalar>
struct EstimatorContact {
  Vector3<Scalar> point = Vector3<Scalar>::Zero();  ///< Contact point in R [m] (smoothed: point_smoothing).
  Vector3<Scalar> local = Vector3<Scalar>::Zero();  ///< The smoothed point in the distal link frame [m].
  Pose<Scalar> tip;                                 ///< Distal link pose in R.
  bool valid = false;                               ///< In contact last cycle.
};

/// State of the object-state estimator: the estimate, the last cycle's
/// contacts and a ring buffer of the last @p History cycles' motions.
template <typename Scalar, int Fingers, int History = 128>
struct ObjectEstimateState {
  static_assert(History >= 1, "the estimator needs a history");
  static constexpr int kHistory = History;  ///< Cycles of motion kept for delayed frames.
  Pose<Scalar> pose;                        ///< The estimated object pose in R (now).
  bool valid = false;                       ///< pose holds an estimate (a frame or exact pose was taken).
  FixedOrDynamicArray<EstimatorContact<Scalar>, Fingers> previous{};       ///< Per finger, the last cycle.
  std::array<ObjectMotionSample<Scalar>, std::size_t(History)> history{};  ///< Ring buffer of motions.
  int next = 0;                                                            ///< Slot the next motion goes to.
  int count = 0;                                                           ///< Motions in the buffer.
  /// Time of the state before the oldest motion in the buffer [s]: frames
  /// stamped earlier are stale.
  Scalar base_time = Scalar(0);
  bool started = false;  ///< A cycle has run since the reset.
  int outliers = 0;      ///< Outliers in a row.
  /// Frames the estimate is made of (it is their running mean while fewer
  /// than 1 / gain); infinite when an exact pose set it.
  Scalar frames = Scalar(0);

  /// Sized for @p fingers fingers (only needed for a run-time count).
  explicit ObjectEstimateState(int fingers = Fingers == Dynamic ? 0 : Fingers) {
    if constexpr (Fingers == Dynamic) previous.resize(std::size_t(fingers));
    (void)fingers;
  }
  /// Forgets the estimate, the contacts and the history.
  void reset() {
    pose = Pose<Scalar>();
    valid = started = false;
    for (auto& c : previous) c = EstimatorContact<Scalar>();
    next = count = outliers = 0;
    frames = Scalar(0);
  }
};

namespace detail {

/// Eigen-decomposition of a symmetric 4x4 matrix by cyclic Jacobi rotations,
/// in place: on return the diagonal of @p a holds the eigenvalues and the
/// columns of @p v the eigenvectors.
template <typename Scalar>
void symmetricEigen4(Eigen::Matrix<Scalar, 4, 4>& a, Eigen::Matrix<Scalar, 4, 4>& v) {
  using std::abs;
  using std::sqrt;
  const Scalar eps = Eigen::NumTraits<Scalar>::epsilon();
  v.setIdentity();
  for (int sweep = 0; sweep < 20; ++sweep) {
    bool rotated = false;
    for (int p = 0; p < 3; ++p) {
      for (int q = p + 1; q < 4; ++q) {
        const Scalar apq = a(p, q);
        if (!(abs(apq) > eps * (abs(a(p, p)) + abs(a(q, q))) * Scalar(0.01)) || !(abs(apq) > Scalar(0))) continue;
        const Scalar theta = (a(q, q) - a(p, p)) / (Scalar(2) * apq);
        const Scalar at = abs(theta);
        const Scalar mag = at > Scalar(1e6) ? Scalar(Scalar(0.5) / at) : Scalar(Scalar(1) / (at + sqrt(at * at + 1)));
        const Scalar t = theta < Scalar(0) ? Scalar(-mag) : mag;
        const Scalar c = Scalar(1) / sqrt(t * t + Scalar(1));
        const Scalar s = t * c;
        for (int k = 0; k < 4; ++k) {
          const Scalar akp = a(k, p), akq = a(k, q);
          a(k, p) = c * akp - s * akq;
          a(k, q) = s * akp + c * akq;
        }
        for (int k = 0; k < 4; ++k) {
          const Scalar apk = a(p, k), aqk = a(q, k);
          a(p, k) = c * apk - s * aqk;
          a(q, k) = s * apk + c * aqk;
        }
        for (int k = 0; k < 4; ++k) {
          const Scalar vkp = v(k, p), vkq = v(k, q);
          v(k, p) = c * vkp - s * vkq;
          v(k, q) = s * vkp + c * vkq;
        }
        rotated = true;
      }
    }
    if (!rotated) break;
  }
}

/// The point of finger @p fd's contact that moves with the object, this cycle,
/// for last cycle's contact @p last.
template <typename Scalar, typename Finger>
Vector3<Scalar> movedPoint(ContactMotionPoints points, const Finger& fd, const EstimatorContact<Scalar>& last) {
  if (points == ContactMotionPoints::kFingertipPoints) return fd.link.back().act(last.tip.actInverse(last.point));
  return fd.contact_point;
}

}  // namespace detail

/// The least-squares rigid motion @p motion (x -> R x + t, in R) of the
/// contacts from last cycle (@p previous) to this one (@p data): the fingers
/// in contact in both with finite points, each of weight 1. R maximises sum (b_i - b)^T R
/// (a_i - a) over the centred points (Horn: the unit quaternion of the
/// largest eigenvalue of his 4x4 matrix), t = b - R a with a, b the
/// centroids. The gap between that eigenvalue and the next is twice the sum
/// of the squared distances of the points from their best-fit line: below
/// options.min_spread RMS the points are collinear, the rotation about the
/// line is unobservable, and R is the fingertips' mean rotation (or none,
/// twist_from_fingertips false) followed by the smallest rotation that turns
/// the line onto this cycle's. @return false (motion the identity) for fewer
/// than two such fingers, no finite points or a fit that is not finite.
template <typename Scalar, int Fingers, int MaxJoints>
bool contactMotion(const ObjectEstimationOptions<Scalar>& options, const HandData<Scalar, Fingers, MaxJoints>& data,
                   const FixedOrDynamicArray<EstimatorContact<Scalar>, Fingers>& previous, Pose<Scalar>& motion) {
  using std::atan2;
  using std::sqrt;
  motion = Pose<Scalar>();
  const auto persists = [&](std::size_t f) {
    return previous[f].valid && data.finger[f].in_contact && !data.finger[f].link.empty() &&
           allFinite(detail::movedPoint(options.points, data.finger[f], previous[f])) &&
           allFinite(data.finger[f].link.back().rotation);
  };
  int n = 0;
  Vector3<Scalar> ca = Vector3<Scalar>::Zero(), cb = Vector3<Scalar>::Zero(), tip_turn = Vector3<Scalar>::Zero();
  for (std::size_t f = 0; f < previous.size(); ++f) {
    if (!persists(f)) continue;
    ca += previous[f].point;
    cb += detail::movedPoint(options.points, data.finger[f], previous[f]);
    tip_turn += logSO3<Scalar>(data.finger[f].link.back().rotation * previous[f].tip.rotation.transpose());
    ++n;
  }
  if (n < 2 || !allFinite(ca) || !allFinite(cb) || !allFinite(tip_turn)) return false;
  ca /= Scalar(n);
  cb /= Scalar(n);
  Matrix3<Scalar> h = Matrix3<Scalar>::Zero();  // sum (a_i - a) (b_i - b)^T
  Scalar far = Scalar(-1);                      // the point farthest from the centroid: the line's direction
  Vector3<Scalar> da = Vector3<Scalar>::Zero(), db = Vector3<Scalar>::Zero();
  for (std::size_t f = 0; f < previous.size(); ++f) {
    if (!persists(f)) continue;
    const Vector3<Scalar> a = previous[f].point - ca;
    const Vector3<Scalar> b = detail::movedPoint(options.points, data.finger[f], previous[f]) - cb;
    h += a * b.transpose();
    if (a.squaredNorm() > far) {
      far = a.squaredNorm();
      da = a;
      db = b;
    }
  }
  Eigen::Matrix<Scalar, 4, 4> nm, v;
  nm << h(0, 0) + h(1, 1) + h(2, 2), h(1, 2) - h(2, 1), h(2, 0) - h(0, 2), h(0, 1) - h(1, 0),  //
      h(1, 2) - h(2, 1), h(0, 0) - h(1, 1) - h(2, 2), h(0, 1) + h(1, 0), h(2, 0) + h(0, 2),    //
      h(2, 0) - h(0, 2), h(0, 1) + h(1, 0), h(1, 1) - h(0, 0) - h(2, 2), h(1, 2) + h(2, 1),    //
      h(0, 1) - h(1, 0), h(2, 0) + h(0, 2), h(1, 2) + h(2, 1), h(2, 2) - h(0, 0) - h(1, 1);
  detail::symmetricEigen4<Scalar>(nm, v);
  int top = 0, second = -1;
  for (int i = 1; i < 4; ++i)
    if (nm(i, i) > nm(top, top)) top = i;
  for (int i = 0; i < 4; ++i)
    if (i != top && (second < 0 || nm(i, i) > nm(second, second))) second = i;
  const Scalar spread2 = (nm(top, top) - nm(second, second)) / Scalar(2 * n);
  Matrix3<Scalar> r;
  if (spread2 >= options.min_spread * options.min_spread) {
    r = rotationFromQuaternion<Scalar>(v(0, top), v(1, top), v(2, top), v(3, top));
  } else {
    r = options.twist_from_fingertips ? expSO3<Scalar>(Vector3<Scalar>(tip_turn / Scalar(n)))
                                      : Matrix3<Scalar>::Identity();
    const Scalar na = da.norm(), nb = db.norm();
    if (na > Scalar(0) && nb > Scalar(0)) {  // turn the (twisted) line onto this cycle's
      const Vector3<Scalar> u = r * da / na, w = db / nb;
      const Vector3<Scalar> axis = u.cross(w);
      const Scalar s = axis.norm(), c = u.dot(w);
      if (s > Scalar(0)) r = expSO3<Scalar>(Vector3<Scalar>(axis * (atan2(s, c) / s))) * r;
    }
  }
  motion.rotation = r;
  motion.translation = cb - r * ca;
  if (!isRotation<Scalar>(motion.rotation) || !allFinite(motion.translation)) {
    motion = Pose<Scalar>();
    return false;
  }
  return true;
}

/// Product of the motions in @p state's history after @p stamp, newest first
/// (the motion from the state at @p stamp to now).
template <typename Scalar, int Fingers, int History>
Pose<Scalar> motionSince(const ObjectEstimateState<Scalar, Fingers, History>& state, const Scalar& stamp) {
  Pose<Scalar> p;
  for (int k = 0; k < state.count; ++k) {
    const auto& sample = state.history[std::size_t((state.next - 1 - k + 2 * History) % History)];
    if (!(sample.time > stamp)) break;
    p = p * sample.motion;
  }
  return p;
}

/// Fuses the time-stamped frame @p frame (captured at @p stamp) into @p state
/// (see updateObjectEstimate()). @return the flags.
template <typename Scalar, int Fingers, int History>
std::uint32_t fuseObjectFrame(const ObjectEstimationOptions<Scalar>& options, const Pose<Scalar>& frame,
                              const Scalar& stamp, const Scalar& time,
                              ObjectEstimateState<Scalar, Fingers, History>& state) {
  if (!isFinite(stamp) || stamp > time || !allFinite(frame.translation) || !isRotation<Scalar>(frame.rotation))
    return kFlagPoseFrameRejected;
  if (stamp < state.base_time) return kFlagPoseFrameStale;
  const Pose<Scalar> since = motionSince(state, stamp);
  Pose<Scalar> at = frame;  // the estimate at the stamp, corrected
  if (state.valid) {
    const Pose<Scalar> old = since.inverse() * state.pose;
    const Vector3<Scalar> dp = frame.translation - old.translation;
    const Vector3<Scalar> dr = logSO3<Scalar>(Matrix3<Scalar>(frame.rotation * old.rotation.transpose()));
    const bool reset = options.outliers_to_reset > 0 && state.outliers >= options.outliers_to_reset;
    if (!reset && (!(dp.norm() <= options.max_position_jump) || !(dr.norm() <= options.max_rotation_jump))) {
      ++state.outliers;
      return kFlagPoseFrameRejected;
    }
    if (reset) state.frames = Scalar(0);
    // The running mean's share of this frame, never below the gain (NaN gain: replaced).
    const Scalar mean_share = Scalar(1) / (state.frames + Scalar(1));
    const Scalar gain = clamp(options.gain, Scalar(0), Scalar(1));
    const Scalar g = gain < mean_share ? mean_share : gain;
    if (!reset && g < Scalar(1)) {
      at.translation = old.translation + g * dp;
      at.rotation = expSO3<Scalar>(Vector3<Scalar>(g * dr)) * old.rotation;
    }
  } else {
    state.frames = Scalar(0);
  }
  state.frames += Scalar(1);
  state.outliers = 0;
  state.pose = since * at;
  state.valid = true;
  return 0;
}

/// One cycle of the object-state estimator, after updateContacts() filled
/// @p data (contacts and distal link frames of this cycle, in R) at @p time.
///
/// 1. Propagation: the rigid motion M of the contacts since the last cycle
///    (contactMotion(); the identity where fewer than two persist) moves the
///    estimate, X <- M X, and joins the ring buffer with @p time.
/// 2. A pose (@p has_pose): with @p stamp NaN it is exact and fresh: it
///    becomes the estimate (when finite and a rotation) and the history is
///    dropped (earlier frames are then stale); nothing is flagged and
///    @p pose_out is @p pose as given. With a finite @p stamp it is a camera
///    frame of the object at that time: with P the product of the motions
///    after the stamp, the estimate at the stamp X_s = P^-1 X is corrected
///    toward the frame Z (X_s' = Z for gain 1) and carried to now, X = P X_s'.
///    A frame stamped before the oldest motion kept is stale
///    (kFlagPoseFrameStale); a NaN, a non-rotation, a stamp after @p time or
///    a frame off X_s by more than the gates is rejected
///    (kFlagPoseFrameRejected); either leaves the estimate as propagated.
///    The first frame is taken as is.
/// Without an exact pose, @p pose_out is the estimate, or NaN when there is
/// none yet. @p time must grow from cycle to cycle (a NaN/Inf time changes
/// nothing; a pose then is rejected). Never throws, never allocates; the estimate stays finite.
/// @return the kFlagPoseFrame* flags of this cycle.
template <typename Scalar, int Fingers, int MaxJoints, int History>
std::uint32_t updateObjectEstimate(const ObjectEstimationOptions<Scalar>& options,
                                   const HandData<Scalar, Fingers, MaxJoints>& data, const Scalar& time,
                                   const Pose<Scalar>& pose, const Scalar& stamp, bool has_pose,
                                   ObjectEstimateState<Scalar, Fingers, History>& state, Pose<Scalar>& pose_out) {
  const bool exact = has_pose && !(stamp == stamp);  // NaN stamp
  if (!isFinite(time)) {                             // no cycle to place: nothing changes
    pose_out = state.pose;
    if (!state.valid) pose_out.translation.setConstant(std::numeric_limits<Scalar>::quiet_NaN());
    return has_pose ? std::uint32_t(kFlagPoseFrameRejected) : 0u;
  }
  if (!state.started || exact) {
    state.next = state.count = 0;
    state.base_time = time;
    state.started = true;
  } else {
    ObjectMotionSample<Scalar>& sample = state.history[std::size_t(state.next)];
    if (state.count == History) state.base_time = sample.time;  // the oldest goes
    (void)contactMotion(options, data, state.previous, sample.motion);
    sample.time = time;
    state.next = (state.next + 1) % History;
    if (state.count < History) ++state.count;
    if (state.valid) {
      state.pose = sample.motion * state.pose;
      // One Newton step of the polar decomposition keeps the product a rotation.
      const Matrix3<Scalar> r = state.pose.rotation;
      state.pose.rotation = r * (Scalar(1.5) * Matrix3<Scalar>::Identity() - Scalar(0.5) * (r.transpose() * r));
    }
  }
  for (std::size_t f = 0; f < state.previous.size(); ++f) {
    const auto& fd = data.finger[f];
    EstimatorContact<Scalar>& c = state.previous[f];
    const bool was_valid = c.valid;
    c.valid = fd.in_contact && !fd.link.empty() && allFinite(fd.contact_point);
    if (!c.valid) continue;
    c.tip = fd.link.back();
    const Scalar share = clamp(options.point_smoothing, Scalar(0), Scalar(1));
    if (options.points == ContactMotionPoints::kFingertipPoints && was_valid && share < Scalar(1) &&
        allFinite(c.local) && allFinite(c.tip.translation) && allFinite(c.tip.rotation)) {  // NaN share: as measured
      c.local += share * (c.tip.actInverse(fd.contact_point) - c.local);
      c.point = c.tip.act(c.local);
    } else {
      c.point = fd.contact_point;
      c.local = c.tip.actInverse(fd.contact_point);
    }
  }
  std::uint32_t flags = 0;
  if (exact) {
    state.valid = allFinite(pose.translation) && isRotation<Scalar>(pose.rotation);
    state.pose = state.valid ? pose : Pose<Scalar>();
    state.frames = state.valid ? std::numeric_limits<Scalar>::infinity() : Scalar(0);
    state.outliers = 0;
    pose_out = pose;
    return 0;
  }
  if (has_pose) flags |= fuseObjectFrame(options, pose, stamp, time, state);
  pose_out = state.pose;
  if (!state.valid) pose_out.translation.setConstant(std::numeric_limits<Scalar>::quiet_NaN());
  return flags;
}

}  // namespace inhand
