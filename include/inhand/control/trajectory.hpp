// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Object trajectories over time: a sequence of smooth (minimum-jerk) segments
/// between full 6-DoF poses, each optionally rotating about a pivot point. The
/// paper's tasks (hold, reciprocating translation, rotate-and-return) are
/// helpers that build such sequences.
#pragma once

#include <stdexcept>

#include "inhand/core/bounded_array.hpp"
#include "inhand/core/so3.hpp"

namespace inhand {

/// Minimum-jerk profile s(tau) = 10 tau^3 - 15 tau^4 + 6 tau^5 on tau in [0, 1]
/// (clamped outside), with ds/dtau.
template <typename Scalar>
void minimumJerk(const Scalar& tau_in, Scalar& s, Scalar& ds) {
  const Scalar tau = clamp(tau_in, Scalar(0), Scalar(1));
  const Scalar t2 = tau * tau, t3 = t2 * tau;
  s = t3 * (Scalar(10) - Scalar(15) * tau + Scalar(6) * t2);
  ds = Scalar(30) * t2 * (Scalar(1) - Scalar(2) * tau + t2);
}

/// Where the object should be at one instant: pose and twist in R.
template <typename Scalar>
struct TrajectorySample {
  Pose<Scalar> pose;                                           ///< Desired object pose.
  Vector3<Scalar> linear_velocity = Vector3<Scalar>::Zero();   ///< Of the object origin [m/s].
  Vector3<Scalar> angular_velocity = Vector3<Scalar>::Zero();  ///< [rad/s], in R.
};

/// One segment: from `start` to `end` over `duration`, rotating about `pivot`
/// (a point in R; the object origin when equal to start.translation) and
/// translating so that the end pose is met exactly.
template <typename Scalar>
struct TrajectorySegment {
  Pose<Scalar> start;                               ///< Pose at the segment start.
  Pose<Scalar> end;                                 ///< Pose at the segment end.
  Vector3<Scalar> pivot = Vector3<Scalar>::Zero();  ///< Rotation centre in R [m].
  Scalar duration = Scalar(0);                      ///< [s], >= 0 (0: a jump, avoid).

  /// Pose and twist at time @p t since the segment start (clamped into [0, duration]).
  TrajectorySample<Scalar> evaluate(const Scalar& t) const {
    Scalar s = Scalar(1), ds = Scalar(0);
    if (duration > Scalar(0)) {
      minimumJerk(t / duration, s, ds);
      ds /= duration;
    }
    const Vector3<Scalar> w = logSO3<Scalar>(end.rotation * start.rotation.transpose());
    const Matrix3<Scalar> rs = expSO3<Scalar>(Vector3<Scalar>(s * w));
    // Rotation about the pivot, plus a linear term that closes the gap to the end position.
    const Vector3<Scalar> arm = start.translation - pivot;
    const Vector3<Scalar> rotated_end = pivot + expSO3<Scalar>(w) * arm;
    const Vector3<Scalar> gap = end.translation - rotated_end;
    TrajectorySample<Scalar> out;
    out.pose.rotation = rs * start.rotation;
    const Vector3<Scalar> rarm = rs * arm;
    out.pose.translation = pivot + rarm + s * gap;
    out.angular_velocity = ds * w;
    out.linear_velocity = ds * (w.cross(rarm) + gap);
    return out;
  }
};

/// A sequence of segments, each starting where the previous ended. Before the
/// first segment the trajectory holds the first start pose, after the last one
/// the last end pose. At most @p MaxSegments segments (inline storage).
template <typename Scalar, int MaxSegments = 16>
class ObjectTrajectory {
 public:
  /// A trajectory that holds @p pose forever.
  static ObjectTrajectory hold(const Pose<Scalar>& pose) {
    ObjectTrajectory t;
    t.start_pose_ = pose;
    return t;
  }

  /// Starts at @p pose at time @p t0 [s].
  explicit ObjectTrajectory(const Pose<Scalar>& pose = Pose<Scalar>(), const Scalar& t0 = Scalar(0))
      : start_pose_(pose), t0_(t0) {}

