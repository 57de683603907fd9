// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The Simbody harness: the Shadow hand built from the same inhand model data,
/// an object, compliant contact with friction, joint position servos,
/// freeze/unfreeze of the object and contact sensing (an Engine). Example/test
/// code only: the inhand headers never depend on Simbody.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "inhand_sim/engine.hpp"

namespace inhand_sim {

/// Mean face edge of the mesh the harness builds for @p object [m] (0 for
/// the sphere and ellipsoid, which are exact surfaces).
double meshMeanEdge(const ObjectOptions& object);

/// The simulated hand and object in Simbody (pimpl: Simbody stays out of
/// this header): the reference Engine. See Engine for the methods.
class HandSimulation final : public Engine {
 public:
  /// Builds the system (the simulation keeps a copy of @p model).
  HandSimulation(const Model& model, const SimOptions& config);
  /// The same for a model of compile-time sizes.
  template <int Fingers, int MaxJoints>
  HandSimulation(const inhand::HandModel<double, Fingers, MaxJoints>& model, const SimOptions& config)
      : HandSimulation(simModel(model), config) {}
  ~HandSimulation() override;
  HandSimulation(const HandSimulation&) = delete;
  HandSimulation& operator=(const HandSimulation&) = delete;

  const char* name() const override { return "simbody"; }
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
  /// See Engine::advanceTo(): a simulator exception (e.g. CPodes failing) or
  /// a watchdog of SimOptions ends the run.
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
  long visualizerFrames() const override;
  int numFingers() const override;
  int numJoints(int finger) const override;
  /// Simbody's body transform of the child link of joint @p joint of @p finger.
  inhand::Pose<double> linkPose(int finger, int joint) const override;
  /// Simbody's station Jacobian (3 x nq, hand joints only) of a point fixed on the
  /// distal link of @p finger, given in that link's frame.
  Eigen::MatrixXd stationJacobian(int finger, const Eigen::Vector3d& point_local) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace inhand_sim
