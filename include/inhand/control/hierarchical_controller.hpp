// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The hierarchical manipulation controller (paper, Fig. 3): one step() per
/// control cycle from measured joint angles, contacts and object pose to joint
/// position targets.
///
///   trajectory -> finger motion solver (micro-manipulation) + online force
///   planner -> composite position/force controller -> WDLS IK -> joint targets
#pragma once

#include <cstdint>
#include <limits>

#include "inhand/control/composite_controller.hpp"
#include "inhand/control/finger_motion.hpp"
#include "inhand/control/force_planner.hpp"
#include "inhand/control/state_monitor.hpp"
#include "inhand/control/trajectory.hpp"
#include "inhand/ik/hand_ik.hpp"
#include "inhand/kinematics/contact_jacobian.hpp"
#include "inhand/kinematics/forward_kinematics.hpp"
#include "inhand/math/ldlt.hpp"

namespace inhand {

/// Bits of ControllerOutput::flags: everything step() noticed this cycle.
enum ControllerFlag : std::uint32_t {
  kFlagNonFiniteJoints = 1u << 0,     ///< q had NaN/Inf: held the command.
  kFlagJointsOutOfLimits = 1u << 1,   ///< q past a limit: clamped before use.
  kFlagInvalidTimeStep = 1u << 2,     ///< dt <= 0, not finite or too large: held the command.
  kFlagInvalidObjectPose = 1u << 3,   ///< Object pose rejected: no pose feedback this cycle.
  kFlagContactLost = 1u << 4,         ///< A finger's contact disappeared (or was rejected).
  kFlagContactAcquired = 1u << 5,     ///< A finger's contact (re)appeared.
  kFlagInvalidContact = 1u << 6,      ///< A contact measurement was rejected (NaN, zero normal, absurd force or point).
  kFlagNonUnitNormal = 1u << 7,       ///< A normal was not unit length (normalised).
  kFlagNegativeForce = 1u << 8,       ///< A measured force was negative (used as 0).
  kFlagNoGrasp = 1u << 9,             ///< Fewer than two contacts.
  kFlagIkDegraded = 1u << 10,         ///< Some finger's IK was damped or velocity limited.
  kFlagIkFailure = 1u << 11,          ///< Some finger's IK rejected its input (that finger held).
  kFlagMotionClipped = 1u << 12,      ///< The object correction was clipped to the speed limits.
  kFlagLimitNear = 1u << 13,          ///< The state monitor reports a limit near for a finger in contact.
  kFlagCommandLeadLimited = 1u << 14, ///< A joint command was held within max_command_lead of the measurement.
  kFlagForcePlanner = 1u << 15,       ///< The force planner rejected its input (desired forces used).
  kFlagStaleInput = 1u << 16,         ///< The measurements are older than max_sensor_age: held the command.
  kFlagGripRaised = 1u << 17,         ///< Grip adaptation raised the grip (slip, or the object off its target).
  kFlagSlip = 1u << 18,               ///< A contact slides faster than GripAdaptationOptions::slip_speed.
};

/// Number of ControllerFlag bits: the flags are 1u << i for 0 <= i < this.
constexpr int kControllerFlagCount = 19;

/// Name of one ControllerFlag bit (static string, never null); "unknown flag"
/// for 0, a combination of bits or an unused bit. To name every flag of
/// ControllerOutput::flags, test each ControllerFlag(1u << i), i <
/// kControllerFlagCount.
constexpr const char* toString(ControllerFlag f) {
  switch (f) {
    case kFlagNonFiniteJoints: return "non-finite joints";
    case kFlagJointsOutOfLimits: return "joints out of limits";
    case kFlagInvalidTimeStep: return "invalid time step";
    case kFlagInvalidObjectPose: return "invalid object pose";
    case kFlagContactLost: return "contact lost";
    case kFlagContactAcquired: return "contact acquired";
    case kFlagInvalidContact: return "invalid contact";
    case kFlagNonUnitNormal: return "non-unit normal";
    case kFlagNegativeForce: return "negative force";
    case kFlagNoGrasp: return "no grasp";
    case kFlagIkDegraded: return "IK degraded";
    case kFlagIkFailure: return "IK failure";
    case kFlagMotionClipped: return "motion clipped";
    case kFlagLimitNear: return "limit near";
    case kFlagCommandLeadLimited: return "command lead limited";
    case kFlagForcePlanner: return "force planner";
    case kFlagStaleInput: return "stale input";
    case kFlagGripRaised: return "grip raised";
    case kFlagSlip: return "slip";
  }
  return "unknown flag";
}

/// Grip adaptation (an extension of the paper's method, off by default): the
/// object's mass and friction are unknown, so a fixed desired grip lets a heavy
/// or slippery object slide out. The paper (sec. VI-A) leaves the internal
/// forces to a slip detector; this is one. Two triggers scale the desired
/// forces up, up to `max_scale`, and by default the scale never shrinks until
/// reset() (a grip that once slipped stays firm; relaxation, below, lets it):
/// - slip: a contact's slip speed (FingerOutput::slip_speed: the fingertip's
///   material point at the contact moving over the object's, tangentially —
///   sliding, not rolling — from the tip and object poses of consecutive
///   cycles, low-pass filtered over `slip_filter`) above `slip_speed` raises
///   the scale at `slip_rate` per second. The slip is evaluated at the contact
///   point low-passed in its fingertip's frame over `contact_filter`: a point
///   measured e off the true one turns the fingertip's rolling (angular
///   velocity w) into a false slip w x e, and tactile noise of millimetres
///   would trip the trigger on rolling alone;
/// - position: the object farther than `position_error` from its target
///   (a slow creep, a push) raises it at `rate` per second.
///
/// Relaxation (off by default): the scale starts at `start_scale` instead of 1
/// (a firm grip for the moment an object of unknown weight is handed to the
/// fingers, before any trigger could act), and once neither trigger has fired
/// for `relax_delay` seconds it falls toward 1 at `relax_rate` per second; a
/// trigger raises it again and restarts the delay, and with `relax_once` (the
/// default) a trigger once the fall has begun ends the relaxation. A light
/// object then ends at the desired forces, a heavy or slippery one where it
/// stops slipping.
template <typename Scalar>
struct GripAdaptationOptions {
  bool enabled = false;                   ///< Off: the desired forces are used as given (the paper).
  Scalar position_error = Scalar(0.002);  ///< Object position error that raises the grip [m], > 0.
  Scalar rate = Scalar(2);                ///< Growth of the scale while above it [1/s], >= 0.
  /// Slip speed that raises the grip [m/s], > 0 (and also sets kFlagSlip,
  /// adaptation on or off); infinity: the slip trigger is off.
  Scalar slip_speed = Scalar(0.004);
  Scalar slip_rate = Scalar(20);          ///< Growth of the scale while a contact slips [1/s], >= 0.
  Scalar slip_filter = Scalar(0.005);     ///< Time constant of the slip-speed low-pass [s], >= 0.
  /// Time constant of the low-pass of each contact point, in its fingertip's
  /// frame, where the slip is evaluated [s], >= 0 (0: the point as measured).
  Scalar contact_filter = Scalar(0.02);
  Scalar max_scale = Scalar(3);           ///< Largest scale of the desired forces, >= 1.
  /// Scale after reset(), in [1, max_scale] (outside: clamped; NaN: 1).
  Scalar start_scale = Scalar(1);
  /// Time without a trigger before the scale falls [s], >= 0; infinity (the
  /// default) or NaN: it never falls.
  Scalar relax_delay = std::numeric_limits<Scalar>::infinity();
  Scalar relax_rate = Scalar(1);          ///< Fall of the scale toward 1 [1/s], >= 0.
  /// A trigger once the fall has begun ends the relaxation until reset(): the
  /// scale then only grows (false: each quiet spell of relax_delay falls again).
  bool relax_once = true;
};

/// Load compensation (an extension of the paper's method, off by default):
/// the planner's targets have a zero resultant, so an object's weight (unknown)
/// must be carried by friction alone, and where gravity points along the grasp
/// axis it cannot be: the object sinks onto the opposing finger, whose force
/// the force loop holds at its target. With compensation the resultant of the
/// targets is a PI law on the object's position error e (desired minus
/// measured, in R): r = stiffness e + integral_gain * int e dt, norm at most
/// `max_force` (the integral too: no wind-up). The integral learns the load
/// (weight, a push) without a model; it runs only while the object is grasped
/// and its pose valid, holds on a hold() (stale data), and resets with the
/// grasp (fewer than two contacts) and reset().
template <typename Scalar>
struct LoadCompensationOptions {
  bool enabled = false;                       ///< Off: a zero resultant (the paper).
  Scalar stiffness = Scalar(100);             ///< P gain [N/m], >= 0.
  Scalar integral_gain = Scalar(1000);        ///< I gain [N/(m s)], >= 0.
  Scalar max_force = Scalar(5);               ///< Largest resultant [N], >= 0.
};

/// One contact measurement (tactile sensor + estimation), all in R.
template <typename Scalar>
struct ContactMeasurement {
  bool valid = false;                                  ///< A contact is sensed on this finger.
  Vector3<Scalar> point = Vector3<Scalar>::Zero();     ///< Contact point [m].
  Vector3<Scalar> normal = Vector3<Scalar>::Zero();    ///< Normal, fingertip into object (normalised here).
  Scalar force = Scalar(0);                            ///< Normal force magnitude [N].
};

/// Settings of the controller, sized for a model.
template <typename Scalar, int Fingers, int MaxJoints>
struct ControllerConfig {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  Scalar period = Scalar(0.001);      ///< Nominal control period [s]: dt of the first cycle.
  Scalar max_period = Scalar(0.05);   ///< Larger dt is rejected (kInvalidTimeStep) [s].
  /// Smaller dt is rejected (kInvalidTimeStep) [s]: position corrections divide
  /// by dt, so two samples microseconds apart would ask for absurd speeds.
  Scalar min_period = Scalar(1e-6);
  /// Measurements stamped (ControllerInput::sensor_time) longer ago than this
  /// are stale (kStaleInput): the hand holds its command [s].
  Scalar max_sensor_age = Scalar(0.01);
  FixedOrDynamicArray<CompositeGains<Scalar>, Fingers> gains{};  ///< Per finger.
  FixedOrDynamicArray<Scalar, Fingers> desired_force{};          ///< Desired grip force per finger [N].
  ForcePlannerOptions<Scalar> planner;     ///< Force planner (opposing finger defaults to the last).
  FingerMotionOptions<Scalar> motion;      ///< Object correction limits.
  HandIkParameters<Scalar, Fingers, MaxJoints> ik;  ///< WDLS options and weights.
  StateMonitorOptions<Scalar> monitor;     ///< Monitor thresholds.
  GripAdaptationOptions<Scalar> grip;      ///< Grip adaptation (off by default).
  LoadCompensationOptions<Scalar> load;    ///< Load compensation (off by default).
  Scalar max_contact_force = Scalar(50);   ///< Measured forces above this are rejected as absurd [N].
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
  /// Share of the force loop's rigid object motion removed, in [0, 1] (an
  /// extension of the paper's method; 0: the paper). The force parts
  /// n_i (kPf e_i + kIf I_i) of the contacts, taken together, also move the
  /// object: where the measured normals are off the true ones, or the forces
  /// are unequal, the force loop pushes and turns the object while the
  /// position loop pulls it back. With rejection the least-squares object
  /// twist (v, w) of the force parts, u_i ~ v + w x (c_i - p_o), is subtracted
  /// from them (this share of it): the force loop squeezes, and only the
  /// position loop moves the object. Values outside [0, 1] are clamped; NaN is 0.
  Scalar force_rigid_rejection = Scalar(0);
  /// Velocity feed-forward (an extension of the paper's method; false: the
  /// paper). The paper's finger motion asks, per cycle, for the share kPp of
  /// the step from the measured pose to the trajectory at t + dt, so with
  /// kPp < 1 a moving plan is followed with a lag, and the step's clip
  /// (FingerMotionOptions) bounds the speed at kPp times its limits. With
  /// feed-forward the plan's own motion from t to t + dt moves the contacts
  /// at gain 1 (ControllerOutput::planned_step, clipped to the speed limits)
  /// and kPp acts on the error to the trajectory at t alone.
  bool velocity_feedforward = false;

