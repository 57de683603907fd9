// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// What the hierarchical controller reads and writes: its settings
/// (ControllerOptions), one cycle's measurements (ControllerInput, with a
/// ContactMeasurement per finger) and results (ControllerOutput, with a
/// FingerOutput per finger).
#pragma once

#include <cstdint>
#include <limits>

#include "inhand/control/composite_controller.hpp"
#include "inhand/control/controller_flags.hpp"
#include "inhand/control/finger_motion.hpp"
#include "inhand/control/force_planner.hpp"
#include "inhand/control/grip_adaptation.hpp"
#include "inhand/control/load_compensation.hpp"
#include "inhand/control/object_estimation.hpp"
#include "inhand/control/pose_error.hpp"
#include "inhand/control/state_monitor.hpp"
#include "inhand/control/trajectory.hpp"
#include "inhand/ik/hand_ik.hpp"

namespace inhand {

/// One contact measurement (tactile sensor + estimation), all in R.
template <typename Scalar>
struct ContactMeasurement {
  bool valid = false;                                ///< A contact is sensed on this finger.
  Vector3<Scalar> point = Vector3<Scalar>::Zero();   ///< Contact point [m].
  Vector3<Scalar> normal = Vector3<Scalar>::Zero();  ///< Normal, fingertip into object (normalised here).
  Scalar force = Scalar(0);                          ///< Normal force magnitude [N].
};

/// Settings of the controller, sized for a model.
template <typename Scalar, int Fingers, int MaxJoints>
struct ControllerOptions {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  Scalar period = Scalar(0.001);                        ///< Nominal control period [s]: dt of the first cycle.
  Scalar max_period = Scalar(0.05);                     ///< Larger dt is rejected (kInvalidTimeStep) [s].
  /// Smaller dt is rejected (kInvalidTimeStep) [s]: position corrections divide
  /// by dt, so two samples microseconds apart would ask for absurd speeds.
  Scalar min_period = Scalar(1e-6);
  /// Measurements stamped (ControllerInput::sensor_time) longer ago than this
  /// are stale (kStaleInput): the hand holds its command [s].
  Scalar max_sensor_age = Scalar(0.01);
  FixedOrDynamicArray<CompositeGains<Scalar>, Fingers> gains{};  ///< Per finger.
  FixedOrDynamicArray<Scalar, Fingers> desired_force{};          ///< Desired grip force per finger [N].
  ForcePlannerOptions<Scalar> planner;  ///< Force planner (opposing finger defaults to the last).
  FingerMotionOptions<Scalar> motion;   ///< Object correction limits.
  /// WDLS options and weights. HierarchicalController solves with the
  /// fingers that are both enabled here and in contact this cycle, and in
  /// actuated coordinates with the couplings of its own model (ik.actuation is
  /// not read).
  HandIkOptions<Scalar, Fingers, MaxJoints> ik;
  StateMonitorOptions<Scalar> monitor;   ///< Monitor thresholds.
  GripAdaptationOptions<Scalar> grip;    ///< Grip adaptation (off by default).
  LoadCompensationOptions<Scalar> load;  ///< Load compensation (off by default).
  /// Object-state estimation, for time-stamped poses (ControllerInput::object_pose_time).
  ObjectEstimationOptions<Scalar> estimation;
  Scalar max_contact_force = Scalar(50);  ///< Measured forces above this are rejected as absurd [N].
  /// Contact points farther than this from their finger's tip frame are
  /// rejected as absurd (kInvalidContact) [m].
  Scalar max_contact_offset = Scalar(0.1);
  /// Object positions farther than this from the centroid of the accepted
  /// contact points are rejected as absurd (kInvalidObjectPose) [m].
  Scalar max_object_distance = Scalar(1);
  /// Measured joint angles within this of a limit count as inside (kJointOutOfLimits
  /// only beyond it; the angle is clamped into the limits either way) [rad].
  Scalar joint_limit_tolerance = Scalar(1e-3);
  /// Joint commands are kept within this of the measured angles [rad]: bounds
  /// the force a blocked finger can build through its servo.
  Scalar max_command_lead = Scalar(0.35);
  /// Share of the force loop's rigid object motion removed, in [0, 1] (0:
  /// none). The force parts
  /// n_i (kPf e_i + kIf I_i) of the contacts, taken together, also move the
  /// object: where the measured normals are off the true ones, or the forces
  /// are unequal, the force loop pushes and turns the object while the
  /// position loop pulls it back. With rejection the least-squares object
  /// twist (v, w) of the force parts, u_i ~ v + w x (c_i - p_o), is subtracted
  /// from them (this share of it): the force loop squeezes, and only the
  /// position loop moves the object. Values outside [0, 1] are clamped; NaN is 0.
  Scalar force_rigid_rejection = Scalar(0);
  /// Velocity feed-forward: the plan's own motion from t to t + dt moves the
  /// contacts at gain 1 (ControllerOutput::planned_step, clipped to the speed
  /// limits) and kPp acts on the error to the trajectory at t alone. Off, each
  /// cycle asks for the share kPp of the step from the measured pose to the
  /// trajectory at t + dt: with kPp < 1 a moving plan is followed with a lag,
  /// and the step's clip (FingerMotionOptions) bounds the speed at kPp times
  /// its limits.
  bool velocity_feedforward = true;

