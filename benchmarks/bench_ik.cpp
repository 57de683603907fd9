// WDLS per finger block (each method) and the hand-level IK, double and float.
#include <benchmark/benchmark.h>

#include <random>
#include <vector>

#include <inhand/inhand.hpp>

namespace {

template <typename Scalar>
struct Block {
  std::vector<inhand::BoundedColsMatrix<Scalar, 3, 5>> jacobians;
  std::vector<Eigen::Matrix<Scalar, 3, 1>> velocities;
  inhand::WdlsJoints<Scalar, 5> joints;
};

template <typename Scalar>
Block<Scalar> makeBlocks(int n) {
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> d(-0.1, 0.1);
  Block<Scalar> b;
  for (int k = 0; k < 64; ++k) {
    inhand::BoundedColsMatrix<Scalar, 3, 5> j(3, n);
    for (int c = 0; c < n; ++c)
      for (int r = 0; r < 3; ++r) j(r, c) = Scalar(d(rng));
    b.jacobians.push_back(j);
    b.velocities.push_back(Eigen::Matrix<Scalar, 3, 1>(Scalar(d(rng)), Scalar(d(rng)), Scalar(d(rng))) * Scalar(0.1));
  }
  b.joints.q.setConstant(n, Scalar(0.3));
  b.joints.lower.setConstant(n, Scalar(-0.5));
  b.joints.upper.setConstant(n, Scalar(1.5));
  b.joints.velocity_limit.setConstant(n, Scalar(2));
  b.joints.weight.setOnes(n);
  return b;
}

template <typename Scalar>
void BM_WdlsBlock(benchmark::State& state, inhand::WdlsMethod method, bool joint_limits) {
  const auto b = makeBlocks<Scalar>(int(state.range(0)));
  inhand::WdlsOptions<Scalar> opt;
  opt.method = method;
  opt.joint_limit_weighting = joint_limits;
  const Eigen::Matrix<Scalar, 3, 1> wx = Eigen::Matrix<Scalar, 3, 1>::Ones();
  inhand::BoundedVector<Scalar, 5> qdot;
  inhand::WdlsReport<Scalar, 3> rep;
  std::size_t i = 0;
  for (auto _ : state) {
    const std::size_t k = i++ & 63;
    benchmark::DoNotOptimize(inhand::solveWdls(b.jacobians[k], b.velocities[k], b.joints, wx, opt, qdot, rep));
    benchmark::ClobberMemory();
  }
}

void BM_WdlsBlockDouble(benchmark::State& s, inhand::WdlsMethod m, bool jl) { BM_WdlsBlock<double>(s, m, jl); }
void BM_WdlsBlockFloat(benchmark::State& s, inhand::WdlsMethod m, bool jl) { BM_WdlsBlock<float>(s, m, jl); }
BENCHMARK_CAPTURE(BM_WdlsBlockDouble, cholesky, inhand::WdlsMethod::kCholesky, false)->Arg(4)->Arg(5);
BENCHMARK_CAPTURE(BM_WdlsBlockDouble, svd, inhand::WdlsMethod::kSvd, false)->Arg(4)->Arg(5);
BENCHMARK_CAPTURE(BM_WdlsBlockDouble, cholesky_jointlimits, inhand::WdlsMethod::kCholesky, true)->Arg(4);
BENCHMARK_CAPTURE(BM_WdlsBlockFloat, cholesky, inhand::WdlsMethod::kCholesky, false)->Arg(4);
BENCHMARK_CAPTURE(BM_WdlsBlockFloat, svd, inhand::WdlsMethod::kSvd, false)->Arg(4);

template <typename Scalar>
void BM_HandIk(benchmark::State& state, inhand::WdlsMethod method) {
  const auto model = inhand::shadowHand<Scalar>();
  inhand::HandData<Scalar, 5, 5> data(model);
  inhand::HandIkParameters<Scalar, 5, 5> params(model);
  inhand::HandIkResult<Scalar, 5, 5> result(model);
  params.options.method = method;
  typename inhand::ShadowHandModel<Scalar>::JointVector q = model.neutralConfiguration();
  for (int f = 0; f < 4; ++f) {
    q[model.fingerOffset(f) + (f == 3 ? 2 : 1)] = Scalar(0.8);
    q[model.fingerOffset(f) + (f == 3 ? 3 : 2)] = Scalar(0.6);
  }
  q[model.jointIndex("THJ4")] = Scalar(1.1);
  (void)inhand::forwardKinematics(model, data, q);
  for (int f = 0; f < 5; ++f)
    (void)inhand::setContact(model, data, f,
                             data.finger[std::size_t(f)].link.back().act(model.fingers[std::size_t(f)].fingertip.center));
  inhand::computeContactJacobians(model, data);
  Eigen::Matrix<Scalar, 15, 1> u;
  for (int i = 0; i < 15; ++i) u[i] = Scalar(0.001 * (i % 4) - 0.0015);
  for (auto _ : state) {
    benchmark::DoNotOptimize(inhand::solveHandIk(model, data, u, q, Scalar(0.001), params, result));
    benchmark::ClobberMemory();
  }
}
void BM_HandIkDouble(benchmark::State& s, inhand::WdlsMethod m) { BM_HandIk<double>(s, m); }
void BM_HandIkFloat(benchmark::State& s, inhand::WdlsMethod m) { BM_HandIk<float>(s, m); }
BENCHMARK_CAPTURE(BM_HandIkDouble, shadow_5_contacts_cholesky, inhand::WdlsMethod::kCholesky);
BENCHMARK_CAPTURE(BM_HandIkDouble, shadow_5_contacts_svd, inhand::WdlsMethod::kSvd);
BENCHMARK_CAPTURE(BM_HandIkFloat, shadow_5_contacts_cholesky, inhand::WdlsMethod::kCholesky);

}  // namespace

BENCHMARK_MAIN();
