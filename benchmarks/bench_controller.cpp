// The whole control cycle, HierarchicalController::step():
//  - Step/<hand>_<contacts>/<scalar>/<sizing>: on a stream of changing grasp
//    inputs (bench_support.hpp) for the Shadow hand (4 and 5 contacts) and
//    the Allegro hand, double and float, compile-time and run-time sized
//    (generated hands of 2-5 fingers and 3-6 joints: bench_scaling);
//  - Step/shadow_5_camera/...: the same with the object pose as a 30 Hz
//    camera's frames, 50 ms late (the object estimator fuses them);
//  - Step/shadow_4_spring/...: inputs recorded from a closed loop (the tests'
//    spring grasp), as in the unit tests;
//  - StepLatency/shadow_5/double/fixed: 200 000 consecutive step() calls, each
//    timed alone: p50, p99, p99.9 and max [ns] and the headroom factors against
//    the 1 ms budget of a 1 kHz hand loop.
// Counter allocs_per_iter: heap allocations per step() in the measured loop.
#include <algorithm>
#include <chrono>
#include <string>
#include <type_traits>
#include <vector>

#include <gtest/gtest.h>  // EXPECT_* used by the shared spring-grasp fixture

#include "bench_support.hpp"
#include "spring_grasp.hpp"

namespace {

using inhand::Dynamic;

template <typename Model>
using ControllerOf = inhand::HierarchicalController<typename Model::Scalar, Model::kFingers, Model::kMaxJoints>;

/// Times step() over a replayed input stream (time keeps increasing). With
/// @p frame_every > 0 the object pose is a camera frame every frame_every
/// cycles, stamped 50 ms before the cycle, and no pose in the others (the
/// object estimator propagates every cycle and fuses each frame).
template <typename Controller>
void runSteps(benchmark::State& state, const typename Controller::Model& model,
              std::vector<typename Controller::Input> inputs, int frame_every = 0) {
  using S = typename Controller::Model::Scalar;
  Controller controller(model, typename Controller::Options(model));
  typename Controller::Output out(model);
  const std::size_t n = inputs.size();
  std::size_t k = 0;
  int failures = 0;
  inhand_bench::AllocationScope allocs;
  for (auto _ : state) {
    auto& in = inputs[k % n];
    in.time = S(0.001) * S(k);
    if (frame_every > 0) {
      in.object_pose_valid = k % std::size_t(frame_every) == 0;
      in.object_pose_time = in.time - S(0.05);
    }
    ++k;
    failures += inhand::isFailure(controller.step(in, out)) ? 1 : 0;
    benchmark::DoNotOptimize(out.q_target.data());
    benchmark::ClobberMemory();
  }
  allocs.report(state);
  if (failures > 0) state.SkipWithError("step() failed on the benchmark inputs");
}

/// Step/<hand>_<contacts>: the exact pose every cycle; with @p camera
/// (Step/<hand>_<contacts>_camera) a 30 Hz camera's frames, 50 ms late.
template <typename Model>
void registerStep(const std::string& hand, const Model& model, int contacts, bool camera = false) {
  const std::string name =
      "Step/" + hand + "_" + std::to_string(contacts) + (camera ? "_camera" : "") + inhand_bench::suffix<Model>();
  benchmark::RegisterBenchmark(name.c_str(), [model, contacts, camera](benchmark::State& state) {
    using Controller = ControllerOf<Model>;
    runSteps<Controller>(
        state, model,
        inhand_bench::graspInputs<Controller>(model, inhand_bench::contactFingers(model.numFingers(), contacts), 1000),
        camera ? 33 : 0);
  });
}

/// 1000 closed-loop inputs of the spring grasp (FF, MF, RF, TH), recorded
/// with a double controller and cast to @p Scalar.
template <typename Scalar>
std::vector<typename inhand::HierarchicalController<Scalar, 5, 5>::Input> springInputs() {
  using Controller = inhand::HierarchicalController<Scalar, 5, 5>;
  using ControllerD = inhand::HierarchicalController<double, 5, 5>;
  const auto model_d = inhand::shadowHand<double>();
  const auto model = inhand::shadowHand<Scalar>();
  inhand_test::SpringGrasp grasp(model_d, inhand_test::shadowGraspPose(model_d), {0, 1, 2, 4}, 0.5);
  ControllerD recorder(model_d, typename ControllerD::Options(model_d));
  typename ControllerD::Output out_d(model_d);
  std::vector<typename Controller::Input> inputs;
  for (int k = 0; k < 1000; ++k) {
    typename ControllerD::Input in_d(model_d);
    grasp.measure(in_d, 0.001 * k);
    (void)recorder.step(in_d, out_d);
    grasp.apply(out_d.q_target);
    typename Controller::Input in(model);
    in.q = in_d.q.template cast<Scalar>();
    for (std::size_t f = 0; f < 5; ++f) {
      in.contact[f].valid = in_d.contact[f].valid;
      in.contact[f].point = in_d.contact[f].point.template cast<Scalar>();
      in.contact[f].normal = in_d.contact[f].normal.template cast<Scalar>();
      in.contact[f].force = Scalar(in_d.contact[f].force);
    }
    in.object_pose = in_d.object_pose.template cast<Scalar>();
    inputs.push_back(in);
  }
  return inputs;
}

template <typename Scalar>
void registerSpring() {
  const std::string name =
      std::string("Step/shadow_4_spring/") + (std::is_same<Scalar, float>::value ? "float" : "double") + "/fixed";
  benchmark::RegisterBenchmark(name.c_str(), [](benchmark::State& state) {
    runSteps<inhand::HierarchicalController<Scalar, 5, 5>>(state, inhand::shadowHand<Scalar>(), springInputs<Scalar>());
  });
}

/// Latency distribution of consecutive step() calls, each timed with
/// steady_clock (its own cost, measured, is reported as clock_ns and included).
void latency(benchmark::State& state) {
  using Controller = inhand::HierarchicalController<double, 5, 5>;
  const auto model = inhand::shadowHand<double>();
  auto inputs = inhand_bench::graspInputs<Controller>(model, inhand_bench::contactFingers(5, 5), 1000);
  constexpr int kCalls = 200000;
  std::vector<double> ns(kCalls);
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    Controller controller(model, Controller::Options(model));
    Controller::Output out(model);
    for (int k = 0; k < kCalls; ++k) {
      auto& in = inputs[std::size_t(k) % inputs.size()];
      in.time = 0.001 * k;
      const auto t0 = Clock::now();
      benchmark::DoNotOptimize(controller.step(in, out));
      const auto t1 = Clock::now();
      ns[std::size_t(k)] = std::chrono::duration<double, std::nano>(t1 - t0).count();
    }
  }
  std::vector<double> clock(10000);
  for (auto& c : clock) {
    const auto t0 = Clock::now();
    const auto t1 = Clock::now();
    c = std::chrono::duration<double, std::nano>(t1 - t0).count();
  }
  std::sort(ns.begin(), ns.end());
  std::sort(clock.begin(), clock.end());
  const auto pct = [&](double p) { return ns[std::min(ns.size() - 1, std::size_t(p * double(ns.size())))]; };
  const double budget = 1e6;  // 1 ms of a 1 kHz loop [ns]
  state.counters["calls"] = kCalls;
  state.counters["p50_ns"] = pct(0.5);
  state.counters["p99_ns"] = pct(0.99);
  state.counters["p999_ns"] = pct(0.999);
  state.counters["max_ns"] = ns.back();
  state.counters["clock_ns"] = clock[clock.size() / 2];
  state.counters["headroom_p50"] = budget / pct(0.5);
  state.counters["headroom_p999"] = budget / pct(0.999);
  state.counters["headroom_max"] = budget / ns.back();
}

template <typename Scalar>
void registerHands() {
  const auto shadow = inhand::shadowHand<Scalar>();
  const auto allegro = inhand::allegroHand<Scalar>();
  registerStep("shadow", shadow, 5);
  registerStep("shadow", shadow, 5, true);
  registerStep("shadow", shadow, 4);
  registerStep("shadow", shadow.template resized<Dynamic, Dynamic>(), 5);
  registerStep("allegro", allegro, 4);
  registerStep("allegro", allegro.template resized<Dynamic, Dynamic>(), 4);
  registerSpring<Scalar>();
}

}  // namespace

int main(int argc, char** argv) {
  registerHands<double>();
  registerHands<float>();
  benchmark::RegisterBenchmark("StepLatency/shadow_5/double/fixed", latency)
      ->Iterations(1)
      ->Unit(benchmark::kMillisecond);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
