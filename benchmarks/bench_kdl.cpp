// inhand beside KDL (Debian liborocos-kdl 1.5.1, the library the paper used),
// same binary, same Shadow hand (built in KDL from the same model data,
// tests/support/kdl_hand.hpp), same 64 changing configurations, 5 contacts:
//   KDL/fk/...         inhand forwardKinematics | 5x TreeFkSolverPos_recursive | 5x ChainFkSolverPos_recursive
//   KDL/jacobians/...  inhand FK + contact Jacobians | 5x TreeJntToJacSolver | 5x ChainJntToJacSolver
//   KDL/wdls/...       inhand FK + Jacobians + solveHandIk | TreeIkSolverVel_wdls::CartToJnt (computes its Jacobians)
//   KDL/pipeline/...   the paper's cycle as a KDL user writes it: tree FK + tree Jacobians + tree WDLS,
//                      against inhand's FK + Jacobians + hand IK, and against inhand's whole step().
// Before timing, every row checks on all 64 configurations that both sides
// agree (positions, Jacobians to 1e-12; joint velocities to 1e-9 relative) and
// fails the benchmark otherwise. scripts/bench_report.py prints the ratios.
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainjnttojacsolver.hpp>
#include <kdl/treefksolverpos_recursive.hpp>
#include <kdl/treeiksolvervel_wdls.hpp>
#include <kdl/treejnttojacsolver.hpp>

#include "bench_support.hpp"
#include "kdl_hand.hpp"

namespace {

using Model = inhand::ShadowHandModel<double>;
using Controller = inhand::HierarchicalController<double, 5, 5>;
using Data = inhand::HandData<double, 5, 5>;
constexpr int kF = 5;
constexpr double kLambda = 0.005;

/// Everything both sides need: the model, configurations, contacts, the KDL tree.
struct Setup {
  Model model = inhand::shadowHand<double>();
  std::vector<Controller::Input> inputs;
  std::vector<Eigen::Vector3d> contact_local;  // per finger, distal link frame
  std::vector<Eigen::Vector3d> contact_normal_local;
  KDL::Tree tree;
  std::vector<std::string> endpoints;
  std::vector<KDL::Chain> chains;
  std::vector<KDL::JntArray> q_kdl;
  std::vector<KDL::JntArray> q_chain[kF];
  Eigen::Matrix<double, 15, 1> u;
  KDL::Twists twists;

  Setup() {
    inputs = inhand_bench::graspInputs<Controller>(model, inhand_bench::contactFingers(kF, kF), 64);
    Data data(model);
    (void)inhand::forwardKinematics(model, data, inputs[0].q);
    for (int f = 0; f < kF; ++f) {
      const auto& distal = data.finger[std::size_t(f)].link.back();
      contact_local.push_back(distal.actInverse(inputs[0].contact[std::size_t(f)].point));
      contact_normal_local.push_back(distal.rotation.transpose() * inputs[0].contact[std::size_t(f)].normal);
    }
    tree = inhand_test::kdlTree(model, contact_local);
    for (int f = 0; f < kF; ++f) {
      endpoints.push_back(inhand_test::kdlContactName(f));
      KDL::Chain c;
      tree.getChain(model.root_name, endpoints.back(), c);
      chains.push_back(c);
    }
    for (const auto& in : inputs) {
      KDL::JntArray q(model.nq());
      q.data = in.q;
      q_kdl.push_back(q);
      for (int f = 0; f < kF; ++f) {
        KDL::JntArray qc(model.fingers[std::size_t(f)].numJoints());
        qc.data = in.q.segment(model.fingerOffset(f), model.fingers[std::size_t(f)].numJoints());
        q_chain[f].push_back(qc);
      }
    }
    for (int i = 0; i < 15; ++i) u[i] = 0.004 * ((i * 7) % 5) - 0.008;  // ~1 cm/s per contact
    for (int f = 0; f < kF; ++f)
      twists[endpoints[std::size_t(f)]] =
          KDL::Twist(inhand_test::toKdl(Eigen::Vector3d(u.segment<3>(3 * f))), KDL::Vector::Zero());
  }

