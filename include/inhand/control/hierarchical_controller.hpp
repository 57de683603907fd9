// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The hierarchical manipulation controller (paper, Fig. 3): one step() per
/// control cycle from measured joint angles, contacts and object pose to joint
/// position targets. step() sequences the stages, each in its own header:
///
///   measurement validation -> object-state estimation -> slip estimation ->
///   trajectory and finger motion (micro-manipulation) -> grip adaptation,
///   load compensation -> force planner -> composite position/force law ->
///   rigid-motion rejection -> WDLS IK -> command limits -> state monitor
#pragma once

#include <cstdint>

#include "inhand/control/command_limits.hpp"
#include "inhand/control/composite_controller.hpp"
#include "inhand/control/contact_velocities.hpp"
#include "inhand/control/controller_flags.hpp"
#include "inhand/control/controller_types.hpp"
#include "inhand/control/finger_motion.hpp"
#include "inhand/control/force_planner.hpp"
#include "inhand/control/grasp_forces.hpp"
#include "inhand/control/grip_adaptation.hpp"
#include "inhand/control/hand_monitor.hpp"
#include "inhand/control/load_compensation.hpp"
#include "inhand/control/measurement_validation.hpp"
#include "inhand/control/rigid_motion_rejection.hpp"
#include "inhand/control/slip_estimation.hpp"
#include "inhand/control/state_monitor.hpp"
#include "inhand/control/trajectory.hpp"
#include "inhand/ik/hand_ik.hpp"
#include "inhand/kinematics/actuation.hpp"
#include "inhand/kinematics/contact_jacobian.hpp"
#include "inhand/kinematics/forward_kinematics.hpp"

namespace inhand {

/// The reactive in-hand manipulation controller. Owns all its state; after
/// construction step() never allocates (compile-time sizes) and never throws,
/// and it never writes the settings. The model must outlive the controller
/// (a temporary model does not compile).
template <typename Scalar, int Fingers, int MaxJoints, int MaxSegments = 16>
class HierarchicalController {
 public:
  using Model = HandModel<Scalar, Fingers, MaxJoints>;            ///< Hand model type.
  using Options = ControllerOptions<Scalar, Fingers, MaxJoints>;  ///< Settings type.
  using Input = ControllerInput<Scalar, Fingers, MaxJoints>;      ///< step() input.
  using Output = ControllerOutput<Scalar, Fingers, MaxJoints>;    ///< step() output.
  using Trajectory = ObjectTrajectory<Scalar, MaxSegments>;       ///< Object trajectory type.

  /// Builds the controller; throws std::invalid_argument for an invalid model
  /// (or coupling). With options.ik.use_couplings the IK runs in actuated
  /// coordinates of @p model's couplings.
  HierarchicalController(const Model& model, const Options& options)
      : model_(model),
        options_(options),
        data_(model),
        ik_(model),
        plan_(model.numFingers()),
        plan_result_(model.numFingers()),
        actuation_(model),
        slip_(model.numFingers()),
        estimate_(model.numFingers()),
        q_cmd_(model.neutralConfiguration()),
        q_(model.neutralConfiguration()),  // sized here: the first step() does not allocate
        lower_(model.lowerLimits()),
        upper_(model.upperLimits()),
        u_(BoundedVector<Scalar, Model::kMaxContactRows>::Zero(3 * model.numFingers())) {
    if constexpr (Fingers == Dynamic) {
      state_.resize(model.fingers.size());
      was_active_.resize(model.fingers.size());
      ik_enabled_.resize(model.fingers.size());
    }
    reset();
  }
  /// The controller keeps a reference to its model: a temporary is refused.
  HierarchicalController(Model&& model, const Options& options) = delete;
  /// The controller keeps a reference to its model: a temporary is refused.
  HierarchicalController(const Model&& model, const Options& options) = delete;

  /// Forgets all state: integrals, contacts, the command, the time and the
  /// trajectory (the next valid object pose is then held).
  void reset() {
    for (auto& s : state_) s.reset();
    for (std::size_t f = 0; f < was_active_.size(); ++f) was_active_[f] = false;  // (may be std::vector<bool>)
    resetGripAdaptation(options_.grip, grip_, gripCeilingFor(options_.grip, options_.desired_force));
    load_.reset();
    slip_.reset();
    estimate_.reset();
    for (auto& b : plan_result_.bound) b = 0;  // the force planner starts cold again
    clock_.initialized = false;
    has_start_command_ = false;
    has_trajectory_ = false;
    error_cycle_ = 0;
  }

