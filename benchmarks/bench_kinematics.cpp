// Forward kinematics and contact Jacobians of the built-in hands, compile-time
// and run-time sized, double and float.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <inhand/inhand.hpp>

namespace {

template <typename Model>
std::vector<typename Model::JointVector> randomConfigurations(const Model& model, int n) {
  std::mt19937 rng(42);
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const auto lo = model.lowerLimits(), hi = model.upperLimits();
  std::vector<typename Model::JointVector> qs;
  for (int k = 0; k < n; ++k) {
    typename Model::JointVector q(model.nq());
    for (int i = 0; i < model.nq(); ++i) q[i] = lo[i] + (hi[i] - lo[i]) * typename Model::Scalar(u(rng));
    qs.push_back(q);
  }
  return qs;
}

template <typename Model>
void attachPadContacts(const Model& model, inhand::HandData<typename Model::Scalar, Model::kFingers,
                                                            Model::kMaxJoints>& data) {
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& c = model.fingers[std::size_t(f)];
    const auto p = data.finger[std::size_t(f)].link.back().act(c.fingertip.center);
    benchmark::DoNotOptimize(inhand::setContact(model, data, f, p));
  }
}

template <typename Model>
void BM_ForwardKinematics(benchmark::State& state, Model model) {
  inhand::HandData<typename Model::Scalar, Model::kFingers, Model::kMaxJoints> data(model);
  const auto qs = randomConfigurations(model, 64);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, qs[i++ & 63]));
    benchmark::ClobberMemory();
  }
}

template <typename Model>
void BM_FkAndContactJacobians(benchmark::State& state, Model model) {
  inhand::HandData<typename Model::Scalar, Model::kFingers, Model::kMaxJoints> data(model);
  const auto qs = randomConfigurations(model, 64);
  benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, qs[0]));
  attachPadContacts(model, data);
  std::size_t i = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inhand::forwardKinematics(model, data, qs[i++ & 63]));
    inhand::computeContactJacobians(model, data);
    benchmark::ClobberMemory();
  }
}

const auto kShadow = inhand::shadowHand<double>();
const auto kShadowF = inhand::shadowHand<float>();
const auto kShadowDyn = inhand::shadowHand<double>().resized<inhand::Dynamic, inhand::Dynamic>();
const auto kAllegro = inhand::allegroHand<double>();

BENCHMARK_CAPTURE(BM_ForwardKinematics, shadow_double, kShadow);
BENCHMARK_CAPTURE(BM_ForwardKinematics, shadow_float, kShadowF);
BENCHMARK_CAPTURE(BM_ForwardKinematics, shadow_double_runtime_sized, kShadowDyn);
BENCHMARK_CAPTURE(BM_ForwardKinematics, allegro_double, kAllegro);
BENCHMARK_CAPTURE(BM_FkAndContactJacobians, shadow_double, kShadow);
BENCHMARK_CAPTURE(BM_FkAndContactJacobians, shadow_float, kShadowF);
BENCHMARK_CAPTURE(BM_FkAndContactJacobians, shadow_double_runtime_sized, kShadowDyn);
BENCHMARK_CAPTURE(BM_FkAndContactJacobians, allegro_double, kAllegro);

}  // namespace

BENCHMARK_MAIN();
