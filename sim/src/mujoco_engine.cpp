// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/mujoco_engine.hpp"

#include <mujoco/mujoco.h>
#include <unistd.h>

#include <Eigen/Geometry>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <mutex>
#include <sstream>

namespace inhand_sim {

namespace {

/// MuJoCo's last warning in this thread. Its default handler prints to stdout
/// and appends to MUJOCO_LOG.TXT in the working directory; this one (set for
/// the whole process, so for every MuJoCo user in it) only records it, and
/// advanceTo() turns a warning into the engine's error.
thread_local std::string last_warning;

void recordWarning(const char* message) { last_warning = message ? message : ""; }

/// The name of MuJoCo's warning @p w.
const char* warningName(int w) {
  switch (w) {
    case mjWARN_INERTIA:
      return "singular inertia";
    case mjWARN_CONTACTFULL:
      return "contact buffer full";
    case mjWARN_CNSTRFULL:
      return "constraint buffer full";
    case mjWARN_VGEOMFULL:
      return "visual geom buffer full";
    case mjWARN_BADQPOS:
      return "bad qpos";
    case mjWARN_BADQVEL:
      return "bad qvel";
    case mjWARN_BADQACC:
      return "bad qacc: unstable";
    case mjWARN_BADCTRL:
      return "bad ctrl";
    default:
      return "warning";
  }
}

void quietWarnings() {
  static std::once_flag once;
  std::call_once(once, [] { mju_user_warning = recordWarning; });
}

std::string vec(const Eigen::Vector3d& v) {
  std::ostringstream s;
  s.precision(17);
  s << v.x() << " " << v.y() << " " << v.z();
  return s.str();
}

std::string quat(const Eigen::Matrix3d& r) {
  const Eigen::Quaterniond q(r);
  std::ostringstream s;
  s.precision(17);
  s << q.w() << " " << q.x() << " " << q.y() << " " << q.z();
  return s.str();
}

std::string num(double x) {
  std::ostringstream s;
  s.precision(17);
  s << x;
  return s.str();
}

/// Geom attributes of the object's shape.
std::string objectGeom(const ObjectOptions& o) {
  switch (o.shape) {
    case ObjectShape::kSphere:
      return "type=\"sphere\" size=\"" + num(o.effectiveRadius()) + "\"";
    case ObjectShape::kCylinder:
      return "type=\"cylinder\" size=\"" + num(o.effectiveRadius()) + " " + num(o.height / 2) + "\"";
    case ObjectShape::kBox:
      return "type=\"box\" size=\"" + vec(o.box_size / 2) + "\"";
    case ObjectShape::kEllipsoid:
      return "type=\"ellipsoid\" size=\"" + vec(o.semi_axes) + "\"";
  }
  return "";
}

}  // namespace

std::string mujocoXml(const Engine::Model& model, const SimOptions& c) {
  std::ostringstream x;
  const double mu = c.contact.static_friction;
  // Torsional friction [m]: a moment of up to (3 pi / 16) mu_d a f_n about the
  // normal, a = 2.6 mm the Hertz radius of a fingertip against a plane at 1 N
  // (docs/simulation.md). The Simbody rig's meshed objects (cylinder, box)
  // resist the spin so through their elastic foundation; its exact shapes
  // (sphere, ellipsoid) only with the soft finger, soft_finger times that.
  const bool meshed = c.object.shape == ObjectShape::kCylinder || c.object.shape == ObjectShape::kBox;
  const double spin = (3 * M_PI / 16) * c.contact.dynamic_friction * 2.6e-3 * (meshed ? 1.0 : c.contact.soft_finger);
  const bool torsion = spin > 0;
  x << "<mujoco model=\"inhand_" << model.name << "\">\n"
    << "  <compiler angle=\"radian\" autolimits=\"true\"/>\n"
    << "  <option timestep=\"" << num(c.mujoco_timestep) << "\" gravity=\""
    << vec(c.gravity ? c.gravity_vector : Eigen::Vector3d::Zero()) << "\" cone=\"elliptic\" impratio=\""
    << num(c.mujoco_impratio) << "\" integrator=\"Euler\"/>\n"
    << "  <default>\n"
    << "    <geom contype=\"0\" conaffinity=\"0\" solref=\"" << num(c.mujoco_contact_time) << " 1\"/>\n"
    << "    <joint damping=\"" << num(c.servo.kd) << "\" armature=\"" << num(c.mujoco_armature) << "\"/>\n"
    << "  </default>\n"
    << "  <worldbody>\n";
  if (c.palm_collision)  // the palm's front face: the palm fills y > palm_face_y, the plane's normal (its z) is -y
    x << "    <geom name=\"palm\" type=\"plane\" size=\"0 0 1\" pos=\"0 " << num(c.palm_face_y)
      << " 0\" zaxis=\"0 -1 0\" contype=\"1\" conaffinity=\"2\" condim=\"" << (torsion ? 4 : 3) << "\" friction=\""
      << num(mu) << " " << num(spin) << " 0\"/>\n";
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& chain = model.fingers[std::size_t(f)];
    std::string indent = "    ";
    for (int j = 0; j < chain.numJoints(); ++j) {
      const auto& jt = chain.joints[std::size_t(j)];
      const double mass = jt.link_mass > 0 ? jt.link_mass : 0.005;
      const double inertia = mass * 0.4 * 0.01 * 0.01;  // a sphere of 1 cm, as the Simbody rig's
      x << indent << "<body name=\"f" << f << "_l" << j << "\" pos=\"" << vec(jt.origin.translation) << "\" quat=\""
        << quat(jt.origin.rotation) << "\">\n"
        << indent << "  <inertial pos=\"0 0 0\" mass=\"" << num(mass) << "\" diaginertia=\"" << num(inertia) << " "
        << num(inertia) << " " << num(inertia) << "\"/>\n"
        << indent << "  <joint name=\"f" << f << "_j" << j << "\" type=\"hinge\" axis=\"" << vec(jt.axis)
        << "\" range=\"" << num(jt.lower) << " " << num(jt.upper) << "\"/>\n";
      if (j + 1 == chain.numJoints())
        x << indent << "  <geom name=\"f" << f << "_tip\" type=\"sphere\" size=\"" << num(chain.fingertip.radius)
          << "\" pos=\"" << vec(chain.fingertip.center) << "\" contype=\"1\" conaffinity=\"2\" condim=\""
          << (torsion ? 4 : 3) << "\" friction=\"" << num(mu) << " " << num(spin) << " 0\" mass=\"0\"/>\n";
      indent += "  ";
    }
    for (int j = chain.numJoints() - 1; j >= 0; --j) {
      indent.resize(indent.size() - 2);
      x << indent << "</body>\n";
    }
  }
  if (c.with_object) {
    const ObjectOptions& o = c.object;
    x << "    <body name=\"object\" pos=\"" << vec(o.pose.translation) << "\" quat=\"" << quat(o.pose.rotation)
      << "\">\n"
      << "      <freejoint name=\"object\"/>\n"
      << "      <geom name=\"object\" " << objectGeom(o) << " mass=\"" << num(o.mass)
      << "\" contype=\"2\" conaffinity=\"1\" condim=\"" << (torsion ? 4 : 3) << "\" friction=\"" << num(mu) << " "
      << num(spin) << " 0\"/>\n"
      << "    </body>\n";
  }
  x << "  </worldbody>\n";
  const std::string stiff = num(2 * c.mujoco_timestep > 0.002 ? 2 * c.mujoco_timestep : 0.002) + " 1";
  x << "  <equality>\n";
  if (c.with_object)  // the phase-0 freeze: the object welded where it starts (off until freezeObject())
    x << "    <weld name=\"freeze\" body1=\"object\" active=\"false\" solref=\"" << stiff << "\"/>\n";
  if (c.coupled_joints) {  // the rigid split: consecutive joints a, b of a coupling keep s_b q_a = s_a q_b
    const SimActuation actuation(model);
    const auto name = [&](int joint) {
      const int f = model.fingerOfJoint(joint);
      return "f" + std::to_string(f) + "_j" + std::to_string(joint - model.fingerOffset(f));
    };
    for (const auto& k : model.couplings)
      for (std::size_t i = 0; i + 1 < k.joints.size(); ++i) {
        int a = k.joints[i], b = k.joints[i + 1];
        if (actuation.split(b) == 0) std::swap(a, b);  // joint2 has the non-zero split
        if (actuation.split(b) == 0) continue;         // both fixed at 0 by their splits: nothing couples them
        x << "    <joint joint1=\"" << name(a) << "\" joint2=\"" << name(b) << "\" polycoef=\"0 "
          << num(actuation.split(a) / actuation.split(b)) << " 0 0 0\" solref=\"" << stiff << "\"/>\n";
      }
  }
  x << "  </equality>\n";
  x << "  <actuator>\n";
  for (int f = 0; f < model.numFingers(); ++f)
    for (int j = 0; j < model.fingers[std::size_t(f)].numJoints(); ++j)
      x << "    <position name=\"f" << f << "_s" << j << "\" joint=\"f" << f << "_j" << j << "\" kp=\""
        << num(c.servo.kp) << "\"/>\n";
  x << "  </actuator>\n</mujoco>\n";
  return x.str();
}