  /// The joint command the servos hold now, for the first step() to integrate
  /// from (clamped into the limits). Without it the first step() starts from
  /// the measured angles — and a hand that already squeezes an object (its servo
  /// targets inside the object by the contact deflection) loses that preload
  /// at the hand-over. Call it after construction or reset(), before the first
  /// step(). @return false, nothing changed, for a wrong size or a NaN/Inf.
  template <typename Derived>
  [[nodiscard]] bool setStartCommand(const Eigen::MatrixBase<Derived>& q_command) {
    const int nq = model_.nq();
    if (q_command.size() != nq || !allFinite(q_command)) return false;
    for (int i = 0; i < nq; ++i) q_cmd_[i] = clamp(Scalar(q_command[i]), lower_[i], upper_[i]);
    has_start_command_ = true;
    return true;
  }

  /// Follows @p trajectory from now on (absolute times, as step()'s input.time).
  /// @return false (and the previous trajectory stays) when the trajectory is
  ///         not valid() (a NaN, a non-rotation, a negative duration).
  [[nodiscard]] bool setTrajectory(const Trajectory& trajectory) {
    if (!trajectory.valid()) return false;
    trajectory_ = trajectory;
    has_trajectory_ = true;
    return true;
  }
  /// Holds @p pose from now on (false, nothing changed, for an invalid pose).
  [[nodiscard]] bool holdPose(const Pose<Scalar>& pose) { return setTrajectory(Trajectory::hold(pose)); }
  /// The current trajectory (valid after setTrajectory(), holdPose() or the first valid step()).
  const Trajectory& trajectory() const { return trajectory_; }
  /// Settings (may be changed between steps, e.g. gains; step() only reads them).
  Options& options() { return options_; }
  /// Settings.
  const Options& options() const { return options_; }
  /// The kinematics workspace of the last step (contact frames, Jacobians).
  const HandData<Scalar, Fingers, MaxJoints>& data() const { return data_; }

