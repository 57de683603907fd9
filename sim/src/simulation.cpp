// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <stdexcept>

#include <Simbody.h>

namespace inhand_sim {

using namespace SimTK;

const char* toString(ObjectShape s) {
  switch (s) {
    case ObjectShape::kSphere:
      return "sphere";
    case ObjectShape::kCylinder:
      return "cylinder";
    case ObjectShape::kBox:
      return "box";
    case ObjectShape::kEllipsoid:
      return "ellipsoid";
  }
  return "unknown";
}

double ObjectOptions::effectiveRadius() const {
  if (radius > 0) return radius;
  return shape == ObjectShape::kSphere ? 0.025 : 0.014;
}

namespace {

Vec3 toVec3(const Eigen::Vector3d& v) { return Vec3(v.x(), v.y(), v.z()); }
Eigen::Vector3d toEigen(const Vec3& v) { return Eigen::Vector3d(v[0], v[1], v[2]); }
Rotation toRotation(const Eigen::Matrix3d& r) {
  Mat33 m;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) m(i, j) = r(i, j);
  return Rotation(m, true);
}
Transform toTransform(const inhand::Pose<double>& p) {
  return Transform(toRotation(p.rotation), toVec3(p.translation));
}
inhand::Pose<double> toPose(const Transform& x) {
  inhand::Pose<double> p;
  const Mat33& m = x.R().asMat33();
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) p.rotation(i, j) = m(i, j);
  p.translation = toEigen(x.p());
  return p;
}

/// Mean edge length of a mesh's faces [m].
double meanEdge(const PolygonalMesh& mesh) {
  double sum = 0;
  int count = 0;
  for (int f = 0; f < mesh.getNumFaces(); ++f) {
    const int n = mesh.getNumVerticesForFace(f);
    for (int k = 0; k < n; ++k) {
      sum += (mesh.getVertexPosition(mesh.getFaceVertex(f, k)) -
              mesh.getVertexPosition(mesh.getFaceVertex(f, (k + 1) % n)))
                 .norm();
      ++count;
    }
  }
  return count ? sum / count : 0.0;
}

/// The coarsest mesh from @p make(resolution) whose mean edge is <= @p edge.
template <typename Make>
PolygonalMesh meshWithEdge(const Make& make, double edge) {
  PolygonalMesh mesh;
  for (int res = 0; res < 400; ++res) {
    mesh = make(res);
    if (meanEdge(mesh) <= edge) break;
  }
  return mesh;
}

/// The triangle mesh of a meshed object (cylinder along z, box): the
/// coarsest resolution whose mean edge is <= object.mesh_edge. Empty for the
/// exact shapes (sphere, ellipsoid).
PolygonalMesh objectMesh(const ObjectOptions& object) {
  switch (object.shape) {
    case ObjectShape::kCylinder:
      return meshWithEdge(
          [&](int res) {
            return PolygonalMesh::createCylinderMesh(ZAxis, object.effectiveRadius(), object.height / 2, res);
          },
          object.mesh_edge);
    case ObjectShape::kBox:
      return meshWithEdge([&](int res) { return PolygonalMesh::createBrickMesh(toVec3(object.box_size / 2), res); },
                          object.mesh_edge);
    default:
      return PolygonalMesh();
  }
}

}  // namespace

double meshMeanEdge(const ObjectOptions& object) { return meanEdge(objectMesh(object)); }

struct HandSimulation::Impl {
  const Model model;  // a copy: the caller need not keep it
  SimOptions config;
  MultibodySystem system;
  SimbodyMatterSubsystem matter{system};
  GeneralForceSubsystem forces{system};
  ContactTrackerSubsystem tracker{system};
  CompliantContactSubsystem contact{system, tracker};
  std::vector<MobilizedBody> joint_body;            // q order
  std::vector<Force::MobilityLinearSpring> spring;  // q order
  std::vector<std::vector<int>> finger_joint;       // finger -> q indices
  std::vector<ContactSurfaceIndex> tip_surface;     // finger -> fingertip surface
  SimActuation actuation;
  Force::DiscreteForces external{forces, matter};  // faults: impulses, added weight
  MobilizedBody::Free object;
  bool has_object = false;
  bool frozen = false;
  State state;
  std::unique_ptr<Integrator> integrator;
  // SimOptions::visualize.
  std::unique_ptr<Visualizer> viz;
  std::string viz_status;
  std::string error;  // why the simulation stopped (advanceTo())
  double next_frame = 0;
  long frames = 0;