struct MujocoSimulation::Impl {
  const Model model;  // a copy: the caller need not keep it
  SimOptions config;
  SimActuation actuation;
  std::string xml, error, viz_status;
  mjModel* m = nullptr;
  mjData* d = nullptr;
  std::vector<int> qpos_adr, dof_adr;     // per model joint
  std::vector<std::vector<int>> body_id;  // per finger, per joint
  std::vector<int> tip_geom;              // per finger
  int object_body = -1, object_geom = -1;
  int freeze_eq = -1;
  bool frozen = false;
  long steps = 0;
  int warnings[mjNWARNING] = {};               ///< MuJoCo's warning counters after the build (mjData::warning).
  std::vector<double> saved_qpos, saved_qvel;  ///< The state before the last step.
  double saved_time = 0;

  /// The warning whose counter rose since the build, or -1.
  int newWarning() const {
    for (int i = 0; i < mjNWARNING; ++i)
      if (d->warning[i].number > warnings[i]) return i;
    return -1;
  }
  void save() {
    std::copy(d->qpos, d->qpos + m->nq, saved_qpos.begin());
    std::copy(d->qvel, d->qvel + m->nv, saved_qvel.begin());
    saved_time = d->time;
  }
  /// Back to the state before the last step (MuJoCo resets a failed one to the initial state).
  void restore() {
    std::copy(saved_qpos.begin(), saved_qpos.end(), d->qpos);
    std::copy(saved_qvel.begin(), saved_qvel.end(), d->qvel);
    d->time = saved_time;
    mj_forward(m, d);
  }

