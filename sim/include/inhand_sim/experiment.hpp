// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The paper's experiment end to end: phase 0 grasp of the frozen object,
/// phase 1 release and stabilise (hold the pose) with the inhand controller,
/// phase 2 manipulate (translate along y, rotate about x of the grasp's
/// reference frame, hold, or waypoints), with per-phase tracking metrics.
#pragma once

#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "inhand/control/hierarchical_controller.hpp"
#include "inhand_sim/camera.hpp"
#include "inhand_sim/grasp.hpp"

namespace inhand_sim {

/// Manipulation task of phase 2.
enum class Task {
  kTranslate,           ///< 0.5 cm along y_r and back (paper Fig. 5).
  kRotate,              ///< About x_r through the object's centre, 0 -> -0.2 rad -> 0 (paper Fig. 6).
  kTranslateAndRotate,  ///< Both, one after the other (the default demo).
  kHold,                ///< Keep the release pose.
  kWaypoints,           ///< A sequence of pose offsets in the reference frame.
};

/// Name of a task ("translate", "rotate", "translate+rotate", "hold", "waypoints").
const char* toString(Task t);

/// The most waypoints a task follows (the object trajectory's segments).
constexpr std::size_t kMaxWaypoints = 15;

/// One waypoint: an offset from the release pose, in the reference frame.
struct Waypoint {
  Eigen::Vector3d translation = Eigen::Vector3d::Zero();  ///< [m].
  Eigen::Vector3d rotation = Eigen::Vector3d::Zero();     ///< Rotation vector about the object's centre [rad].
  double duration = 1.0;                                  ///< Time to reach it [s].
};

/// Faults injected in phase 2 (the reliability campaign, docs/reliability.md).
/// Times are from the start of phase 2 [s]; a negative time: that fault is off.
struct FaultOptions {
  /// Stale data: from stale_start on, for stale_cycles cycles, the controller
  /// gets the measurement of the cycle before, stamped with its time
  /// (ControllerInput::sensor_time); older than max_sensor_age it says kStaleInput.
  double stale_start = -1;
  int stale_cycles = 0;
  /// An impulse on the object at impulse_time, in the reference frame [N s],
  /// applied as a constant force over one control period at the object's centre.
  double impulse_time = -1;
  Eigen::Vector3d impulse = Eigen::Vector3d::Zero();
  /// From mass_change_time on the object weighs added_mass [kg] more (a force
  /// along gravity; its inertia is not changed).
  double mass_change_time = -1;
  double added_mass = 0;
  /// Finger stuck_finger's servos keep their targets from stuck_start for
  /// stuck_duration [s] (the controller is not told).
  int stuck_finger = -1;
  double stuck_start = 0, stuck_duration = 0;
  /// True when some fault is set.
  bool any() const {
    return (stale_start >= 0 && stale_cycles > 0) || impulse_time >= 0 || (mass_change_time >= 0 && added_mass > 0) ||
           (stuck_finger >= 0 && stuck_duration > 0);
  }
};

/// ExperimentOptions::grasp.on_pose.
enum class GraspOnPose { kOff, kCarry, kReplan };

/// Name of a grasp-on-pose mode ("off", "carry", "replan").
const char* toString(GraspOnPose g);

/// ExperimentOptions::grasp.thumb_midline.
enum class ThumbMidline { kAuto, kOn, kOff };

/// Name of a thumb-midline mode ("auto", "on", "off").
const char* toString(ThumbMidline t);

/// ExperimentOptions::grasp.palm_room: which of the object's poses
/// placeForGrasp() keeps kPalmGap from the palm's face.
enum class PalmRoom {
  kStart,  ///< The pose the fingers close on.
  kTask,   ///< That pose and each of the task's (taskDisplacements()).
};

/// Name of a palm-room mode ("start", "task").
const char* toString(PalmRoom p);

/// A joint's limits changed for a run (ExperimentOptions::hand.joint_limits).
struct JointLimitOverride {
  std::string joint;  ///< Joint name, e.g. "THJ5".
  double lower = 0;   ///< [rad].
  double upper = 0;   ///< [rad], > lower.
};

/// The phase-2 task and the timing of phases 1 and 2 (ExperimentOptions::task).
struct TaskOptions {
  Task kind = Task::kTranslateAndRotate;  ///< What phase 2 does.
  double translation = 0.005;             ///< Translation amplitude along y_r [m].
  double rotation = -0.2;                 ///< Rotation angle about x_r [rad].
  double move_time = 1.0;                 ///< Each move of the trajectory [s].
  double pause = 0.5;                     ///< Pause after each move [s].
  double stabilise_time = 1.0;            ///< Phase 1 [s].
  double hold_time = 2.0;                 ///< Phase 2 of the hold task [s].
  std::vector<Waypoint> waypoints;        ///< For Task::kWaypoints (the first kMaxWaypoints of them).
};

/// The hand as simulated, planned for and controlled (ExperimentOptions::hand).
struct HandOptions {
  /// Which hand: a name findSimHand() knows ("shadow", "allegro", ...). Used
  /// by runExperiment(config); runExperiment(hand, config) is given the hand.
  std::string name = "shadow";
  /// The coupled hand: one actuator per J1 + J2 (SimOptions::coupled_joints,
  /// the rigid split J1 = J2), grasp planned and IK solved in actuated
  /// coordinates (HandIkOptions::use_couplings), actuator targets commanded.
  bool coupled = false;
  /// Joint limits to change in the hand model for this run (planner,
  /// simulation and controller alike), e.g. the Shadow thumb's THJ5 with more
  /// range. Empty: the model as given.
  std::vector<JointLimitOverride> joint_limits;
};

/// What the controller is told of the hand and the object (ExperimentOptions::sensing).
struct SensingOptions {
  NoiseOptions noise;  ///< Contact sensing: noise, dropouts, tactile array (default exact).
  /// The object pose from a camera (default off: the exact pose every cycle).
  /// On, the controller gets the latest delivered frame, held until the next
  /// one (the true pose until the first arrives); the log records both.
  CameraOptions camera;
  /// Tactile-only (excludes camera): after the hand-over, no object pose at
  /// all; the controller's estimator carries the exact pose of the first
  /// cycle by the contacts' motion alone (inhand::ObjectEstimationOptions).
  bool tactile_only = false;
  /// The controller estimates the object pose (the camera or tactile-only).
  bool estimated() const { return camera.enabled || tactile_only; }
};

/// Phase 0: the grasp routine and where the object is when it closes
/// (ExperimentOptions::grasp).
struct ExperimentGraspOptions {
  GraspOptions options;  ///< Closing and squeeze (runGrasp()).
  /// A grasp for the object's measured pose, made before the fingers close:
  /// kOff, the plan as it is; kCarry, the plan carried with the object
  /// (moveGraspPlan()); kReplan, a new plan for the object where it is
  /// (replanGrasp()). Where that fails the planned postures are used.
  GraspOnPose on_pose = GraspOnPose::kOff;
  /// Plan the grasp with room for the task (GraspPlanOptions::task, from
  /// taskDisplacements()): the postures with the fingertips carried to the
  /// task's extremes count in the planner's joint margin.
  bool task_aware = false;
  /// Keep the thumb on the fingers' midline (GraspPlanOptions::thumb_midline):
  /// kOn; kOff, the hand's thumb shifts searched alike; kAuto, on when
  /// tactile-only (SensingOptions::tactile_only), where no camera sees the
  /// creep that a moment of the weight about the grasp axis drives.
  ThumbMidline thumb_midline = ThumbMidline::kAuto;
  /// Where the placed object keeps kPalmGap from the palm's face
  /// (placeForGrasp()): kTask moves it back so that the task's turns and
  /// moves do not press it into the palm.
  PalmRoom palm_room = PalmRoom::kStart;
  /// Offset of the object from the planned grasp pose while it is grasped
  /// (reference frame, about the object's centre): a grasp that is not where planned.
  inhand::Pose<double> object_offset;
};

/// The library's controller defaults for the simulated hand
/// (inhand::ControllerOptions(shadowHand()), built once): the defaults of
/// ExperimentControllerOptions are read from it, so that a run uses the
/// library's values unless an option changes one.
const inhand::ControllerOptions<double, 5, 5>& libraryControllerDefaults();

/// The controller's settings for the run (ExperimentOptions::controller):
/// what the command line can change of inhand::ControllerOptions. Each
/// default is the library's.
struct ExperimentControllerOptions {
  /// Composite controller gains, the same on every finger (inhand::CompositeGains).
  double kPp = libraryControllerDefaults().gains[0].kPp;
  double kPf = libraryControllerDefaults().gains[0].kPf;  ///< See kPp.
  double kIf = libraryControllerDefaults().gains[0].kIf;  ///< See kPp.
  /// The paper's opposing planner instead of the general one (inhand::ForcePlannerType).
  bool paper_planner = libraryControllerDefaults().planner.type == inhand::ForcePlannerType::kOpposing;
  /// General planner: inhand::ForcePlannerOptions::balance_weight.
  double balance_weight = libraryControllerDefaults().planner.balance_weight;
  /// General planner: also balance the moment of the normal forces about the
  /// object's origin (inhand::ForcePlannerOptions::balance_moment).
  bool balance_moment = libraryControllerDefaults().planner.balance_moment;
  /// inhand::ControllerOptions::force_rigid_rejection: share of the force
  /// loop's rigid object motion removed.
  double force_rigid_rejection = libraryControllerDefaults().force_rigid_rejection;
  /// inhand::ControllerOptions::velocity_feedforward.
  bool velocity_feedforward = libraryControllerDefaults().velocity_feedforward;
  /// Speed limits of the object correction (inhand::FingerMotionOptions).
  inhand::FingerMotionOptions<double> motion = libraryControllerDefaults().motion;
  double period = libraryControllerDefaults().period;  ///< Control period [s].
  /// Grip adaptation (inhand::GripAdaptationOptions, defaults): raise the
  /// desired forces while a contact slips or the object is more than 2 mm off its target.
  bool grip_adaptation = libraryControllerDefaults().grip.enabled;
  /// A firm grip at the release (grip adaptation with relaxation,
  /// inhand::GripAdaptationOptions::start_scale): the squeeze grips with
  /// release_scale times the grip, the controller starts at that scale and,
  /// once no trigger has fired for relax_delay [s], falls to the grip at
  /// relax_rate [1/s]; a slip raises it again (and a stray, with
  /// grip_adaptation; else the position trigger is off). 1: off (> 1 turns
  /// grip adaptation on).
  double release_scale = 1;
  /// release_scale as used: 1 (off) unless it is above 1.
  double releaseScale() const { return release_scale > 1 ? release_scale : 1.0; }
  double relax_delay = 1;    ///< See release_scale [s].
  double relax_rate = 0.25;  ///< See release_scale [1/s].
  /// inhand::GripAdaptationOptions::relax_once (false: --relax-repeat).
  bool relax_once = true;
  /// inhand::GripAdaptationOptions::max_finger_force, also the squeeze's
  /// (GraspOptions::max_finger_force) [N]; infinity: none.
  double max_finger_force = libraryControllerDefaults().grip.max_finger_force;
  /// Load compensation (inhand::LoadCompensationOptions; off by default): the
  /// planner's resultant from a PI law on the object's position error.
  inhand::LoadCompensationOptions<double> load = libraryControllerDefaults().load;
  /// The object estimator with the camera (inhand::ObjectEstimationOptions::
  /// gain): the share of a frame's correction taken at its stamp.
  double estimator_gain = libraryControllerDefaults().estimation.gain;
  /// The object estimator's smoothing of the contact points it moves with
  /// the fingertips (inhand::ObjectEstimationOptions::point_smoothing).
  double estimator_smoothing = libraryControllerDefaults().estimation.point_smoothing;
  /// Start the controller from the measured joint angles instead of the
  /// squeeze's servo targets (HierarchicalController::setStartCommand), which
  /// drops the grip's preload at the hand-over.
  bool cold_start = false;
};

/// Everything one run needs, by group. Defaults: the paper's cylinder,
/// translate then rotate.
struct ExperimentOptions {
  SimOptions sim;                          ///< The rig: object, contact, servos (gravity is set along -z_r).
  HandOptions hand;                        ///< Couplings and joint limits of the hand.
  SensingOptions sensing;                  ///< Sensor imperfections.
  ExperimentGraspOptions grasp;            ///< Phase 0.
  TaskOptions task;                        ///< Phases 1 and 2.
  ExperimentControllerOptions controller;  ///< The inhand controller.
  FaultOptions faults;                     ///< Faults injected in phase 2.
  std::string csv_path;                    ///< Per-cycle CSV log (empty: none).
  /// The geometry log (GeometryLog: geometry.csv and geometry.json in this
  /// folder, for scripts/render_run.py; empty: none) and its cycles between rows.
  std::string geometry_dir;
  int geometry_every = 10;
  /// With SimOptions::engine mujoco: the generated MJCF is written here (empty: not).
  std::string mjcf_path;
};

/// Whether @p config's grasp keeps the thumb on the fingers' midline
/// (ExperimentGraspOptions::thumb_midline, kAuto resolved).
bool thumbOnMidline(const ExperimentOptions& config);

/// The paper's position law (inhand::ControllerOptions::paper()): its kPp,
/// feed-forward and speed limits in @p config.
void usePaperLaw(ExperimentOptions& config);

/// Tracking during one phase (or task segment).
struct PhaseMetrics {
  std::string name;
  double start = 0, end = 0;          ///< [s].
  double rms_task = 0, max_task = 0;  ///< Along the task: y_r position [m] or rotation about x_r [rad].
  double max_off_axis = 0;            ///< Position error perpendicular to y_r (translate) or all of it (others) [m].
  double rms_position = 0, max_position = 0;  ///< Object position error [m].
  double rms_angle = 0, max_angle = 0;        ///< Orientation error (other angles for rotate) [rad].
  std::vector<double> rms_force_error;  ///< Per finger, true force vs the planner's target [N] (0: not in contact).
  double final_position = 0, final_angle = 0;  ///< Error at the end [m, rad].
  /// Simulated seconds per wall second of the control loop in this phase
  /// (engine, sensors, controller and logs).
  double real_time_factor = 0;
};

/// The time after the release that ExperimentResult::release_speed covers [s].
constexpr double kReleaseWindow = 0.02;

/// Outcome of runExperiment().
struct ExperimentResult {
  bool ok = false;      ///< Grasped and never dropped.
  std::string message;  ///< What went wrong.
  /// Why the simulator stopped the run (an integrator failure, a watchdog of
  /// SimOptions, an exception while building the system); empty when it did
  /// not. The run then failed (ok false) and the results stop there.
  std::string simulator_error;
  /// Cycles after phase 0, and those in which the controller controlled the
  /// grasp: a usable status other than kNoGrasp and kStaleInput.
  long judged_cycles = 0, controlled_cycles = 0;
  long integrator_steps = 0;  ///< Integrator steps the run took (HandSimulation::integratorSteps()).
  GraspPlan plan;
  /// ExperimentOptions::grasp.on_pose: the plan made for the object's pose and
  /// used for the grasp (ok = false: off, or not possible, `message` says why;
  /// `carried` for kCarry).
  GraspPlan pose_plan;
  /// The plan the fingers closed on: pose_plan where it was made, else plan.
  const GraspPlan& graspedPlan() const { return pose_plan.ok ? pose_plan : plan; }
  GraspResult grasp;
  /// How far placeForGrasp() moved the object away from the palm, which the
  /// drawn offset put within kPalmGap of its face or into it [m] (0: as drawn).
  double palm_shift = 0;
  /// Fastest the object's centre moved in the kReleaseWindow after the release
  /// [m/s]: a few cm/s while the fingers take its weight over, far more for a kick.
  double release_speed = 0;
  std::vector<PhaseMetrics> phases;  ///< "stabilise", then the task's parts.
  bool dropped = false;              ///< Fewer than two contacts, or the object 2 cm off target.
  double drop_time = -1;             ///< When [s].
  double real_time_factor = 0;       ///< Simulated seconds per wall second, whole run.
  /// The same for phase 0: the closing, the squeeze and the hand-over on the frozen object.
  double grasp_real_time_factor = 0;
  /// Wall time of runExperiment() [s]: the grasp planning, the engine's build and the run.
  double wall_seconds = 0;
  long cycles = 0;                ///< Control cycles run.
  int worst_status = 0;           ///< Worst controller status after phase 0 (inhand::ControllerStatus as int).
  std::uint32_t flags_seen = 0;   ///< OR of the controller's flags after phase 0 (inhand::ControllerFlag).
  int stale_cycles_injected = 0;  ///< Cycles that got stale data (FaultOptions::stale_cycles, unless dropped first).
  int stale_cycles_reported = 0;  ///< Cycles in which step() returned kStaleInput.
  /// Finger-cycles after phase 0 in which a true contact was not reported (dropouts).
  int hidden_contacts = 0;
  /// Cycles whose command was not finite or outside the joint limits (must be 0).
  int bad_outputs = 0;
  /// The grip after phase 0: the mean over the cycles of the sum of the
  /// force targets of the fingers in contact, and the largest target of any
  /// finger in any cycle [N].
  double grip_total_mean = 0, max_force_target = 0;
  /// The controller's desired forces (its grip shares): their sum over their
  /// largest (the total grip per newton of the largest finger's).
  double grip_share_ratio = 0;
  /// SensingOptions::camera, after phase 0: frames delivered, cycles occluded.
  long camera_frames = 0;
  long camera_occluded_cycles = 0;
  /// SensingOptions::estimated() (the camera or tactile-only), after phase 0:
  /// the error of the controller's object estimate (ControllerOutput::
  /// estimated_pose) against the true pose, RMS, largest and at the end of the
  /// run [m, rad]. Tactile-only, the largest and the last are its drift.
  double camera_position_rms = 0, camera_angle_rms = 0;
  double estimate_max_position = 0, estimate_max_angle = 0;
  double estimate_final_position = 0, estimate_final_angle = 0;
  double phase2_start = -1;  ///< When phase 2 began [s].
  /// SimOptions::visualize: HandSimulation::visualizerStatus() at the end
  /// (empty when not asked for) and the frames shown.
  std::string visualizer;
  long visualizer_frames = 0;
};

/// The object displacements @p config's task asks for, from the pose it starts
/// from, in the plan's reference frame (GraspPlanOptions::task): the
/// translation's and the rotation's far ends, or each waypoint; none for a hold.
std::vector<inhand::Pose<double>> taskDisplacements(const ExperimentOptions& config);

/// Runs the experiment (deterministic for a given config and seed). Never
/// throws for a simulator failure: ExperimentResult::simulator_error says it.
ExperimentResult runExperiment(const SimHand& hand, const ExperimentOptions& config);

/// runExperiment() on the hand HandOptions::name names (findSimHand()); an
/// unknown name fails the run with the reason in ExperimentResult::message.
ExperimentResult runExperiment(const ExperimentOptions& config);

/// The result as a JSON document (summary.json): the main settings at the top
/// level, every setting under "parameters", the library version, and
/// @p command_line, the arguments that reproduce the run
/// (`paper_experiment --from-summary` replays them).
std::string toJson(const ExperimentOptions& config, const ExperimentResult& result,
                   const std::vector<std::string>& command_line = {});

}  // namespace inhand_sim
