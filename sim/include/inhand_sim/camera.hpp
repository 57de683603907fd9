// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What a camera tells the controller of the object: its pose captured at a
/// fixed frame rate, delivered a latency later, with Gaussian noise, and not
/// at all while the object is occluded.
#pragma once

#include <cstdint>
#include <deque>
#include <optional>
#include <random>

#include "inhand/core/pose.hpp"

namespace inhand_sim {

/// The camera's settings. Off by default (the controller gets the exact pose
/// every cycle); the other defaults are a 30 Hz camera 50 ms late with 1 mm
/// and 0.02 rad of noise, and no occlusions.
struct CameraOptions {
  /// Use the camera. Off: CameraModel::poll() never returns a frame.
  bool enabled = false;
  /// Frame rate [Hz]: captures are due at the instants k / rate (k integer)
  /// of simulated time from the first poll on, each taken at the first poll at
  /// or after its instant; at most one per poll (a rate above the polling rate
  /// captures every poll).
  double rate = 30;
  /// From capture to delivery [s]: a frame is returned by the first poll at or
  /// after its capture time + latency.
  double latency = 0.05;
  /// Gaussian sigma on each coordinate of the position [m].
  double position_sigma = 0.001;
  /// Gaussian sigma on each component of the rotation vector of the
  /// orientation error [rad]: the frame's rotation is exp(n) R with n drawn
  /// per component and R the true rotation.
  double rotation_sigma = 0.02;
  /// Rate at which occlusion gaps start [1/s]: in each poll's interval dt of
  /// visibility a gap starts with probability 1 - exp(-rate dt) (a Poisson
  /// process per second of visibility). 0: never occluded.
  double occlusion_rate = 0;
  /// A gap lasts a duration drawn uniformly from [occlusion_min, occlusion_max]
  /// [s]; no frame is captured during it (frames already taken are still
  /// delivered). At least one poll is visible between two gaps.
  double occlusion_min = 0.1;
  double occlusion_max = 0.5;  ///< See occlusion_min [s].
  std::uint64_t seed = 1;      ///< Random seed (noise and occlusions).

  /// The defaults with the camera on.
  static CameraOptions defaults() {
    CameraOptions c;
    c.enabled = true;
    return c;
  }
};

/// One delivered camera frame.
struct CameraFrame {
  double stamp = 0;           ///< Capture time: the true pose is that of this poll [s].
  inhand::Pose<double> pose;  ///< The noisy object pose (palm frame).
};

/// The camera: polled every control cycle with the true object pose, it
/// captures, queues and delivers frames. Seeded, deterministic for a sequence
/// of polls.
class CameraModel {
 public:
  explicit CameraModel(const CameraOptions& options);

  /// One control cycle at time @p t [s] (non-decreasing from call to call)
  /// with the object's true pose @p true_pose now. Captures a frame when one is
  /// due and the object is not occluded, then returns the newest queued frame
  /// whose delivery time has come (older ready ones are dropped as
  /// superseded), or none.
  std::optional<CameraFrame> poll(double t, const inhand::Pose<double>& true_pose);

  /// The object was occluded at the last poll.
  bool occluded() const { return occluded_; }
  /// Frames captured, delivered and dropped as superseded so far.
  long captured() const { return captured_; }
  long delivered() const { return delivered_; }
  long superseded() const { return superseded_; }
  const CameraOptions& options() const { return options_; }

 private:
  CameraOptions options_;
  std::mt19937_64 noise_rng_, occlusion_rng_;
  std::deque<CameraFrame> queue_;
  long next_capture_ = 0;  ///< Index k of the next capture instant k / rate.
  bool first_poll_ = true, occluded_ = false;
  double last_t_ = 0, gap_end_ = 0;
  long captured_ = 0, delivered_ = 0, superseded_ = 0;
};

}  // namespace inhand_sim