  Impl(const Model& mo, const SimOptions& c) : model(mo), config(c), actuation(mo) {}
  ~Impl() {
    if (d) mj_deleteData(d);
    if (m) mj_deleteModel(m);
  }

  bool build() {
    if (model.numMountJoints() != 0) {
      error = "MujocoSimulation: build the hand without the wrist mount";
      return false;
    }
    xml = mujocoXml(model, config);
    char path[] = "/tmp/inhand_mjcf_XXXXXX.xml";
    const int fd = mkstemps(path, 4);
    if (fd < 0) {
      error = "MujocoSimulation: cannot write a temporary MJCF file";
      return false;
    }
    {
      std::ofstream file(path);
      file << xml;
    }
    ::close(fd);
    char message[1000] = "";
    m = mj_loadXML(path, nullptr, message, sizeof message);
    std::remove(path);
    if (!m) {
      error = std::string("MujocoSimulation: MuJoCo refused the model: ") + message;
      return false;
    }
    d = mj_makeData(m);
    if (!d) {
      error = "MujocoSimulation: MuJoCo could not allocate its data";
      return false;
    }
    body_id.resize(std::size_t(model.numFingers()));
    for (int f = 0; f < model.numFingers(); ++f) {
      for (int j = 0; j < model.fingers[std::size_t(f)].numJoints(); ++j) {
        const std::string suffix = "f" + std::to_string(f) + "_";
        const int jid = mj_name2id(m, mjOBJ_JOINT, (suffix + "j" + std::to_string(j)).c_str());
        qpos_adr.push_back(m->jnt_qposadr[jid]);
        dof_adr.push_back(m->jnt_dofadr[jid]);
        body_id[std::size_t(f)].push_back(mj_name2id(m, mjOBJ_BODY, (suffix + "l" + std::to_string(j)).c_str()));
      }
      tip_geom.push_back(mj_name2id(m, mjOBJ_GEOM, ("f" + std::to_string(f) + "_tip").c_str()));
    }
    if (config.with_object) {
      object_body = mj_name2id(m, mjOBJ_BODY, "object");
      object_geom = mj_name2id(m, mjOBJ_GEOM, "object");
      freeze_eq = mj_name2id(m, mjOBJ_EQUALITY, "freeze");
    }
    mj_forward(m, d);
    for (int i = 0; i < mjNWARNING; ++i) warnings[i] = d->warning[i].number;
    saved_qpos.assign(std::size_t(m->nq), 0.0);
    saved_qvel.assign(std::size_t(m->nv), 0.0);
    return true;
  }