  /// ContactOptions::soft_finger as a force element: calls applyTorsion().
  struct Torsion : Force::Custom::Implementation {
    const Impl* impl;
    explicit Torsion(const Impl* i) : impl(i) {}
    void calcForce(const State& s, Vector_<SpatialVec>& body_forces, Vector_<Vec3>&, Vector&) const override {
      impl->applyTorsion(s, body_forces);
    }
    Real calcPotentialEnergy(const State&) const override { return 0; }
  };

  Impl(const Model& m, const SimOptions& c) : model(m), config(c), actuation(m) {
    if (m.numMountJoints() != 0) throw std::invalid_argument("HandSimulation: build the hand without the wrist mount");
    contact.setTransitionVelocity(c.contact.transition_velocity);
    if (c.gravity) Force::UniformGravity(forces, matter, toVec3(c.gravity_vector));
    const ContactMaterial material(c.contact.stiffness, c.contact.dissipation, c.contact.static_friction,
                                   c.contact.dynamic_friction, c.contact.viscous_friction);
    const ContactCliqueId hand_clique = ContactSurface::createNewContactClique();

    // The hand: one Pin per joint. inhand: child = parent * origin * Rot(axis, q).
    // Simbody Pin turns about the common z of F and M: X_PF = origin * R_a,
    // X_BM = R_a with R_a's z along the axis, so X_PB = origin * Rot(axis, q).
    finger_joint.resize(std::size_t(m.numFingers()));
    for (int f = 0; f < m.numFingers(); ++f) {
      const auto& chain = m.fingers[std::size_t(f)];
      MobilizedBody parent = matter.Ground();
      for (int j = 0; j < chain.numJoints(); ++j) {
        const auto& jt = chain.joints[std::size_t(j)];
        const double mass = jt.link_mass > 0 ? jt.link_mass : 0.005;
        Body::Rigid body(MassProperties(mass, Vec3(0), UnitInertia::sphere(0.01)));
        if (c.visualize) {  // the link up to the next joint, or to the fingertip's centre
          const bool distal = j + 1 == chain.numJoints();
          const Eigen::Vector3d end =
              distal ? chain.fingertip.center : chain.joints[std::size_t(j) + 1].origin.translation;
          addLinkDecoration(body, end);
          if (distal)
            body.addDecoration(Transform(toVec3(chain.fingertip.center)),
                               DecorativeSphere(chain.fingertip.radius).setColor(Vec3(0.85, 0.75, 0.6)));
        }
        if (j + 1 == chain.numJoints()) {
          body.addContactSurface(
              Transform(toVec3(chain.fingertip.center)),
              ContactSurface(ContactGeometry::Sphere(chain.fingertip.radius), material).joinClique(hand_clique));
        }
        const Rotation r_a(UnitVec3(toVec3(jt.axis)), ZAxis);
        const Transform x_pf = toTransform(jt.origin) * Transform(r_a);
        MobilizedBody::Pin pin(parent, x_pf, body, Transform(r_a));
        pin.setDefaultQ(0);
        finger_joint[std::size_t(f)].push_back(int(joint_body.size()));
        joint_body.push_back(pin);
        spring.emplace_back(forces, pin, MobilizerQIndex(0), c.servo.kp, 0.0);
        Force::MobilityLinearDamper(forces, pin, MobilizerUIndex(0), c.servo.kd);
        if (c.servo.stop_stiffness > 0)  // the joint's mechanical limits
          Force::MobilityLinearStop(forces, pin, MobilizerQIndex(0), c.servo.stop_stiffness, c.servo.stop_dissipation,
                                    jt.lower, jt.upper);
        parent = pin;
      }
    }
    if (c.coupled_joints) {
      // Rigid split: consecutive joints k, l of a coupling keep s_l q_k - s_k q_l = 0.
      for (const auto& k : m.couplings) {
        for (std::size_t i = 0; i + 1 < k.joints.size(); ++i) {
          const int a = k.joints[i], b = k.joints[i + 1];
          Vector coefficients(3);
          coefficients[0] = actuation.split(b);
          coefficients[1] = -actuation.split(a);
          coefficients[2] = 0;
          const std::vector<MobilizedBodyIndex> bodies{joint_body[std::size_t(a)].getMobilizedBodyIndex(),
                                                       joint_body[std::size_t(b)].getMobilizedBodyIndex()};
          const std::vector<MobilizerQIndex> coords{MobilizerQIndex(0), MobilizerQIndex(0)};
          Constraint::CoordinateCoupler(matter, new Function::Linear(coefficients), bodies, coords);
        }
      }
    }
    if (c.palm_collision) {
      // The palm's front face as a half-space (ContactGeometry::HalfSpace fills
      // x > 0 of its frame): the frame's x points to palm +y, its origin on the
      // face. In the hand's clique, so only the object collides with it.
      const Transform x_face(Rotation(UnitVec3(0, 1, 0), XAxis, UnitVec3(0, 0, 1), ZAxis), Vec3(0, c.palm_face_y, 0));
      matter.Ground().updBody().addContactSurface(
          x_face, ContactSurface(ContactGeometry::HalfSpace(), material).joinClique(hand_clique));
    }
    if (c.with_object) addObject(material);
    // The meshed objects' elastic foundation spreads each contact over a
    // patch of faces whose friction already resists the spin (about as much
    // as a Hertz patch: docs/simulation.md); the exact shapes' Hertz point
    // contacts do not, and get the soft finger.
    const bool point_contacts = c.object.shape == ObjectShape::kSphere || c.object.shape == ObjectShape::kEllipsoid;
    if (c.with_object && point_contacts && c.contact.soft_finger > 0) Force::Custom(forces, new Torsion(this));
    if (c.visualize) startVisualizer();
    state = system.realizeTopology();
    system.realizeModel(state);
    // Fingertip surfaces, for telling contacts apart.
    for (int f = 0; f < m.numFingers(); ++f)
      tip_surface.push_back(tracker.getContactSurfaceIndex(distal(std::size_t(f)).getMobilizedBodyIndex(), 0));
    system.realize(state, Stage::Position);
    resetIntegrator();
  }