  /// Defaults for @p model: 1 N per finger, the last finger opposes the others.
  explicit ControllerConfig(const Model& model) : ik(model) {
    if constexpr (Fingers == Dynamic) {
      gains.resize(model.fingers.size());
      desired_force.resize(model.fingers.size());
    }
    for (auto& g : gains) g = CompositeGains<Scalar>();
    for (auto& f : desired_force) f = Scalar(1);
    planner.opposing_finger = model.numFingers() - 1;
  }
};

/// Everything step() reads.
template <typename Scalar, int Fingers, int MaxJoints>
struct ControllerInput {
  using Model = HandModel<Scalar, Fingers, MaxJoints>;  ///< The matching model type.
  typename Model::JointVector q;                          ///< Measured joint angles [rad].
  FixedOrDynamicArray<ContactMeasurement<Scalar>, Fingers> contact{};  ///< Per finger.
  Pose<Scalar> object_pose;                               ///< Measured object pose in R.
  Scalar time = Scalar(0);                                ///< [s], increasing.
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
  bool active = false;                                       ///< In contact and controlled.
  Scalar force_measured = Scalar(0);                         ///< f [N] as used.
  Scalar force_target = Scalar(0);                           ///< f^t from the planner [N].
  Scalar force_integral = Scalar(0);                         ///< int e dt [N s].
  /// Slip speed at the contact: tangential speed of the fingertip's material
  /// point over the object's, low-pass filtered (GripAdaptationOptions) [m/s];
  /// 0 without a contact or the poses of the cycle before.
  Scalar slip_speed = Scalar(0);
  Vector3<Scalar> contact_target = Vector3<Scalar>::Zero();  ///< c* [m].
  ContactVelocity<Scalar> velocity;                          ///< u and its parts [m/s].
  WdlsReport<Scalar, 3> ik;                                  ///< IK report.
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
  TrajectorySample<Scalar> desired;     ///< Desired object pose/twist used (at t + dt).
  /// Desired minus measured object pose (the desired pose at t + dt; at t
  /// with ControllerConfig::velocity_feedforward).
  PoseError<Scalar> object_error;
  ObjectStep<Scalar> object_step;       ///< The (clipped) correction requested this cycle.
  /// The plan's own motion over this cycle, from the trajectory at t to t + dt
  /// (clipped to the speed limits), carried to the contacts at gain 1
  /// (ControllerConfig::velocity_feedforward; zero when off).
  ObjectStep<Scalar> planned_step;
  Vector3<Scalar> residual_force = Vector3<Scalar>::Zero();  ///< Planner's sum f^t n minus load_force [N].
  /// The resultant asked of the planner (LoadCompensationOptions; 0 when off) [N].
  Vector3<Scalar> load_force = Vector3<Scalar>::Zero();
  int active_contacts = 0;              ///< Fingers in contact and controlled.
  Scalar grip_scale = Scalar(1);        ///< Factor on the desired forces (grip adaptation; 1 when off).
  Status status = Status::kOk;          ///< Most severe problem (same as step()'s return).
  std::uint32_t flags = 0;              ///< ControllerFlag bits: everything noticed.

