// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/verdict.hpp"

#include <algorithm>
#include <cstdio>

namespace inhand_sim {

namespace {

template <typename... Args>
std::string format(const char* fmt, Args... args) {
  char buf[200];
  std::snprintf(buf, sizeof buf, fmt, args...);
  return buf;
}

/// The task phases a run of @p task has (after "stabilise").
int taskPhases(Task task) { return task == Task::kTranslateAndRotate ? 2 : 1; }

/// The tracking check of one task phase.
VerdictCheck tracking(const ExperimentOptions& config, const PhaseMetrics& p, const VerdictOptions& o) {
  VerdictCheck c;
  c.name = "tracking";
  const double pos = o.scale * positionTolerance(config, o);
  if (p.name == "translate") {
    c.pass = p.rms_task <= pos;
    c.detail = "translate: y RMS " + format("%.3g mm (limit %.3g mm)", 1e3 * p.rms_task, 1e3 * pos);
  } else if (p.name == "rotate") {
    const double lim = o.scale * rotationTolerance(config, o);
    c.pass = p.rms_task <= lim;
    c.detail = "rotate: angle RMS " + format("%.3g rad (limit %.3g rad)", p.rms_task, lim);
  } else if (p.name == "waypoints") {
    const double lim = o.scale * rotationTolerance(config, o);
    c.pass = p.rms_position <= pos && p.rms_angle <= lim;
    c.detail = "waypoints: position RMS " + format("%.3g mm (limit %.3g mm)", 1e3 * p.rms_position, 1e3 * pos) +
               ", angle RMS " + format("%.3g rad (limit %.3g rad)", p.rms_angle, lim);
  } else {  // hold
    const double lim_p = o.scale * o.hold_position_rms, lim_a = o.scale * o.hold_angle_rms;
    c.pass = p.rms_position <= lim_p && p.rms_angle <= lim_a;
    c.detail = p.name + ": position RMS " + format("%.3g mm (limit %.3g mm)", 1e3 * p.rms_position, 1e3 * lim_p) +
               ", angle RMS " + format("%.3g rad (limit %.3g rad)", p.rms_angle, lim_a);
  }
  return c;
}

}  // namespace

const VerdictCheck* Verdict::firstFailure() const {
  for (const auto& c : checks)
    if (!c.pass) return &c;
  return nullptr;
}

std::string Verdict::summary() const {
  if (pass) return "pass";
  std::string s = "fail:";
  for (const auto& c : checks)
    if (!c.pass) s += " " + c.name + " (" + c.detail + ");";
  s.pop_back();
  return s;
}

double positionTolerance(const ExperimentOptions& config, const VerdictOptions& options) {
  const NoiseOptions& n = config.sensing.noise;
  double tol = options.translate_rms;
  if (n.tactile_array) tol = std::max(tol, options.tactile_rms);
  if (config.sensing.camera.enabled) tol = std::max(tol, options.camera_rms);
  if (config.sensing.tactile_only) tol = std::max(tol, options.tactile_only_rms);
  if (n.position_sigma > 0 || n.force_sigma > 0) tol = std::max(tol, options.noisy_rms);
  return tol;
}

double rotationTolerance(const ExperimentOptions& config, const VerdictOptions& options) {
  double tol = options.rotate_rms;
  if (config.sensing.camera.enabled) tol = std::max(tol, options.camera_rotate_rms);
  if (config.sensing.tactile_only) tol = std::max(tol, options.tactile_only_rotate_rms);
  return tol;
}

Verdict judgeRun(const ExperimentOptions& config, const ExperimentResult& r, const VerdictOptions& o) {
  Verdict v;
  const bool simulated = r.simulator_error.empty();
  const bool grasped = simulated && r.grasp.contact_time > 0 && r.plan.ok;
  v.checks.push_back(
      {"grasped", grasped,
       grasped ? "every finger reached the object" : (r.message.empty() ? std::string("no grasp") : r.message)});
  const bool held = grasped && !r.dropped;
  v.checks.push_back({"not dropped", held,
                      !grasped    ? "not grasped"
                      : r.dropped ? format("dropped at t = %.3f s", r.drop_time)
                                  : "held to the end"});
  v.checks.push_back({"safe commands", grasped && r.bad_outputs == 0,
                      format("%d cycles with a non-finite or out-of-limit command", r.bad_outputs)});
  const double share = r.judged_cycles > 0 ? double(r.controlled_cycles) / double(r.judged_cycles) : 0.0;
  v.checks.push_back({"controller active", grasped && share >= o.min_controlled_share,
                      format("controlled %.1f %% of the cycles after the grasp (limit %.0f %%)", 100 * share,
                             100 * o.min_controlled_share)});
  const int expected = taskPhases(config.task.kind);
  int judged = 0;
  for (const PhaseMetrics& p : r.phases) {
    if (p.name == "stabilise") continue;
    v.checks.push_back(tracking(config, p, o));
    ++judged;
  }
  if (judged < expected || !r.ok)
    v.checks.push_back({"tracking", false,
                        judged < expected ? format("%d of %d task phases ran", judged, expected)
                                          : "the run did not complete (" + r.message + ")"});
  v.pass = v.firstFailure() == nullptr;
  return v;
}

}  // namespace inhand_sim