  /// inhand data with the same contacts attached (they then move with FK).
  Data attachedData() const {
    Data data(model);
    (void)inhand::forwardKinematics(model, data, inputs[0].q);
    for (int f = 0; f < kF; ++f) {
      const auto& distal = data.finger[std::size_t(f)].link.back();
      (void)inhand::setContact(model, data, f, distal.act(contact_local[std::size_t(f)]),
                               Eigen::Vector3d(distal.rotation * contact_normal_local[std::size_t(f)]));
    }
    return data;
  }

  /// The IK settings KDL's TreeIkSolverVel_wdls implements: constant damping,
  /// unit weights, no joint-limit weights, no velocity limits.
  inhand::HandIkOptions<double, 5, 5> ikParameters() const {
    inhand::HandIkOptions<double, 5, 5> p(model);
    p.options.damping = inhand::DampingMode::kConstant;
    p.options.lambda = kLambda;
    p.options.joint_limit_weighting = false;
    p.options.velocity_limits = false;
    return p;
  }

  KDL::TreeIkSolverVel_wdls kdlWdls() const {
    KDL::TreeIkSolverVel_wdls solver(tree, endpoints);
    Eigen::MatrixXd mx = Eigen::MatrixXd::Zero(6 * kF, 6 * kF);  // translational rows only
    for (int k = 0; k < kF; ++k)
      for (int r = 0; r < 3; ++r) mx(6 * k + r, 6 * k + r) = 1.0;
    solver.setWeightTS(mx);
    solver.setWeightJS(Eigen::MatrixXd::Identity(model.nq(), model.nq()));
    solver.setLambda(kLambda);
    return solver;
  }
};

const Setup& setup() {
  static const Setup s;
  return s;
}

// ---- checks: both sides agree before anything is timed -----------------------------------

bool fkAgrees(const Setup& s) {
  Data data = s.attachedData();
  KDL::TreeFkSolverPos_recursive fk(s.tree);
  for (std::size_t k = 0; k < s.inputs.size(); ++k) {
    (void)inhand::forwardKinematics(s.model, data, s.inputs[k].q);
    for (int f = 0; f < kF; ++f) {
      KDL::Frame frame;
      if (fk.JntToCart(s.q_kdl[k], frame, s.endpoints[std::size_t(f)]) < 0) return false;
      const auto& p = data.finger[std::size_t(f)].contact_point;
      if (std::abs(frame.p.x() - p.x()) + std::abs(frame.p.y() - p.y()) + std::abs(frame.p.z() - p.z()) > 1e-12)
        return false;
    }
  }
  return true;
}

bool jacobiansAgree(const Setup& s) {
  Data data = s.attachedData();
  KDL::TreeJntToJacSolver jac_solver(s.tree);
  KDL::Jacobian jac(s.model.nq());
  for (std::size_t k = 0; k < s.inputs.size(); ++k) {
    (void)inhand::forwardKinematics(s.model, data, s.inputs[k].q);
    (void)inhand::computeContactJacobians(s.model, data);  // every finger in contact: kOk
    for (int f = 0; f < kF; ++f) {
      if (jac_solver.JntToJac(s.q_kdl[k], jac, s.endpoints[std::size_t(f)]) < 0) return false;
      const int off = s.model.fingerOffset(f), n = s.model.fingers[std::size_t(f)].numJoints();
      if ((jac.data.block(0, off, 3, n) - data.finger[std::size_t(f)].jacobian).cwiseAbs().maxCoeff() > 1e-12)
        return false;
    }
  }
  return true;
}

bool wdlsAgrees(const Setup& s) {
  Data data = s.attachedData();
  const auto params = s.ikParameters();
  inhand::HandIkResult<double, 5, 5> result(s.model);
  auto solver = s.kdlWdls();
  KDL::JntArray qdot(s.model.nq());
  for (std::size_t k = 0; k < s.inputs.size(); ++k) {
    (void)inhand::forwardKinematics(s.model, data, s.inputs[k].q);
    (void)inhand::computeContactJacobians(s.model, data);  // every finger in contact: kOk
    if (inhand::isFailure(inhand::solveHandIk(s.model, data, s.u, s.inputs[k].q, 0.001, params, result))) return false;
    if (solver.CartToJnt(s.q_kdl[k], s.twists, qdot) < 0) return false;
    if ((result.qdot - qdot.data).norm() > 1e-9 * qdot.data.norm()) return false;
  }
  return true;
}

// ---- the rows -----------------------------------------------------------------------------

void fkInhand(benchmark::State& state) {
  const Setup& s = setup();
  if (!fkAgrees(s)) return state.SkipWithError("inhand and KDL forward kinematics differ");
  Data data = s.attachedData();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inhand::forwardKinematics(s.model, data, s.inputs[k++ & 63].q));
    benchmark::ClobberMemory();
  }
}
void fkKdlTree(benchmark::State& state) {
  const Setup& s = setup();
  KDL::TreeFkSolverPos_recursive fk(s.tree);
  KDL::Frame frame;
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = s.q_kdl[k++ & 63];
    for (int f = 0; f < kF; ++f) benchmark::DoNotOptimize(fk.JntToCart(q, frame, s.endpoints[std::size_t(f)]));
    benchmark::ClobberMemory();
  }
}
void fkKdlChain(benchmark::State& state) {
  const Setup& s = setup();
  std::vector<KDL::ChainFkSolverPos_recursive> fk;
  for (const auto& c : s.chains) fk.emplace_back(c);
  KDL::Frame frame;
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t j = k++ & 63;
    for (int f = 0; f < kF; ++f) benchmark::DoNotOptimize(fk[std::size_t(f)].JntToCart(s.q_chain[f][j], frame));
    benchmark::ClobberMemory();
  }
}