  /// One control cycle. Safe for any input: outputs are finite, q_target is
  /// inside the joint limits, and the returned status (also out.status) names
  /// the most severe problem; out.flags lists all of them.
  /// @return kOk or kDamped/kVelocityLimited (IK), kJointOutOfLimits, kContactLost,
  ///         kInvalidContact, kInvalidObjectPose, kNoGrasp or kStaleInput (hold), or the
  ///         failures kIkFailure, kNonFiniteInput (q), kSizeMismatch, kInvalidTimeStep
  ///         (hold); ControllerStatus gives their order of severity.
  [[nodiscard]] ControllerStatus step(const Input& in, Output& out) {
    ++cycle_;
    out.flags = 0;
    out.active_contacts = 0;
    if (in.q.size() != model_.nq() || out.q_target.size() != model_.nq())
      return hold(in, out, ControllerStatus::kSizeMismatch, true);

    // Measurements: the time step and the data's age, the joint angles.
    Scalar dt = Scalar(0);
    if (const std::uint32_t timing = validateTiming(options_, in.time, in.sensor_time, clock_, dt)) {
      out.flags |= timing;
      return hold(in, out,
                  (timing & kFlagInvalidTimeStep) ? ControllerStatus::kInvalidTimeStep : ControllerStatus::kStaleInput,
                  false);
    }
    out.flags |= validateJoints(in.q, lower_, upper_, options_.joint_limit_tolerance, q_);
    if (out.flags & kFlagNonFiniteJoints) return hold(in, out, ControllerStatus::kNonFiniteInput, false);
    if (!clock_.initialized && !has_start_command_) q_cmd_ = q_;
    clock_.initialized = true;
    clock_.last_time = in.time;

    // Kinematics, contacts, the object pose and slip.
    (void)forwardKinematics(model_, data_, q_);  // q_ is finite and sized: always kOk
    out.flags |= updateContacts(model_, data_, in.contact, options_, out.finger);
    out.active_contacts = trackContacts(out);
    Pose<Scalar> pose;  // in.object_pose, or for a stamped pose or none the estimate
    out.flags |= updateObjectEstimate(options_.estimation, data_, in.time, in.object_pose, in.object_pose_time,
                                      in.object_pose_valid, estimate_, pose);
    Vector3<Scalar> centroid;
    out.flags |= validateObjectPose(pose, data_, options_.max_object_distance, centroid);
    const bool pose_ok = !(out.flags & kFlagInvalidObjectPose);
    const bool slipping = updateSlip(options_.grip, data_, in.time, pose, pose_ok, slip_);
    for (std::size_t f = 0; f < out.finger.size(); ++f) out.finger[f].slip_speed = slip_.finger[f].speed;
    if (slipping) out.flags |= kFlagSlip;
    if (out.active_contacts < 2) {
      out.flags |= kFlagNoGrasp;
      for (auto& s : state_) s.reset();
      load_.reset();
      return hold(in, out, ControllerStatus::kNoGrasp, false);
    }

    // Desired object motion, then the grip and the load it calls for.
    objectMotion(in.time, dt, pose, pose_ok, out);
    const bool feedback = pose_ok && has_trajectory_;
    if (updateGripAdaptation(options_.grip, slipping, feedback, out.object_error.translation, dt, grip_,
                             gripCeilingFor(options_.grip, options_.desired_force)))
      out.flags |= kFlagGripRaised;
    out.grip_scale = gripScale(options_.grip, grip_);
    out.load_force = updateLoadCompensation(options_.load, feedback, out.object_error.translation, dt, load_);

    // Force planner, composite law, rigid-motion rejection -> contact velocities.
    const Vector3<Scalar> reference = pose_ok ? Vector3<Scalar>(pose.translation) : centroid;
    out.flags |= planGraspForces(options_, data_, reference, plan_, plan_result_, out);
    contactVelocities(options_, data_, pose, pose_ok, dt, state_, out);
    rejectRigidForceMotion(options_.force_rigid_rejection, data_, reference, out.finger);
    u_.setZero(3 * model_.numFingers());
    for (std::size_t f = 0; f < out.finger.size(); ++f) {
      if (out.finger[f].active) u_.template segment<3>(3 * Eigen::Index(f)) = out.finger[f].velocity.total;
      ik_enabled_[f] = options_.ik.enabled[f] && out.finger[f].active;
    }

    // Inverse kinematics from the previous command (the servo target carries the
    // contact preload), then bounds: lead over the measurement, joint limits.
    (void)computeContactJacobians(model_, data_);  // kInactive for a finger without contact: no matter
    out.ik_status = solveHandIk(model_, data_, u_, q_cmd_, dt, options_.ik, ik_enabled_, actuation_, ik_);
    if (isFailure(out.ik_status)) out.flags |= kFlagIkFailure;
    out.flags |= limitCommand(ik_.q_target, ik_.qdot, q_, q_cmd_, lower_, upper_, options_.max_command_lead,
                              out.q_target, out.qdot);
    q_cmd_ = out.q_target;
    (void)actuation_.toActuators(out.q_target, out.actuator_target);  // sizes checked above

    out.flags |= monitorHand(model_, q_, ik_, options_.monitor, state_, out.finger);
    out.estimated_pose = estimate_.pose;
    out.estimate_valid = estimate_.valid;
    out.status = mostSevereStatus(out.flags);
    return out.status;
  }

 private:
  /// Contact events: kFlagContactAcquired / kFlagContactLost for a finger
  /// whose contact changed (its force integral restarts). @return the number
  /// of fingers in contact.
  int trackContacts(Output& out) {
    int active = 0;
    for (std::size_t f = 0; f < out.finger.size(); ++f) {
      const bool ok = out.finger[f].active;
      if (ok != was_active_[f]) {
        out.flags |= ok ? kFlagContactAcquired : kFlagContactLost;
        state_[f].reset();
      }
      was_active_[f] = ok;
      active += ok ? 1 : 0;
    }
    return active;
  }