  /// Sized for @p model.
  explicit ControllerOutput(const Model& model) {
    q_target.setZero(model.nq());
    qdot.setZero(model.nq());
    actuator_target.setZero(model.numActuators());
    if constexpr (Fingers == Dynamic) finger.resize(model.fingers.size());
  }
};

/// The reactive in-hand manipulation controller. Owns all its state; after
/// construction step() never allocates (compile-time sizes) and never throws.
/// The model must outlive the controller.
template <typename Scalar, int Fingers, int MaxJoints, int MaxSegments = 16>
class HierarchicalController {
 public:
  using Model = HandModel<Scalar, Fingers, MaxJoints>;              ///< Hand model type.
  using Config = ControllerConfig<Scalar, Fingers, MaxJoints>;       ///< Settings type.
  using Input = ControllerInput<Scalar, Fingers, MaxJoints>;         ///< step() input.
  using Output = ControllerOutput<Scalar, Fingers, MaxJoints>;       ///< step() output.
  using Trajectory = ObjectTrajectory<Scalar, MaxSegments>;          ///< Object trajectory type.

  /// Builds the controller; throws std::invalid_argument for an invalid model
  /// (or coupling). With config.ik.use_couplings the IK runs in actuated
  /// coordinates of the model's couplings (config.ik.actuation is rebuilt from @p model).
  HierarchicalController(const Model& model, const Config& config)
      : model_(model), config_(config), data_(model), ik_(model), plan_(model.numFingers()),
        actuation_(model), q_cmd_(model.neutralConfiguration()), lower_(model.lowerLimits()),
        upper_(model.upperLimits()) {
    config_.ik.actuation = actuation_;
    if constexpr (Fingers == Dynamic) {
      state_.resize(model.fingers.size());
      was_active_.resize(model.fingers.size());
      slip_.resize(model.fingers.size());
    }
    reset();
  }

