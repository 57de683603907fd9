// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What the controller gets to see: the simulation's true contact readings
/// turned into measurements with the paper's Gaussian noise, contact dropouts,
/// or the quantisation of a tactile array.
#pragma once

#include <cstdint>
#include <random>
#include <vector>

#include "inhand_sim/engine.hpp"

namespace inhand_sim {

/// Sensor imperfections. All off by default (exact sensing).
struct NoiseOptions {
  double position_sigma = 0;       ///< Gaussian sigma on each coordinate of the contact point [m].
  double force_sigma = 0;          ///< Gaussian sigma on the normal force magnitude [N].
  double dropout_probability = 0;  ///< Per cycle and finger: probability that a contact starts a dropout.
  int dropout_cycles = 5;          ///< Cycles a dropout lasts (the contact is reported lost).
  /// Report the contact point as the centroid of the activated taxels (within
  /// 1.5 pitches of the true point) of a fingertip array, and the normal from
  /// the pad's known shape there.
  bool tactile_array = false;
  int taxels = 34;          ///< Taxels per fingertip (the Shadow tactile fingertip's 34).
  double pad_angle = 1.24;  ///< Half-angle of the spherical pad the taxels cover [rad] (~71 deg: 3 mm pitch).
  std::uint64_t seed = 1;   ///< Random seed.

  /// The paper's noise: 0.5 cm on contact positions, 0.3 N on force magnitudes.
  static NoiseOptions paper() {
    NoiseOptions p;
    p.position_sigma = 0.005;
    p.force_sigma = 0.3;
    return p;
  }
};

/// One finger's measurement as a controller would receive it (palm frame).
struct Measurement {
  bool valid = false;                                ///< Contact reported.
  Eigen::Vector3d point = Eigen::Vector3d::Zero();   ///< Contact point [m].
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();  ///< Unit normal, fingertip into object.
  double force = 0;                                  ///< Normal force magnitude [N].
};

/// Turns true readings into measurements; seeded, deterministic.
class SensorModel {
 public:
  /// @p model gives the fingertip spheres (taxel layout) of each finger.
  SensorModel(const SimModel& model, const NoiseOptions& params);
  /// The same for a model of compile-time sizes.
  template <int Fingers, int MaxJoints>
  SensorModel(const inhand::HandModel<double, Fingers, MaxJoints>& model, const NoiseOptions& params)
      : SensorModel(simModel(model), params) {}

  /// Measurements of this cycle from the true readings, using the distal link
  /// poses @p distal (palm frame, one per finger) for the tactile array.
  std::vector<Measurement> measure(const std::vector<ContactReading>& truth,
                                   const std::vector<inhand::Pose<double>>& distal);

  /// The taxel centres of finger @p f in its distal link frame.
  const std::vector<Eigen::Vector3d>& taxels(int f) const { return taxels_[std::size_t(f)]; }
  /// Mean distance between neighbouring taxels of finger @p f [m].
  double taxelPitch(int f) const;

 private:
  const SimModel model_;
  NoiseOptions params_;
  std::mt19937_64 rng_;
  std::vector<int> dropout_left_;
  std::vector<std::vector<Eigen::Vector3d>> taxels_;
};

}  // namespace inhand_sim