  /// The servo targets (q order, in the split ratio when coupled).
  void setTargets(const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < qpos_adr.size(); ++i) d->ctrl[i] = q[Eigen::Index(i)];
  }

  /// The freeze: the weld to where the object starts on or off.
  void setFrozen(bool on) {
    if (freeze_eq < 0) return;
    m->eq_active[freeze_eq] = on ? 1 : 0;
    frozen = on;
  }
};

MujocoSimulation::MujocoSimulation(const Model& model, const SimOptions& options)
    : impl_(std::make_unique<Impl>(model, options)) {
  quietWarnings();
  if (!impl_->build()) {
    if (impl_->d) mj_deleteData(impl_->d);
    if (impl_->m) mj_deleteModel(impl_->m);
    impl_->d = nullptr;
    impl_->m = nullptr;
  }
  if (options.visualize)
    impl_->viz_status = "visualizer: not shown (the mujoco engine has none; render_run.py draws a run)";
}

MujocoSimulation::~MujocoSimulation() = default;

const std::string& MujocoSimulation::xml() const { return impl_->xml; }

void MujocoSimulation::setJointAngles(const Eigen::VectorXd& q_in) {
  Eigen::VectorXd q;
  if (!impl_->d || !splitRatio(impl_->actuation, impl_->config.coupled_joints, q_in, q)) return;
  for (std::size_t i = 0; i < impl_->qpos_adr.size(); ++i) {
    impl_->d->qpos[impl_->qpos_adr[i]] = q[Eigen::Index(i)];
    impl_->d->qvel[impl_->dof_adr[i]] = 0;
    impl_->d->ctrl[i] = q[Eigen::Index(i)];
  }
  mj_forward(impl_->m, impl_->d);
}

void MujocoSimulation::setJointTargets(const Eigen::VectorXd& q_in) {
  Eigen::VectorXd q_target;
  if (!impl_->d || !splitRatio(impl_->actuation, impl_->config.coupled_joints, q_in, q_target)) return;
  impl_->setTargets(q_target);
}

void MujocoSimulation::setActuatorTargets(const Eigen::VectorXd& a_target) {
  SimActuation::JointVector q;
  if (impl_->d && impl_->actuation.split(a_target, q)) impl_->setTargets(q);
}

void MujocoSimulation::setObjectExternalForce(const Eigen::Vector3d& force, const Eigen::Vector3d& torque) {
  if (!impl_->d || impl_->object_body < 0) return;
  double* x = impl_->d->xfrc_applied + 6 * impl_->object_body;
  for (int k = 0; k < 3; ++k) {
    x[k] = force[k];
    x[3 + k] = torque[k];
  }
}

bool MujocoSimulation::coupled() const { return impl_->config.coupled_joints; }

const SimActuation& MujocoSimulation::actuation() const { return impl_->actuation; }

void MujocoSimulation::freezeObject() {
  if (impl_->d) impl_->setFrozen(true);
}

void MujocoSimulation::unfreezeObject() {
  if (impl_->d) impl_->setFrozen(false);
}

bool MujocoSimulation::objectFrozen() const { return impl_->frozen; }

bool MujocoSimulation::advanceTo(double t) {
  Impl& s = *impl_;
  if (!s.d) return false;
  if (!s.error.empty()) return false;
  const auto start = std::chrono::steady_clock::now();
  long calls = 0;
  while (s.d->time < t - 1e-12) {
    s.save();
    last_warning.clear();
    mj_step(s.m, s.d);
    ++s.steps;
    ++calls;
    if (const int w = s.newWarning(); w >= 0) {
      // MuJoCo reset the state to the initial one and would go on: stop where the step began instead.
      s.restore();
      char b[200];
      std::snprintf(b, sizeof b, "MuJoCo warned (%s) in the step from t = %.6f s: ", warningName(w), s.saved_time);
      s.error = b + (last_warning.empty() ? std::string("(no message)") : last_warning);
      return false;
    }
    // A non-finite state stays non-finite: checking every 64th step (and the last) finds it.
    bool finite = true;
    if (calls % 64 == 0 || s.d->time >= t - 1e-12)
      for (int i = 0; i < s.m->nq && finite; ++i) finite = std::isfinite(s.d->qpos[i]);
    if (!finite) {
      char b[200];
      std::snprintf(b, sizeof b, "MuJoCo's state became non-finite at t = %.6f s", s.d->time);
      s.error = b;
      return false;
    }
    if (s.config.max_wall_per_call > 0 && calls % 256 == 0 &&
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count() > s.config.max_wall_per_call) {
      char b[200];
      std::snprintf(b, sizeof b, "watchdog: one call took more than %.3g s of wall time at t = %.6f s",
                    s.config.max_wall_per_call, s.d->time);
      s.error = b;
      return false;
    }
  }
  return true;
}