  /// Forgets all state: integrals, contacts, the command, the time and the
  /// trajectory (the next valid object pose is then held).
  void reset() {
    for (auto& s : state_) s.reset();
    for (std::size_t f = 0; f < was_active_.size(); ++f) was_active_[f] = false;  // (may be std::vector<bool>)
    grip_scale_ = startScale(config_.grip);
    grip_quiet_ = Scalar(0);
    grip_fell_ = grip_relaxed_ = false;
    load_integral_.setZero();
    for (auto& s : slip_) s = SlipState();
    slip_object_ok_ = false;
    initialized_ = false;
    has_start_command_ = false;
    has_trajectory_ = false;
  }

  /// The joint command the servos hold now, for the first step() to integrate
  /// from (clamped into the limits). Without it the first step() starts from
  /// the measured angles — and a hand that already squeezes an object (its servo
  /// targets inside the object by the contact deflection) loses that preload
  /// at the hand-over. Call it after construction or reset(), before the first
  /// step(). @return false, nothing changed, for a wrong size or a NaN/Inf.
  template <typename Derived>
  bool setStartCommand(const Eigen::MatrixBase<Derived>& q_command) {
    const int nq = model_.nq();
    if (q_command.size() != nq || !allFinite(q_command)) return false;
    for (int i = 0; i < nq; ++i) q_cmd_[i] = clamp(Scalar(q_command[i]), lower_[i], upper_[i]);
    has_start_command_ = true;
    return true;
  }

  /// Follows @p trajectory from now on (absolute times, as step()'s input.time).
  /// @return false (and the previous trajectory stays) when the trajectory is
  ///         not valid() (a NaN, a non-rotation, a negative duration).
  bool setTrajectory(const Trajectory& trajectory) {
    if (!trajectory.valid()) return false;
    trajectory_ = trajectory;
    has_trajectory_ = true;
    return true;
  }
  /// Holds @p pose from now on (false, nothing changed, for an invalid pose).
  bool holdPose(const Pose<Scalar>& pose) { return setTrajectory(Trajectory::hold(pose)); }
  /// The current trajectory (valid after setTrajectory(), holdPose() or the first valid step()).
  const Trajectory& trajectory() const { return trajectory_; }
  /// Settings (may be changed between steps, e.g. gains).
  Config& config() { return config_; }
  /// The kinematics workspace of the last step (contact frames, Jacobians).
  const HandData<Scalar, Fingers, MaxJoints>& data() const { return data_; }

