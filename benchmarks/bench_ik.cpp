// Inverse kinematics families: the WDLS block solve (each method, with and
// without joint-limit weights, 3-5 joints) and the hand-level solve on the
// contact Jacobians of a grasp (Shadow 4 and 5 contacts, Allegro), double and
// float, compile-time and run-time sized. Generated hands: bench_scaling.
// Names: Family/case/scalar/sizing; counter allocs_per_iter.
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include "bench_support.hpp"

namespace {

using inhand::Dynamic;

template <typename Scalar>
void registerWdls(inhand::WdlsMethod method, bool joint_limits, int n) {
  const std::string name = std::string("WDLS/") + (method == inhand::WdlsMethod::kSvd ? "svd" : "cholesky") +
                           (joint_limits ? "_jointlimits" : "") + "_" + std::to_string(n) + "joints/" +
                           inhand_bench::scalarName<Scalar>() + "/fixed";
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> d(-0.1, 0.1);
    std::vector<inhand::BoundedColsMatrix<Scalar, 3, 5>> jacobians;
    std::vector<inhand::Vector3<Scalar>> velocities;
    for (int k = 0; k < 64; ++k) {
      inhand::BoundedColsMatrix<Scalar, 3, 5> j(3, n);
      for (int c = 0; c < n; ++c)
        for (int r = 0; r < 3; ++r) j(r, c) = Scalar(d(rng));
      jacobians.push_back(j);
      velocities.push_back(inhand::Vector3<Scalar>(Scalar(d(rng)), Scalar(d(rng)), Scalar(d(rng))) * Scalar(0.1));
    }
    inhand::WdlsJoints<Scalar, 5> joints;
    joints.q.setConstant(n, Scalar(0.3));
    joints.lower.setConstant(n, Scalar(-0.5));
    joints.upper.setConstant(n, Scalar(1.5));
    joints.velocity_limit.setConstant(n, Scalar(2));
    joints.weight.setOnes(n);
    inhand::WdlsOptions<Scalar> opt;
    opt.method = method;
    opt.joint_limit_weighting = joint_limits;
    const inhand::Vector3<Scalar> wx = inhand::Vector3<Scalar>::Ones();
    inhand::BoundedVector<Scalar, 5> qdot;
    inhand::WdlsResult<Scalar, 3> rep;
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const std::size_t k = i++ & 63;
      benchmark::DoNotOptimize(inhand::solveWdls(jacobians[k], velocities[k], joints, wx, opt, qdot, rep));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
}

/// solveHandIk on the Jacobians of grasp inputs (FK and contacts done in the setup).
template <typename Model>
void registerHandIk(const std::string& hand, const Model& model, const std::vector<int>& fingers,
                    inhand::WdlsMethod method = inhand::WdlsMethod::kCholesky) {
  using S = typename Model::Scalar;
  using Controller = inhand::HierarchicalController<S, Model::kFingers, Model::kMaxJoints>;
  const std::string name = "HandIK" + std::string(method == inhand::WdlsMethod::kSvd ? "_svd/" : "/") + hand + "_" +
                           std::to_string(fingers.size()) + "/" + inhand_bench::scalarName<S>() +
                           (Model::kFingers == Dynamic ? "/runtime" : "/fixed");
  benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
    const auto inputs = inhand_bench::graspInputs<Controller>(model, fingers, 64);
    std::vector<inhand::HandData<S, Model::kFingers, Model::kMaxJoints>> data;
    for (const auto& in : inputs) {
      data.emplace_back(model);
      (void)inhand::forwardKinematics(model, data.back(), in.q);
      for (int f : fingers)
        (void)inhand::setContact(model, data.back(), f, in.contact[std::size_t(f)].point,
                                 in.contact[std::size_t(f)].normal);
      (void)inhand::computeContactJacobians(model, data.back());  // every finger in contact: kOk
    }
    inhand::HandIkOptions<S, Model::kFingers, Model::kMaxJoints> params(model);
    params.options.method = method;
    inhand::HandIkResult<S, Model::kFingers, Model::kMaxJoints> result(model);
    Eigen::Matrix<S, Eigen::Dynamic, 1, 0, Model::kMaxContactRows, 1> u;
    u.setZero(3 * model.numFingers());
    for (int i = 0; i < u.size(); ++i) u[i] = S(0.004 * ((i * 7) % 5) - 0.008);  // ~1 cm/s per contact
    std::size_t k = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const std::size_t j = k++ & 63;
      benchmark::DoNotOptimize(inhand::solveHandIk(model, data[j], u, inputs[j].q, S(0.001), params, result));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
}

template <typename Scalar>
void registerHands() {
  const auto shadow = inhand::shadowHand<Scalar>();
  const auto allegro = inhand::allegroHand<Scalar>();
  registerHandIk("shadow", shadow, inhand_bench::contactFingers(5, 5));
  registerHandIk("shadow", shadow, inhand_bench::contactFingers(5, 4));
  registerHandIk("shadow", shadow.template resized<Dynamic, Dynamic>(), inhand_bench::contactFingers(5, 5));
  registerHandIk("allegro", allegro, inhand_bench::contactFingers(4, 4));
  registerHandIk("allegro", allegro.template resized<Dynamic, Dynamic>(), inhand_bench::contactFingers(4, 4));
}

}  // namespace

int main(int argc, char** argv) {
  for (int n : {3, 4, 5}) {
    registerWdls<double>(inhand::WdlsMethod::kCholesky, false, n);
    registerWdls<double>(inhand::WdlsMethod::kSvd, false, n);
  }
  registerWdls<double>(inhand::WdlsMethod::kCholesky, true, 4);
  registerWdls<double>(inhand::WdlsMethod::kSvd, true, 4);
  registerWdls<float>(inhand::WdlsMethod::kCholesky, false, 4);
  registerWdls<float>(inhand::WdlsMethod::kSvd, false, 4);
  registerWdls<float>(inhand::WdlsMethod::kCholesky, true, 4);
  registerHands<double>();
  registerHands<float>();
  registerHandIk("shadow", inhand::shadowHand<double>(), inhand_bench::contactFingers(5, 5), inhand::WdlsMethod::kSvd);
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