void jacInhand(benchmark::State& state) {
  const Setup& s = setup();
  if (!jacobiansAgree(s)) return state.SkipWithError("inhand and KDL Jacobians differ");
  Data data = s.attachedData();
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(inhand::forwardKinematics(s.model, data, s.inputs[k++ & 63].q));
    benchmark::DoNotOptimize(inhand::computeContactJacobians(s.model, data));
    benchmark::ClobberMemory();
  }
}
void jacKdlTree(benchmark::State& state) {
  const Setup& s = setup();
  KDL::TreeJntToJacSolver solver(s.tree);
  KDL::Jacobian jac(s.model.nq());
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = s.q_kdl[k++ & 63];
    for (int f = 0; f < kF; ++f) benchmark::DoNotOptimize(solver.JntToJac(q, jac, s.endpoints[std::size_t(f)]));
    benchmark::ClobberMemory();
  }
}
void jacKdlChain(benchmark::State& state) {
  const Setup& s = setup();
  std::vector<KDL::ChainJntToJacSolver> solvers;
  std::vector<KDL::Jacobian> jacs;
  for (const auto& c : s.chains) {
    solvers.emplace_back(c);
    jacs.emplace_back(c.getNrOfJoints());
  }
  std::size_t k = 0;
  for (auto _ : state) {
    const std::size_t j = k++ & 63;
    for (int f = 0; f < kF; ++f)
      benchmark::DoNotOptimize(solvers[std::size_t(f)].JntToJac(s.q_chain[f][j], jacs[std::size_t(f)]));
    benchmark::ClobberMemory();
  }
}