  /// One control cycle. Safe for any input: outputs are finite, q_target is
  /// inside the joint limits, and the returned status (also out.status) names
  /// the most severe problem; out.flags lists all of them.
  /// @return kOk or kDamped/kVelocityLimited (IK), kJointOutOfLimits, kContactLost,
  ///         kInvalidContact, kInvalidObjectPose, kNoGrasp or kStaleInput (hold), or the
  ///         failures kNonFiniteInput (q), kSizeMismatch, kInvalidTimeStep (hold).
  [[nodiscard]] Status step(const Input& in, Output& out) {
    out.flags = 0;
    out.active_contacts = 0;
    const int nq = model_.nq(), nf = model_.numFingers();
    if (in.q.size() != nq || out.q_target.size() != nq) return hold(in, out, Status::kSizeMismatch, true);

    // Time step.
    const bool time_ok = isFinite(in.time);
    const Scalar dt = initialized_ ? Scalar(in.time - last_time_) : config_.period;
    if (!time_ok || !(dt >= config_.min_period) || dt > config_.max_period) {
      if (time_ok && initialized_ && dt > config_.max_period) last_time_ = in.time;  // re-anchor after a pause
      out.flags |= kFlagInvalidTimeStep;
      return hold(in, out, Status::kInvalidTimeStep, false);
    }
    // Staleness (only for stamped measurements): the clock is fine, the data old.
    if (isFinite(in.sensor_time) && !(in.time - in.sensor_time <= config_.max_sensor_age)) {
      if (initialized_) last_time_ = in.time;
      out.flags |= kFlagStaleInput;
      return hold(in, out, Status::kStaleInput, false);
    }
    // Joint angles.
    if (!allFinite(in.q)) {
      out.flags |= kFlagNonFiniteJoints;
      return hold(in, out, Status::kNonFiniteInput, false);
    }
    q_ = in.q;
    for (int i = 0; i < nq; ++i) {
      const Scalar c = clamp(q_[i], lower_[i], upper_[i]);
      // Servos resting on a limit overshoot it by a hair: only a violation
      // beyond the tolerance is reported (the value is clamped either way).
      if (q_[i] < lower_[i] - config_.joint_limit_tolerance || q_[i] > upper_[i] + config_.joint_limit_tolerance)
        out.flags |= kFlagJointsOutOfLimits;
      q_[i] = c;
    }
    if (!initialized_ && !has_start_command_) q_cmd_ = q_;
    initialized_ = true;
    last_time_ = in.time;

    // Object pose.
    const Pose<Scalar>& pose = in.object_pose;
    bool pose_ok = allFinite(pose.translation) && isRotation<Scalar>(pose.rotation);

    // Kinematics and contacts.
    (void)forwardKinematics(model_, data_, q_);  // q_ is finite and sized: always kOk
    int active = 0;
    for (int f = 0; f < nf; ++f) {
      const auto fu = std::size_t(f);
      const ContactMeasurement<Scalar>& m = in.contact[fu];
      bool ok = m.valid;
      Scalar force = m.force;
      Vector3<Scalar> normal = m.normal;
      if (ok) {
        const Scalar nn = normal.norm();
        if (!allFinite(m.point) || !allFinite(normal) || !isFinite(nn) || !(nn > minNormalNorm<Scalar>()) ||
            !isFinite(force) || force > config_.max_contact_force ||
            !((m.point - data_.finger[fu].tip.translation).norm() <= config_.max_contact_offset)) {
          ok = false;
          out.flags |= kFlagInvalidContact;
        } else {
          using std::abs;
          if (abs(nn - Scalar(1)) > Scalar(0.1)) out.flags |= kFlagNonUnitNormal;
          normal /= nn;
          if (force < Scalar(0)) {
            out.flags |= kFlagNegativeForce;
            force = Scalar(0);
          }
        }
      }
      if (ok && setContact(model_, data_, f, m.point, normal) != Status::kOk) ok = false;
      if (!ok) clearContact(data_, f);
      if (ok != was_active_[fu]) {
        out.flags |= ok ? kFlagContactAcquired : kFlagContactLost;
        state_[fu].reset();
      }
      was_active_[fu] = ok;
      FingerOutput<Scalar>& fo = out.finger[fu];
      fo = FingerOutput<Scalar>();
      fo.active = ok;
      fo.force_measured = ok ? force : Scalar(0);
      active += ok ? 1 : 0;
    }
    out.active_contacts = active;
    Vector3<Scalar> centroid = Vector3<Scalar>::Zero();
    for (int f = 0; f < nf; ++f)
      if (out.finger[std::size_t(f)].active) centroid += data_.finger[std::size_t(f)].contact_point;
    if (active > 0) centroid /= Scalar(active);
    if (pose_ok && active > 0 && !((pose.translation - centroid).norm() <= config_.max_object_distance))
      pose_ok = false;
    if (!pose_ok) out.flags |= kFlagInvalidObjectPose;
    if (updateSlip(in.time, pose, pose_ok, out)) out.flags |= kFlagSlip;
    if (active < 2) {
      out.flags |= kFlagNoGrasp;
      for (auto& s : state_) s.reset();
      load_integral_.setZero();
      return hold(in, out, Status::kNoGrasp, false);
    }

    // Desired object motion (feed-forward: the trajectory at t + dt).
    if (!has_trajectory_ && pose_ok) holdPose(pose);
    out.desired = trajectory_.evaluate(in.time + dt);
    out.planned_step = ObjectStep<Scalar>();
    if (pose_ok && has_trajectory_) {
      // The paper: the error to the plan at t + dt. With feed-forward the
      // plan's own motion over this cycle passes at gain 1, and the gains act
      // on the error to where the plan is now.
      Pose<Scalar> goal = out.desired.pose;
      if (config_.velocity_feedforward) {
        goal = trajectory_.evaluate(in.time).pose;
        out.planned_step = objectStep(out.desired.pose, goal, dt, config_.motion);
      }
      out.object_error = poseError(goal, pose);
      out.object_step = objectStep(goal, pose, dt, config_.motion);
      if (out.object_step.clipped || out.planned_step.clipped) out.flags |= kFlagMotionClipped;
    } else {
      out.object_error = PoseError<Scalar>();
      out.object_step = ObjectStep<Scalar>();
    }

    // Grip adaptation: a contact slips, or the object is off its target ->
    // grip harder; neither for relax_delay -> relax toward the desired forces.
    const GripAdaptationOptions<Scalar>& grip = config_.grip;
    if (grip.enabled && isFinite(grip.max_scale) && grip.max_scale >= Scalar(1)) {
      Scalar rate = Scalar(0);
      bool triggered = false;
      if ((out.flags & kFlagSlip) && isFinite(grip.slip_rate) && grip.slip_rate >= Scalar(0)) {
        rate = grip.slip_rate;
        triggered = true;
      }
      if (pose_ok && has_trajectory_ && out.object_error.translation.norm() > grip.position_error &&
          isFinite(grip.rate) && grip.rate >= Scalar(0)) {
        if (grip.rate > rate) rate = grip.rate;
        triggered = true;
      }
      if (triggered && grip_fell_ && grip.relax_once) grip_relaxed_ = true;
      grip_quiet_ = triggered ? Scalar(0) : Scalar(grip_quiet_ + dt);
      const bool falling = !triggered && !grip_relaxed_ && grip_quiet_ > grip.relax_delay &&
                           isFinite(grip.relax_rate) && grip.relax_rate > Scalar(0) && grip_scale_ > Scalar(1);
      if (falling) {
        rate = -grip.relax_rate;
        grip_fell_ = true;
      }
      const Scalar scaled = clamp(Scalar(grip_scale_ + rate * dt), Scalar(1), grip.max_scale);
      if (scaled > grip_scale_) out.flags |= kFlagGripRaised;
      grip_scale_ = scaled;
    }
    out.grip_scale = grip.enabled ? grip_scale_ : Scalar(1);

    // Load compensation: a PI law on the position error sets the resultant.
    out.load_force = updateLoad(pose_ok && has_trajectory_, out.object_error.translation, dt);

    // Force planner.
    for (int f = 0; f < nf; ++f) {
      const auto fu = std::size_t(f);
      plan_.active[fu] = out.finger[fu].active;
      plan_.normal[fu] = data_.finger[fu].contact_normal;
      plan_.point[fu] = data_.finger[fu].contact_point;
      plan_.desired[fu] = config_.desired_force[fu] * out.grip_scale;
    }
    plan_.reference_point = pose_ok ? Vector3<Scalar>(pose.translation) : centroid;
    plan_.resultant = out.load_force;
    if (isFailure(planContactForces(config_.planner, plan_))) out.flags |= kFlagForcePlanner;
    out.residual_force = plan_.residual_force;

    // Composite controller -> contact velocities.
    u_.setZero(3 * nf);
    for (int f = 0; f < nf; ++f) {
      const auto fu = std::size_t(f);
      FingerOutput<Scalar>& fo = out.finger[fu];
      if (!fo.active) continue;
      const auto& fd = data_.finger[fu];
      fo.contact_target = pose_ok ? contactTarget(fd.contact_point, pose, out.object_step) : fd.contact_point;
      fo.force_target = plan_.target[fu];
      const Vector3<Scalar> feedforward =
          pose_ok && config_.velocity_feedforward
              ? Vector3<Scalar>((contactTarget(fd.contact_point, pose, out.planned_step) - fd.contact_point) / dt)
              : Vector3<Scalar>::Zero();
      fo.velocity = compositeControl(config_.gains[fu], fd.contact_point, fo.contact_target, fd.contact_normal,
                                     fo.force_target, fo.force_measured, dt, state_[fu], feedforward);
      fo.force_integral = state_[fu].integral;
      if (!allFinite(fo.velocity.total)) {  // only reachable through non-finite gains
        fo.velocity = ContactVelocity<Scalar>();
        state_[fu].reset();
      }
    }
    rejectRigidForceMotion(out, pose_ok ? Vector3<Scalar>(pose.translation) : centroid);
    for (int f = 0; f < nf; ++f)
      if (out.finger[std::size_t(f)].active) u_.template segment<3>(3 * f) = out.finger[std::size_t(f)].velocity.total;

    // Inverse kinematics from the previous command (the servo target carries the
    // contact preload), then bounds: lead over the measurement, joint limits.
    for (int f = 0; f < nf; ++f) config_.ik.enabled[std::size_t(f)] = out.finger[std::size_t(f)].active;
    computeContactJacobians(model_, data_);
    const Status ik_status = solveHandIk(model_, data_, u_, q_cmd_, dt, config_.ik, ik_);
    Status status = Status::kOk;
    if (isFailure(ik_status)) out.flags |= kFlagIkFailure;
    for (int i = 0; i < nq; ++i) {
      const Scalar lead = config_.max_command_lead;
      Scalar t = ik_.q_target[i];
      if (t > q_[i] + lead || t < q_[i] - lead) {
        t = clamp(t, Scalar(q_[i] - lead), Scalar(q_[i] + lead));
        out.flags |= kFlagCommandLeadLimited;
      }
      t = clamp(t, lower_[i], upper_[i]);
      if (!isFinite(t)) t = clamp(q_cmd_[i], lower_[i], upper_[i]);
      out.q_target[i] = t;
      out.qdot[i] = isFinite(ik_.qdot[i]) ? Scalar(ik_.qdot[i]) : Scalar(0);
    }
    q_cmd_ = out.q_target;
    (void)actuation_.toActuators(out.q_target, out.actuator_target);  // sizes checked above

    // Monitor and per-finger reports.
    bool degraded_ik = false;
    for (int f = 0; f < nf; ++f) {
      const auto fu = std::size_t(f);
      FingerOutput<Scalar>& fo = out.finger[fu];
      fo.ik = ik_.finger[fu];
      if (fo.active && isFailure(fo.ik.status)) state_[fu].reset();
      degraded_ik = degraded_ik || fo.ik.status == Status::kDamped || fo.ik.status == Status::kVelocityLimited;
      monitorFinger(model_.fingers[fu], q_.segment(model_.fingerOffset(f), model_.fingers[fu].numJoints()),
                    fo.active, fo.ik, config_.monitor, fo.monitor);
      // Only fingers in contact matter for the manipulation (a free finger
      // resting on its limit is no reason to regrasp); fo.monitor reports all.
      if (fo.active && fo.monitor.limit_near) out.flags |= kFlagLimitNear;
    }
    if (degraded_ik) out.flags |= kFlagIkDegraded;

    // The most severe status.
    if (out.flags & kFlagInvalidObjectPose) status = Status::kInvalidObjectPose;
    else if (out.flags & kFlagInvalidContact) status = Status::kInvalidContact;
    else if (out.flags & kFlagContactLost) status = Status::kContactLost;
    else if (out.flags & kFlagJointsOutOfLimits) status = Status::kJointOutOfLimits;
    else if (out.flags & kFlagIkFailure) status = ik_status;
    else if (out.flags & kFlagIkDegraded) status = Status::kDamped;
    out.status = status;
    return status;
  }

