// Kinematics families: forward kinematics, contact Jacobians, and the
// kinematics part of a control cycle (FK + attaching the measured contacts +
// Jacobians), for the Shadow and Allegro hands; double and float;
// compile-time-sized models beside run-time-sized ones (HandModel<S, Dynamic,
// Dynamic>). Generated hands of 2-5 fingers and 3-6 joints: bench_scaling.
// Names: Family/hand/scalar/sizing. Counter allocs_per_iter: heap allocations
// per iteration inside the measured loop.
#include <string>
#include <type_traits>
#include <vector>

#include "bench_support.hpp"

namespace {

using inhand::Dynamic;

template <typename Model>
using Data = inhand::HandData<typename Model::Scalar, Model::kFingers, Model::kMaxJoints>;
template <typename Model>
using Controller = inhand::HierarchicalController<typename Model::Scalar, Model::kFingers, Model::kMaxJoints>;

/// Inputs of the kinematics benchmarks: 256 changing grasp configurations.
template <typename Model>
std::vector<typename Controller<Model>::Input> inputs(const Model& model) {
  std::vector<int> all;
  for (int f = 0; f < model.numFingers(); ++f) all.push_back(f);
  return inhand_bench::graspInputs<Controller<Model>>(model, all, 256);
}

template <typename Model>
void attach(const Model& model, Data<Model>& data, const typename Controller<Model>::Input& in) {
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& c = in.contact[std::size_t(f)];
    benchmark::DoNotOptimize(inhand::setContact(model, data, f, c.point, c.normal));
  }
}

template <typename Model>
void registerHand(const std::string& hand, const Model& model) {
  const std::string sfx = inhand_bench::suffix<Model>();
  benchmark::RegisterBenchmark(("FK/" + hand + sfx).c_str(), [model](benchmark::State& state) {
    Data<Model> data(model);
    const auto in = inputs(model);
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, in[i++ & 255].q));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
  benchmark::RegisterBenchmark(("ContactJacobians/" + hand + sfx).c_str(), [model](benchmark::State& state) {
    Data<Model> data(model);
    const auto in = inputs(model);
    (void)inhand::forwardKinematics(model, data, in[0].q);
    attach(model, data, in[0]);
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      benchmark::DoNotOptimize(inhand::computeContactJacobians(model, data));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
  benchmark::RegisterBenchmark(("KinematicsCycle/" + hand + sfx).c_str(), [model](benchmark::State& state) {
    Data<Model> data(model);
    const auto in = inputs(model);
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const auto& x = in[i++ & 255];
      benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, x.q));
      attach(model, data, x);
      benchmark::DoNotOptimize(inhand::computeContactJacobians(model, data));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
}

template <typename Scalar>
void registerBuiltIn() {
  const auto shadow = inhand::shadowHand<Scalar>();
  const auto allegro = inhand::allegroHand<Scalar>();
  registerHand("shadow", shadow);
  registerHand("shadow", shadow.template resized<Dynamic, Dynamic>());
  registerHand("allegro", allegro);
  registerHand("allegro", allegro.template resized<Dynamic, Dynamic>());
}

}  // namespace

int main(int argc, char** argv) {
  registerBuiltIn<double>();
  registerBuiltIn<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