  void addObject(const ContactMaterial& material) {
    const ObjectOptions& o = config.object;
    Body::Rigid body;
    const double m = o.mass;
    const double r = o.effectiveRadius();
    switch (o.shape) {
      case ObjectShape::kSphere:
        body = Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::sphere(r)));
        body.addContactSurface(Transform(), ContactSurface(ContactGeometry::Sphere(r), material));
        break;
      case ObjectShape::kEllipsoid: {
        const Vec3 a = toVec3(o.semi_axes);
        body = Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::ellipsoid(a)));
        body.addContactSurface(Transform(), ContactSurface(ContactGeometry::Ellipsoid(a), material));
        break;
      }
      case ObjectShape::kCylinder: {
        const double half = o.height / 2;
        body = Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::cylinderAlongZ(r, half)));
        const PolygonalMesh mesh = objectMesh(o);
        body.addContactSurface(
            Transform(), ContactSurface(ContactGeometry::TriangleMesh(mesh), material, config.contact.mesh_layer));
        break;
      }
      case ObjectShape::kBox: {
        const Vec3 h = toVec3(o.box_size / 2);
        body = Body::Rigid(MassProperties(m, Vec3(0), UnitInertia::brick(h)));
        const PolygonalMesh mesh = objectMesh(o);
        body.addContactSurface(
            Transform(), ContactSurface(ContactGeometry::TriangleMesh(mesh), material, config.contact.mesh_layer));
        break;
      }
    }
    if (config.visualize) {
      const ContactGeometry& g = body.getContactSurface(0).getShape();
      body.addDecoration(Transform(), g.createDecorativeGeometry().setColor(Vec3(0.9, 0.45, 0.1)).setOpacity(0.8));
    }
    object = MobilizedBody::Free(matter.Ground(), Transform(), body, Transform());
    object.setDefaultTransform(toTransform(o.pose));
    has_object = true;
  }

  /// The distal link of finger @p f, which carries its fingertip.
  const MobilizedBody& distal(std::size_t f) const { return joint_body[std::size_t(finger_joint[f].back())]; }

  /// Calls visit(f, point, on_object) for each contact force between
  /// fingertip f and the object: its point and the force on the object
  /// (Ground). The hand's surfaces share a clique, so a fingertip's only
  /// partner is the object. @p s is realized to Velocity at least.
  template <typename Visit>
  void forEachTipContact(const State& s, Visit&& visit) const {
    const ContactSnapshot& snapshot = tracker.getActiveContacts(s);
    const int n = contact.getNumContactForces(s);
    for (int i = 0; i < n; ++i) {
      const ContactForce& cf = contact.getContactForce(s, i);
      const Contact& c = snapshot.getContactById(cf.getContactId());
      for (std::size_t f = 0; f < tip_surface.size(); ++f) {
        const ContactSurfaceIndex tip = tip_surface[f];
        if (c.getSurface1() != tip && c.getSurface2() != tip) continue;
        // Force on surface 2; the object's share is that or its opposite.
        const Vec3 f2 = cf.getForceOnSurface2()[1];
        visit(f, cf.getContactPoint(), c.getSurface2() == tip ? Vec3(-f2) : f2);
      }
    }
  }

  /// The soft-finger moments (ContactOptions::soft_finger) of the fingertip
  /// contacts on the object and, opposite, on the distal links. The state is
  /// realized to Velocity (the contact forces are evaluated on demand).
  void applyTorsion(const State& s, Vector_<SpatialVec>& body_forces) const {
    const ContactOptions& p = config.contact;
    if (!has_object || tip_surface.empty()) return;
    // Simbody's Hertz law for two surfaces of stiffness E: it combines
    // E^(2/3) in series, so the effective modulus is E / 2^(3/2).
    const double k = p.stiffness / (2 * std::sqrt(2.0));
    const double mu = p.dynamic_friction;
    const Vec3 w_object = object.getBodyAngularVelocity(s);
    forEachTipContact(s, [&](std::size_t f, const Vec3& point, const Vec3& on_object) {
      const auto& chain = model.fingers[f];
      const MobilizedBody& link = distal(f);
      const Vec3 d = point - link.getBodyTransform(s) * toVec3(chain.fingertip.center);
      const double length = d.norm();
      if (!(length > 1e-9)) return;
      const Vec3 normal = d / length;
      const double fn = dot(on_object, normal);
      if (!(fn > 0)) return;
      const double a = std::cbrt(3 * fn * chain.fingertip.radius / (4 * k));
      const double limit = p.soft_finger * (3 * Pi / 16) * mu * a * fn;
      const double w = dot(w_object - link.getBodyAngularVelocity(s), normal);
      const double w_t = contact.getTransitionVelocity() / a;
      const double moment = -limit * w / std::sqrt(w * w + w_t * w_t);
      object.applyBodyTorque(s, moment * normal, body_forces);
      link.applyBodyTorque(s, -moment * normal, body_forces);
    });
  }

  /// A grey rod from the body's origin to @p end (body frame).
  static void addLinkDecoration(Body::Rigid& body, const Eigen::Vector3d& end) {
    const double length = end.norm();
    if (!(length > 1e-6)) return;
    const Vec3 d = toVec3(end);
    body.addDecoration(Transform(Rotation(UnitVec3(d), YAxis), d / 2),
                       DecorativeCylinder(0.006, length / 2).setColor(Vec3(0.55, 0.55, 0.6)));
  }

  /// Ground decorations (the palm), then Simbody's visualizer process. It
  /// needs a display; without one, or if it fails to start, the run goes on
  /// without it and viz_status says why.
  void startVisualizer() {
    // The palm: a slab behind its front face, spanning the fingers' bases.
    Eigen::Vector3d lo = Eigen::Vector3d::Constant(1e9), hi = -lo;
    for (const auto& chain : model.fingers) {
      const Eigen::Vector3d b = chain.joints[0].origin.translation;
      lo = lo.cwiseMin(b);
      hi = hi.cwiseMax(b);
    }
    const double t = 0.01;  // half thickness
    const Vec3 half((hi.x() - lo.x()) / 2 + 0.012, t, (hi.z() - lo.z()) / 2 + 0.012);
    const Vec3 centre((hi.x() + lo.x()) / 2, config.palm_face_y + t, (hi.z() + lo.z()) / 2);
    matter.Ground().updBody().addDecoration(Transform(centre),
                                            DecorativeBrick(half).setColor(Vec3(0.5, 0.5, 0.55)).setOpacity(0.6));
    const char* display = std::getenv("DISPLAY");
    if (display == nullptr || *display == '\0') {
      viz_status = "visualizer: not shown (no display: DISPLAY is not set)";
      return;
    }
    try {
      std::signal(SIGPIPE, SIG_IGN);         // a closed window must not end the run
      matter.setShowDefaultGeometry(false);  // no body-frame axes and mobilizer lines
      viz = std::make_unique<Visualizer>(system);
      viz->setMode(Visualizer::Sampling);  // drop frames rather than slow the simulation down
      viz->setDesiredFrameRate(1.0 / config.visualize_interval);
      viz->setBackgroundType(Visualizer::SolidColor);
      viz->setBackgroundColor(White);
      viz->setShowSimTime(true);
      viz->setSystemUpDirection(ZAxis);
      viz_status = "visualizer: running";
    } catch (const std::exception& e) {
      viz.reset();
      viz_status = std::string("visualizer: not shown (") + e.what() + ")";
    }
  }

  /// Sends a frame when one is due.
  void report() {
    if (!viz || state.getTime() + 1e-12 < next_frame) return;
    try {
      viz->report(state);
      if (frames == 0) {  // the camera, once the window shows the scene: all of it, then closer
        viz->zoomCameraToShowAllGeometry();
        viz->setCameraFieldOfView(0.15);
      }
      ++frames;
    } catch (const std::exception& e) {
      viz_status = std::string("visualizer: stopped (") + e.what() + ")";
      (void)viz.release();  // its pipe is gone: do not let its destructor write to it
    }
    next_frame = state.getTime() + config.visualize_interval;
  }

  void resetIntegrator() {
    switch (config.integrator) {
      case IntegratorKind::kCPodesBdf:
        integrator = std::make_unique<CPodesIntegrator>(system, CPodes::BDF, CPodes::Newton);
        break;
      case IntegratorKind::kRungeKuttaMerson:
        integrator = std::make_unique<RungeKuttaMersonIntegrator>(system);
        break;
      case IntegratorKind::kSemiExplicitEuler2:
        integrator = std::make_unique<SemiExplicitEuler2Integrator>(system);
        break;
    }
    integrator->setAccuracy(config.accuracy);
    integrator->setAllowInterpolation(false);
    integrator->setMaximumStepSize(config.max_step);
    // The coupling constraints: held to 1e-6 rad (the default ties this to the
    // accuracy, 1e-2, which would let J1 and J2 drift apart visibly).
    if (config.coupled_joints) integrator->setConstraintTolerance(1e-6);
    integrator->initialize(state);
  }
  /// The integrator's own state, to be modified; call changed() after.
  State& editState() { return integrator->updAdvancedState(); }
  /// Tells the integrator that the state was edited: it re-realizes and
  /// restarts its step-size history from the current state (CPodes keeps its
  /// memory otherwise). Only Instance-stage and later quantities change here
  /// (servo zeros, locks, q and u), so no topology/model work is repeated.
  void changed() {
    system.realize(integrator->updAdvancedState(), Stage::Velocity);
    integrator->reinitialize(Stage::Instance, false);
    state = integrator->getState();
  }
  const State& current() const { return integrator->getState(); }
};