  /// The object's correction (finger motion) toward the trajectory at t + dt,
  /// and with feed-forward the plan's own motion over the cycle, which passes
  /// at gain 1 while the gains act on the error to where the plan is now.
  void objectMotion(Scalar time, Scalar dt, const Pose<Scalar>& pose, bool pose_ok, Output& out) {
    if (!has_trajectory_ && pose_ok) (void)holdPose(pose);  // a validated pose: always taken
    out.desired = trajectory_.evaluate(time + dt);
    out.planned_step = ObjectStep<Scalar>();
    out.error_change = PoseError<Scalar>();
    out.object_error = PoseError<Scalar>();
    out.object_step = ObjectStep<Scalar>();
    if (!pose_ok || !has_trajectory_) return;
    Pose<Scalar> goal = out.desired.pose;
    if (options_.velocity_feedforward) {
      goal = trajectory_.evaluate(time).pose;
      out.planned_step = objectStep(out.desired.pose, goal, dt, options_.motion);
    }
    out.object_error = poseError(goal, pose);
    const Scalar td = options_.motion.derivative_time;
    if (td > Scalar(0)) {
      PoseError<Scalar> correction = out.object_error;
      if (error_cycle_ != 0 && error_cycle_ + 1 == cycle_) {  // the last cycle had an error too
        out.error_change.translation = out.object_error.translation - last_error_.translation;
        out.error_change.rotation = out.object_error.rotation - last_error_.rotation;
        correction.translation += (td / dt) * out.error_change.translation;
        correction.rotation += (td / dt) * out.error_change.rotation;
      }
      last_error_ = out.object_error;
      error_cycle_ = cycle_;
      out.object_step = objectStep(correction, dt, options_.motion);
    } else {
      out.object_step = objectStep(out.object_error, dt, options_.motion);
    }
    if (out.object_step.clipped || out.planned_step.clipped) out.flags |= kFlagMotionClipped;
  }

  /// Safe output: keep the previous command (clamped into the limits); zero velocities.
  [[nodiscard]] ControllerStatus hold(const Input& in, Output& out, ControllerStatus s, bool size_error) {
    const int nq = model_.nq();
    if (out.q_target.size() != nq) out.q_target.resize(nq);  // only a run-time-sized output can differ
    if (out.qdot.size() != nq) out.qdot.resize(nq);
    if (!clock_.initialized && !has_start_command_) {
      // Nothing commanded yet: the measured angles if usable, else the neutral pose.
      const bool q_ok = !size_error && in.q.size() == nq && allFinite(in.q);
      for (int i = 0; i < nq; ++i) q_cmd_[i] = clamp(q_ok ? Scalar(in.q[i]) : Scalar(0), lower_[i], upper_[i]);
    }
    for (int i = 0; i < nq; ++i) out.q_target[i] = clamp(q_cmd_[i], lower_[i], upper_[i]);
    out.qdot.setZero();
    (void)actuation_.toActuators(out.q_target, out.actuator_target);  // resizes a run-time-sized output
    for (auto& fo : out.finger) {
      const bool active = fo.active;
      fo = FingerOutput<Scalar>();
      fo.active = s == ControllerStatus::kNoGrasp ? active : false;
    }
    out.residual_force.setZero();
    out.load_force.setZero();
    out.estimated_pose = estimate_.pose;
    out.estimate_valid = estimate_.valid;
    out.grip_scale = gripScale(options_.grip, grip_);
    out.ik_status = Status::kInactive;
    out.status = s;
    return s;
  }

  const Model& model_;
  Options options_;
  HandData<Scalar, Fingers, MaxJoints> data_;
  HandIkResult<Scalar, Fingers, MaxJoints> ik_;
  ForcePlanInput<Scalar, Fingers> plan_;
  ForcePlanResult<Scalar, Fingers> plan_result_;
  Actuation<Scalar, Fingers, MaxJoints> actuation_;
  FixedOrDynamicArray<CompositeState<Scalar>, Fingers> state_{};
  FixedOrDynamicArray<bool, Fingers> was_active_{};
  FixedOrDynamicArray<bool, Fingers> ik_enabled_{};  // per cycle: enabled in options_.ik and in contact
  SlipState<Scalar, Fingers> slip_;
  ObjectEstimateState<Scalar, Fingers> estimate_;
  GripAdaptationState<Scalar> grip_;
  LoadCompensationState<Scalar> load_;
  MeasurementClock<Scalar> clock_;
  typename Model::JointVector q_cmd_, q_, lower_, upper_;
  BoundedVector<Scalar, Model::kMaxContactRows> u_;
  Trajectory trajectory_;
  PoseError<Scalar> last_error_;   // object_error of cycle error_cycle_
  std::uint64_t cycle_ = 0;        // step() calls
  std::uint64_t error_cycle_ = 0;  // the cycle last_error_ is from (0: none; kept with derivative_time > 0)
  bool has_trajectory_ = false;
  bool has_start_command_ = false;
};

}  // namespace inhand
