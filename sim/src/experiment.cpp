// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/experiment.hpp"

#include "inhand_sim/geometry_log.hpp"
#include "inhand_sim/mujoco_engine.hpp"
#include "inhand_sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <memory>
#include <optional>

#include <nlohmann/json.hpp>

#include "hand_size.hpp"
#include "inhand/version.hpp"
#include "inhand_sim/verdict.hpp"

namespace inhand_sim {

namespace {

/// The controller presets' hand (libraryControllerDefaults()).
using PresetModel = inhand::ShadowHandModel<double>;
using PresetController = inhand::HierarchicalController<double, 5, 5>;

enum class Measure { kHold, kTranslate, kRotate };

/// Simulated seconds per wall second (0 when no wall time passed).
double rate(double simulated, double wall) { return wall > 0 ? simulated / wall : 0.0; }

/// Accumulates one phase's errors.
struct Accumulator {
  PhaseMetrics m;
  Measure measure = Measure::kHold;
  Eigen::Vector3d x_r, y_r;
  long n = 0, nf = 0;
  double sum_task = 0, sum_pos = 0, sum_angle = 0;
  std::vector<double> sum_force;
  std::vector<long> n_force;

  template <typename Output>
  void add(const inhand::Pose<double>& measured, const inhand::Pose<double>& desired, const Cycle& c,
           const Output& out) {
    const Eigen::Vector3d ep = measured.translation - desired.translation;
    const Eigen::Vector3d er = inhand::logSO3<double>(measured.rotation * desired.rotation.transpose());
    double task = 0, off = ep.norm(), angle = er.norm();
    if (measure == Measure::kTranslate) {
      task = ep.dot(y_r);
      off = (ep - task * y_r).norm();
    } else if (measure == Measure::kRotate) {
      task = er.dot(x_r);
      angle = (er - task * x_r).norm();
    }
    ++n;
    sum_task += task * task;
    m.max_task = std::max(m.max_task, std::abs(task));
    m.max_off_axis = std::max(m.max_off_axis, off);
    sum_pos += ep.squaredNorm();
    m.max_position = std::max(m.max_position, ep.norm());
    sum_angle += angle * angle;
    m.max_angle = std::max(m.max_angle, angle);
    m.final_position = ep.norm();
    m.final_angle = er.norm();
    if (sum_force.empty()) {
      sum_force.assign(c.truth.size(), 0.0);
      n_force.assign(c.truth.size(), 0);
    }
    for (std::size_t f = 0; f < c.truth.size(); ++f) {
      if (!out.finger[f].active || !c.truth[f].in_contact) continue;
      const double e = c.truth[f].normal_force - out.finger[f].force_target;
      sum_force[f] += e * e;
      ++n_force[f];
    }
  }
  PhaseMetrics finish(double end) {
    m.end = end;
    if (n > 0) {
      m.rms_task = std::sqrt(sum_task / double(n));
      m.rms_position = std::sqrt(sum_pos / double(n));
      m.rms_angle = std::sqrt(sum_angle / double(n));
    }
    m.rms_force_error.assign(sum_force.size(), 0.0);
    for (std::size_t f = 0; f < sum_force.size(); ++f)
      m.rms_force_error[f] = n_force[f] ? std::sqrt(sum_force[f] / double(n_force[f])) : 0.0;
    return m;
  }
};

}  // namespace

const char* toString(Task t) {
  switch (t) {
    case Task::kTranslate:
      return "translate";
    case Task::kRotate:
      return "rotate";
    case Task::kTranslateAndRotate:
      return "translate+rotate";
    case Task::kHold:
      return "hold";
    case Task::kWaypoints:
      return "waypoints";
  }
  return "unknown";
}

namespace {

/// The Shadow hand the controller presets are sized for, built once.
const PresetModel& presetModel() {
  static const PresetModel model = inhand::shadowHand<double>();
  return model;
}

}  // namespace

const inhand::ControllerOptions<double, 5, 5>& libraryControllerDefaults() {
  static const PresetController::Options defaults(presetModel());
  return defaults;
}

void usePaperLaw(ExperimentOptions& config) {
  const PresetController::Options paper = PresetController::Options::paper(presetModel());
  config.controller.kPp = paper.gains[0].kPp;
  config.controller.velocity_feedforward = paper.velocity_feedforward;
  config.controller.motion = paper.motion;
}

const char* toString(GraspOnPose g) {
  return g == GraspOnPose::kCarry ? "carry" : g == GraspOnPose::kReplan ? "replan" : "off";
}

const char* toString(ThumbMidline t) {
  return t == ThumbMidline::kOn ? "on" : t == ThumbMidline::kOff ? "off" : "auto";
}

const char* toString(PalmRoom p) { return p == PalmRoom::kTask ? "task" : "start"; }

bool thumbOnMidline(const ExperimentOptions& config) {
  return config.grasp.thumb_midline == ThumbMidline::kOn ||
         (config.grasp.thumb_midline == ThumbMidline::kAuto && config.sensing.tactile_only);
}

std::vector<inhand::Pose<double>> taskDisplacements(const ExperimentOptions& config) {
  std::vector<inhand::Pose<double>> moves;
  const auto translation = [&] {
    inhand::Pose<double> m;
    m.translation = config.task.translation * Eigen::Vector3d::UnitY();
    moves.push_back(m);
  };
  const auto rotation = [&] {
    inhand::Pose<double> m;
    m.rotation = inhand::rotationAboutAxis<double>(Eigen::Vector3d::UnitX(), config.task.rotation);
    moves.push_back(m);
  };
  switch (config.task.kind) {
    case Task::kTranslate:
      translation();
      break;
    case Task::kRotate:
      rotation();
      break;
    case Task::kTranslateAndRotate:
      translation();
      rotation();
      break;
    case Task::kHold:
      break;
    case Task::kWaypoints:
      for (std::size_t k = 0; k < std::min(config.task.waypoints.size(), kMaxWaypoints); ++k) {
        inhand::Pose<double> m;
        m.rotation = inhand::expSO3<double>(config.task.waypoints[k].rotation);
        m.translation = config.task.waypoints[k].translation;
        moves.push_back(m);
      }
      break;
  }
  return moves;
}

namespace {

/// The experiment on @p hand, whose model @p model is at the size the
/// controller runs (detail::withHandSize()).
template <typename Model>
ExperimentResult runExperimentOn(const Model& model, const SimHand& hand, const ExperimentOptions& config) {
  using Controller = inhand::HierarchicalController<double, Model::kFingers, Model::kMaxJoints>;
  using Trajectory = typename Controller::Trajectory;
  ExperimentResult result;
  GraspPlanOptions plan_options;
  plan_options.coupled = config.hand.coupled;
  if (config.grasp.task_aware) plan_options.task = taskDisplacements(config);
  plan_options.thumb_midline = thumbOnMidline(config);
  result.plan = planGrasp(hand, config.sim.object, plan_options);
  if (!result.plan.ok) {
    result.message = "grasp planning failed: " + result.plan.message;
    return result;
  }
  const GraspPlan& plan = result.plan;
  SimOptions sim_config = config.sim;
  sim_config.palm_face_y = hand.grasp.palm_face_y;
  result.palm_shift =  // (an offset: a grasp not where it was planned)
      placeForGrasp(
          sim_config, plan, config.grasp.object_offset,
          config.grasp.palm_room == PalmRoom::kTask ? taskDisplacements(config) : std::vector<inhand::Pose<double>>{});
  sim_config.coupled_joints = config.hand.coupled;
  const std::unique_ptr<Engine> engine = makeEngine(hand.model, sim_config);
  Engine& sim = *engine;
  if (const auto* mujoco = dynamic_cast<const MujocoSimulation*>(engine.get()); mujoco && !config.mjcf_path.empty()) {
    std::ofstream mjcf(config.mjcf_path);
    mjcf << mujoco->xml();
  }
  result.visualizer = sim.visualizerStatus();
  if (!sim.error().empty()) {
    result.simulator_error = result.message = sim.error();
    return result;
  }
  SensorModel sensors(hand.model, config.sensing.noise);
  ControlLoop loop(sim, sensors, config.controller.period);
  std::unique_ptr<GeometryLog> geometry;
  if (!config.geometry_dir.empty()) {
    geometry = std::make_unique<GeometryLog>(config.geometry_dir, hand.model, sim_config, config.geometry_every);
    if (!geometry->ok()) {
      result.message = geometry->error();
      return result;
    }
    loop.setGeometryLog(geometry.get());
  }
  std::unique_ptr<CsvLog> log;
  if (!config.csv_path.empty()) {
    std::vector<std::string> extra;
    for (int f = 0; f < model.numFingers(); ++f) extra.push_back("f" + std::to_string(f) + "_force_target");
    for (const char* part : {"pos", "force", "total"})
      for (const char* axis : {"x", "y", "z"}) extra.push_back(std::string("th_u_") + part + "_" + axis);
    for (const char* c : {"des_x", "des_y", "des_z", "des_rx", "des_ry", "des_rz", "status"}) extra.push_back(c);
    for (int f = 0; f < model.numFingers(); ++f) extra.push_back("f" + std::to_string(f) + "_slip");
    extra.push_back("grip_scale");
    for (const char* c : {"load_x", "load_y", "load_z"}) extra.push_back(c);
    if (config.sensing.camera.enabled)  // the pose the controller got, beside the true obj_* columns
      for (const char* c :
           {"cam_x", "cam_y", "cam_z", "cam_rx", "cam_ry", "cam_rz", "cam_stamp", "cam_new", "cam_occluded"})
        extra.push_back(c);
    if (config.sensing.estimated())  // the controller's estimate of it
      for (const char* c : {"est_x", "est_y", "est_z", "est_rx", "est_ry", "est_rz"}) extra.push_back(c);
    log = std::make_unique<CsvLog>(config.csv_path, model.numFingers(), model.nq(), extra);
    if (!log->ok()) {
      result.message = "cannot write " + config.csv_path;
      return result;
    }
  }

  // Phase 0: grasp the frozen object.
  if (config.grasp.on_pose != GraspOnPose::kOff)  // the object's pose is measured: grasp it there
    result.pose_plan = config.grasp.on_pose == GraspOnPose::kCarry
                           ? moveGraspPlan(hand, plan, sim_config.object, plan_options)
                           : replanGrasp(hand, plan, sim_config.object, plan_options);
  const double release_scale = config.controller.releaseScale();
  GraspOptions squeeze = config.grasp.options;
  squeeze.grip_force *= release_scale;  // the release grip: the controller relaxes it
  squeeze.max_finger_force = config.controller.max_finger_force;
  result.grasp = runGrasp(sim, loop, hand, result.graspedPlan(), squeeze, log.get());
  if (!sim.error().empty()) {
    result.simulator_error = sim.error();
    result.message = "simulator: " + sim.error();
    return result;
  }
  if (result.grasp.contact_time == 0) {
    result.message = "grasp failed: " + result.grasp.message;
    return result;
  }

  // The inhand controller.
  typename Controller::Options cc(model);
  cc.period = config.controller.period;
  for (auto& g : cc.gains) {
    g.kPp = config.controller.kPp;
    g.kPf = config.controller.kPf;
    g.kIf = config.controller.kIf;
  }
  for (auto& f : cc.desired_force) f = config.grasp.options.grip_force;
  if (config.grasp.options.balance_moment)  // hold the squeeze's balanced shares (the grip adaptation scales them)
    for (int f : plan.fingers)
      cc.desired_force[std::size_t(f)] =
          result.grasp.force_target[std::size_t(f)] / (release_scale * result.grasp.squeeze_cut);
  cc.planner.type =
      config.controller.paper_planner ? inhand::ForcePlannerType::kOpposing : inhand::ForcePlannerType::kGeneral;
  cc.planner.balance_weight = config.controller.balance_weight;
  cc.planner.balance_moment = config.controller.balance_moment;
  cc.force_rigid_rejection = config.controller.force_rigid_rejection;
  cc.ik.use_couplings = config.hand.coupled;
  cc.grip.enabled = config.controller.grip_adaptation || release_scale > 1;
  cc.grip.max_finger_force = config.controller.max_finger_force;
  if (release_scale > 1) {
    cc.grip.start_scale = release_scale;
    cc.grip.relax_delay = config.controller.relax_delay;
    cc.grip.relax_rate = config.controller.relax_rate;
    cc.grip.relax_once = config.controller.relax_once;
    if (cc.grip.max_scale < release_scale) cc.grip.max_scale = release_scale;
    // The slip trigger alone unless --grip-adapt asks for both: the object
    // settling at the release is the position loop's to correct.
    if (!config.controller.grip_adaptation) cc.grip.position_error = std::numeric_limits<double>::infinity();
  }
  cc.motion = config.controller.motion;
  cc.velocity_feedforward = config.controller.velocity_feedforward;
  cc.load = config.controller.load;
  cc.estimation.gain = config.controller.estimator_gain;
  cc.estimation.point_smoothing = config.controller.estimator_smoothing;
  {
    double sum = 0, largest = 0;
    for (double d : cc.desired_force) sum += d, largest = std::max(largest, d);
    result.grip_share_ratio = largest > 0 ? sum / largest : 0;
  }
  double grip_sum = 0;
  Controller controller(model, cc);
  // Hand over from the squeeze: the servo targets hold the grip's preload.
  if (!config.controller.cold_start) (void)controller.setStartCommand(result.grasp.q_target);
  typename Controller::Input in(model);
  typename Controller::Output out(model);
  const inhand::Pose<double> p0 = sim.objectPose();
  const Eigen::Vector3d x_r = plan.reference.col(0), y_r = plan.reference.col(1);
  Trajectory trajectory = Trajectory::hold(p0);
  if (!controller.setTrajectory(trajectory)) {
    result.message = "the object's pose after the grasp is not a valid pose to hold";
    return result;
  }
  Accumulator* acc = nullptr;
  int worst = 0;
  // The camera (SensingOptions::camera): each delivered frame goes to the
  // controller with its capture time, which fuses it into its object estimate
  // (propagated by the contacts' motion in between); cycles without a frame
  // give no pose. The first cycle gives the exact pose at the hand-over (the
  // object is frozen where the grasp was planned). Tactile-only: that first
  // pose and no frame after it.
  const bool use_camera = config.sensing.estimated();
  const bool camera_frames = config.sensing.camera.enabled && !config.sensing.tactile_only;
  bool camera_started = false;
  CameraModel camera(config.sensing.camera);
  CameraFrame held;
  held.stamp = -1;
  bool frame_new = false;
  double camera_sum_pos = 0, camera_sum_angle = 0;
  long camera_n = 0;
  // Faults (phase 2): their state.
  const FaultOptions& faults = config.faults;
  double t2 = -1;  // start of phase 2
  typename Controller::Input stale_in(model);
  int stale_left = 0;
  bool stale_started = false, impulse_done = false;
  Eigen::Vector3d applied_force = Eigen::Vector3d::Zero();
  Eigen::VectorXd stuck_q, last_cmd;
  const Eigen::VectorXd lower = model.lowerLimits(), upper = model.upperLimits();
  double release_time = -1;
  const auto step = [&](Cycle& c) {
    if (release_time >= 0 && c.time <= release_time + kReleaseWindow + 1e-9)
      result.release_speed = std::max(result.release_speed, c.object_twist.head<3>().norm());
    in.q = c.q;
    in.time = c.time;
    in.sensor_time = c.time;  // stamped: the controller checks their age
    in.object_pose = c.object_pose;
    if (use_camera) {
      const std::optional<CameraFrame> frame =
          camera_frames ? camera.poll(c.time, c.object_pose) : std::optional<CameraFrame>();
      frame_new = frame.has_value();
      if (frame_new) {
        held = *frame;
      } else if (held.stamp < 0) {
        held.pose = c.object_pose;
        held.stamp = c.time;
      }
      in.object_pose_valid = frame_new || !camera_started;
      in.object_pose_time = camera_started ? held.stamp : std::numeric_limits<double>::quiet_NaN();
      in.object_pose = camera_started ? held.pose : c.object_pose;
      camera_started = true;
      if (c.phase > 0) {
        result.camera_frames += frame_new ? 1 : 0;
        result.camera_occluded_cycles += camera.occluded() ? 1 : 0;
      }
    }
    for (std::size_t f = 0; f < c.measured.size(); ++f) {
      in.contact[f].valid = c.measured[f].valid;
      in.contact[f].point = c.measured[f].point;
      in.contact[f].normal = c.measured[f].normal;
      in.contact[f].force = c.measured[f].force;
    }
    const double t_rel = t2 >= 0 ? c.time - t2 : -1;
    // Stale data: the measurement of the cycle before the fault, again and again.
    if (t_rel >= 0 && faults.stale_cycles > 0 && faults.stale_start >= 0 && !stale_started &&
        t_rel >= faults.stale_start - 1e-9) {
      stale_started = true;
      stale_left = faults.stale_cycles;
    }
    const bool stale = stale_left > 0;
    if (stale) {
      --stale_left;
      ++result.stale_cycles_injected;
      stale_in.time = c.time;
    } else {
      stale_in = in;  // the latest fresh measurement
    }
    // Impulse and added weight: the object's external force this cycle.
    Eigen::Vector3d force = Eigen::Vector3d::Zero();
    if (t_rel >= 0 && faults.mass_change_time >= 0 && t_rel >= faults.mass_change_time - 1e-9)
      force += faults.added_mass * sim_config.gravity_vector;
    if (t_rel >= 0 && faults.impulse_time >= 0 && !impulse_done && t_rel >= faults.impulse_time - 1e-9) {
      impulse_done = true;
      force += plan.reference * faults.impulse / config.controller.period;
    }
    if (force != applied_force) {
      sim.setObjectExternalForce(force);
      applied_force = force;
    }
    const inhand::ControllerStatus s = controller.step(stale ? stale_in : in, out);
    if (use_camera && c.phase > 0) {  // the pose the controller used: its estimate
      const inhand::Pose<double>& e = out.estimated_pose;
      const double position = (e.translation - c.object_pose.translation).norm();
      const double angle = inhand::logSO3<double>(e.rotation * c.object_pose.rotation.transpose()).norm();
      camera_sum_pos += position * position;
      camera_sum_angle += angle * angle;
      ++camera_n;
      result.estimate_max_position = std::max(result.estimate_max_position, position);
      result.estimate_max_angle = std::max(result.estimate_max_angle, angle);
      result.estimate_final_position = position;
      result.estimate_final_angle = angle;
    }
    c.q_target = out.q_target;
    // A stuck finger: its servos keep the targets they had when it stuck.
    const bool stuck = t_rel >= 0 && faults.stuck_finger >= 0 && t_rel >= faults.stuck_start - 1e-9 &&
                       t_rel < faults.stuck_start + faults.stuck_duration;
    if (stuck) {
      const int o = model.fingerOffset(faults.stuck_finger);
      const int n = model.fingers[std::size_t(faults.stuck_finger)].numJoints();
      if (stuck_q.size() == 0) stuck_q = (last_cmd.size() ? last_cmd : c.q_target).segment(o, n);
      c.q_target.segment(o, n) = stuck_q;
    }
    last_cmd = c.q_target;
    if (config.hand.coupled) {  // the servos take actuator targets
      SimActuation::JointVector a;
      (void)sim.actuation().toActuators(c.q_target, a);
      c.actuator_target = a;
    }
    if (c.phase > 0) {
      ++result.judged_cycles;
      if (inhand::isUsable(s) && s != inhand::ControllerStatus::kNoGrasp && s != inhand::ControllerStatus::kStaleInput)
        ++result.controlled_cycles;
      result.flags_seen |= out.flags;
      if (s == inhand::ControllerStatus::kStaleInput) ++result.stale_cycles_reported;
      for (std::size_t f = 0; f < c.truth.size(); ++f)
        result.hidden_contacts += c.truth[f].in_contact && !c.measured[f].valid ? 1 : 0;
      double total = 0;
      for (const auto& fo : out.finger) {
        if (!fo.active) continue;
        total += fo.force_target;
        result.max_force_target = std::max(result.max_force_target, fo.force_target);
      }
      grip_sum += total;
      const bool finite = out.q_target.allFinite() && out.qdot.allFinite() && out.actuator_target.allFinite();
      if (!finite || (out.q_target.array() < lower.array()).any() || (out.q_target.array() > upper.array()).any())
        ++result.bad_outputs;
    }
    if (c.phase > 0 && std::abs(int(s)) > std::abs(worst) && s != inhand::ControllerStatus::kDamped &&
        s != inhand::ControllerStatus::kVelocityLimited)
      worst = int(s);
    const inhand::Pose<double> desired = trajectory.evaluate(c.time).pose;
    c.desired_pose = desired;
    if (use_camera) c.estimated_pose = out.estimated_pose;
    if (acc) acc->add(c.object_pose, desired, c, out);
    if (log) {  // the controller's side of the log row
      c.extra.clear();
      for (std::size_t f = 0; f < c.truth.size(); ++f) c.extra.push_back(out.finger[f].force_target);
      const auto& v = out.finger[std::size_t(plan.thumb)].velocity;
      for (const Eigen::Vector3d& part : {v.position_part, v.force_part, v.total})
        for (int k = 0; k < 3; ++k) c.extra.push_back(part[k]);
      const Eigen::Vector3d r = inhand::logSO3<double>(desired.rotation);
      for (int k = 0; k < 3; ++k) c.extra.push_back(desired.translation[k]);
      for (int k = 0; k < 3; ++k) c.extra.push_back(r[k]);
      c.extra.push_back(double(int(s)));
      for (std::size_t f = 0; f < c.truth.size(); ++f) c.extra.push_back(out.finger[f].slip_speed);
      c.extra.push_back(out.grip_scale);
      for (int k = 0; k < 3; ++k) c.extra.push_back(out.load_force[k]);
      if (camera_frames) {
        const Eigen::Vector3d rc = inhand::logSO3<double>(held.pose.rotation);
        for (int k = 0; k < 3; ++k) c.extra.push_back(held.pose.translation[k]);
        for (int k = 0; k < 3; ++k) c.extra.push_back(rc[k]);
        c.extra.push_back(held.stamp);
        c.extra.push_back(frame_new ? 1.0 : 0.0);
        c.extra.push_back(camera.occluded() ? 1.0 : 0.0);
      }
      if (use_camera) {
        const Eigen::Vector3d re = inhand::logSO3<double>(out.estimated_pose.rotation);
        for (int k = 0; k < 3; ++k) c.extra.push_back(out.estimated_pose.translation[k]);
        for (int k = 0; k < 3; ++k) c.extra.push_back(re[k]);
      }
    }
    int contacts = 0;
    for (const auto& t : c.truth) contacts += t.in_contact ? 1 : 0;
    if (!result.dropped && !sim.objectFrozen() &&
        (contacts < 2 || (c.object_pose.translation - desired.translation).norm() > 0.02)) {
      result.dropped = true;
      result.drop_time = c.time;
    }
  };
  // The controller takes over on the frozen object (its integrals settle), then release.
  loop.runUntil(sim.time() + 0.1, step, 0, log.get());
  sim.unfreezeObject();
  release_time = sim.time();
  result.grasp_real_time_factor = rate(loop.simulatedSeconds(), loop.wallSeconds());

  std::string refused;  // a phase whose trajectory the controller refused (NaN, negative times)
  const auto run_phase = [&](const std::string& name, const Trajectory& t, Measure measure, int phase) {
    if (!sim.error().empty()) return;  // the simulation stopped
    trajectory = t;
    if (!controller.setTrajectory(t)) {
      if (refused.empty()) refused = name;
      return;
    }
    Accumulator a;
    a.m.name = name;
    a.m.start = sim.time();
    a.measure = measure;
    a.x_r = x_r;
    a.y_r = y_r;
    acc = &a;
    if (phase == 2 && t2 < 0) t2 = result.phase2_start = sim.time();
    const double wall0 = loop.wallSeconds(), simulated0 = loop.simulatedSeconds();
    loop.runUntil(t.startTime() + std::max(t.duration(), 1e-3), step, phase, log.get(),
                  [&](const Cycle&) { return result.dropped; });
    acc = nullptr;
    result.phases.push_back(a.finish(sim.time()));
    result.phases.back().real_time_factor = rate(loop.simulatedSeconds() - simulated0, loop.wallSeconds() - wall0);
  };
  Trajectory hold(p0, sim.time());
  hold.holdFor(config.task.stabilise_time);
  run_phase("stabilise", hold, Measure::kHold, 1);
  const auto translate = [&] {
    if (result.dropped) return;
    run_phase("translate",
              inhand::reciprocatingTranslation<double>(p0, sim.time(), y_r, config.task.translation,
                                                       config.task.move_time, config.task.pause),
              Measure::kTranslate, 2);
  };
  const auto rotate = [&] {
    if (result.dropped) return;
    run_phase("rotate",
              inhand::rotateAndReturn<double>(p0, sim.time(), x_r, p0.translation, config.task.rotation,
                                              config.task.move_time, config.task.pause),
              Measure::kRotate, 2);
  };
  switch (config.task.kind) {
    case Task::kTranslate:
      translate();
      break;
    case Task::kRotate:
      rotate();
      break;
    case Task::kTranslateAndRotate:
      translate();
      rotate();
      break;
    case Task::kHold: {
      Trajectory t(p0, sim.time());
      t.holdFor(config.task.hold_time);
      if (!result.dropped) run_phase("hold", t, Measure::kHold, 2);
      break;
    }
    case Task::kWaypoints: {
      Trajectory t(p0, sim.time());
      const std::size_t n = std::min(config.task.waypoints.size(), kMaxWaypoints);
      for (std::size_t k = 0; k < n; ++k) {
        const Waypoint& w = config.task.waypoints[k];
        inhand::Pose<double> target;
        target.rotation = inhand::expSO3<double>(plan.reference * w.rotation) * p0.rotation;
        target.translation = p0.translation + plan.reference * w.translation;
        t.moveTo(target, w.duration);
      }
      t.holdFor(config.task.pause);
      if (!result.dropped) run_phase("waypoints", t, Measure::kHold, 2);
      break;
    }
  }
  result.worst_status = worst;
  if (result.judged_cycles > 0) result.grip_total_mean = grip_sum / double(result.judged_cycles);
  if (camera_n > 0) {
    result.camera_position_rms = std::sqrt(camera_sum_pos / double(camera_n));
    result.camera_angle_rms = std::sqrt(camera_sum_angle / double(camera_n));
  }
  result.real_time_factor = rate(loop.simulatedSeconds(), loop.wallSeconds());
  result.visualizer = sim.visualizerStatus();
  result.visualizer_frames = sim.visualizerFrames();
  result.cycles = log ? log->rows() : long(std::lround(loop.simulatedSeconds() / config.controller.period));
  result.simulator_error = sim.error();
  result.integrator_steps = sim.integratorSteps();
  result.ok = !result.dropped && refused.empty() && result.simulator_error.empty();
  if (result.dropped) result.message = "object dropped";
  if (!refused.empty()) result.message = "the controller refused the " + refused + " trajectory";
  if (!result.simulator_error.empty()) result.message = "simulator: " + result.simulator_error;
  return result;
}

}  // namespace

namespace {

ExperimentResult runExperimentUnguarded(const SimHand& given, const ExperimentOptions& config) {
  ExperimentResult result;
  const std::string problem = given.validate();
  if (!problem.empty()) {
    result.message = problem;
    return result;
  }
  if (config.faults.stuck_finger >= given.model.numFingers()) {
    result.message = "stuck finger " + std::to_string(config.faults.stuck_finger) + ": the hand has " +
                     std::to_string(given.model.numFingers()) + " fingers";
    return result;
  }
  // ExperimentOptions::hand.joint_limits: a copy of the hand with those limits.
  std::unique_ptr<SimHand> changed;
  for (const JointLimitOverride& o : config.hand.joint_limits) {
    if (!changed) changed = std::make_unique<SimHand>(given);
    SimModel& m = changed->model;
    const int q = m.jointIndex(o.joint), f = m.fingerOfJoint(q);
    if (f < 0 || !(o.lower < o.upper)) {
      result.message = "joint limits: no finger joint " + o.joint + " or lower >= upper";
      return result;
    }
    auto& joint = m.fingers[std::size_t(f)].joints[std::size_t(q - m.fingerOffset(f))];
    joint.lower = o.lower;
    joint.upper = o.upper;
  }
  const SimHand& hand = changed ? *changed : given;
  return detail::withHandSize(hand.model, [&](const auto& model) { return runExperimentOn(model, hand, config); });
}

}  // namespace

ExperimentResult runExperiment(const ExperimentOptions& config) {
  SimHand hand;
  std::string error;
  if (!findSimHand(config.hand.name, hand, error)) {
    ExperimentResult result;
    result.message = error;
    return result;
  }
  return runExperiment(hand, config);
}

ExperimentResult runExperiment(const SimHand& hand, const ExperimentOptions& config) {
  const auto start = std::chrono::steady_clock::now();
  ExperimentResult result;
  try {
    result = runExperimentUnguarded(hand, config);
  } catch (const std::exception& e) {  // building the simulated system (the integrator's are caught in advanceTo())
    result = ExperimentResult();
    result.simulator_error = e.what();
    result.message = std::string("simulator: ") + e.what();
  }
  result.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  return result;
}

namespace {

using Json = nlohmann::ordered_json;

Json vec(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json poseJson(const inhand::Pose<double>& p) {
  return Json{{"translation", vec(p.translation)}, {"rotation_vector", vec(inhand::logSO3<double>(p.rotation))}};
}

const char* integratorName(IntegratorKind k) {
  switch (k) {
    case IntegratorKind::kCPodesBdf:
      return "cpodes_bdf";
    case IntegratorKind::kRungeKuttaMerson:
      return "runge_kutta_merson";
    case IntegratorKind::kSemiExplicitEuler2:
      return "semi_explicit_euler2";
  }
  return "unknown";
}

/// The palm's face the run used: its hand's (runExperimentOn()).
double palmFaceY(const ExperimentOptions& c) {
  SimHand hand;
  std::string error;
  return findSimHand(c.hand.name, hand, error) ? hand.grasp.palm_face_y : c.sim.palm_face_y;
}

/// Every setting of the run, grouped as ExperimentOptions is.
Json parametersJson(const ExperimentOptions& c) {
  const ObjectOptions& ob = c.sim.object;
  const ContactOptions& ct = c.sim.contact;
  const ServoOptions& sv = c.sim.servo;
  const NoiseOptions& n = c.sensing.noise;
  const CameraOptions& cam = c.sensing.camera;
  const GraspOptions& g = c.grasp.options;
  const ExperimentControllerOptions& k = c.controller;
  const FaultOptions& f = c.faults;
  Json joint_limits = Json::array();
  for (const auto& j : c.hand.joint_limits)
    joint_limits.push_back({{"joint", j.joint}, {"lower", j.lower}, {"upper", j.upper}});
  Json waypoints = Json::array();
  for (const auto& w : c.task.waypoints)
    waypoints.push_back({{"translation", vec(w.translation)}, {"rotation", vec(w.rotation)}, {"duration", w.duration}});
  return Json{{"object",
               {{"shape", toString(ob.shape)},
                {"radius", ob.effectiveRadius()},
                {"height", ob.height},
                {"box_size", vec(ob.box_size)},
                {"semi_axes", vec(ob.semi_axes)},
                {"mass", ob.mass},
                {"mesh_edge", ob.mesh_edge},
                {"pose", poseJson(ob.pose)}}},
              {"contact",
               {{"stiffness", ct.stiffness},
                {"dissipation", ct.dissipation},
                {"static_friction", ct.static_friction},
                {"dynamic_friction", ct.dynamic_friction},
                {"viscous_friction", ct.viscous_friction},
                {"transition_velocity", ct.transition_velocity},
                {"frozen_transition_velocity", ct.frozen_transition_velocity},
                {"mesh_layer", ct.mesh_layer},
                {"soft_finger", ct.soft_finger}}},
              {"servo",
               {{"kp", sv.kp},
                {"kd", sv.kd},
                {"stop_stiffness", sv.stop_stiffness},
                {"stop_dissipation", sv.stop_dissipation}}},
              {"rig",
               {{"engine", toString(c.sim.engine)},
                {"mujoco",
                 {{"timestep", c.sim.mujoco_timestep},
                  {"contact_time", c.sim.mujoco_contact_time},
                  {"armature", c.sim.mujoco_armature}}},
                {"gravity", c.sim.gravity},
                {"gravity_vector", vec(c.sim.gravity_vector)},
                {"integrator", integratorName(c.sim.integrator)},
                {"accuracy", c.sim.accuracy},
                {"max_step", c.sim.max_step},
                {"palm_collision", c.sim.palm_collision},
                {"palm_face_y", palmFaceY(c)},
                {"max_steps_per_second", c.sim.max_steps_per_second},
                {"max_wall_per_call", c.sim.max_wall_per_call}}},
              {"hand", {{"name", c.hand.name}, {"coupled", c.hand.coupled}, {"joint_limits", joint_limits}}},
              {"sensing",
               {{"noise",
                 {{"position_sigma", n.position_sigma},
                  {"force_sigma", n.force_sigma},
                  {"dropout_probability", n.dropout_probability},
                  {"dropout_cycles", n.dropout_cycles},
                  {"tactile_array", n.tactile_array},
                  {"taxels", n.taxels},
                  {"pad_angle", n.pad_angle},
                  {"seed", n.seed}}},
                {"camera",
                 {{"enabled", cam.enabled},
                  {"rate", cam.rate},
                  {"latency", cam.latency},
                  {"position_sigma", cam.position_sigma},
                  {"rotation_sigma", cam.rotation_sigma},
                  {"occlusion_rate", cam.occlusion_rate},
                  {"occlusion_gap", {cam.occlusion_min, cam.occlusion_max}},
                  {"seed", cam.seed}}},
                {"tactile_only", c.sensing.tactile_only}}},
              {"grasp",
               {{"grip_force", g.grip_force},
                {"close_speed", g.close_speed},
                {"squeeze_time", g.squeeze_time},
                {"force_gain", g.force_gain},
                {"max_close_time", g.max_close_time},
                {"balance_moment", g.balance_moment},
                {"min_share", g.min_share},
                {"end_share", g.end_share},
                {"on_pose", toString(c.grasp.on_pose)},
                {"task_aware", c.grasp.task_aware},
                {"thumb_midline", toString(c.grasp.thumb_midline)},
                {"palm_room", toString(c.grasp.palm_room)},
                {"object_offset", poseJson(c.grasp.object_offset)}}},
              {"task",
               {{"kind", toString(c.task.kind)},
                {"translation", c.task.translation},
                {"rotation", c.task.rotation},
                {"move_time", c.task.move_time},
                {"pause", c.task.pause},
                {"stabilise_time", c.task.stabilise_time},
                {"hold_time", c.task.hold_time},
                {"waypoints", waypoints}}},
              {"controller",
               {{"kPp", k.kPp},
                {"kPf", k.kPf},
                {"kIf", k.kIf},
                {"planner", k.paper_planner ? "paper" : "general"},
                {"balance_weight", k.balance_weight},
                {"balance_moment", k.balance_moment},
                {"force_rigid_rejection", k.force_rigid_rejection},
                {"velocity_feedforward", k.velocity_feedforward},
                {"max_speed", {k.motion.max_linear_speed, k.motion.max_angular_speed}},
                {"derivative_time", k.motion.derivative_time},
                {"period", k.period},
                {"grip_adaptation", k.grip_adaptation},
                {"max_finger_force", std::isfinite(k.max_finger_force) ? Json(k.max_finger_force) : Json(nullptr)},
                {"release_grip",
                 {{"scale", k.releaseScale()},
                  {"relax_delay", k.relax_delay},
                  {"relax_rate", k.relax_rate},
                  {"relax_once", k.relax_once}}},
                {"load_compensation",
                 {{"enabled", k.load.enabled},
                  {"stiffness", k.load.stiffness},
                  {"integral_gain", k.load.integral_gain},
                  {"max_force", k.load.max_force}}},
                {"estimator_gain", k.estimator_gain},
                {"estimator_smoothing", k.estimator_smoothing},
                {"cold_start", k.cold_start}}},
              {"faults",
               {{"stale_start", f.stale_start},
                {"stale_cycles", f.stale_cycles},
                {"impulse_time", f.impulse_time},
                {"impulse", vec(f.impulse)},
                {"mass_change_time", f.mass_change_time},
                {"added_mass", f.added_mass},
                {"stuck_finger", f.stuck_finger},
                {"stuck_start", f.stuck_start},
                {"stuck_duration", f.stuck_duration}}}};
}

}  // namespace

std::string toJson(const ExperimentOptions& config, const ExperimentResult& r,
                   const std::vector<std::string>& command_line) {
  const ExperimentControllerOptions& k = config.controller;
  Json o;
  o["inhand_version"] = inhand::kVersionString;
  o["command_line"] = command_line;
  o["engine"] = toString(config.sim.engine);
  o["object"] = toString(config.sim.object.shape);
  o["mass"] = config.sim.object.mass;
  o["task"] = toString(config.task.kind);
  o["noise"] = {{"position_sigma", config.sensing.noise.position_sigma},
                {"force_sigma", config.sensing.noise.force_sigma},
                {"dropout_probability", config.sensing.noise.dropout_probability},
                {"tactile_array", config.sensing.noise.tactile_array},
                {"seed", config.sensing.noise.seed}};
  const Json parameters = parametersJson(config);  // every setting; the top-level keys repeat the main ones
  o["camera"] = parameters["sensing"]["camera"];
  o["camera"]["frames"] = r.camera_frames;
  o["camera"]["occluded_cycles"] = r.camera_occluded_cycles;
  o["camera"]["position_error_rms"] = r.camera_position_rms;
  o["camera"]["angle_error_rms"] = r.camera_angle_rms;
  o["estimate"] = {{"used", config.sensing.estimated()},
                   {"tactile_only", config.sensing.tactile_only},
                   {"position_error_rms", r.camera_position_rms},
                   {"angle_error_rms", r.camera_angle_rms},
                   {"position_error_max", r.estimate_max_position},
                   {"angle_error_max", r.estimate_max_angle},
                   {"position_error_final", r.estimate_final_position},
                   {"angle_error_final", r.estimate_final_angle}};
  o["gains"] = {{"kPp", k.kPp}, {"kPf", k.kPf}, {"kIf", k.kIf}};
  o["planner"] = k.paper_planner ? "paper" : "general";
  o["balance_weight"] = k.balance_weight;
  o["balance_moment"] = k.balance_moment;
  o["squeeze"] = {{"grip_force", config.grasp.options.grip_force},
                  {"balance_moment", config.grasp.options.balance_moment},
                  {"end_share", config.grasp.options.end_share}};
  o["force_rigid_rejection"] = k.force_rigid_rejection;
  o["velocity_feedforward"] = k.velocity_feedforward;
  o["max_speed"] = {k.motion.max_linear_speed, k.motion.max_angular_speed};
  o["hand"] = config.hand.name;
  o["coupled"] = config.hand.coupled;
  o["grip_adaptation"] = k.grip_adaptation;
  o["release_grip"] = parameters["controller"]["release_grip"];
  o["load_compensation"] = parameters["controller"]["load_compensation"];
  o["servo"] = {{"kp", config.sim.servo.kp}, {"kd", config.sim.servo.kd}};
  o["contact"] = {{"soft_finger", config.sim.contact.soft_finger},
                  {"transition_velocity", config.sim.contact.transition_velocity},
                  {"frozen_transition_velocity", config.sim.contact.frozen_transition_velocity}};
  o["faults"] = parameters["faults"];
  o["parameters"] = parameters;
  o["phase2_start"] = r.phase2_start;
  o["stale_cycles_injected"] = r.stale_cycles_injected;
  o["stale_cycles_reported"] = r.stale_cycles_reported;
  o["hidden_contacts"] = r.hidden_contacts;
  o["bad_outputs"] = r.bad_outputs;
  o["grip"] = {
      {"total_mean", r.grip_total_mean}, {"max_force_target", r.max_force_target}, {"share_ratio", r.grip_share_ratio}};
  o["flags_seen"] = r.flags_seen;
  o["palm_shift"] = r.palm_shift;
  o["palm_room"] = toString(config.grasp.palm_room);
  o["release_speed"] = r.release_speed;
  o["ok"] = r.ok;
  o["message"] = r.message;
  o["simulator_error"] = r.simulator_error;
  o["integrator_steps"] = r.integrator_steps;
  o["dropped"] = r.dropped;
  o["drop_time"] = r.drop_time;
  o["real_time_factor"] = r.real_time_factor;
  o["grasp_real_time_factor"] = r.grasp_real_time_factor;
  o["wall_seconds"] = r.wall_seconds;
  Json reference = Json::array();
  for (int i = 0; i < 3; ++i)
    reference.push_back({r.plan.reference(i, 0), r.plan.reference(i, 1), r.plan.reference(i, 2)});
  o["reference"] = reference;
  o["grasp_theta"] = std::atan2(r.plan.reference(2, 1), r.plan.reference(1, 1));
  o["grasp_on_pose"] = {
      {"mode", toString(config.grasp.on_pose)}, {"moved", r.pose_plan.ok}, {"carried", r.pose_plan.carried}};
  o["task_aware_grasp"] = {{"on", config.grasp.task_aware},
                           {"joint_margin", r.plan.joint_margin},
                           {"task_margin", r.plan.task_margin},
                           {"task_shortfall", r.plan.task_shortfall}};
  o["grasp_thumb"] = {{"midline", toString(config.grasp.thumb_midline)},
                      {"on_midline", thumbOnMidline(config)},
                      {"shift", r.graspedPlan().thumb_shift}};
  o["grasp_imbalance"] = {
      {"planned", r.plan.imbalance}, {"actual", r.grasp.imbalance}, {"net_normal_force", r.grasp.net_normal_force}};
  Json phases = Json::array();
  for (const PhaseMetrics& p : r.phases)
    phases.push_back({{"name", p.name},
                      {"real_time_factor", p.real_time_factor},
                      {"start", p.start},
                      {"end", p.end},
                      {"rms_task", p.rms_task},
                      {"max_task", p.max_task},
                      {"max_off_axis", p.max_off_axis},
                      {"rms_position", p.rms_position},
                      {"max_position", p.max_position},
                      {"rms_angle", p.rms_angle},
                      {"max_angle", p.max_angle},
                      {"final_position", p.final_position},
                      {"final_angle", p.final_angle},
                      {"rms_force_error", p.rms_force_error}});
  o["phases"] = phases;
  const Verdict v = judgeRun(config, r);
  Json checks = Json::array();
  for (const auto& c : v.checks) checks.push_back({{"name", c.name}, {"pass", c.pass}, {"detail", c.detail}});
  o["verdict"] = {{"pass", v.pass}, {"summary", v.summary()}, {"checks", checks}};
  o["judged_cycles"] = r.judged_cycles;
  o["controlled_cycles"] = r.controlled_cycles;
  // Invalid UTF-8 in a message (a simulator's text) is replaced, never thrown.
  return o.dump(2, ' ', false, Json::error_handler_t::replace) + "\n";
}

}  // namespace inhand_sim