const std::string& MujocoSimulation::error() const { return impl_->error; }

long MujocoSimulation::integratorSteps() const { return impl_->steps; }

double MujocoSimulation::time() const { return impl_->d ? impl_->d->time : 0.0; }

Eigen::VectorXd MujocoSimulation::jointAngles() const {
  Eigen::VectorXd q = Eigen::VectorXd::Zero(Eigen::Index(impl_->qpos_adr.size()));
  if (!impl_->d) return q;
  for (std::size_t i = 0; i < impl_->qpos_adr.size(); ++i) q[Eigen::Index(i)] = impl_->d->qpos[impl_->qpos_adr[i]];
  return q;
}

Eigen::VectorXd MujocoSimulation::jointVelocities() const {
  Eigen::VectorXd v = Eigen::VectorXd::Zero(Eigen::Index(impl_->dof_adr.size()));
  if (!impl_->d) return v;
  for (std::size_t i = 0; i < impl_->dof_adr.size(); ++i) v[Eigen::Index(i)] = impl_->d->qvel[impl_->dof_adr[i]];
  return v;
}

inhand::Pose<double> MujocoSimulation::objectPose() const {
  inhand::Pose<double> p;
  if (!impl_->d || impl_->object_body < 0) return p;
  const double* x = impl_->d->xpos + 3 * impl_->object_body;
  const double* r = impl_->d->xmat + 9 * impl_->object_body;
  p.translation = Eigen::Vector3d(x[0], x[1], x[2]);
  p.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(r);
  return p;
}

Eigen::Matrix<double, 6, 1> MujocoSimulation::objectTwist() const {
  Eigen::Matrix<double, 6, 1> t = Eigen::Matrix<double, 6, 1>::Zero();
  if (!impl_->d || impl_->object_body < 0) return t;
  double v[6];
  mj_objectVelocity(impl_->m, impl_->d, mjOBJ_BODY, impl_->object_body, v, 0);  // [angular; linear], world frame
  t << v[3], v[4], v[5], v[0], v[1], v[2];
  return t;
}

std::vector<ContactReading> MujocoSimulation::contacts() const {
  const Impl& s = *impl_;
  std::vector<ContactReading> out(std::size_t(s.model.numFingers()));
  if (!s.d || s.object_geom < 0) return out;
  for (int i = 0; i < s.d->ncon; ++i) {
    const mjContact& c = s.d->contact[i];
    int tip = -1;
    double sign = 1;  // +1: the object is geom2
    if (c.geom2 == s.object_geom) {
      tip = c.geom1;
    } else if (c.geom1 == s.object_geom) {
      tip = c.geom2;
      sign = -1;
    } else {
      continue;
    }
    for (std::size_t f = 0; f < out.size(); ++f) {
      if (s.tip_geom[f] != tip) continue;
      double local[6];
      mj_contactForce(s.m, s.d, i, local);  // contact frame: normal (geom1 to geom2) first; the force on geom2
      const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> frame(c.frame);
      ContactReading& r = out[f];
      r.in_contact = true;
      r.force += sign * (frame.transpose() * Eigen::Vector3d(local[0], local[1], local[2]));
      r.point = Eigen::Vector3d(c.pos[0], c.pos[1], c.pos[2]);
    }
  }
  for (std::size_t f = 0; f < out.size(); ++f)
    if (out[f].in_contact)
      completeContactReading(out[f], linkPose(int(f), s.model.fingers[f].numJoints() - 1),
                             s.model.fingers[f].fingertip.center);  // the normal as the Simbody rig's
  return out;
}

const std::string& MujocoSimulation::visualizerStatus() const { return impl_->viz_status; }

int MujocoSimulation::numFingers() const { return int(impl_->model.fingers.size()); }
int MujocoSimulation::numJoints(int finger) const { return impl_->model.fingers[std::size_t(finger)].numJoints(); }

inhand::Pose<double> MujocoSimulation::linkPose(int finger, int joint) const {
  inhand::Pose<double> p;
  if (!impl_->d) return p;
  const int b = impl_->body_id[std::size_t(finger)][std::size_t(joint)];
  const double* x = impl_->d->xpos + 3 * b;
  p.translation = Eigen::Vector3d(x[0], x[1], x[2]);
  p.rotation = Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(impl_->d->xmat + 9 * b);
  return p;
}

}  // namespace inhand_sim