 private:
  /// Per finger: the tip pose of the last cycle, the filtered slip speed and
  /// the filtered contact point (in the tip's frame).
  struct SlipState {
    Pose<Scalar> tip;
    Vector3<Scalar> point = Vector3<Scalar>::Zero();
    Scalar speed = Scalar(0);
    bool valid = false;        ///< tip is from an earlier cycle
    bool point_valid = false;  ///< point holds this contact's earlier cycles
  };

  /// Slip speeds (FingerOutput::slip_speed) from the tip and object poses of
  /// the last cycle, then remembers this cycle's. The material point at the
  /// contact point p was, a cycle ago, at T_tip' T_tip^-1 p on the finger and
  /// at T_obj' T_obj^-1 p on the object: their difference's tangential part
  /// over the time between is the slip velocity (rolling moves both alike).
  /// p is the measured point low-passed in the tip's frame (contact_filter).
  /// @return true when a contact slips faster than config_.grip.slip_speed.
  bool updateSlip(Scalar time, const Pose<Scalar>& pose, bool pose_ok, Output& out) {
    const GripAdaptationOptions<Scalar>& grip = config_.grip;
    const Scalar h = Scalar(time - slip_time_);
    const bool h_ok = isFinite(h) && h > Scalar(0);
    const bool timed = slip_object_ok_ && pose_ok && h_ok;
    const auto timeConstant = [](Scalar t) { return isFinite(t) && t > Scalar(0) ? t : Scalar(0); };
    const Scalar tau = timeConstant(grip.slip_filter);
    const Scalar tau_point = timeConstant(grip.contact_filter);
    bool slipping = false;
    for (std::size_t f = 0; f < slip_.size(); ++f) {
      SlipState& st = slip_[f];
      FingerOutput<Scalar>& fo = out.finger[f];
      const auto& fd = data_.finger[f];
      if (fo.active) {
        const Vector3<Scalar> local = fd.tip.actInverse(fd.contact_point);
        const bool filtered = st.point_valid && h_ok && allFinite(local);
        if (filtered) st.point += (local - st.point) * (h / (h + tau_point));
        else st.point = local;
        st.point_valid = allFinite(st.point);
      } else {
        st.point_valid = false;
      }
      if (st.point_valid && timed && st.valid) {  // point_valid: in contact
        const Vector3<Scalar> p = fd.tip.act(st.point);
        const Vector3<Scalar> d = slip_object_.act(pose.actInverse(p)) - st.tip.act(st.point);
        const Vector3<Scalar> tangential = d - fd.contact_normal * fd.contact_normal.dot(d);
        const Scalar v = tangential.norm() / h;
        if (isFinite(v)) st.speed += (v - st.speed) * (h / (h + tau));
      } else {
        st.speed = Scalar(0);
      }
      fo.slip_speed = st.speed;
      slipping = slipping || (fo.active && st.speed > grip.slip_speed);
      st.tip = fd.tip;
      st.valid = true;
    }
    slip_object_ok_ = pose_ok;
    if (pose_ok) slip_object_ = pose;
    slip_time_ = time;
    return slipping;
  }