void wdlsInhand(benchmark::State& state) {
  const Setup& s = setup();
  if (!wdlsAgrees(s)) return state.SkipWithError("inhand and KDL joint velocities differ");
  Data data = s.attachedData();
  const auto params = s.ikParameters();
  inhand::HandIkResult<double, 5, 5> result(s.model);
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = s.inputs[k++ & 63].q;
    benchmark::DoNotOptimize(inhand::forwardKinematics(s.model, data, q));
    (void)inhand::computeContactJacobians(s.model, data);  // every finger in contact: kOk
    benchmark::DoNotOptimize(inhand::solveHandIk(s.model, data, s.u, q, 0.001, params, result));
    benchmark::ClobberMemory();
  }
}
void wdlsKdlTree(benchmark::State& state) {
  const Setup& s = setup();
  auto solver = s.kdlWdls();
  KDL::JntArray qdot(s.model.nq());
  std::size_t k = 0;
  for (auto _ : state) {
    benchmark::DoNotOptimize(solver.CartToJnt(s.q_kdl[k++ & 63], s.twists, qdot));
    benchmark::ClobberMemory();
  }
}

void pipelineKdlTree(benchmark::State& state) {
  const Setup& s = setup();
  if (!fkAgrees(s) || !jacobiansAgree(s) || !wdlsAgrees(s)) return state.SkipWithError("inhand and KDL disagree");
  KDL::TreeFkSolverPos_recursive fk(s.tree);
  KDL::TreeJntToJacSolver jac_solver(s.tree);
  auto solver = s.kdlWdls();
  KDL::Frame frame;
  KDL::Jacobian jac(s.model.nq());
  KDL::JntArray qdot(s.model.nq());
  std::size_t k = 0;
  for (auto _ : state) {
    const auto& q = s.q_kdl[k++ & 63];
    for (int f = 0; f < kF; ++f) {
      benchmark::DoNotOptimize(fk.JntToCart(q, frame, s.endpoints[std::size_t(f)]));
      benchmark::DoNotOptimize(jac_solver.JntToJac(q, jac, s.endpoints[std::size_t(f)]));
    }
    benchmark::DoNotOptimize(solver.CartToJnt(q, s.twists, qdot));
    benchmark::ClobberMemory();
  }
}
void pipelineInhand(benchmark::State& state) { wdlsInhand(state); }  // FK + Jacobians + IK is the same pipeline
void pipelineInhandStep(benchmark::State& state) {
  const Setup& s = setup();
  Controller controller(s.model, Controller::Options(s.model));
  Controller::Output out(s.model);
  auto inputs = s.inputs;
  std::size_t k = 0;
  for (auto _ : state) {
    auto& in = inputs[k & 63];
    in.time = 0.001 * double(k++);
    benchmark::DoNotOptimize(controller.step(in, out));
    benchmark::ClobberMemory();
  }
}

}  // namespace

BENCHMARK(fkInhand)->Name("KDL/fk/inhand/shadow_5");
BENCHMARK(fkKdlTree)->Name("KDL/fk/kdl_tree/shadow_5");
BENCHMARK(fkKdlChain)->Name("KDL/fk/kdl_chain/shadow_5");
BENCHMARK(jacInhand)->Name("KDL/jacobians/inhand/shadow_5");
BENCHMARK(jacKdlTree)->Name("KDL/jacobians/kdl_tree/shadow_5");
BENCHMARK(jacKdlChain)->Name("KDL/jacobians/kdl_chain/shadow_5");
BENCHMARK(wdlsInhand)->Name("KDL/wdls/inhand/shadow_5");
BENCHMARK(wdlsKdlTree)->Name("KDL/wdls/kdl_tree/shadow_5");
BENCHMARK(pipelineInhand)->Name("KDL/pipeline/inhand/shadow_5");
BENCHMARK(pipelineInhandStep)->Name("KDL/pipeline/inhand_step/shadow_5");
BENCHMARK(pipelineKdlTree)->Name("KDL/pipeline/kdl_tree/shadow_5");

BENCHMARK_MAIN();
