// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// paper_experiment: the paper's experiment with the inhand controller in
// the Simbody harness.
//
// Teaches: the three phases — 0) grasp the frozen object, 1) release it and
// stabilise (hold the pose), 2) manipulate it (translate along y, rotate about
// x of the grasp's reference frame, hold, or waypoints) — driven by one
// HierarchicalController::step() per 1 ms cycle from sensed contacts and the
// object pose; and how to read the per-phase tracking metrics.
//
//   paper_experiment                       # the paper's default: cylinder, translate then rotate
//   paper_experiment --object box --task rotate --noise paper --out results/box
//   paper_experiment --help
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <string>

#include "inhand_sim/cli.hpp"
#include "inhand_sim/stderr_filter.hpp"
#include "inhand_sim/summary.hpp"
#include "inhand_sim/verdict.hpp"

int main(int argc, char** argv) {
  inhand_sim::ExperimentOptions config;
  const auto fail = [](const std::string& message) {
    std::fprintf(stderr, "paper_experiment: %s (see --help)\n", message.c_str());
    return 2;
  };
  // --from-summary FILE: the arguments recorded in a run's summary.json, then
  // the others given here (later options override earlier ones; --out is not
  // recorded, so a replay writes where it is told).
  std::vector<std::string> given(argv + 1, argv + argc), run_args;
  for (std::size_t i = 0; i < given.size(); ++i) {
    if (given[i] != "--from-summary") {
      run_args.push_back(given[i]);
      continue;
    }
    if (i + 1 >= given.size()) return fail("--from-summary needs a summary.json");
    std::string error;
    const auto recorded = inhand_sim::commandLineFromSummary(given[++i], error);
    if (!error.empty()) return fail(error);
    run_args.insert(run_args.begin(), recorded.begin(), recorded.end());
  }
  const inhand_sim::ParsedArgs args = inhand_sim::parseExperimentArgs(run_args, config);
  if (args.help) {
    inhand_sim::printExperimentUsage(stdout);
    return 0;
  }
  if (args.markdown) {
    std::fputs(inhand_sim::experimentOptionsMarkdown().c_str(), stdout);
    return 0;
  }
  if (!args.ok) return fail(args.error);
  const std::string& out_dir = args.out_dir;
  // Output folder, with its missing parents.
  const std::string made = inhand_sim::makeDirectories(out_dir);
  if (!made.empty()) return fail(made);
  config.csv_path = out_dir + "/log.csv";
  if (config.geometry_every > 0) config.geometry_dir = out_dir;
  if (config.sim.engine == inhand_sim::EngineKind::kMujoco) config.mjcf_path = out_dir + "/mujoco_model.xml";

  inhand_sim::SimHand hand;
  std::string hand_error;
  if (!inhand_sim::findSimHand(config.hand.name, hand, hand_error)) return fail(hand_error);
  const auto& model = hand.model;
  std::printf(
      "inhand: the paper's experiment (%s, %s hand) — %s, %.0f g, task %s, noise %.1f mm / %.2f N%s, planner %s\n",
      inhand_sim::toString(config.sim.engine), config.hand.name.c_str(), inhand_sim::toString(config.sim.object.shape),
      1e3 * config.sim.object.mass, inhand_sim::toString(config.task.kind), 1e3 * config.sensing.noise.position_sigma,
      config.sensing.noise.force_sigma, config.sensing.noise.tactile_array ? ", tactile array" : "",
      config.controller.paper_planner ? "paper" : "general");
  if (config.hand.coupled)
    std::printf("coupled hand: J0 = J1 + J2 per finger, rigid split J1 = J2, actuator targets\n");
  if (config.controller.velocity_feedforward)
    std::printf(
        "position law: velocity feed-forward, the plan's motion at gain 1, kPp %.2f on the error (clipped to "
        "%.3f m/s, %.2f rad/s of error per cycle)\n",
        config.controller.kPp, config.controller.motion.max_linear_speed, config.controller.motion.max_angular_speed);
  else
    std::printf(
        "position law: the paper's, kPp %.2f of the step to the plan at t + dt (clipped to %.3f m/s, "
        "%.2f rad/s per cycle)\n",
        config.controller.kPp, config.controller.motion.max_linear_speed, config.controller.motion.max_angular_speed);
  for (const auto& o : config.hand.joint_limits)
    std::printf("joint limits changed: %s in [%.4f, %.4f] rad\n", o.joint.c_str(), o.lower, o.upper);
  const auto& camera = config.sensing.camera;
  if (camera.enabled)
    std::printf(
        "object pose from a camera: %.0f Hz, %.0f ms late, noise %.1f mm / %.3f rad, occlusion gaps %.2f per s; "
        "the latest frame held between frames\n",
        camera.rate, 1e3 * camera.latency, 1e3 * camera.position_sigma, camera.rotation_sigma, camera.occlusion_rate);
  if (config.sensing.tactile_only)
    std::printf("object pose: tactile-only, the exact pose at the hand-over, then the contacts' motion alone\n");
  // The integrator's repeated messages (one per failed step) are counted, not printed.
  inhand_sim::StderrFilter filter("paper_experiment: ");
  const auto r = inhand_sim::runExperiment(hand, config);
  filter.finish();
  if (r.plan.ok)
    std::printf(
        "grasp frame: y_r = (%.2f, %.2f, %.2f) in the palm frame (theta %.2f rad); gravity along -z_r; "
        "imbalance %.2f\n",
        r.plan.reference(0, 1), r.plan.reference(1, 1), r.plan.reference(2, 1),
        std::atan2(r.plan.reference(2, 1), r.plan.reference(1, 1)), r.plan.imbalance);
  if (r.plan.ok && inhand_sim::thumbOnMidline(config)) {
    const double thumb_shift = r.graspedPlan().thumb_shift;
    if (thumb_shift == 0)
      std::printf("grasp: the thumb on the fingers' midline\n");
    else
      std::printf("grasp: none with the thumb on the fingers' midline; the thumb %.1f mm along them from it\n",
                  1e3 * thumb_shift);
  }
  if (r.plan.ok && config.grasp.task_aware)
    std::printf(
        "grasp with room for the task: joint margin %.3f rad, %.3f rad over the task, fingertips %.1f mm "
        "short of it (rigid carry)\n",
        r.plan.joint_margin, r.plan.task_margin, 1e3 * r.plan.task_shortfall);
  if (config.grasp.on_pose != inhand_sim::GraspOnPose::kOff) {
    const auto& pp = r.pose_plan;
    if (!pp.ok)
      std::printf("grasp on the object's pose: not possible, planned postures used (%s)\n", pp.message.c_str());
    else if (config.grasp.on_pose == inhand_sim::GraspOnPose::kReplan)
      std::printf("grasp on the object's pose: re-planned, imbalance %.2f\n", pp.imbalance);
    else
      std::printf("grasp on the object's pose: carried %.0f %% of the way, imbalance %.2f\n", 100 * pp.carried,
                  pp.imbalance);
  }
  if (r.grasp.contact_time > 0) {
    std::printf("phase 0 (frozen): contact at %.3f s; forces", r.grasp.contact_time);
    for (int f : r.plan.fingers)
      std::printf(" %s %.2f/%.2f N", model.fingers[std::size_t(f)].name.c_str(), r.grasp.force[std::size_t(f)],
                  r.grasp.force_target[std::size_t(f)]);
    std::printf(
        "\n                  imbalance of the contacts as they are %.2f; net normal force %.2f N "
        "(friction carries it)\n",
        r.grasp.imbalance, r.grasp.net_normal_force);
  }
  std::printf("\n%-10s %8s %10s %10s %12s %10s %10s %12s\n", "phase", "time[s]", "task rms", "task max", "off-axis max",
              "pos max", "angle max", "force rms[N]");
  for (const auto& p : r.phases) {
    const bool rotate = p.name == "rotate";
    double force = 0;
    int n = 0;
    for (double e : p.rms_force_error)
      if (e > 0) force += e * e, ++n;
    std::printf("%-10s %8.2f %7.3f %s %7.3f %s %9.3f mm %7.3f mm %7.4f rad %9.3f\n", p.name.c_str(), p.end - p.start,
                rotate ? p.rms_task : 1e3 * p.rms_task, rotate ? "rad" : " mm", rotate ? p.max_task : 1e3 * p.max_task,
                rotate ? "rad" : " mm", 1e3 * p.max_off_axis, 1e3 * p.max_position, p.max_angle,
                n ? std::sqrt(force / n) : 0.0);
  }
  std::printf(
      "\n(translate: task = y_r error, off-axis = the rest of the position error; rotate: task = angle about\n"
      " x_r, angle max = the other angles; stabilise/hold: task = 0, angle = orientation error.)\n");
  if (camera.enabled)
    std::printf(
        "camera after the grasp: %ld frames, %ld cycles occluded; the controller's object estimate off by %.3f mm "
        "/ %.4f rad RMS\n",
        r.camera_frames, r.camera_occluded_cycles, 1e3 * r.camera_position_rms, r.camera_angle_rms);
  if (config.sensing.tactile_only)
    std::printf(
        "tactile-only after the grasp: the controller's object estimate off by %.3f mm / %.4f rad RMS, at most "
        "%.3f mm / %.4f rad, %.3f mm / %.4f rad at the end\n",
        1e3 * r.camera_position_rms, r.camera_angle_rms, 1e3 * r.estimate_max_position, r.estimate_max_angle,
        1e3 * r.estimate_final_position, r.estimate_final_angle);
  std::printf("dropped: %s; real-time factor %.2f; %ld cycles logged\n",
              r.dropped ? ("yes, at t = " + std::to_string(r.drop_time) + " s").c_str() : "no", r.real_time_factor,
              r.cycles);
  std::printf("real-time factor by phase: grasp %.2f", r.grasp_real_time_factor);
  for (const auto& p : r.phases) std::printf(", %s %.2f", p.name.c_str(), p.real_time_factor);
  std::printf("\n");
  if (!r.visualizer.empty()) std::printf("%s; %ld frames shown\n", r.visualizer.c_str(), r.visualizer_frames);
  const inhand_sim::Verdict verdict = inhand_sim::judgeRun(config, r);
  std::printf("verdict: %s\n", verdict.pass ? "pass" : "FAIL");
  for (const auto& c : verdict.checks)
    std::printf("  [%-4s] %-17s %s\n", c.pass ? "ok" : "FAIL", c.name.c_str(), c.detail.c_str());
  {
    std::ofstream json(out_dir + "/summary.json");
    json << inhand_sim::toJson(config, r, inhand_sim::withoutOutputOptions(run_args));
    if (!json) return fail("cannot write " + out_dir + "/summary.json");
  }
  std::printf("wrote %s/log.csv%s and %s/summary.json\n", out_dir.c_str(),
              config.geometry_dir.empty() ? "" : (", " + out_dir + "/geometry.csv").c_str(), out_dir.c_str());
  if (!r.ok) std::fprintf(stderr, "paper_experiment: %s\n", r.message.c_str());
  if (!r.simulator_error.empty()) return 3;  // the simulator stopped the run
  if (!verdict.pass) std::fprintf(stderr, "paper_experiment: %s\n", verdict.summary().c_str());
  return verdict.pass ? 0 : 1;
}
