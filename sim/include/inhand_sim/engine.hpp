// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The harness's physics engine: what a rig is (the object, contact, servos,
/// the integrator's limits) and what the experiment, the grasp routine, the
/// sensors and the control-loop driver ask of a simulated hand (Engine).
/// HandSimulation (simulation.hpp, Simbody) is the reference implementation.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include <Eigen/Core>

#include <inhand/inhand.hpp>

namespace inhand_sim {
/// The harness's hand model: run-time sized, so that one rig, sensor model
/// and log serve every hand (the controller and the grasp planner keep the
/// hand's own compile-time sizes where it has them).
using SimModel = inhand::HandModel<double, inhand::Dynamic, inhand::Dynamic>;
/// The joint-to-actuator map of a SimModel.
using SimActuation = inhand::Actuation<double, inhand::Dynamic, inhand::Dynamic>;

/// @p model (any size) as a SimModel.
template <int Fingers, int MaxJoints>
SimModel simModel(const inhand::HandModel<double, Fingers, MaxJoints>& model) {
  return model.template resized<inhand::Dynamic, inhand::Dynamic>();
}

/// Object shapes of the paper (sphere, cylinder, box) plus an ellipsoid.
enum class ObjectShape { kSphere, kCylinder, kBox, kEllipsoid };

/// Name of a shape ("sphere", "cylinder", "box", "ellipsoid").
const char* toString(ObjectShape s);

/// The object. Defaults are the paper's: sphere r = 2.5 cm; cylinder r = 1.4 cm,
/// h = 9 cm; box 6 x 4 x 21 cm; ellipsoid semi-axes 2.0 x 2.5 x 3.5 cm (ours).
struct ObjectOptions {
  ObjectShape shape = ObjectShape::kCylinder;
  double radius = -1;                              ///< Sphere/cylinder radius [m]; < 0: the shape's default.
  double height = 0.09;                            ///< Cylinder height [m] (axis along z of the object).
  Eigen::Vector3d box_size{0.06, 0.04, 0.21};      ///< Box edge lengths [m].
  Eigen::Vector3d semi_axes{0.020, 0.025, 0.035};  ///< Ellipsoid semi-axes [m].
  double mass = 0.05;                              ///< [kg].
  double mesh_edge = 0.002;                        ///< Largest mean face edge of meshed shapes (cylinder, box) [m].
  inhand::Pose<double> pose;                       ///< Initial pose in the palm frame.
  /// Effective radius of the shape's default (for sphere/cylinder).
  double effectiveRadius() const;
};

/// Compliant contact (Hunt-Crossley / elastic foundation) with Stribeck-like
/// smoothed friction.
struct ContactOptions {
  double stiffness = 1e6;             ///< Contact material stiffness [Pa] (Hertz / elastic foundation).
  double dissipation = 0.5;           ///< Hunt-Crossley dissipation [s/m].
  double static_friction = 1.0;       ///< mu_s.
  double dynamic_friction = 0.8;      ///< mu_d.
  double viscous_friction = 0.0;      ///< mu_v [s/m].
  double transition_velocity = 1e-3;  ///< Below this slip speed friction is smoothed [m/s].
  /// The transition velocity while the object is frozen (phase 0, the
  /// grasp's squeeze), Simbody only; 0: transition_velocity. The closing
  /// fingertips slide over the frozen object, and the friction that slide
  /// builds below the transition velocity is carried by the lock until the
  /// release lets it go at once; a higher value here stores less of it.
  double frozen_transition_velocity = 0;
  double mesh_layer = 0.002;  ///< Elastic-foundation layer thickness of meshed objects [m].
  /// Soft-finger torsional friction at the fingertips, as a fraction of a
  /// Hertz patch's: each fingertip contact resists the object's spin about
  /// its normal with a moment of up to soft_finger * (3 pi / 16) mu_d a f_n,
  /// a the Hertz radius of the fingertip against a plane at the normal force
  /// f_n (Simbody's Hertz modulus; the object's curvature is left out),
  /// smoothed over the spin rate w_t = transition_velocity / a: the moment
  /// is M w / sqrt(w^2 + w_t^2). 0: point contacts, no torsion (the default).
  /// Applied to the exact shapes (sphere, ellipsoid) only: the meshed ones'
  /// elastic foundation resists the spin by itself, about as much (see
  /// docs/simulation.md). The sensed contacts do not report the moment.
  double soft_finger = 0.0;
};

/// Joint position servos: a spring-damper per joint toward its target.
struct ServoOptions {
  double kp = 2.0;   ///< [N m / rad].
  double kd = 0.03;  ///< [N m s / rad].
  /// Joint limit stops (Force::MobilityLinearStop at the model's limits): a
  /// linear spring past the limit, Hunt-Crossley-like dissipation. 0: no stops
  /// (a servo can then be pushed past a limit, e.g. an idle finger by gravity).
  double stop_stiffness = 50.0;   ///< [N m / rad].
  double stop_dissipation = 1.0;  ///< [s / rad].
};

/// Simbody integrators the harness can use.
enum class IntegratorKind {
  kCPodesBdf,           ///< CPodesIntegrator(BDF, Newton), implicit, variable order (default).
  kRungeKuttaMerson,    ///< RungeKuttaMersonIntegrator, explicit, error controlled.
  kSemiExplicitEuler2,  ///< SemiExplicitEuler2Integrator, explicit, error controlled.
};

/// The physics engines of the harness.
enum class EngineKind {
  kSimbody,  ///< HandSimulation (simulation.hpp): the reference, the default.
  kMujoco,   ///< MujocoSimulation (mujoco_engine.hpp).
};

/// Name of an engine ("simbody", "mujoco").
const char* toString(EngineKind e);

/// Everything the harness needs.
struct SimOptions {
  EngineKind engine = EngineKind::kSimbody;  ///< Which engine makeEngine() builds.
  ObjectOptions object;
  ContactOptions contact;
  ServoOptions servo;
  bool gravity = true;                          ///< Gravity on/off.
  Eigen::Vector3d gravity_vector{0, 0, -9.81};  ///< In the palm frame [m/s^2] (fingers point +z).
  /// Integrator. The default, CPodes BDF with Newton iterations, is the one
  /// shared/reference/simbody_notes.md measured ~10x faster on these stiff
  /// contacts than the explicit ones, which are offered for comparison.
  IntegratorKind integrator = IntegratorKind::kCPodesBdf;
  double accuracy = 1e-2;   ///< Integrator accuracy (relative error tolerance).
  double max_step = 1e-3;   ///< Largest integrator step [s].
  bool with_object = true;  ///< Build the object (off: the hand alone).
  /// Collision of the object with the palm's front face (a half-space at
  /// y = palm_face_y, palm frame): a slipping object lands on the palm instead
  /// of passing through it. Fingertip spheres are the only other contact geometry.
  bool palm_collision = true;
  /// [m]: the Shadow's knuckles' radius in front of the joint axes;
  /// runExperiment() sets the hand's (GraspHand::palm_face_y).
  double palm_face_y = -0.011;
  /// Drive the model's couplings (Shadow J0 = J1 + J2) as one actuator each,
  /// with the rigid split model: a Simbody CoordinateCoupler keeps the coupled
  /// joints in their split ratio (J1 = J2), and the servo springs of a
  /// coupling's joints pull toward the split of the actuator's target, i.e. a
  /// spring kp * sum(split^2) on the actuated coordinate (kp / 2 for J0). Off:
  /// every joint has its own servo. See docs/simulation.md.
  bool coupled_joints = false;
  /// Show the run in Simbody's visualizer (the simbody-visualizer program, a
  /// window on $DISPLAY): the hand's links and fingertips, the palm face and
  /// the object, one frame per visualize_interval of simulated time, the
  /// simulation not slowed down. If the visualizer cannot start (no display,
  /// the program missing) the simulation runs without it and
  /// HandSimulation::visualizerStatus() says why.
  bool visualize = false;
  double visualize_interval = 1.0 / 30;  ///< [s] of simulated time.
  /// Watchdog on integrator work: HandSimulation::advanceTo() fails (and the
  /// simulation stops) when an interval needs more than this many integrator
  /// steps per simulated second (plus a floor of 2000 steps per call): a
  /// stiffness or mass the integrator cannot resolve otherwise makes it crawl
  /// at ever smaller steps. 0: no limit.
  double max_steps_per_second = 1e6;
  /// Watchdog on wall time: advanceTo() fails when one call takes longer than
  /// this [s of wall time]. 0: no limit.
  double max_wall_per_call = 30;
  /// The mujoco engine: its (Euler) time step [s], the time constant of its
  /// contacts (solref) [s] and the armature of every joint [kg m^2].
  double mujoco_timestep = 1e-3;
  double mujoco_contact_time = 0.004;  ///< See mujoco_timestep.
  double mujoco_armature = 1e-5;       ///< See mujoco_timestep.
  /// The mujoco engine's impratio: the stiffness of friction over that of
  /// the normal (MuJoCo's soft contacts let a loaded contact creep; more is
  /// firmer; lower values let heavy cylinders turn out of the grasp,
  /// docs/simulation.md).
  double mujoco_impratio = 30;
};

/// What the simulation knows about one fingertip's contact with the object.
struct ContactReading {
  bool in_contact = false;
  Eigen::Vector3d point = Eigen::Vector3d::Zero();             ///< Contact point, palm frame [m].
  Eigen::Vector3d point_local = Eigen::Vector3d::Zero();       ///< Same, in the distal link frame.
  Eigen::Vector3d normal = Eigen::Vector3d::Zero();            ///< Unit, fingertip into the object.
  double normal_force = 0;                                     ///< Force on the object along normal [N].
  Eigen::Vector3d tangential_force = Eigen::Vector3d::Zero();  ///< Rest of the force on the object [N].
  Eigen::Vector3d force = Eigen::Vector3d::Zero();             ///< Total force of the finger on the object [N].
};

/// Completes a reading whose point and force an engine has set: the point in
/// the distal link frame (pose @p distal), the normal from the fingertip
/// sphere's centre (@p tip_centre, distal frame) through the point, and the
/// force split into its normal and tangential parts.
void completeContactReading(ContactReading& reading, const inhand::Pose<double>& distal,
                            const Eigen::Vector3d& tip_centre);

/// @p in (q order) with its coupled joints put into the split ratio of
/// @p actuation when @p coupled (SimOptions::coupled_joints), else as it is.
/// False (and @p out untouched) for a vector of the wrong size.
bool splitRatio(const SimActuation& actuation, bool coupled, const Eigen::VectorXd& in, Eigen::VectorXd& out);

/// A simulated hand holding an object: the interface the experiment, the
/// grasp routine (runGrasp()), the sensors and the control loop use. Time
/// starts at 0; the object pose and the contacts are in the palm frame.
class Engine {
 public:
  using Model = SimModel;

