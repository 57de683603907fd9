// Families of the controller's parts, each alone on grasp inputs of the
// Shadow hand: pose error, the finger motion solver (object step + contact
// targets), the force planners (opposing, general, general with moment
// balance; 4 and 5 contacts), the composite position/force law, the state
// monitor and the trajectory. double and float.
// Names: Family/case/scalar/fixed; counter allocs_per_iter.
#include <string>
#include <type_traits>
#include <vector>

#include "bench_support.hpp"

namespace {

template <typename Scalar>
std::string tail() {
  return std::string("/") + (std::is_same<Scalar, float>::value ? "float" : "double") + "/fixed";
}

template <typename Scalar>
using Controller = inhand::HierarchicalController<Scalar, 5, 5>;

template <typename Scalar>
std::vector<typename Controller<Scalar>::Input> shadowInputs(int contacts) {
  return inhand_bench::graspInputs<Controller<Scalar>>(inhand::shadowHand<Scalar>(),
                                                       inhand_bench::contactFingers(5, contacts), 256);
}

template <typename Scalar>
void registerParts() {
  using Pose = inhand::Pose<Scalar>;
  using V3 = inhand::Vector3<Scalar>;
  const std::string sfx = tail<Scalar>();

  benchmark::RegisterBenchmark(("PoseError/object" + sfx).c_str(), [](benchmark::State& state) {
    const auto in = shadowInputs<Scalar>(5);
    Pose desired = in[0].object_pose;
    desired.translation += V3(Scalar(0.001), Scalar(0), Scalar(0));
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      benchmark::DoNotOptimize(inhand::poseError(desired, in[i++ & 255].object_pose));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });

  benchmark::RegisterBenchmark(("FingerMotion/5_contacts" + sfx).c_str(), [](benchmark::State& state) {
    const auto in = shadowInputs<Scalar>(5);
    Pose desired = in[0].object_pose;
    desired.translation += V3(Scalar(0.0005), Scalar(0), Scalar(0));
    const inhand::FingerMotionOptions<Scalar> options;
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const auto& x = in[i++ & 255];
      const auto step = inhand::objectStep(desired, x.object_pose, Scalar(0.001), options);
      for (const auto& c : x.contact) benchmark::DoNotOptimize(inhand::contactTarget(c.point, x.object_pose, step));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });

  for (int contacts : {4, 5}) {
    for (int kind = 0; kind < 3; ++kind) {
      const char* names[] = {"opposing", "general", "general_moment"};
      const std::string name =
          std::string("ForcePlanner/") + names[kind] + "_" + std::to_string(contacts) + "_contacts" + sfx;
      benchmark::RegisterBenchmark(name.c_str(), [=](benchmark::State& state) {
        const auto in = shadowInputs<Scalar>(contacts);
        inhand::ForcePlannerOptions<Scalar> options;
        options.type = kind == 0 ? inhand::ForcePlannerType::kOpposing : inhand::ForcePlannerType::kGeneral;
        options.opposing_finger = 4;
        options.balance_moment = kind == 2;
        std::vector<inhand::ForcePlanInput<Scalar, 5>> plans(in.size());
        inhand::ForcePlanResult<Scalar, 5> planned;
        for (std::size_t k = 0; k < in.size(); ++k) {
          for (std::size_t f = 0; f < 5; ++f) {
            plans[k].active[f] = in[k].contact[f].valid;
            plans[k].normal[f] = in[k].contact[f].normal;
            plans[k].point[f] = in[k].contact[f].point;
            plans[k].desired[f] = Scalar(1);
          }
          plans[k].reference_point = in[k].object_pose.translation;
        }
        std::size_t i = 0;
        inhand_bench::AllocationScope allocs;
        for (auto _ : state) {
          benchmark::DoNotOptimize(inhand::planContactForces(options, plans[i++ & 255], planned));
          benchmark::ClobberMemory();
        }
        allocs.report(state);
      });
    }
  }

  benchmark::RegisterBenchmark(("Composite/one_contact" + sfx).c_str(), [](benchmark::State& state) {
    const auto in = shadowInputs<Scalar>(5);
    const inhand::CompositeGains<Scalar> gains;
    inhand::CompositeState<Scalar> s;
    const V3 target = in[0].contact[0].point + V3(Scalar(1e-5), Scalar(0), Scalar(0));
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const auto& c = in[i++ & 255].contact[0];
      benchmark::DoNotOptimize(
          inhand::compositeControl(gains, c.point, target, c.normal, Scalar(1), c.force, Scalar(0.001), s));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });

  benchmark::RegisterBenchmark(("StateMonitor/5_fingers" + sfx).c_str(), [](benchmark::State& state) {
    const auto model = inhand::shadowHand<Scalar>();
    const auto in = shadowInputs<Scalar>(5);
    const inhand::StateMonitorOptions<Scalar> options;
    inhand::WdlsResult<Scalar, 3> report;
    report.singular_values = V3(Scalar(0.08), Scalar(0.04), Scalar(0.02));
    report.manipulability = Scalar(6.4e-5);
    inhand::FingerMonitor<Scalar> out;
    std::size_t i = 0;
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      const auto& x = in[i++ & 255];
      for (int f = 0; f < 5; ++f) {
        inhand::monitorFinger(model.fingers[std::size_t(f)],
                              x.q.segment(model.fingerOffset(f), model.fingers[std::size_t(f)].numJoints()), true,
                              report, options, out);
        benchmark::DoNotOptimize(out);
      }
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });

  benchmark::RegisterBenchmark(("Trajectory/translate_rotate" + sfx).c_str(), [](benchmark::State& state) {
    const auto in = shadowInputs<Scalar>(5);
    const Pose start = in[0].object_pose;
    Pose moved = start;
    moved.translation += V3(Scalar(0), Scalar(0.005), Scalar(0));
    Pose turned = moved;
    turned.rotation = inhand::expSO3<Scalar>(V3(Scalar(-0.2), Scalar(0), Scalar(0))) * moved.rotation;
    inhand::ObjectTrajectory<Scalar, 16> traj(start, Scalar(0));
    traj.moveTo(moved, Scalar(1)).holdFor(Scalar(0.5)).moveTo(turned, Scalar(1)).moveTo(start, Scalar(1));
    Scalar t = Scalar(0);
    inhand_bench::AllocationScope allocs;
    for (auto _ : state) {
      benchmark::DoNotOptimize(traj.evaluate(t));
      t = t > Scalar(3.5) ? Scalar(0) : Scalar(t + Scalar(0.001));
      benchmark::ClobberMemory();
    }
    allocs.report(state);
  });
}

}  // namespace

int main(int argc, char** argv) {
  registerParts<double>();
  registerParts<float>();
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
