// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/engine.hpp"

#include "inhand_sim/mujoco_engine.hpp"
#include "inhand_sim/simulation.hpp"

namespace inhand_sim {

const char* toString(EngineKind e) { return e == EngineKind::kMujoco ? "mujoco" : "simbody"; }

std::unique_ptr<Engine> makeEngine(const Engine::Model& model, const SimOptions& options) {
  if (options.engine == EngineKind::kMujoco) return std::make_unique<MujocoSimulation>(model, options);
  return std::make_unique<HandSimulation>(model, options);
}

}  // namespace inhand_sim
