// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 02_wdls_finger: weighted damped least squares (WDLS) on one Shadow finger.
//
// What it teaches (include/inhand/ik/wdls.hpp, hand_ik.hpp; docs/inverse_kinematics.md):
//  * the controller asks each finger in contact for a contact-point velocity
//    u [m/s]; solveWdls() turns it into joint velocities q_dot [rad/s] for
//    that finger's 3 x n contact Jacobian, and fills a WdlsResult (status,
//    singular values, damping, velocity scale, residual |J q_dot - u|);
//  * near a singularity (a stretched finger) the undamped solution explodes;
//    adaptive damping switches on below sigma_min = epsilon (status kDamped)
//    and bounds |q_dot| by |u| / epsilon;
//  * joint-limit weights slow a joint that moves toward its nearer limit, and
//    velocity limits scale a too-fast q_dot down uniformly (kVelocityLimited);
//  * solveHandIk() does the same per finger for the whole hand and integrates
//    q_target = q + q_dot dt inside the joint limits: what the controller calls.
//
// Run: build/examples/02_wdls_finger   (exit 0 when every property shown holds)
#include <cmath>
#include <cstdio>

#include <inhand/inhand.hpp>

namespace {

using Model = inhand::ShadowHandModel<double>;
using Data = inhand::HandData<double, 5, 5>;
using Report = inhand::WdlsResult<double, 3>;
using FingerVector = inhand::BoundedVector<double, 5>;

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

// FF's joint angles (J4, J3, J2, J1) put into a whole-hand vector; the other
// fingers stay at the neutral pose.
Eigen::VectorXd handPose(const Model& model, double j4, double j3, double j2, double j1) {
  Eigen::VectorXd q = model.neutralConfiguration();
  q[model.jointIndex("FFJ4")] = j4;
  q[model.jointIndex("FFJ3")] = j3;
  q[model.jointIndex("FFJ2")] = j2;
  q[model.jointIndex("FFJ1")] = j1;
  return q;
}

// Forward kinematics at q, a contact on FF's pad (normal out of the pad; or,
// with @p on_axis, at the fingertip sphere's centre on the finger's axis) and
// its contact Jacobian. Returns false if the model rejects the input.
bool attachContact(const Model& model, Data& data, const Eigen::VectorXd& q, bool on_axis = false) {
  if (inhand::forwardKinematics(model, data, q) != inhand::Status::kOk) return false;
  const auto& chain = model.fingers[inhand::kShadowFF];
  const auto& distal = data.finger[inhand::kShadowFF].link.back();
  const Eigen::Vector3d local =
      on_axis ? chain.fingertip.center
              : Eigen::Vector3d(chain.fingertip.center - chain.fingertip.radius * Eigen::Vector3d::UnitY());
  if (inhand::setContact(model, data, inhand::kShadowFF, distal.act(local), (-distal.rotation.col(1)).eval()) !=
      inhand::Status::kOk)
    return false;
  if (inhand::computeContactJacobians(model, data) != inhand::Status::kOk) return false;
  return true;
}

// The per-joint inputs of FF's block: angles, limits, velocity limits, unit weights.
inhand::WdlsJoints<double, 5> fingerJoints(const Model& model, const Eigen::VectorXd& q) {
  const auto& chain = model.fingers[inhand::kShadowFF];
  const int n = chain.numJoints(), off = model.fingerOffset(inhand::kShadowFF);
  inhand::WdlsJoints<double, 5> j;
  j.q = q.segment(off, n);
  j.lower.resize(n);
  j.upper.resize(n);
  j.velocity_limit.resize(n);
  j.weight = FingerVector::Ones(n);
  for (int k = 0; k < n; ++k) {
    j.lower[k] = chain.joints[std::size_t(k)].lower;
    j.upper[k] = chain.joints[std::size_t(k)].upper;
    j.velocity_limit[k] = chain.joints[std::size_t(k)].velocity_limit;
  }
  return j;
}

void printSolve(const char* title, const FingerVector& qdot, const Report& r) {
  std::printf("%s\n", title);
  std::printf("    status %-17s damped %d  lambda %.2f mm  velocity_scale %.3f  residual %.2e m/s\n",
              inhand::toString(r.status), int(r.damped), r.lambda * 1e3, r.velocity_scale, r.residual);
  std::printf("    singular values [mm/rad] %.3f %.3f %.3f  manipulability %.3e\n", r.singular_values[0] * 1e3,
              r.singular_values[1] * 1e3, r.singular_values[2] * 1e3, r.manipulability);
  std::printf("    q_dot (J4 J3 J2 J1) [rad/s]");
  for (Eigen::Index k = 0; k < qdot.size(); ++k) std::printf(" %8.4f", qdot[k]);
  std::printf("   |q_dot| %.3f\n", qdot.norm());
}

}  // namespace

