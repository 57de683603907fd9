// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/control_loop.hpp"

#include "inhand_sim/geometry_log.hpp"

#include <charconv>
#include <chrono>
#include <cmath>

namespace inhand_sim {

namespace {

/// Appends ",x" to @p line with @p digits significant digits (printf's %.<digits>g).
void appendG(std::string& line, double x, int digits) {
  char b[40];
  b[0] = ',';
  const auto r = std::to_chars(b + 1, b + sizeof b, x, std::chars_format::general, digits);
  line.append(b, r.ptr);
}

/// Appends ",n" to @p line.
void appendInt(std::string& line, int n) {
  char b[16];
  b[0] = ',';
  const auto r = std::to_chars(b + 1, b + sizeof b, n);
  line.append(b, r.ptr);
}

}  // namespace

CsvLog::CsvLog(const std::string& path, int fingers, int joints, const std::vector<std::string>& extra_columns)
    : file_(std::fopen(path.c_str(), "w")), fingers_(fingers), joints_(joints), extra_(int(extra_columns.size())) {
  if (!file_) return;
  std::fprintf(file_, "time,phase,obj_x,obj_y,obj_z,obj_rx,obj_ry,obj_rz");
  for (int f = 0; f < fingers; ++f) {
    std::fprintf(file_, ",f%d_valid,f%d_px,f%d_py,f%d_pz,f%d_nx,f%d_ny,f%d_nz,f%d_force", f, f, f, f, f, f, f, f);
    std::fprintf(file_,
                 ",f%d_true_contact,f%d_true_px,f%d_true_py,f%d_true_pz,f%d_true_nx,f%d_true_ny,f%d_true_nz,"
                 "f%d_true_force,f%d_true_tangential",
                 f, f, f, f, f, f, f, f, f);
  }
  for (int j = 0; j < joints; ++j) std::fprintf(file_, ",q%d", j);
  for (int j = 0; j < joints; ++j) std::fprintf(file_, ",q_target%d", j);
  for (const auto& name : extra_columns) std::fprintf(file_, ",%s", name.c_str());
  std::fprintf(file_, "\n");
}

CsvLog::~CsvLog() {
  if (file_) std::fclose(file_);
}

void CsvLog::write(const Cycle& c) {
  if (!file_) return;
  const Eigen::Vector3d r = inhand::logSO3<double>(c.object_pose.rotation);
  const Eigen::Vector3d& p = c.object_pose.translation;
  // std::to_chars with a precision formats as printf does (%.6f, %.9g, %.6g), without its cost.
  line_.clear();
  char b[400];  // %.6f of the largest double: 309 digits, the point and 6 more
  line_.append(b, std::to_chars(b, b + sizeof b, c.time, std::chars_format::fixed, 6).ptr);
  appendInt(line_, c.phase);
  for (double x : {p.x(), p.y(), p.z(), r.x(), r.y(), r.z()}) appendG(line_, x, 9);
  for (int f = 0; f < fingers_; ++f) {
    const Measurement& m = c.measured[std::size_t(f)];
    const ContactReading& t = c.truth[std::size_t(f)];
    appendInt(line_, int(m.valid));
    for (int k = 0; k < 3; ++k) appendG(line_, m.point[k], 9);
    for (int k = 0; k < 3; ++k) appendG(line_, m.normal[k], 6);
    appendG(line_, m.force, 6);
    appendInt(line_, int(t.in_contact));
    for (int k = 0; k < 3; ++k) appendG(line_, t.point[k], 9);
    for (int k = 0; k < 3; ++k) appendG(line_, t.normal[k], 6);
    appendG(line_, t.normal_force, 6);
    appendG(line_, t.tangential_force.norm(), 6);
  }
  for (int j = 0; j < joints_; ++j) appendG(line_, c.q[j], 9);
  for (int j = 0; j < joints_; ++j) appendG(line_, c.q_target.size() > j ? c.q_target[j] : 0.0, 9);
  for (int k = 0; k < extra_; ++k) appendG(line_, std::size_t(k) < c.extra.size() ? c.extra[std::size_t(k)] : 0.0, 9);
  line_ += '\n';
  std::fwrite(line_.data(), 1, line_.size(), file_);
  ++rows_;
}

ControlLoop::ControlLoop(Engine& sim, SensorModel& sensors, double period)
    : sim_(sim), sensors_(sensors), period_(period) {}

void ControlLoop::sense() {
  cycle_.time = sim_.time();
  cycle_.q = sim_.jointAngles();
  cycle_.object_pose = sim_.objectPose();
  cycle_.object_twist = sim_.objectTwist();
  cycle_.truth = sim_.contacts();
  cycle_.distal.clear();
  for (int f = 0; f < sim_.numFingers(); ++f) cycle_.distal.push_back(sim_.linkPose(f, sim_.numJoints(f) - 1));
  cycle_.measured = sensors_.measure(cycle_.truth, cycle_.distal);
}

int ControlLoop::runUntil(double t_end, const Controller& controller, int phase, CsvLog* log,
                          const std::function<bool(const Cycle&)>& done) {
  const auto start = std::chrono::steady_clock::now();
  int cycles = 0;
  // Whole periods on a fixed grid: t_k = k * period.
  while (sim_.time() < t_end - 1e-9) {
    sense();
    cycle_.phase = phase;
    cycle_.q_target = cycle_.q;
    cycle_.actuator_target.resize(0);
    cycle_.estimated_pose.reset();
    cycle_.desired_pose.reset();
    controller(cycle_);
    if (cycle_.actuator_target.size() > 0) {
      sim_.setActuatorTargets(cycle_.actuator_target);
    } else {
      sim_.setJointTargets(cycle_.q_target);
    }
    if (log) log->write(cycle_);
    if (geometry_) geometry_->write(cycle_);
    const double next = (std::floor(sim_.time() / period_ + 1e-6) + 1) * period_;
    const bool advanced = sim_.advanceTo(next);
    simulated_ += period_;
    ++cycles;
    if (!advanced || (done && done(cycle_))) break;
  }
  wall_ += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return cycles;
}

}  // namespace inhand_sim
