// The whole control cycle: HierarchicalController::step() on inputs recorded
// from a closed loop (Shadow hand, 4 contacts on a spring grasp), double and float.
#include <benchmark/benchmark.h>

#include <vector>

#include <gtest/gtest.h>  // EXPECT_* used by the shared test fixture

#include "spring_grasp.hpp"

namespace {

template <typename Scalar>
void BM_ControllerStep(benchmark::State& state) {
  using Controller = inhand::HierarchicalController<Scalar, 5, 5>;
  const auto model_d = inhand::shadowHand<double>();
  const auto model = inhand::shadowHand<Scalar>();
  inhand_test::SpringGrasp grasp(model_d, inhand_test::shadowGraspPose(model_d), {0, 1, 2, 4}, 0.5);
  // Record 1000 closed-loop inputs with a double controller, then replay them.
  using ControllerD = inhand::HierarchicalController<double, 5, 5>;
  ControllerD recorder(model_d, typename ControllerD::Config(model_d));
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
  Controller controller(model, typename Controller::Config(model));
  typename Controller::Output out(model);
  std::size_t k = 0;
  for (auto _ : state) {
    auto& in = inputs[k % 1000];
    in.time = Scalar(0.001) * Scalar(k);
    ++k;
    benchmark::DoNotOptimize(controller.step(in, out));
    benchmark::ClobberMemory();
  }
}
void BM_ControllerStep_shadow_4_contacts_double(benchmark::State& s) { BM_ControllerStep<double>(s); }
void BM_ControllerStep_shadow_4_contacts_float(benchmark::State& s) { BM_ControllerStep<float>(s); }
BENCHMARK(BM_ControllerStep_shadow_4_contacts_double);
BENCHMARK(BM_ControllerStep_shadow_4_contacts_float);

}  // namespace

BENCHMARK_MAIN();
