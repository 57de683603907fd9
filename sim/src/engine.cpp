// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/engine.hpp"

#include "inhand_sim/mujoco_engine.hpp"
#include "inhand_sim/simulation.hpp"

namespace inhand_sim {

const char* toString(EngineKind e) { return e == EngineKind::kMujoco ? "mujoco" : "simbody"; }

void completeContactReading(ContactReading& r, const inhand::Pose<double>& distal, const Eigen::Vector3d& tip_centre) {
  r.point_local = distal.actInverse(r.point);
  r.normal = (r.point - distal.act(tip_centre)).normalized();
  r.normal_force = r.force.dot(r.normal);
  r.tangential_force = r.force - r.normal_force * r.normal;
}

bool splitRatio(const SimActuation& actuation, bool coupled, const Eigen::VectorXd& in, Eigen::VectorXd& out) {
  if (in.size() != Eigen::Index(actuation.numJoints())) return false;
  if (!coupled) {
    out = in;
    return true;
  }
  SimActuation::JointVector v = in;
  if (!actuation.project(v)) return false;
  out = v;
  return true;
}

Eigen::Vector3d Engine::totalContactForce() const {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const auto& c : contacts()) sum += c.force;
  return sum;
}

std::unique_ptr<Engine> makeEngine(const Engine::Model& model, const SimOptions& options) {
  if (options.engine == EngineKind::kMujoco) return std::make_unique<MujocoSimulation>(model, options);
  return std::make_unique<HandSimulation>(model, options);
}

}  // namespace inhand_sim