HandSimulation::HandSimulation(const Model& model, const SimOptions& config)
    : impl_(std::make_unique<Impl>(model, config)) {}
HandSimulation::~HandSimulation() = default;

namespace {
/// @p q with its coupled joints in the split ratio (when @p coupled); throws for a vector of the wrong size.
Eigen::VectorXd splitRatio(const SimActuation& act, bool coupled, const Eigen::VectorXd& q) {
  Eigen::VectorXd out;
  if (!inhand_sim::splitRatio(act, coupled, q, out))
    throw std::invalid_argument("HandSimulation: joint vector of the wrong size");
  return out;
}
}  // namespace

void HandSimulation::setObjectExternalForce(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  if (!impl_->has_object) return;
  State& s = impl_->editState();
  impl_->external.clearAllBodyForces(s);
  impl_->external.setOneBodyForce(s, impl_->object, SpatialVec(toVec3(torque), toVec3(force)));
  // A Dynamics-stage change, as the servo targets: the integrator carries on.
}

bool HandSimulation::coupled() const { return impl_->config.coupled_joints; }
const SimActuation& HandSimulation::actuation() const { return impl_->actuation; }

void HandSimulation::setActuatorTargets(const Eigen::VectorXd& a_target) {
  SimActuation::JointVector q;
  if (!impl_->actuation.split(a_target, q))
    throw std::invalid_argument("HandSimulation::setActuatorTargets: expected " +
                                std::to_string(impl_->actuation.numActuators()) + " actuator targets");
  State& s = impl_->editState();
  for (std::size_t i = 0; i < impl_->spring.size(); ++i) impl_->spring[i].setQZero(s, q[Eigen::Index(i)]);
}