  /// Defaults for @p model, the settings the closed-loop experiments run
  /// with: 1 N per finger, the general force planner (the last finger opposes
  /// the others for ForcePlannerType::kOpposing), velocity feed-forward with
  /// CompositeGains' defaults, FingerMotionOptions' speed limits.
  explicit ControllerOptions(const Model& model) : ik(model) {
    if constexpr (Fingers == Dynamic) {
      gains.resize(model.fingers.size());
      desired_force.resize(model.fingers.size());
    }
    for (auto& g : gains) g = CompositeGains<Scalar>();
    for (auto& f : desired_force) f = Scalar(1);
    planner.opposing_finger = model.numFingers() - 1;
  }

  /// The paper's position law on top of the defaults: each cycle asks for
  /// kPp = 0.3 of the step from the measured pose to the trajectory at
  /// t + dt, without velocity feed-forward, the rotation clipped at 1 rad/s.
  /// The force loop and the planner are the defaults (the paper's opposing
  /// planner: planner.type = ForcePlannerType::kOpposing).
  static ControllerOptions paper(const Model& model) {
    ControllerOptions options(model);
    for (auto& g : options.gains) g.kPp = Scalar(0.3);
    options.velocity_feedforward = false;
    options.motion.max_angular_speed = Scalar(1);
    return options;
  }
};

/// Everything step() reads.
template <typename Scalar, int Fingers, int MaxJoints>
struct ControllerInput {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;                 ///< The matching model type.
  typename Model::JointVector q;                                       ///< Measured joint angles [rad].
  FixedOrDynamicArray<ContactMeasurement<Scalar>, Fingers> contact{};  ///< Per finger.
  Pose<Scalar> object_pose;                                            ///< Measured object pose in R.
  /// When object_pose was captured (a camera frame) [s], on the clock of
  /// `time`: the controller then uses the estimator's pose, the frame fused
  /// at its stamp (updateObjectEstimate()). NaN (the default): object_pose is
  /// exact and fresh, and is used as given.
  Scalar object_pose_time = std::numeric_limits<Scalar>::quiet_NaN();
  /// False: no pose this cycle (object_pose is not read); the controller uses
  /// the estimator's pose, propagated by the contacts' motion.
  bool object_pose_valid = true;
  Scalar time = Scalar(0);  ///< [s], increasing.
  /// When q, the contacts and the pose were measured [s], on the clock of
  /// `time`. NaN (the default): not stamped, no staleness check.
  Scalar sensor_time = std::numeric_limits<Scalar>::quiet_NaN();

