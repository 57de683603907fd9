// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// Real-time factor of the Simbody harness: the full Shadow hand (22 joints)
// holding each object with four contacts (thumb and three fingers) after the
// grasp, gravity on, 1 ms control cycle, CPodes BDF at accuracy 1e-2.
// Setup (grasp planning, phase 0) is not timed; each iteration simulates
// 0.1 s of holding. Counter rtf = simulated seconds per wall second.
//
//   build/benchmarks/bench_simulation --benchmark_min_time=2
#include <chrono>
#include <memory>

#include <benchmark/benchmark.h>

#include "inhand_sim/experiment.hpp"
#include "inhand_sim/simulation.hpp"

namespace {

void BM_HoldRealTimeFactor(benchmark::State& state) {
  const auto shape = static_cast<inhand_sim::ObjectShape>(state.range(0));
  const auto model = inhand::shadowHand<double>();
  inhand_sim::SimOptions config;
  config.object.shape = shape;
  const auto plan = inhand_sim::planGrasp(model, config.object);
  if (!plan.ok) {
    state.SkipWithError(plan.message.c_str());
    return;
  }
  inhand_sim::placeForGrasp(config, plan);
  inhand_sim::HandSimulation sim(model, config);
  inhand_sim::SensorModel sensors(model, inhand_sim::NoiseOptions{});
  inhand_sim::ControlLoop loop(sim, sensors);
  const auto grasp = inhand_sim::runGrasp(sim, loop, model, plan);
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
  }
  for (const auto& c : sim.contacts()) contacts += c.in_contact ? 1 : 0;
  state.SetLabel(inhand_sim::toString(shape));
  state.counters["rtf"] = simulated / wall;
  state.counters["contacts"] = contacts;
}
BENCHMARK(BM_HoldRealTimeFactor)->ArgName("object")->DenseRange(0, 3)->Unit(benchmark::kMillisecond)->UseRealTime();

// The same hold with the inhand controller in the loop (targets change every
// cycle, so the integrator works harder): one whole experiment (plan, grasp,
// stabilise 1 s, hold 2 s) per iteration; rtf is its simulated / wall seconds
// inside the control loop.
void BM_ControlledHoldRealTimeFactor(benchmark::State& state) {
  const auto model = inhand::shadowHand<double>();
  inhand_sim::ExperimentOptions config;
  config.sim.object.shape = static_cast<inhand_sim::ObjectShape>(state.range(0));
  config.task.kind = inhand_sim::Task::kHold;
  double rtf = 0;
  for (auto _ : state) {
    const auto r = inhand_sim::runExperiment(model, config);
    if (!r.ok) {
      state.SkipWithError(r.message.c_str());
      return;
    }
    rtf = r.real_time_factor;
  }
  state.SetLabel(inhand_sim::toString(config.sim.object.shape));
  state.counters["rtf"] = rtf;
}
BENCHMARK(BM_ControlledHoldRealTimeFactor)
    ->ArgName("object")
    ->DenseRange(0, 3)
    ->Iterations(1)
    ->Unit(benchmark::kSecond)
    ->UseRealTime();

}  // namespace

BENCHMARK_MAIN();