void HandSimulation::setJointAngles(const Eigen::VectorXd& q_in) {
  const Eigen::VectorXd q = splitRatio(impl_->actuation, impl_->config.coupled_joints, q_in);
  State& s = impl_->editState();
  for (std::size_t i = 0; i < impl_->joint_body.size(); ++i) {
    impl_->joint_body[i].setOneQ(s, 0, q[Eigen::Index(i)]);
    impl_->joint_body[i].setOneU(s, 0, 0.0);
    impl_->spring[i].setQZero(s, q[Eigen::Index(i)]);
  }
  impl_->changed();
}

void HandSimulation::setJointTargets(const Eigen::VectorXd& q_in) {
  const Eigen::VectorXd q_target = splitRatio(impl_->actuation, impl_->config.coupled_joints, q_in);
  State& s = impl_->editState();
  for (std::size_t i = 0; i < impl_->spring.size(); ++i) impl_->spring[i].setQZero(s, q_target[Eigen::Index(i)]);
  // A Dynamics-stage change (the spring zeros): CPodes carries on from its
  // step history and its error control absorbs the step in the servo torques.
  // Restarting it every cycle (changed()) cost ~8x in run time for the same
  // trajectory.
}

void HandSimulation::freezeObject() {
  if (!impl_->has_object) return;
  State& s = impl_->editState();
  impl_->object.lock(s, Motion::Position);
  impl_->frozen = true;
  if (impl_->config.contact.frozen_transition_velocity > 0)
    impl_->contact.setTransitionVelocity(impl_->config.contact.frozen_transition_velocity);
  impl_->changed();
}

