// How the cost grows with fingers and joints: hands generated from the same
// templates (bench_support.hpp), every finger in contact, double.
//  - fingers: F = 2..5 fingers of 4 joints, compile-time and run-time sized;
//  - joints:  3 fingers of J = 3..6 joints, run-time sized (and J = 4 fixed).
// Families: FK, KinematicsCycle (FK + contacts + Jacobians), HandIK, Step.
// Names: Family/gen_F<F>_J<J>/double/<sizing>; counter allocs_per_iter.
// scripts/bench_report.py plots these against the joint count.
#include <string>
#include <vector>

#include "bench_support.hpp"

namespace {

using inhand::Dynamic;

template <typename Model>
void registerHand(const Model& model, int fingers, int joints) {
  using S = typename Model::Scalar;
  using Controller = inhand::HierarchicalController<S, Model::kFingers, Model::kMaxJoints>;
  using Data = inhand::HandData<S, Model::kFingers, Model::kMaxJoints>;
  const std::string sfx = "/gen_F" + std::to_string(fingers) + "_J" + std::to_string(joints) + "/double/" +
                          (Model::kFingers == Dynamic ? "runtime" : "fixed");
  const auto all = inhand_bench::contactFingers(fingers, fingers);
  benchmark::RegisterBenchmark(("FK" + sfx).c_str(), [=](benchmark::State& state) {
    const auto in = inhand_bench::graspInputs<Controller>(model, all, 256);
    Data data(model);
    std::size_t k = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, in[k++ & 255].q));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
  benchmark::RegisterBenchmark(("KinematicsCycle" + sfx).c_str(), [=](benchmark::State& state) {
    const auto in = inhand_bench::graspInputs<Controller>(model, all, 256);
    Data data(model);
    std::size_t k = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const auto& x = in[k++ & 255];
      benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, x.q));
      for (int f : all)
        benchmark::DoNotOptimize(
            inhand::setContact(model, data, f, x.contact[std::size_t(f)].point, x.contact[std::size_t(f)].normal));
      benchmark::DoNotOptimize(inhand::computeContactJacobians(model, data));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
  benchmark::RegisterBenchmark(("HandIK" + sfx).c_str(), [=](benchmark::State& state) {
    const auto in = inhand_bench::graspInputs<Controller>(model, all, 64);
    std::vector<Data> data;
    for (const auto& x : in) {
      data.emplace_back(model);
      (void)inhand::forwardKinematics(model, data.back(), x.q);
      for (int f : all)
        (void)inhand::setContact(model, data.back(), f, x.contact[std::size_t(f)].point,
                                 x.contact[std::size_t(f)].normal);
      (void)inhand::computeContactJacobians(model, data.back());  // every finger in contact: kOk
    }
    inhand::HandIkOptions<S, Model::kFingers, Model::kMaxJoints> params(model);
    inhand::HandIkResult<S, Model::kFingers, Model::kMaxJoints> result(model);
    Eigen::Matrix<S, Eigen::Dynamic, 1, 0, Model::kMaxContactRows, 1> u;
    u.setZero(3 * fingers);
    for (int i = 0; i < u.size(); ++i) u[i] = S(0.004 * ((i * 7) % 5) - 0.008);
    std::size_t k = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const std::size_t j = k++ & 63;
      benchmark::DoNotOptimize(inhand::solveHandIk(model, data[j], u, in[j].q, S(0.001), params, result));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
  benchmark::RegisterBenchmark(("Step" + sfx).c_str(), [=](benchmark::State& state) {
    auto in = inhand_bench::graspInputs<Controller>(model, all, 1000);
    Controller controller(model, typename Controller::Options(model));
    typename Controller::Output out(model);
    std::size_t k = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      auto& x = in[k % 1000];
      x.time = S(0.001) * S(k++);
      benchmark::DoNotOptimize(controller.step(x, out));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
}

template <int F, int J>
void fixedAndRuntime() {
  registerHand(inhand_bench::generatedHand<double, F, J>(), F, J);
  registerHand(inhand_bench::generatedHand<double, Dynamic, Dynamic>(F, J), F, J);
}

}  // namespace

int main(int argc, char** argv) {
  fixedAndRuntime<2, 4>();
  fixedAndRuntime<3, 4>();
  fixedAndRuntime<4, 4>();
  fixedAndRuntime<5, 4>();
  for (int j : {3, 5, 6}) registerHand(inhand_bench::generatedHand<double, Dynamic, Dynamic>(3, j), 3, j);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
