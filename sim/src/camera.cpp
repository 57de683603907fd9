// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/camera.hpp"

#include <algorithm>
#include <cmath>

#include "inhand/core/so3.hpp"

namespace inhand_sim {

namespace {

/// Tolerance on time comparisons [s]: polls on a grid of k * period land on
/// capture and delivery instants despite rounding.
constexpr double kTimeTolerance = 1e-9;

/// An engine for stream @p stream of @p seed: the noise and the occlusions
/// draw from separate streams, so that one does not shift the other.
std::mt19937_64 engine(std::uint64_t seed, std::uint32_t stream) {
  std::seed_seq s{std::uint32_t(seed & 0xffffffffu), std::uint32_t(seed >> 32), stream};
  return std::mt19937_64(s);
}

}  // namespace

CameraModel::CameraModel(const CameraOptions& options)
    : options_(options), noise_rng_(engine(options.seed, 1)), occlusion_rng_(engine(options.seed, 2)) {}

std::optional<CameraFrame> CameraModel::poll(double t, const inhand::Pose<double>& true_pose) {
  if (!options_.enabled) return std::nullopt;
  const double dt = first_poll_ ? 0.0 : t - last_t_;
  if (first_poll_ && options_.rate > 0)  // instants before the first poll are not captured
    next_capture_ = long(std::ceil((t - kTimeTolerance) * options_.rate));
  first_poll_ = false;
  last_t_ = t;

  // Occlusion: a gap ends at the first poll at or after its end, which is
  // visible; otherwise one may start in the interval since the last poll.
  if (occluded_) {
    if (t >= gap_end_ - kTimeTolerance) occluded_ = false;
  } else if (options_.occlusion_rate > 0 && dt > 0) {
    std::uniform_real_distribution<double> uniform(0.0, 1.0);
    if (uniform(occlusion_rng_) < 1.0 - std::exp(-options_.occlusion_rate * dt)) {
      std::uniform_real_distribution<double> length(options_.occlusion_min, options_.occlusion_max);
      occluded_ = true;
      gap_end_ = t + length(occlusion_rng_);
    }
  }

  // Capture: due at next_capture_ / rate; the next one is the first instant after t.
  if (options_.rate > 0 && t >= double(next_capture_) / options_.rate - kTimeTolerance) {
    if (!occluded_) {
      std::normal_distribution<double> gauss(0.0, 1.0);
      Eigen::Vector3d dp, dr;
      for (int i = 0; i < 3; ++i) dp[i] = options_.position_sigma * gauss(noise_rng_);
      for (int i = 0; i < 3; ++i) dr[i] = options_.rotation_sigma * gauss(noise_rng_);
      CameraFrame frame;
      frame.stamp = t;
      frame.pose.translation = true_pose.translation + dp;
      frame.pose.rotation = inhand::expSO3<double>(dr) * true_pose.rotation;
      queue_.push_back(frame);
      ++captured_;
    }
    const long after = long(std::floor((t + kTimeTolerance) * options_.rate)) + 1;
    next_capture_ = std::max(next_capture_ + 1, after);
  }

  // Delivery: the newest frame that is due; older due ones are superseded.
  std::optional<CameraFrame> out;
  while (!queue_.empty() && t >= queue_.front().stamp + options_.latency - kTimeTolerance) {
    if (out) ++superseded_;
    out = queue_.front();
    queue_.pop_front();
  }
  if (out) ++delivered_;
  return out;
}

}  // namespace inhand_sim