  virtual ~Engine() = default;

  /// The engine's name, e.g. "simbody".
  virtual const char* name() const = 0;

  /// Sets the joint angles (and zero velocities) directly, and the servo
  /// targets to them (coupled joints: put into the split ratio first).
  virtual void setJointAngles(const Eigen::VectorXd& q) = 0;
  /// Sets the servo targets (q order) [rad]. With SimOptions::coupled_joints
  /// the targets of coupled joints are first put into the split ratio (their
  /// actuator's target is A q_target).
  virtual void setJointTargets(const Eigen::VectorXd& q_target) = 0;
  /// Sets the servo targets per actuator (inhand::Actuation order: 18 for the
  /// hand without wrist) [rad]; each joint's servo gets its split.
  virtual void setActuatorTargets(const Eigen::VectorXd& a_target) = 0;
  /// A constant external force [N] and torque [N m] on the object (palm frame,
  /// at its origin) until changed; zero to remove it.
  virtual void setObjectExternalForce(const Eigen::Vector3d& force,
                                      const Eigen::Vector3d& torque = Eigen::Vector3d::Zero()) = 0;
  /// Whether the couplings are driven as actuators (SimOptions::coupled_joints).
  virtual bool coupled() const = 0;
  /// The model's joint-to-actuator map.
  virtual const SimActuation& actuation() const = 0;
  /// Freezes the object at its current pose (it does not move under contact forces).
  virtual void freezeObject() = 0;
  /// Releases a frozen object.
  virtual void unfreezeObject() = 0;
  /// Whether the object is frozen.
  virtual bool objectFrozen() const = 0;
  /// Integrates to absolute time @p t [s]. Never throws: when the engine fails
  /// or a watchdog of SimOptions ends the call, it returns false, error() says
  /// why, and every later call returns false at once (the state stays where
  /// it stopped).
  [[nodiscard]] virtual bool advanceTo(double t) = 0;
  /// Why the simulation stopped (empty while it runs).
  virtual const std::string& error() const = 0;
  /// Integrator steps taken so far.
  virtual long integratorSteps() const = 0;
  /// Current time [s].
  virtual double time() const = 0;