void HandSimulation::unfreezeObject() {
  if (!impl_->has_object) return;
  State& s = impl_->editState();
  impl_->object.unlock(s);
  impl_->frozen = false;
  impl_->contact.setTransitionVelocity(impl_->config.contact.transition_velocity);
  impl_->changed();
}

bool HandSimulation::objectFrozen() const { return impl_->frozen; }

bool HandSimulation::advanceTo(double t) {
  if (!impl_->error.empty()) return false;
  Integrator& integ = *impl_->integrator;
  const double t0 = integ.getTime();
  const long steps0 = integ.getNumStepsTaken();
  const SimOptions& o = impl_->config;
  const double budget = o.max_steps_per_second > 0 ? 2000 + o.max_steps_per_second * std::max(0.0, t - t0) : 0;
  const auto wall0 = std::chrono::steady_clock::now();
  char why[256];
  try {
    // stepTo() also returns at the start of a continuous interval (right after
    // initialize), at events and after a bounded amount of work: step until the
    // time is reached.
    while (integ.getTime() < t) {
      const Integrator::SuccessfulStepStatus s = integ.stepTo(t);
      if (s == Integrator::EndOfSimulation) {
        std::snprintf(why, sizeof why, "the integrator ended the simulation at t = %.6f s (%s)", integ.getTime(),
                      Integrator::getTerminationReasonString(integ.getTerminationReason()).c_str());
        impl_->error = why;
        break;
      }
      const long steps = integ.getNumStepsTaken() - steps0;
      if (budget > 0 && double(steps) > budget) {
        std::snprintf(why, sizeof why,
                      "watchdog: %ld integrator steps for %.3g s of simulated time at t = %.6f s (limit %.3g steps/s): "
                      "the integrator cannot resolve this system",
                      steps, t - t0, integ.getTime(), o.max_steps_per_second);
        impl_->error = why;
        break;
      }
      const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
      if (o.max_wall_per_call > 0 && wall > o.max_wall_per_call) {
        std::snprintf(why, sizeof why,
                      "watchdog: %.1f s of wall time for %.3g s of simulated time at t = %.6f s (limit %.3g s)", wall,
                      t - t0, integ.getTime(), o.max_wall_per_call);
        impl_->error = why;
        break;
      }
    }
  } catch (const std::exception& e) {
    impl_->error = std::string("simulator error at t = ") + std::to_string(integ.getTime()) + " s: " + e.what();
  }
  impl_->state = integ.getState();
  impl_->report();
  return impl_->error.empty();
}

