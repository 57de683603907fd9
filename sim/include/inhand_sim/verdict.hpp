// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Whether a run did what it was asked: the checks a run of the paper's
/// experiment must pass (grasped, not dropped, safe commands, the controller
/// in control, the task tracked within its tolerance), shared by the demo and
/// the campaign.
#pragma once

#include <string>
#include <vector>

#include "inhand_sim/experiment.hpp"

namespace inhand_sim {

/// The tolerances of the task's tracking (docs/results.md states them), for
/// exact sensing; judgeRun() widens the position tolerance with the sensing.
struct VerdictOptions {
  double translate_rms = 0.5e-3;    ///< RMS of the y_r error of a translation, exact sensing [m].
  double tactile_rms = 1e-3;        ///< ... with the tactile array [m].
  double noisy_rms = 1.5e-3;        ///< ... with contact noise [m].
  double camera_rms = 1e-3;         ///< ... with the camera (SensingOptions::camera) [m].
  double rotate_rms = 0.01;         ///< RMS of the angle error about x_r of a rotation [rad].
  double camera_rotate_rms = 0.02;  ///< ... with the camera [rad].
  /// Tactile-only (SensingOptions::tactile_only): the estimator's drift is
  /// the task's error, up to 2 mm and 0.03 rad (docs/results.md) [m, rad].
  double tactile_only_rms = 2e-3;
  double tactile_only_rotate_rms = 0.03;  ///< See tactile_only_rms [rad].
  double hold_position_rms = 1e-3;        ///< RMS of the position error while holding [m].
  double hold_angle_rms = 0.01;           ///< RMS of the orientation error while holding [rad].
  /// Share of the cycles after the grasp in which the controller controlled the
  /// grasp (a usable status other than kNoGrasp and kStaleInput).
  double min_controlled_share = 0.9;
  /// Factor on every tracking tolerance (the campaign judges at 2).
  double scale = 1;
};

/// One check of a run.
struct VerdictCheck {
  std::string name;    ///< "grasped", "not dropped", "safe commands", "controller active", "tracking".
  bool pass = false;   ///< Met.
  std::string detail;  ///< The value and its limit, or what went wrong.
};

/// The judgement of one run.
struct Verdict {
  bool pass = false;                 ///< Every check met.
  std::vector<VerdictCheck> checks;  ///< In the order above; tracking once per task phase.
  /// The first failed check (nullptr when the run passed).
  const VerdictCheck* firstFailure() const;
  /// "pass", or "fail: " and the failed checks with their details.
  std::string summary() const;
};

/// The tolerance on the position RMS of the task for @p config's sensing [m]
/// (before VerdictOptions::scale): the largest of those that apply (exact,
/// tactile, camera, tactile-only, contact noise).
double positionTolerance(const ExperimentOptions& config, const VerdictOptions& options = {});
/// The tolerance on the rotation RMS of the task [rad] (before the scale):
/// with the camera camera_rotate_rms, tactile-only tactile_only_rotate_rms,
/// else rotate_rms.
double rotationTolerance(const ExperimentOptions& config, const VerdictOptions& options = {});

/// Judges @p result of a run of @p config. A run that the simulator stopped
/// or that was not grasped fails the later checks too (nothing to judge).
Verdict judgeRun(const ExperimentOptions& config, const ExperimentResult& result, const VerdictOptions& options = {});

}  // namespace inhand_sim
