// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 03_force_balancers: the online force planners on hand-written contacts.
//
// What it teaches (include/inhand/control/force_planner.hpp; docs/controller.md, step 4):
//  * a ForcePlanInput holds, per contact slot (here: per Shadow finger),
//    whether it is active, its unit normal n_i (fingertip into the object),
//    its point and the desired grip force; planContactForces() writes the
//    target forces f_i^t and the residual force sum f_i^t n_i and moment about
//    the object into a ForcePlanResult;
//  * the paper's planner (kOpposing) keeps every finger's desired force and
//    gives the opposing finger (the thumb) the sum of the others projected on
//    its normal: exact for collinear opposing normals, a residual otherwise;
//  * the general planner (kGeneral) solves a small box-constrained QP: targets
//    >= the desired forces, as close to them as possible, zero resultant (and
//    with balance_moment also zero moment) in least squares;
//  * on collinear normals both give the same targets; with the thumb missing
//    the paper's planner reports kInvalidParameter and falls back to the
//    desired forces.
//
// Run: build/examples/03_force_balancers   (exit 0 when every property shown holds)
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <tuple>

#include <inhand/inhand.hpp>

namespace {

using Plan = inhand::ForcePlanInput<double, 5>;  // one slot per Shadow finger (FF MF RF LF TH)
using Result = inhand::ForcePlanResult<double, 5>;
const char* const kNames[5] = {"FF", "MF", "RF", "LF", "TH"};

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

// A contact at @p point [m] (object frame = R here) with normal @p normal (normalised).
void setSlot(Plan& plan, int finger, const Eigen::Vector3d& point, const Eigen::Vector3d& normal) {
  const auto f = std::size_t(finger);
  plan.active[f] = true;
  plan.point[f] = point;
  plan.normal[f] = normal.normalized();
  plan.desired[f] = 1.0;  // the paper's 1 N per finger
}

inhand::Status runPlanner(const char* title, const inhand::ForcePlannerOptions<double>& options, const Plan& plan,
                          Result& result) {
  const inhand::Status s = inhand::planContactForces(options, plan, result);
  std::printf("  %-34s %-18s targets [N]:", title, inhand::toString(s));
  for (int f = 0; f < plan.size(); ++f)
    if (plan.active[std::size_t(f)]) std::printf(" %s %.3f", kNames[f], result.target[std::size_t(f)]);
  std::printf("\n  %-34s residual force %.2e N, moment %.2e N m\n", "", result.residual_force.norm(),
              result.residual_moment.norm());
  return s;
}

}  // namespace

