// Shared by the benchmark programs: the hands (built-in and generated), a
// grasp-like input stream for step(), and allocation counting around a
// measured loop. Benchmark code only.
#pragma once

#include <benchmark/benchmark.h>

#include <cmath>
#include <random>
#include <string>
#include <type_traits>
#include <vector>

#include <inhand/inhand.hpp>

#include "allocation_counter.hpp"  // replaces the global operator new: one translation unit per program

namespace inhand_bench {

inline constexpr double kPi = 3.14159265358979323846;

/// "double" or "float".
template <typename Scalar>
const char* scalarName() {
  return std::is_same<Scalar, float>::value ? "float" : "double";
}

/// The "/scalar/sizing" tail of a benchmark name for hands of type @p Model.
template <typename Model>
std::string suffix() {
  return std::string("/") + scalarName<typename Model::Scalar>() +
         (Model::kFingers == inhand::Dynamic ? "/runtime" : "/fixed");
}

/// A hand generated from the same templates for the scaling families: F
/// fingers of J joints each (an abduction joint about y, then J - 1 flexion
/// joints about x, phalanges 45, 30, 25, 20, 18 mm), side by side along the
/// palm's x; the last finger is a thumb facing the others across the palm.
/// Fingers/MaxJoints may be inhand::Dynamic (then @p fingers, @p joints count).
template <typename Scalar, int Fingers, int MaxJoints>
inhand::HandModel<Scalar, Fingers, MaxJoints> generatedHand(int fingers = Fingers, int joints = MaxJoints) {
  using Model = inhand::HandModel<Scalar, Fingers, MaxJoints>;
  Model m(fingers);
  m.name = "generated_" + std::to_string(fingers) + "x" + std::to_string(joints);
  const double phalanx[] = {0.045, 0.030, 0.025, 0.020, 0.018, 0.016, 0.015};
  for (int f = 0; f < fingers; ++f) {
    auto& c = m.fingers[std::size_t(f)];
    const bool thumb = f == fingers - 1 && fingers > 1;
    c.name = thumb ? "TH" : "F" + std::to_string(f);
    for (int j = 0; j < joints; ++j) {
      inhand::RevoluteJoint<Scalar> jt;
      jt.name = c.name + "J" + std::to_string(j);
      jt.link_name = c.name + "_link" + std::to_string(j);
      if (j == 0) {
        const double x = thumb ? 0.0 : 0.022 * (f - 0.5 * (fingers - 2));
        jt.origin.translation = inhand::Vector3<Scalar>(Scalar(x), Scalar(thumb ? -0.07 : 0.0), Scalar(0.09));
        if (thumb)
          jt.origin.rotation = inhand::rotationAboutAxis<Scalar>(inhand::Vector3<Scalar>::UnitZ(), Scalar(kPi));
        jt.axis = inhand::Vector3<Scalar>::UnitY();
        jt.lower = Scalar(-0.35);
        jt.upper = Scalar(0.35);
      } else {
        jt.origin.translation = inhand::Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(j == 1 ? 0.0 : phalanx[j - 2]));
        jt.axis = inhand::Vector3<Scalar>::UnitX();
        jt.lower = Scalar(0);
        jt.upper = Scalar(1.57);
      }
      jt.velocity_limit = Scalar(4);
      c.joints.push_back(jt);
    }
    const double distal = phalanx[joints >= 2 ? joints - 2 : 0];  // length of the distal phalanx
    c.tip.translation = inhand::Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(distal + 0.01));
    c.fingertip.center = inhand::Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(distal));
    c.fingertip.radius = Scalar(0.008);
  }
  m.checkValid();
  return m;
}

/// Fingers in contact for @p contacts contacts: the first contacts - 1 fingers
/// and the opposing last one (Shadow, 4 contacts: FF, MF, RF, TH).
inline std::vector<int> contactFingers(int num_fingers, int contacts) {
  std::vector<int> f;
  for (int i = 0; i < contacts - 1; ++i) f.push_back(i);
  f.push_back(num_fingers - 1);
  return f;
}

/// A grasp-like pose: every joint at 45 % of its range (fingers half flexed).
template <typename Model>
typename Model::JointVector graspPose(const Model& model) {
  using S = typename Model::Scalar;
  const auto lo = model.lowerLimits(), hi = model.upperLimits();
  typename Model::JointVector q = model.neutralConfiguration();
  for (int i = 0; i < model.nq(); ++i) q[i] = lo[i] + S(0.45) * (hi[i] - lo[i]);
  return q;
}

/// A stream of @p n realistic, changing step() inputs (1 kHz): joint angles
/// breathing around graspPose() by +-0.05 rad, the contacts on the pads of
/// @p fingers with normals toward their centroid, forces 1 +- 0.2 N, an object
/// pose drifting by +-1 mm and +-0.02 rad.
template <typename Controller>
std::vector<typename Controller::Input> graspInputs(const typename Controller::Model& model,
                                                    const std::vector<int>& fingers, int n) {
  using S = typename Controller::Model::Scalar;
  using V3 = inhand::Vector3<S>;
  inhand::HandData<S, Controller::Model::kFingers, Controller::Model::kMaxJoints> data(model);
  const auto q0 = graspPose(model);
  std::vector<typename Controller::Input> out;
  out.reserve(std::size_t(n));
  for (int k = 0; k < n; ++k) {
    typename Controller::Input in(model);
    in.q = q0;
    for (int i = 0; i < model.nq(); ++i) in.q[i] += S(0.05 * std::sin(2 * kPi * k / 500.0 + 0.7 * i));
    (void)inhand::forwardKinematics(model, data, in.q);
    V3 centroid = V3::Zero();
    for (int f : fingers)
      centroid += data.finger[std::size_t(f)].link.back().act(model.fingers[std::size_t(f)].fingertip.center);
    centroid /= S(fingers.size());
    for (int f : fingers) {
      const auto& c = model.fingers[std::size_t(f)];
      const V3 center = data.finger[std::size_t(f)].link.back().act(c.fingertip.center);
      auto& m = in.contact[std::size_t(f)];
      m.valid = true;
      m.normal = (centroid - center).normalized();
      m.point = center + c.fingertip.radius * m.normal;
      m.force = S(1.0 + 0.2 * std::sin(2 * kPi * k / 300.0 + f));
    }
    in.object_pose.translation =
        centroid + V3(S(1e-3 * std::sin(2 * kPi * k / 700.0)), S(1e-3 * std::cos(2 * kPi * k / 900.0)), S(0));
    in.object_pose.rotation = inhand::expSO3<S>(V3(S(0.02 * std::sin(2 * kPi * k / 800.0)), S(0), S(0)));
    in.time = S(1e-3 * k);
    out.push_back(in);
  }
  return out;
}

/// Counts heap allocations from construction to report(), which stores them
/// per iteration as the counter "allocs_per_iter".
class AllocationScope {
 public:
  AllocationScope() : start_(inhand_test::g_allocations) { ++inhand_test::g_counting; }
  ~AllocationScope() { stop(); }
  void stop() {
    if (counting_) {
      --inhand_test::g_counting;
      counting_ = false;
    }
  }
  void report(benchmark::State& state) {
    stop();
    const double n = state.iterations() > 0 ? double(state.iterations()) : 1.0;
    state.counters["allocs_per_iter"] = double(inhand_test::g_allocations - start_) / n;
  }

 private:
  long start_;
  bool counting_ = true;
};

}  // namespace inhand_bench