  /// Joint angles [rad] and velocities [rad/s], q order.
  virtual Eigen::VectorXd jointAngles() const = 0;
  virtual Eigen::VectorXd jointVelocities() const = 0;  ///< See jointAngles().
  /// Object pose in the palm frame, and its twist (linear velocity of its origin, angular velocity).
  virtual inhand::Pose<double> objectPose() const = 0;
  virtual Eigen::Matrix<double, 6, 1> objectTwist() const = 0;  ///< See objectPose().
  /// Per-finger contact readings (true values, no noise).
  virtual std::vector<ContactReading> contacts() const = 0;
  /// Summed force of all fingertips on the object [N], palm frame (the sum of contacts()).
  Eigen::Vector3d totalContactForce() const;

  /// What happened to the visualizer: empty when it was not asked for,
  /// "visualizer: running" or why it is not shown.
  virtual const std::string& visualizerStatus() const = 0;
  /// Frames sent to the visualizer so far.
  virtual long visualizerFrames() const = 0;

  /// Number of fingers of the simulated hand.
  virtual int numFingers() const = 0;
  /// Number of joints of finger @p finger.
  virtual int numJoints(int finger) const = 0;
  /// Pose of the child link of joint @p joint of finger @p finger (palm frame).
  virtual inhand::Pose<double> linkPose(int finger, int joint) const = 0;
};

/// The engine @p options.engine names, for @p model (the engine keeps a copy).
/// Check its error() before running: an engine that could not build its
/// model says why there.
std::unique_ptr<Engine> makeEngine(const Engine::Model& model, const SimOptions& options);
/// makeEngine() for a model of compile-time sizes.
template <int Fingers, int MaxJoints>
std::unique_ptr<Engine> makeEngine(const inhand::HandModel<double, Fingers, MaxJoints>& model,
                                   const SimOptions& options) {
  return makeEngine(simModel(model), options);
}

}  // namespace inhand_sim
