// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The control-loop driver: a fixed control period; each cycle it reads the
/// simulation (true values) and the sensor model (measurements), hands them to
/// any controller, applies its joint targets and integrates one period. Every
/// cycle can be logged as a CSV row.
#pragma once

#include <cstdio>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "inhand_sim/sensors.hpp"

namespace inhand_sim {

/// What a controller sees in one cycle, and what the log records.
struct Cycle {
  double time = 0;                   ///< [s].
  int phase = 0;                     ///< Caller's phase label (0 grasp, 1 stabilise, 2 manipulate).
  Eigen::VectorXd q;                 ///< Measured joint angles [rad].
  inhand::Pose<double> object_pose;  ///< Object pose (exact: the paper's vision estimate).
  Eigen::Matrix<double, 6, 1> object_twist = Eigen::Matrix<double, 6, 1>::Zero();  ///< [m/s; rad/s].
  std::vector<ContactReading> truth;                                               ///< True contacts per finger.
  std::vector<Measurement> measured;                                               ///< Sensed contacts per finger.
  std::vector<inhand::Pose<double>> distal;                                        ///< Distal link poses (palm frame).
  Eigen::VectorXd q_target;  ///< Targets the controller chose [rad].
  /// Actuator targets (inhand::Actuation order) [rad]: when the controller
  /// sets them (non-empty), the loop commands these instead of q_target (which
  /// it still logs); reset to empty every cycle.
  Eigen::VectorXd actuator_target;
  std::vector<double> extra;  ///< The controller's own columns for the log (CsvLog's extra_columns).
  /// The controller's estimate of the object pose and the pose it is asked to
  /// hold, when the controller sets them (the geometry log records them).
  std::optional<inhand::Pose<double>> estimated_pose, desired_pose;
};

class GeometryLog;

/// Writes one CSV row per cycle (header first). Columns: time, phase, object
/// pose (x y z, rotation vector rx ry rz), per finger f: measured valid, point,
/// normal, force; true contact flag, point, normal, force; then q and q_target;
/// then the caller's extra columns (Cycle::extra, 0 where not set).
class CsvLog {
 public:
  /// Opens @p path for writing; check ok().
  CsvLog(const std::string& path, int fingers, int joints, const std::vector<std::string>& extra_columns = {});
  ~CsvLog();
  CsvLog(const CsvLog&) = delete;
  CsvLog& operator=(const CsvLog&) = delete;
  bool ok() const { return file_ != nullptr; }
  /// Appends one cycle.
  void write(const Cycle& c);
  /// Rows written.
  long rows() const { return rows_; }

 private:
  std::FILE* file_ = nullptr;
  int fingers_ = 0, joints_ = 0, extra_ = 0;
  long rows_ = 0;
  std::string line_;  ///< The row being written.
};

/// Fixed-period loop around an Engine and a SensorModel.
class ControlLoop {
 public:
  /// The controller: reads the cycle (all but q_target) and writes q_target.
  using Controller = std::function<void(Cycle&)>;

  ControlLoop(Engine& sim, SensorModel& sensors, double period = 1e-3);
  /// Runs whole periods until time >= @p t_end [s] (at least one cycle if
  /// t_end > now), until @p done (if given) returns true after a cycle, or
  /// until the simulation fails (Engine::error() says why).
  /// @return the number of cycles run.
  int runUntil(double t_end, const Controller& controller, int phase, CsvLog* log = nullptr,
               const std::function<bool(const Cycle&)>& done = {});
  /// The last cycle (inputs and the targets applied).
  const Cycle& last() const { return cycle_; }
  /// Control period [s].
  double period() const { return period_; }
  /// Every cycle also goes to @p log (nullptr: none; it must outlive the runs).
  void setGeometryLog(GeometryLog* log) { geometry_ = log; }
  /// Wall-clock seconds spent in runUntil() so far, and simulated seconds: their
  /// ratio is the real-time factor.
  double wallSeconds() const { return wall_; }
  double simulatedSeconds() const { return simulated_; }

 private:
  void sense();
  Engine& sim_;
  SensorModel& sensors_;
  double period_;
  Cycle cycle_;
  GeometryLog* geometry_ = nullptr;
  double wall_ = 0, simulated_ = 0;
};

}  // namespace inhand_sim