  /// GripAdaptationOptions::start_scale, clamped into [1, max_scale] (NaN: 1).
  static Scalar startScale(const GripAdaptationOptions<Scalar>& grip) {
    if (!isFinite(grip.start_scale) || !isFinite(grip.max_scale) || !(grip.max_scale >= Scalar(1))) return Scalar(1);
    return clamp(grip.start_scale, Scalar(1), grip.max_scale);
  }

  /// The load compensation's resultant for this cycle (and its integral).
  Vector3<Scalar> updateLoad(bool feedback, const Vector3<Scalar>& error, Scalar dt) {
    const LoadCompensationOptions<Scalar>& lc = config_.load;
    const bool options_ok = isFinite(lc.stiffness) && lc.stiffness >= Scalar(0) && isFinite(lc.integral_gain) &&
                            lc.integral_gain >= Scalar(0) && isFinite(lc.max_force) && lc.max_force >= Scalar(0);
    if (!lc.enabled || !options_ok) {
      load_integral_.setZero();
      return Vector3<Scalar>::Zero();
    }
    const auto bounded = [&](Vector3<Scalar> v) {
      const Scalar norm = v.norm();
      if (!isFinite(norm)) return Vector3<Scalar>(Vector3<Scalar>::Zero());
      if (norm > lc.max_force) v *= lc.max_force / norm;
      return v;
    };
    if (!feedback || !allFinite(error)) return bounded(load_integral_);
    load_integral_ = bounded(load_integral_ + (lc.integral_gain * dt) * error);
    return bounded(lc.stiffness * error + load_integral_);
  }

