// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 04_controller_step: HierarchicalController::step() fed by hand-written
// measurements, no simulator.
//
// What it teaches (include/inhand/control/hierarchical_controller.hpp;
// docs/controller.md, docs/realtime.md):
//  * start-up, once: the constant model, the Config (gains, desired forces,
//    planner), the controller, one Input and one Output, the trajectory;
//  * each cycle: fill ControllerInput (joint angles q, one ContactMeasurement
//    per finger: valid, point, normal, force; the object pose; the time), call
//    step(), send out.q_target to the servos, look at out.status and out.flags;
//  * what the output carries: per finger the force target, the contact target
//    c*, the velocity's position and force parts, the IK report; the desired
//    object pose and the residual force of the planner;
//  * a bad measurement (a NaN contact point) is rejected, named by the status
//    (kInvalidContact) and the flags, and the command stays finite and inside
//    the joint limits; the next good measurement re-acquires the contact.
//
// The "hand" here is a few lines: ideal servos (the measured q is the last
// command), contacts on the fingertip pads of FF, MF, RF and TH with normals
// toward their centroid, the object pose that centroid, and each measured
// force the target of the cycle before (1 N at the start). So the force
// errors vanish after the first cycle (the thumb keeps the integral of that
// one cycle's error) and the position loop moves the object along a 0.5 mm
// translation in y.
//
// Run: build/examples/04_controller_step   (exit 0 when every property shown holds)
#include <cmath>
#include <cstdint>
#include <cstdio>
#include <string>

#include <inhand/inhand.hpp>

namespace {

using Model = inhand::ShadowHandModel<double>;
using Controller = inhand::HierarchicalController<double, 5, 5>;

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

std::string flagNames(std::uint32_t flags) {
  std::string out;
  for (int i = 0; i < inhand::kControllerFlagCount; ++i)
    if (flags & (1u << i))
      out += (out.empty() ? "" : "|") + std::string(inhand::toString(inhand::ControllerFlag(1u << i)));
  return out.empty() ? "-" : out;
}

// The hand-written "sensor": FK at q, the pad point of each contacting finger,
// normals fixed toward the first centroid, forces = the previous targets.
struct FakeHand {
  const Model& model;
  inhand::HandData<double, 5, 5> data;
  Eigen::VectorXd q;
  const int fingers[4] = {inhand::kShadowFF, inhand::kShadowMF, inhand::kShadowRF, inhand::kShadowTH};
  Eigen::Vector3d normal[4];
  Eigen::Vector3d start_centroid = Eigen::Vector3d::Zero();
  double force[5] = {1.0, 1.0, 1.0, 1.0, 1.0};  // [N], per finger

  FakeHand(const Model& m, const Eigen::VectorXd& q0) : model(m), data(m), q(q0) {
    start_centroid = centroid();
    for (int k = 0; k < 4; ++k) normal[k] = (start_centroid - pad(fingers[k])).normalized();
  }
  Eigen::Vector3d pad(int f) {
    const auto& chain = model.fingers[std::size_t(f)];
    return data.finger[std::size_t(f)].link.back().act(
        (chain.fingertip.center - chain.fingertip.radius * Eigen::Vector3d::UnitY()).eval());
  }
  Eigen::Vector3d centroid() {
    if (inhand::forwardKinematics(model, data, q) != inhand::Status::kOk) return Eigen::Vector3d::Zero();
    Eigen::Vector3d c = Eigen::Vector3d::Zero();
    for (int f : fingers) c += pad(f);
    return c / 4.0;
  }
  void read(Controller::Input& in, double time) {
    in.q = q;
    in.time = time;
    in.object_pose = inhand::Pose<double>();  // identity rotation
    in.object_pose.translation = centroid();  // (runs FK for pad() below)
    for (auto& c : in.contact) c.valid = false;
    for (int k = 0; k < 4; ++k) {
      auto& c = in.contact[std::size_t(fingers[k])];
      c.valid = true;
      c.point = pad(fingers[k]);
      c.normal = normal[k];
      c.force = force[fingers[k]];
    }
  }
  void write(const Controller::Output& out) {
    q = out.q_target;  // ideal servos
    for (int f = 0; f < 5; ++f)
      if (out.finger[std::size_t(f)].active) force[f] = out.finger[std::size_t(f)].force_target;
  }
};

// A grasp-like Shadow pose (fingers flexed, thumb opposing; as tests/support/spring_grasp.hpp).
Eigen::VectorXd graspPose(const Model& model) {
  Eigen::VectorXd q = model.neutralConfiguration();
  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    const std::string p = f;
    q[model.jointIndex(p + "J3")] = 0.8;
    q[model.jointIndex(p + "J2")] = 0.6;
    q[model.jointIndex(p + "J1")] = 0.4;
  }
  q[model.jointIndex("THJ5")] = 0.30;
  q[model.jointIndex("THJ4")] = 1.15;
  q[model.jointIndex("THJ3")] = 0.10;
  q[model.jointIndex("THJ2")] = 0.45;
  q[model.jointIndex("THJ1")] = 1.40;
  return q;
}