int main() {
  const Model model = inhand::shadowHand<double>();
  Data data(model);
  const Eigen::Vector3d unit_weights = Eigen::Vector3d::Ones();
  const auto& jac = data.finger[inhand::kShadowFF].jacobian;  // 3 x 4, filled by attachContact()
  FingerVector qdot;
  Report report;

  // --- 1. A well-conditioned pose: the default options solve exactly. ----------
  const Eigen::VectorXd q_grasp = handPose(model, 0.0, 0.8, 0.6, 0.4);
  if (!attachContact(model, data, q_grasp)) return 1;
  const Eigen::Vector3d u_grasp(0.0, -0.01, 0.005);  // 1 cm/s toward the palm side, 5 mm/s up [m/s]
  std::printf("== 1. FF flexed, u = (0, -10, 5) mm/s, default options ==\n");
  inhand::WdlsOptions<double> options;  // Cholesky, adaptive damping, joint-limit weights, velocity limits
  inhand::Status s = inhand::solveWdls(jac, u_grasp, fingerJoints(model, q_grasp), unit_weights, options, qdot, report);
  printSolve("  default options:", qdot, report);
  check(s == inhand::Status::kOk && report.status == s, "status kOk: far from singular, no damping, no limits hit");
  check(report.residual < 1e-9, "J q_dot = u (residual < 1e-9 m/s)");

  // --- 2. Near a singularity: the stretched finger. ----------------------------
  // Straight, the finger cannot move a point on its axis along itself (z):
  // sigma_min -> 0. (A pad point, 8.5 mm off the axis, still can: the flexion
  // joints swing it along z with that lever.) FFJ3, FFJ2 and FFJ1 flexed by a
  // hair keep the block just non-singular.
  const Eigen::VectorXd q_straight = handPose(model, 0.0, 0.002, 0.002, 0.002);
  if (!attachContact(model, data, q_straight, true)) return 1;
  const Eigen::Vector3d u_pull(0.0, 0.0, -0.01);  // pull the contact 1 cm/s toward the palm, along the finger
  std::printf("\n== 2. FF nearly straight, contact on its axis, u = (0, 0, -10) mm/s along the finger ==\n");
  inhand::WdlsOptions<double> undamped;
  undamped.damping = inhand::DampingMode::kConstant;  // lambda = 0: the plain (weighted) pseudo-inverse
  undamped.velocity_limits = false;                   // show the raw solutions
  s = inhand::solveWdls(jac, u_pull, fingerJoints(model, q_straight), unit_weights, undamped, qdot, report);
  printSolve("  undamped (kConstant, lambda = 0):", qdot, report);
  check(s == inhand::Status::kOk, "undamped: kOk (just non-singular)");
  const double undamped_norm = qdot.norm();
  inhand::WdlsOptions<double> adaptive;
  adaptive.velocity_limits = false;
  s = inhand::solveWdls(jac, u_pull, fingerJoints(model, q_straight), unit_weights, adaptive, qdot, report);
  printSolve("  adaptive damping (lambda_max = epsilon = 5 mm):", qdot, report);
  check(s == inhand::Status::kDamped && report.damped, "adaptive damping is active (kDamped)");
  check(qdot.norm() < 0.2 * undamped_norm, "damping shrinks |q_dot| at least 5x");
  check(qdot.norm() <= u_pull.norm() / adaptive.singular_region * (1 + 1e-9),
        "|q_dot| <= |u| / epsilon (the documented bound)");
  check(report.residual > 0, "the price: J q_dot != u while damped");

  // --- 3. Joint-limit weights: FFJ3 at 98 % of its range, flexing further. -----
  const auto& j3 = model.fingers[inhand::kShadowFF].joints[1];
  const double q3 = j3.lower + 0.98 * (j3.upper - j3.lower);
  const Eigen::VectorXd q_limit = handPose(model, 0.0, q3, 0.6, 0.4);
  if (!attachContact(model, data, q_limit)) return 1;
  const Eigen::Vector3d u_flex = jac.col(1) * 0.5;  // the contact velocity of FFJ3 flexing at 0.5 rad/s
  std::printf("\n== 3. FFJ3 at %.3f rad (98 %% of [%.3f, %.3f]), u = FFJ3's own direction ==\n", q3, j3.lower,
              j3.upper);
  inhand::WdlsOptions<double> no_limits;
  no_limits.joint_limit_weighting = false;
  s = inhand::solveWdls(jac, u_flex, fingerJoints(model, q_limit), unit_weights, no_limits, qdot, report);
  printSolve("  without joint-limit weights:", qdot, report);
  const double j3_free = qdot[1];
  const inhand::Status s_free = s;
  s = inhand::solveWdls(jac, u_flex, fingerJoints(model, q_limit), unit_weights, options, qdot, report);
  printSolve("  with joint-limit weights (default):", qdot, report);
  check(s_free == inhand::Status::kOk && s == inhand::Status::kOk, "both solves kOk");
  check(j3_free > 0 && qdot[1] < 0.5 * j3_free, "FFJ3 moves toward its limit at least 2x slower");
  check(report.residual < 1e-6, "the other joints still deliver u");

  // --- 4. Velocity limits: a 0.5 m/s request on the flexed finger. --------------
  if (!attachContact(model, data, q_grasp)) return 1;
  const Eigen::Vector3d u_fast = u_grasp * 50.0;
  std::printf("\n== 4. FF flexed, u = (0, -500, 250) mm/s: faster than the joints can go ==\n");
  s = inhand::solveWdls(jac, u_fast, fingerJoints(model, q_grasp), unit_weights, options, qdot, report);
  printSolve("  default options:", qdot, report);
  const auto limits = fingerJoints(model, q_grasp).velocity_limit;
  const double worst_ratio = (qdot.cwiseAbs().array() / limits.array()).maxCoeff();
  check(s == inhand::Status::kVelocityLimited && report.velocity_scale < 1,
        "status kVelocityLimited, q_dot scaled by velocity_scale < 1");
  check(std::abs(worst_ratio - 1.0) < 1e-9, "the fastest joint runs exactly at its limit");

  // --- 5. The hand solve: the same block inside solveHandIk(). ------------------
  // Only FF has a contact (the others hold): q_target = q + q_dot dt, clamped.
  if (!attachContact(model, data, q_grasp)) return 1;
  inhand::HandIkOptions<double, 5, 5> params(model);
  inhand::HandIkResult<double, 5, 5> result(model);
  Eigen::VectorXd u_hand = Eigen::VectorXd::Zero(3 * model.numFingers());
  u_hand.segment<3>(3 * inhand::kShadowFF) = u_grasp;
  const double dt = 0.001;
  const inhand::Status hand_status = inhand::solveHandIk(model, data, u_hand, q_grasp, dt, params, result);
  std::printf("\n== 5. solveHandIk(), FF in contact, dt = 1 ms: %s ==\n", inhand::toString(hand_status));
  for (int f = 0; f < model.numFingers(); ++f)
    std::printf("  %-2s %s\n", model.fingers[std::size_t(f)].name.c_str(),
                inhand::toString(result.finger[std::size_t(f)].status));
  s = inhand::solveWdls(jac, u_grasp, fingerJoints(model, q_grasp), unit_weights, options, qdot, report);
  check(s == inhand::Status::kOk, "the single-block solve kOk");
  const int off = model.fingerOffset(inhand::kShadowFF);
  check(hand_status == inhand::Status::kOk, "hand solve kOk");
  check((result.qdot.segment(off, 4) - qdot).norm() < 1e-12, "FF's q_dot equals the single-block solve");
  check((result.qdot.norm() - qdot.norm()) < 1e-12, "the fingers without contact hold (q_dot = 0)");
  check((result.q_target - (q_grasp + dt * result.qdot)).norm() < 1e-12, "q_target = q + q_dot dt");

  std::printf("\n%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