  /// Safe output: keep the previous command (clamped into the limits); zero velocities.
  Status hold(const Input& in, Output& out, Status s, bool size_error) {
    const int nq = model_.nq();
    if (out.q_target.size() != nq) out.q_target.resize(nq);  // only a run-time-sized output can differ
    if (out.qdot.size() != nq) out.qdot.resize(nq);
    if (!initialized_ && !has_start_command_) {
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
      fo.active = s == Status::kNoGrasp ? active : false;
    }
    out.residual_force.setZero();
    out.load_force.setZero();
    out.grip_scale = config_.grip.enabled ? grip_scale_ : Scalar(1);
    out.status = s;
    return s;
  }

  // ControllerConfig::force_rigid_rejection: subtracts (a share of) the
  // least-squares object twist (v, w) of the active contacts' force parts u_i.
  // Normal equations: sum J_i^T J_i (v, w) = sum J_i^T u_i, J_i = [I, -[r_i]x],
  // with the lever arms r_i = c_i - p scaled by their RMS length (the 6x6
  // matrix is then of order one); a small damping keeps the rotation about
  // the line of two contacts (unobservable) at zero. Nothing changes when the
  // fit is not finite.
  void rejectRigidForceMotion(Output& out, const Vector3<Scalar>& p) const {
    using std::sqrt;
    Scalar share = config_.force_rigid_rejection;
    if (!(share > Scalar(0))) return;  // also NaN
    if (share > Scalar(1)) share = Scalar(1);
    const std::size_t nf = out.finger.size();
    int n = 0;
    Scalar length2 = Scalar(0);
    for (std::size_t f = 0; f < nf; ++f) {
      if (!out.finger[f].active) continue;
      length2 += (data_.finger[f].contact_point - p).squaredNorm();
      ++n;
    }
    if (n < 2) return;
    const Scalar length = sqrt(length2 / Scalar(n));
    if (!(length > Scalar(0)) || !isFinite(length)) return;
    const Scalar inv_length = Scalar(1) / length;
    Eigen::Matrix<Scalar, 6, 6> a = Eigen::Matrix<Scalar, 6, 6>::Zero();
    Eigen::Matrix<Scalar, 6, 1> b = Eigen::Matrix<Scalar, 6, 1>::Zero();
    for (std::size_t f = 0; f < nf; ++f) {
      if (!out.finger[f].active) continue;
      const Matrix3<Scalar> k = skew(Vector3<Scalar>((data_.finger[f].contact_point - p) * inv_length));
      const Vector3<Scalar>& u = out.finger[f].velocity.force_part;
      a.template topLeftCorner<3, 3>() += Matrix3<Scalar>::Identity();
      a.template topRightCorner<3, 3>() -= k;
      a.template bottomLeftCorner<3, 3>() += k;
      a.template bottomRightCorner<3, 3>() -= k * k;
      b.template head<3>() += u;
      b.template tail<3>() += k * u;
    }
    for (int i = 0; i < 6; ++i) a(i, i) += Scalar(1e-9) * Scalar(n);
    Eigen::Matrix<Scalar, 6, 1> twist;
    Scalar det;
    if (!ldltSolve<Scalar, 6>(a, b, twist, det) || !allFinite(twist)) return;
    const Vector3<Scalar> v = twist.template head<3>(), w = twist.template tail<3>();  // w scaled by length
    for (std::size_t f = 0; f < nf; ++f) {
      FingerOutput<Scalar>& fo = out.finger[f];
      if (!fo.active) continue;
      const Vector3<Scalar> r = (data_.finger[f].contact_point - p) * inv_length;
      fo.velocity.force_part -= share * (v + w.cross(r));
      fo.velocity.total = fo.velocity.position_part + fo.velocity.force_part;
    }
  }

  const Model& model_;
  Config config_;
  HandData<Scalar, Fingers, MaxJoints> data_;
  HandIkResult<Scalar, Fingers, MaxJoints> ik_;
  ForcePlan<Scalar, Fingers> plan_;
  Actuation<Scalar, Fingers, MaxJoints> actuation_;
  FixedOrDynamicArray<CompositeState<Scalar>, Fingers> state_{};
  FixedOrDynamicArray<bool, Fingers> was_active_{};
  FixedOrDynamicArray<SlipState, Fingers> slip_{};
  Pose<Scalar> slip_object_;
  Scalar slip_time_ = Scalar(0);
  bool slip_object_ok_ = false;
  typename Model::JointVector q_cmd_, q_, lower_, upper_;
  BoundedVector<Scalar, Model::kMaxContactRows> u_;
  Trajectory trajectory_;
  Scalar last_time_ = Scalar(0);
  Scalar grip_scale_ = Scalar(1);
  Scalar grip_quiet_ = Scalar(0);  // time since a grip trigger last fired [s]
  bool grip_fell_ = false;          // the relaxation has begun since reset() (relax_once)
  bool grip_relaxed_ = false;       // a trigger ended the relaxation (relax_once)
  Vector3<Scalar> load_integral_ = Vector3<Scalar>::Zero();
  bool initialized_ = false;
  bool has_trajectory_ = false;
  bool has_start_command_ = false;
};

}  // namespace inhand