const std::string& HandSimulation::error() const { return impl_->error; }
long HandSimulation::integratorSteps() const { return impl_->integrator->getNumStepsTaken(); }

const std::string& HandSimulation::visualizerStatus() const { return impl_->viz_status; }
long HandSimulation::visualizerFrames() const { return impl_->frames; }

double HandSimulation::time() const { return impl_->current().getTime(); }

Eigen::VectorXd HandSimulation::jointAngles() const {
  Eigen::VectorXd q(Eigen::Index(impl_->joint_body.size()));
  for (std::size_t i = 0; i < impl_->joint_body.size(); ++i)
    q[Eigen::Index(i)] = impl_->joint_body[i].getOneQ(impl_->current(), 0);
  return q;
}

Eigen::VectorXd HandSimulation::jointVelocities() const {
  Eigen::VectorXd u(Eigen::Index(impl_->joint_body.size()));
  for (std::size_t i = 0; i < impl_->joint_body.size(); ++i)
    u[Eigen::Index(i)] = impl_->joint_body[i].getOneU(impl_->current(), 0);
  return u;
}

inhand::Pose<double> HandSimulation::objectPose() const {
  if (!impl_->has_object) return {};
  return toPose(impl_->object.getBodyTransform(impl_->current()));
}

Eigen::Matrix<double, 6, 1> HandSimulation::objectTwist() const {
  Eigen::Matrix<double, 6, 1> t = Eigen::Matrix<double, 6, 1>::Zero();
  if (!impl_->has_object) return t;
  const State& s = impl_->current();
  impl_->system.realize(s, Stage::Velocity);
  t.head<3>() = toEigen(impl_->object.getBodyOriginVelocity(s));
  t.tail<3>() = toEigen(impl_->object.getBodyAngularVelocity(s));
  return t;
}

std::vector<ContactReading> HandSimulation::contacts() const {
  std::vector<ContactReading> out(std::size_t(impl_->model.numFingers()));
  if (!impl_->has_object) return out;
  const State& s = impl_->current();
  impl_->system.realize(s, Stage::Dynamics);
  impl_->forEachTipContact(s, [&](std::size_t f, const Vec3& point, const Vec3& on_object) {
    ContactReading& r = out[f];
    r.in_contact = true;
    r.force += toEigen(on_object);
    r.point = toEigen(point);  // one contact per fingertip-object pair
  });
  for (std::size_t f = 0; f < out.size(); ++f)
    if (out[f].in_contact)
      completeContactReading(out[f], toPose(impl_->distal(f).getBodyTransform(s)),
                             impl_->model.fingers[f].fingertip.center);
  return out;
}

int HandSimulation::numFingers() const { return int(impl_->finger_joint.size()); }
int HandSimulation::numJoints(int finger) const { return int(impl_->finger_joint[std::size_t(finger)].size()); }

inhand::Pose<double> HandSimulation::linkPose(int finger, int joint) const {
  const MobilizedBody& b = impl_->joint_body[std::size_t(impl_->finger_joint[std::size_t(finger)][std::size_t(joint)])];
  return toPose(b.getBodyTransform(impl_->current()));
}

Eigen::MatrixXd HandSimulation::stationJacobian(int finger, const Eigen::Vector3d& point_local) const {
  const State& s = impl_->current();
  impl_->system.realize(s, Stage::Position);
  const MobilizedBody& distal = impl_->distal(std::size_t(finger));
  Matrix js;
  impl_->matter.calcStationJacobian(s, distal.getMobilizedBodyIndex(), toVec3(point_local), js);
  Eigen::MatrixXd out(3, Eigen::Index(impl_->joint_body.size()));
  for (std::size_t i = 0; i < impl_->joint_body.size(); ++i) {
    const int u = impl_->joint_body[i].getFirstUIndex(s);
    for (int r = 0; r < 3; ++r) out(r, Eigen::Index(i)) = js(r, u);
  }
  return out;
}

}  // namespace inhand_sim