int main() {
  inhand::ForcePlannerOptions<double> paper;
  paper.type = inhand::ForcePlannerType::kOpposing;
  paper.opposing_finger = inhand::kShadowTH;
  inhand::ForcePlannerOptions<double> general = paper;
  general.type = inhand::ForcePlannerType::kGeneral;
  // A near-exact balance for these exact normals. The default weight, 100,
  // leaves about 1 % of the imbalance: softer on measured (noisy) normals.
  general.balance_weight = 1e4;
  inhand::ForcePlannerOptions<double> general_moment = general;
  general_moment.balance_moment = true;

  // --- 1. A box held between three finger pads and the thumb (collinear normals).
  // Fingers on the +y face pressing along -y, thumb on the -y face pressing
  // along +y, but 10 mm higher than the fingers' mean: the forces balance, the
  // moment about x does not.
  Plan box;
  const double half = 0.02;  // half thickness of the box [m]
  setSlot(box, inhand::kShadowFF, {0.0, half, 0.02}, {0, -1, 0});
  setSlot(box, inhand::kShadowMF, {0.0, half, 0.0}, {0, -1, 0});
  setSlot(box, inhand::kShadowRF, {0.0, half, -0.02}, {0, -1, 0});
  setSlot(box, inhand::kShadowTH, {0.0, -half, 0.01}, {0, 1, 0});
  box.reference_point.setZero();  // the object origin
  std::printf("== 1. box, collinear normals, thumb 10 mm off the fingers' mean ==\n");
  Result box_paper, box_general, box_moment;
  const inhand::Status s_paper = runPlanner("paper (kOpposing):", paper, box, box_paper);
  const inhand::Status s_general = runPlanner("general (kGeneral):", general, box, box_general);
  double largest_difference = 0;
  for (std::size_t f = 0; f < 5; ++f)
    largest_difference = std::max(largest_difference, std::abs(box_general.target[f] - box_paper.target[f]));
  check(s_paper == inhand::Status::kOk && s_general == inhand::Status::kOk, "both planners kOk");
  check(std::abs(box_paper.target[inhand::kShadowTH] - 3.0) < 1e-12, "paper: the thumb takes 3 x 1 N");
  check(box_paper.residual_force.norm() < 1e-12, "paper: zero resultant on collinear normals");
  check(largest_difference < 1e-3, "general = paper on collinear normals (to 1 mN)");
  const double moment_before = box_general.residual_moment.norm();
  const inhand::Status s_moment = runPlanner("general + balance_moment:", general_moment, box, box_moment);
  check(s_moment == inhand::Status::kOk, "general with moments kOk");
  // balance_weight (1e4) trades exactness for closeness to the desired forces:
  // what is left is a small fraction of the imbalance.
  check(box_moment.residual_moment.norm() < 1e-2 * moment_before,
        "the moment about the object origin is balanced (to 1 %)");
  check(box_moment.residual_force.norm() < 1e-2, "... and the force still is (to 10 mN)");
  for (std::size_t f = 0; f < 5; ++f)
    if (box.active[f] && box_moment.target[f] < box.desired[f] - 1e-9)
      check(false, "no finger grips less than desired");

  // --- 2. A sphere (r = 30 mm) with non-collinear normals toward its centre. ----
  // Fingers spread along x over the +y half, thumb on the -y side 4 mm off
  // their middle in x (all in the plane z = 0). The normals positively span
  // the plane, so a balanced set with every force at 1 N or more exists: the
  // general planner finds it (RF, on the side the thumb's push leans away
  // from, takes more).
  Plan sphere;
  const double r = 0.03;
  const auto onSphere = [&](double x, double z, double side) {
    return Eigen::Vector3d(x, side * std::sqrt(r * r - x * x - z * z), z);
  };
  for (const auto& [finger, x, z] : {std::tuple<int, double, double>{inhand::kShadowFF, 0.012, 0.0},
                                     {inhand::kShadowMF, 0.0, 0.0},
                                     {inhand::kShadowRF, -0.012, 0.0}}) {
    const Eigen::Vector3d p = onSphere(x, z, +1);
    setSlot(sphere, finger, p, -p);  // normal from the fingertip into the object: toward the centre
  }
  const Eigen::Vector3d thumb = onSphere(0.004, 0.0, -1);
  setSlot(sphere, inhand::kShadowTH, thumb, -thumb);
  std::printf("\n== 2. sphere, normals through the centre, not collinear ==\n");
  Result sphere_paper, sphere_general;
  const inhand::Status s2_paper = runPlanner("paper (kOpposing):", paper, sphere, sphere_paper);
  const double residual_paper = sphere_paper.residual_force.norm();
  const inhand::Status s2_general = runPlanner("general (kGeneral):", general, sphere, sphere_general);
  check(s2_paper == inhand::Status::kOk && s2_general == inhand::Status::kOk, "both planners kOk");
  check(residual_paper > 0.05, "paper: a residual force remains (normals not collinear)");
  check(sphere_general.residual_force.norm() < 1e-2 * residual_paper, "general: the residual is 100x smaller");
  check(sphere_general.residual_moment.norm() < 1e-12, "normals through the centre: no moment about it");

  // --- 3. The thumb lost its contact. --------------------------------------------
  sphere.active[inhand::kShadowTH] = false;
  std::printf("\n== 3. the same sphere without the thumb ==\n");
  Result lost_paper, lost_general;
  const inhand::Status s3_paper = runPlanner("paper (kOpposing):", paper, sphere, lost_paper);
  const inhand::Status s3_general = runPlanner("general (kGeneral):", general, sphere, lost_general);
  check(s3_paper == inhand::Status::kInvalidParameter, "paper: kInvalidParameter (no opposing contact)");
  check(lost_paper.target[inhand::kShadowTH] == 0 && lost_general.target[inhand::kShadowTH] == 0,
        "an inactive contact gets no force");
  check(s3_general == inhand::Status::kOk, "general: kOk, the fingers keep 1 N (nothing left to balance them)");

  std::printf("\n%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