bool outputSafe(const Model& model, const Controller::Output& out) {
  const auto lo = model.lowerLimits(), hi = model.upperLimits();
  for (int i = 0; i < model.nq(); ++i)
    if (!std::isfinite(out.q_target[i]) || out.q_target[i] < lo[i] || out.q_target[i] > hi[i]) return false;
  return true;
}

}  // namespace

int main() {
  // ---- start-up: may allocate and throw ----------------------------------------
  const Model model = inhand::shadowHand<double>();
  Controller::Options config(model);  // the defaults: 1 N per finger, velocity feed-forward, kPp 0.1
  config.planner.type = inhand::ForcePlannerType::kOpposing;  // the paper's planner: the thumb (last finger) opposes
  config.period = 0.001;
  Controller controller(model, config);
  Controller::Input in(model);
  Controller::Output out(model);
  FakeHand hand(model, graspPose(model));

  const double dt = 0.001, t0 = 0.005, amplitude = 0.0005, move_time = 0.02;
  inhand::Pose<double> start;
  start.translation = hand.start_centroid;
  inhand::Pose<double> goal = start;
  goal.translation.y() += amplitude;
  Controller::Trajectory trajectory(start, t0);  // hold until t0, then 0.5 mm along y in 20 ms
  trajectory.moveTo(goal, move_time).holdFor(0.01);
  if (!controller.setTrajectory(trajectory)) {
    std::printf("the trajectory was rejected\n");
    return 1;
  }

  // ---- the loop ------------------------------------------------------------------
  std::printf("cycle  t [ms]  status        %-26s  desired dy [um]  object dy [um]  |u_FF| [mm/s]  TH target [N]\n",
              "flags");
  bool all_ok = true;
  double t = 0;
  const int cycles = 40;
  for (int k = 0; k < cycles; ++k, t += dt) {
    hand.read(in, t);
    const inhand::ControllerStatus status = controller.step(in, out);
    hand.write(out);
    all_ok = all_ok && status == inhand::ControllerStatus::kOk && outputSafe(model, out);
    if (k % 4 == 0 || k == cycles - 1 || status != inhand::ControllerStatus::kOk)
      std::printf("%5d  %6.1f  %-12s  %-26s  %15.1f  %14.1f  %13.3f  %13.3f\n", k, t * 1e3, inhand::toString(status),
                  flagNames(out.flags).c_str(), (out.desired.pose.translation.y() - start.translation.y()) * 1e6,
                  (in.object_pose.translation.y() - start.translation.y()) * 1e6,
                  out.finger[inhand::kShadowFF].velocity.total.norm() * 1e3,
                  out.finger[inhand::kShadowTH].force_target);
  }
  const double final_dy = hand.centroid().y() - start.translation.y();

  std::printf("\nlast cycle, per finger:\n");
  std::printf(
      "  finger active  force [N] target [N]  c* - c [um]  |u pos| [mm/s]  |u force| [mm/s]  IK        "
      "limit dist [rad]  sigma_min [mm]\n");
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& fo = out.finger[std::size_t(f)];
    const Eigen::Vector3d c = controller.data().finger[std::size_t(f)].contact_point;
    // limit_near: a joint within 0.05 rad of a limit (or, in contact, sigma_min < 5 mm);
    // LF rests with LFJ5 on its lower limit (0 rad): reported here, but no LimitNear flag,
    // which is raised for fingers in contact only.
    const int closest = fo.monitor.closest_joint;
    const std::string near = fo.monitor.limit_near && closest >= 0
                                 ? "  <- limit near: " + model.fingers[std::size_t(f)].joints[std::size_t(closest)].name
                                 : "";
    std::printf("  %-6s %6d  %9.3f  %9.3f  %11.2f  %14.3f  %16.3f  %-8s  %16.3f  %14.2f%s\n",
                model.fingers[std::size_t(f)].name.c_str(), int(fo.active), fo.force_measured, fo.force_target,
                fo.active ? (fo.contact_target - c).norm() * 1e6 : 0.0, fo.velocity.position_part.norm() * 1e3,
                fo.velocity.force_part.norm() * 1e3, inhand::toString(fo.ik.status), fo.monitor.joint_limit_distance,
                fo.monitor.min_singular_value * 1e3, near.c_str());
  }
  // The paper's planner: the thumb takes the others' forces projected on its
  // normal; with these normals (not collinear) a residual force remains.
  double thumb_share = 0;
  for (int k = 0; k < 3; ++k) thumb_share -= 1.0 * hand.normal[k].dot(hand.normal[3]);
  std::printf("  thumb target %.3f N = -sum_i f_i n_i . n_TH; residual force of the planner %.3f N; %d contacts\n",
              out.finger[inhand::kShadowTH].force_target, out.residual_force.norm(), out.active_contacts);

  check(all_ok, "every cycle kOk, q_target finite and inside the joint limits");
  check(out.active_contacts == 4, "four contacts controlled");
  check(std::abs(out.finger[inhand::kShadowTH].force_target - thumb_share) < 1e-9,
        "the thumb's target is the fingers' 1 N projected on its normal");
  check(std::abs(out.finger[inhand::kShadowTH].force_measured - out.finger[inhand::kShadowTH].force_target) < 1e-9,
        "measured forces at their targets (force errors zero)");
  check(std::abs(final_dy - amplitude) < 0.05e-3, "the pads' centroid moved 0.5 mm along y (within 50 um)");

  // ---- one bad input: a NaN contact point on FF ----------------------------------
  std::printf("\nbad input: FF's contact point x = NaN\n");
  hand.read(in, t);
  in.contact[inhand::kShadowFF].point.x() = std::nan("");
  const inhand::ControllerStatus bad = controller.step(in, out);
  hand.write(out);
  std::printf("  status %s, flags %s, FF active %d, active contacts %d\n", inhand::toString(bad),
              flagNames(out.flags).c_str(), int(out.finger[inhand::kShadowFF].active), out.active_contacts);
  check(bad == inhand::ControllerStatus::kInvalidContact, "step() names it: kInvalidContact");
  check((out.flags & inhand::kFlagInvalidContact) && (out.flags & inhand::kFlagContactLost),
        "flags InvalidContact and ContactLost");
  check(!out.finger[inhand::kShadowFF].active && out.active_contacts == 3, "FF is left out, the other three go on");
  check(outputSafe(model, out), "q_target still finite and inside the joint limits");

  t += dt;
  hand.read(in, t);
  const inhand::ControllerStatus again = controller.step(in, out);
  std::printf("next cycle, good input: status %s, flags %s\n", inhand::toString(again), flagNames(out.flags).c_str());
  check(again == inhand::ControllerStatus::kOk && (out.flags & inhand::kFlagContactAcquired), "FF re-acquired, kOk");

  std::printf("\n%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