  /// Sized for @p model (q = 0, no contacts).
  explicit ControllerInput(const Model& model) {
    q.setZero(model.nq());
    if constexpr (Fingers == Dynamic) contact.resize(model.fingers.size());
  }
};

/// What one finger did this cycle.
template <typename Scalar>
struct FingerOutput {
  bool active = false;                ///< In contact and controlled.
  Scalar force_measured = Scalar(0);  ///< f [N] as used.
  Scalar force_target = Scalar(0);    ///< f^t from the planner [N].
  Scalar force_integral = Scalar(0);  ///< int e dt [N s].
  /// Slip speed at the contact: tangential speed of the fingertip's material
  /// point over the object's, low-pass filtered (GripAdaptationOptions) [m/s];
  /// 0 without a contact or the poses of the cycle before.
  Scalar slip_speed = Scalar(0);
  Vector3<Scalar> contact_target = Vector3<Scalar>::Zero();  ///< c* [m].
  ContactVelocity<Scalar> velocity;                          ///< u and its parts [m/s].
  WdlsResult<Scalar, 3> ik;                                  ///< IK report.
  FingerMonitor<Scalar> monitor;                             ///< State monitor.
};

/// Everything step() writes.
template <typename Scalar, int Fingers, int MaxJoints>
struct ControllerOutput {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  typename Model::JointVector q_target;  ///< Joint position targets for the servos [rad], inside the limits.
  typename Model::JointVector qdot;      ///< Joint velocities from the IK [rad/s].
  /// The command in actuated coordinates, a = A q_target (see Actuation): for
  /// a hand with coupled joints (Shadow: 20 actuators for 24 joints) these are
  /// the servo targets; without couplings it equals q_target [rad].
  typename Model::JointVector actuator_target;
  FixedOrDynamicArray<FingerOutput<Scalar>, Fingers> finger{};  ///< Per finger.
  TrajectorySample<Scalar> desired;                             ///< Desired object pose/twist used (at t + dt).
  /// Desired minus measured object pose (the desired pose at t + dt; at t
  /// with ControllerOptions::velocity_feedforward).
  PoseError<Scalar> object_error;
  /// The (clipped) correction requested this cycle: object_error, with
  /// FingerMotionOptions::derivative_time T_d plus T_d/dt times error_change.
  ObjectStep<Scalar> object_step;
  /// object_error minus the last cycle's (with derivative_time > 0; zero
  /// without, and in the first cycle with a pose and a trajectory after one
  /// without).
  PoseError<Scalar> error_change;
  /// The plan's own motion over this cycle, from the trajectory at t to t + dt
  /// (clipped to the speed limits), carried to the contacts at gain 1
  /// (ControllerOptions::velocity_feedforward; zero when off).
  ObjectStep<Scalar> planned_step;
  Vector3<Scalar> residual_force = Vector3<Scalar>::Zero();  ///< Planner's sum f^t n minus load_force [N].
  /// The resultant asked of the planner (LoadCompensationOptions; 0 when off) [N].
  Vector3<Scalar> load_force = Vector3<Scalar>::Zero();
  /// The estimator's object pose in R (ObjectEstimateState::pose): with an
  /// exact pose each cycle, that pose.
  Pose<Scalar> estimated_pose;
  bool estimate_valid = false;                      ///< estimated_pose holds an estimate.
  int active_contacts = 0;                          ///< Fingers in contact and controlled.
  Scalar grip_scale = Scalar(1);                    ///< Factor on the desired forces (grip adaptation; 1 when off).
  ControllerStatus status = ControllerStatus::kOk;  ///< Most severe problem (same as step()'s return).
  /// The hand IK's status this cycle (solveHandIk(); kInactive when the cycle
  /// was held before the IK).
  Status ik_status = Status::kInactive;
  std::uint32_t flags = 0;  ///< ControllerFlag bits: everything noticed.

  /// Sized for @p model.
  explicit ControllerOutput(const Model& model) {
    q_target.setZero(model.nq());
    qdot.setZero(model.nq());
    actuator_target.setZero(model.numActuators());
    if constexpr (Fingers == Dynamic) finger.resize(model.fingers.size());
  }
};

}  // namespace inhand
