// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The run's geometry for pictures of it (scripts/render_run.py): the hand's
/// link frames from the library's forward kinematics, the object's pose, the
/// controller's estimate and target, and each contact as measured and as
/// simulated, every k-th control cycle.
#pragma once

#include <cstdio>
#include <string>

#include "inhand/kinematics/hand_data.hpp"
#include "inhand_sim/control_loop.hpp"
#include "inhand_sim/engine.hpp"

namespace inhand_sim {

/// Writes DIR/geometry.csv, one row per logged cycle, and DIR/geometry.json,
/// what does not change: the fingers (names, joints, fingertip sphere
/// radius), the palm slab the harness has, the object's shape and size, the
/// gravity vector and the logging interval.
///
/// Row columns: time, phase; the object pose obj_x..obj_rz (position [m],
/// rotation vector [rad], palm frame); est_* (the controller's estimate) and
/// des_* (its target pose), NaN where the controller gave none; per finger f
/// and frame j (j = 0 .. joints - 1 the link frames, j = joints the tip
/// frame, then the fingertip sphere's centre) its origin f<f>_p<j>_x/y/z;
/// per finger the contact measured (f<f>_m_valid, point, normal, force) and
/// simulated (f<f>_t_contact, point, normal, the force vector on the object).
class GeometryLog {
 public:
  using Model = Engine::Model;

  /// Opens @p dir/geometry.csv and writes @p dir/geometry.json; @p every > 0
  /// cycles between rows (the first cycle, the first of each phase and then
  /// every every-th). Check ok(). The log keeps a copy of @p model.
  GeometryLog(const std::string& dir, const Model& model, const SimOptions& sim, int every);
  /// The same for a model of compile-time sizes.
  template <int Fingers, int MaxJoints>
  GeometryLog(const std::string& dir, const inhand::HandModel<double, Fingers, MaxJoints>& model, const SimOptions& sim,
              int every)
      : GeometryLog(dir, simModel(model), sim, every) {}
  ~GeometryLog();
  GeometryLog(const GeometryLog&) = delete;
  GeometryLog& operator=(const GeometryLog&) = delete;

  bool ok() const { return file_ != nullptr; }
  /// Why it is not ok() (empty when it is).
  const std::string& error() const { return error_; }
  /// Considers cycle @p c: writes a row when one is due.
  void write(const Cycle& c);
  /// Rows written.
  long rows() const { return rows_; }
  /// The link frames of the last cycle considered (forward kinematics of its q).
  const inhand::HandData<double, inhand::Dynamic, inhand::Dynamic>& frames() const { return data_; }

 private:
  const Model model_;
  inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> data_;
  std::FILE* file_ = nullptr;
  std::string error_;
  int every_ = 1, since_ = 0, last_phase_ = -1;
  long rows_ = 0;
};

}  // namespace inhand_sim