  /// Appends a smooth move to @p pose over @p duration [s], rotating about the
  /// current object origin. Throws std::length_error when full.
  ObjectTrajectory& moveTo(const Pose<Scalar>& pose, const Scalar& duration) {
    return moveTo(pose, duration, endPose().translation);
  }
  /// Appends a smooth move to @p pose over @p duration [s], rotating about @p pivot (in R).
  ObjectTrajectory& moveTo(const Pose<Scalar>& pose, const Scalar& duration, const Vector3<Scalar>& pivot) {
    TrajectorySegment<Scalar> seg;
    seg.start = endPose();
    seg.end = pose;
    seg.pivot = pivot;
    seg.duration = duration;
    segments_.push_back(seg);
    return *this;
  }
  /// Appends a pause of @p duration [s] at the current end pose.
  ObjectTrajectory& holdFor(const Scalar& duration) { return moveTo(endPose(), duration); }

  /// Sample at absolute time @p t [s]. Never allocates or throws.
  TrajectorySample<Scalar> evaluate(const Scalar& t) const {
    Scalar local = t - t0_;
    TrajectorySample<Scalar> out;
    out.pose = start_pose_;
    if (local <= Scalar(0) || segments_.empty()) return out;
    for (const auto& seg : segments_) {
      if (local <= seg.duration) return seg.evaluate(local);
      local -= seg.duration;
    }
    out.pose = segments_.back().end;
    return out;
  }

  /// Pose at the end of the last segment (the start pose when empty).
  const Pose<Scalar>& endPose() const { return segments_.empty() ? start_pose_ : segments_.back().end; }
  /// Start time [s].
  Scalar startTime() const { return t0_; }
  /// Total duration of all segments [s].
  Scalar duration() const {
    Scalar d = Scalar(0);
    for (const auto& s : segments_) d += s.duration;
    return d;
  }
  /// Number of segments.
  int numSegments() const { return static_cast<int>(segments_.size()); }

  /// True when every number is usable: finite start time, poses with finite
  /// positions and rotation matrices, finite pivots, finite durations >= 0.
  bool valid() const {
    const auto pose_ok = [](const Pose<Scalar>& p) {
      return allFinite(p.translation) && isRotation<Scalar>(p.rotation);
    };
    if (!isFinite(t0_) || !pose_ok(start_pose_)) return false;
    for (const auto& seg : segments_) {
      if (!pose_ok(seg.start) || !pose_ok(seg.end) || !allFinite(seg.pivot)) return false;
      if (!isFinite(seg.duration) || seg.duration < Scalar(0)) return false;
    }
    return true;
  }

 private:
  Pose<Scalar> start_pose_;
  Scalar t0_ = Scalar(0);
  BoundedArray<TrajectorySegment<Scalar>, MaxSegments> segments_;
};

/// The paper's reciprocating translation: from @p start, move by
/// @p amplitude [m] along the unit @p axis (in R) and back, each move taking
/// @p move_time [s] and followed by a pause of @p hold_time [s]
/// (paper: 0.5 cm along y).
template <typename Scalar, int MaxSegments = 16>
ObjectTrajectory<Scalar, MaxSegments> reciprocatingTranslation(const Pose<Scalar>& start, const Scalar& t0,
                                                               const Vector3<Scalar>& axis, const Scalar& amplitude,
                                                               const Scalar& move_time, const Scalar& hold_time) {
  ObjectTrajectory<Scalar, MaxSegments> traj(start, t0);
  Pose<Scalar> out = start;
  out.translation += amplitude * axis;
  traj.moveTo(out, move_time).holdFor(hold_time).moveTo(start, move_time).holdFor(hold_time);
  return traj;
}

/// The paper's rotate-and-return: from @p start, rotate by @p angle [rad]
/// about the unit @p axis through @p pivot (both in R) and back, each move
/// taking @p move_time [s] and followed by a pause of @p hold_time [s]
/// (paper: 0 -> -0.2 rad -> 0 about x).
template <typename Scalar, int MaxSegments = 16>
ObjectTrajectory<Scalar, MaxSegments> rotateAndReturn(const Pose<Scalar>& start, const Scalar& t0,
                                                      const Vector3<Scalar>& axis, const Vector3<Scalar>& pivot,
                                                      const Scalar& angle, const Scalar& move_time,
                                                      const Scalar& hold_time) {
  ObjectTrajectory<Scalar, MaxSegments> traj(start, t0);
  const Matrix3<Scalar> r = rotationAboutAxis<Scalar>(axis, angle);
  Pose<Scalar> out;
  out.rotation = r * start.rotation;
  out.translation = pivot + r * (start.translation - pivot);
  traj.moveTo(out, move_time, pivot).holdFor(hold_time).moveTo(start, move_time, pivot).holdFor(hold_time);
  return traj;
}

}  // namespace inhand
