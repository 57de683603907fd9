// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// Real-time factor of the harness, per engine (0 Simbody: CPodes BDF at
// accuracy 1e-2; 1 MuJoCo: Euler at 1 ms) and object: the Shadow hand holding
// the object with four contacts (thumb and three fingers) after the grasp,
// gravity on, 1 ms control cycle. Counter rtf = simulated seconds per wall
// second of the control loop (engine, sensors and controller; no log).
//
//   build/benchmarks/bench_simulation
#include <chrono>
#include <memory>

#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>

#include "inhand_sim/engine.hpp"
#include "inhand_sim/experiment.hpp"

namespace {

inhand_sim::EngineKind engineArg(const benchmark::State& state) {
  return state.range(0) == 1 ? inhand_sim::EngineKind::kMujoco : inhand_sim::EngineKind::kSimbody;
}

std::string label(inhand_sim::EngineKind engine, inhand_sim::ObjectShape shape) {
  return std::string(inhand_sim::toString(engine)) + " " + inhand_sim::toString(shape);
}

// Constant joint targets: setup (grasp planning, phase 0) untimed; each
// iteration simulates 0.1 s of holding, 5 s in all.
void BM_HoldRealTimeFactor(benchmark::State& state) {
  const auto shape = static_cast<inhand_sim::ObjectShape>(state.range(1));
  const inhand_sim::SimHand hand = inhand_sim::shadowSimHand();
  const auto& model = hand.model;
  inhand_sim::SimOptions config;
  config.engine = engineArg(state);
  config.object.shape = shape;
  const auto plan = inhand_sim::planGrasp(hand, config.object);
  if (!plan.ok) {
    state.SkipWithError(plan.message.c_str());
    return;
  }
  inhand_sim::placeForGrasp(config, plan);
  const auto engine = inhand_sim::makeEngine(model, config);
  if (!engine->error().empty()) {
    state.SkipWithError(engine->error().c_str());
    return;
  }
  inhand_sim::Engine& sim = *engine;
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
  inhand_sim::ControlLoop loop(sim, sensors);
  const auto grasp = inhand_sim::runGrasp(sim, loop, hand, plan);
  if (!grasp.ok) {
    state.SkipWithError(grasp.message.c_str());
    return;
  }
  sim.unfreezeObject();
  const auto hold = [&](inhand_sim::Cycle& c) { c.q_target = grasp.q_target; };
  double simulated = 0, wall = 0;
  int contacts = 0;
  for (auto _ : state) {
    const auto start = std::chrono::steady_clock::now();
    loop.runUntil(sim.time() + 0.1, hold, 1);
    wall += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    simulated += 0.1;
    if (!sim.error().empty()) {
      state.SkipWithError(("the engine stopped at t = " + std::to_string(sim.time()) + " s: " + sim.error()).c_str());
      return;
    }
  }
  for (const auto& c : sim.contacts()) contacts += c.in_contact ? 1 : 0;
  state.SetLabel(label(config.engine, shape));
  state.counters["rtf"] = simulated / wall;
  state.counters["contacts"] = contacts;
}
BENCHMARK(BM_HoldRealTimeFactor)
    ->ArgNames({"engine", "object"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}})
    ->Iterations(50)  // 5 s of holding
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// One whole experiment per iteration (runExperiment: plan, grasp, then the
// controller in the loop), no log: rtf is its control loop's simulated over
// wall seconds, min_phase_rtf that of its slowest phase (the grasp included).
// task 0: hold (stabilise 1 s, hold 2 s); 1: the demo's translate and rotate.
void BM_ExperimentRealTimeFactor(benchmark::State& state) {
  inhand_sim::ExperimentOptions config;
  config.sim.engine = engineArg(state);
  config.sim.object.shape = static_cast<inhand_sim::ObjectShape>(state.range(1));
  config.task.kind = state.range(2) == 0 ? inhand_sim::Task::kHold : inhand_sim::Task::kTranslateAndRotate;
  double rtf = 0, slowest = 0;
  for (auto _ : state) {
    const auto r = inhand_sim::runExperiment(config);
    if (!r.ok) {
      state.SkipWithError(r.message.c_str());
      return;
    }
    rtf = r.real_time_factor;
    slowest = r.grasp_real_time_factor;
    for (const auto& p : r.phases) slowest = std::min(slowest, p.real_time_factor);
  }
  state.SetLabel(label(config.sim.engine, config.sim.object.shape) +
                 (state.range(2) == 0 ? " hold" : " translate+rotate"));
  state.counters["rtf"] = rtf;
  state.counters["min_phase_rtf"] = slowest;
}
BENCHMARK(BM_ExperimentRealTimeFactor)
    ->ArgNames({"engine", "object", "task"})
    ->ArgsProduct({{0, 1}, {0, 1, 2, 3}, {0, 1}})
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
