// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The MuJoCo engine (Debian libmujoco-dev, the C API): the same hand and
/// object as the Simbody rig, its model (MJCF) generated from the library's
/// HandModel and the run's SimOptions.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "inhand_sim/engine.hpp"

namespace inhand_sim {

/// The MJCF of @p model's hand with the object and rig of @p options: one
/// body per joint (its origin and axis from the model, hinge with the
/// model's limits), a position servo per joint (kp, and kd as joint damping),
/// the fingertip spheres and the palm's front face (a plane at palm_face_y)
/// as the only geometry that touches the object, the object as a primitive
/// on a free joint (sphere, cylinder, box, ellipsoid), friction mu_s with
/// elliptic cones and torsional friction (the meshed objects' of the Simbody
/// rig on the cylinder and box, the soft finger's on the others), a joint
/// equality per coupling with coupled_joints, gravity, Euler integration.
/// Bodies are named f<f>_l<j>, joints f<f>_j<j>, fingertip geoms f<f>_tip;
/// the object is "object".
std::string mujocoXml(const Engine::Model& model, const SimOptions& options);

/// The hand and object in MuJoCo: see Engine for the methods. The phase-0
/// freeze welds the object to where it starts (freezeObject() holds it
/// there, not where it is then). If the model cannot be built, error() says
/// why and advanceTo() returns false; so after any MuJoCo warning (an
/// unstable state, which MuJoCo itself would reset and go on from).
class MujocoSimulation final : public Engine {
 public:
  /// Builds the model (the simulation keeps a copy of @p model).
  MujocoSimulation(const Model& model, const SimOptions& options);
  /// The same for a model of compile-time sizes.
  template <int Fingers, int MaxJoints>
  MujocoSimulation(const inhand::HandModel<double, Fingers, MaxJoints>& model, const SimOptions& options)
      : MujocoSimulation(simModel(model), options) {}
  ~MujocoSimulation() override;
  MujocoSimulation(const MujocoSimulation&) = delete;
  MujocoSimulation& operator=(const MujocoSimulation&) = delete;

  const char* name() const override { return "mujoco"; }
  void setJointAngles(const Eigen::VectorXd& q) override;
  void setJointTargets(const Eigen::VectorXd& q_target) override;
  void setActuatorTargets(const Eigen::VectorXd& a_target) override;
  void setObjectExternalForce(const Eigen::Vector3d& force,
                              const Eigen::Vector3d& torque = Eigen::Vector3d::Zero()) override;
  bool coupled() const override;
  const SimActuation& actuation() const override;
  void freezeObject() override;
  void unfreezeObject() override;
  bool objectFrozen() const override;
  [[nodiscard]] bool advanceTo(double t) override;
  const std::string& error() const override;
  long integratorSteps() const override;
  double time() const override;
  Eigen::VectorXd jointAngles() const override;
  Eigen::VectorXd jointVelocities() const override;
  inhand::Pose<double> objectPose() const override;
  Eigen::Matrix<double, 6, 1> objectTwist() const override;
  std::vector<ContactReading> contacts() const override;
  const std::string& visualizerStatus() const override;
  long visualizerFrames() const override { return 0; }
  int numFingers() const override;
  int numJoints(int finger) const override;
  inhand::Pose<double> linkPose(int finger, int joint) const override;

  /// The MJCF it was built from (mujocoXml()).
  const std::string& xml() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inhand_sim
