// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 05_urdf_hand: loading a hand model from URDF.
//
// What it teaches (include/inhand/io/urdf.hpp; docs/urdf.md):
//  * the optional URDF loader (CMake target inhand::urdf, needs urdfdom)
//    builds a run-time-sized HandModel<double, Dynamic, Dynamic> from a URDF
//    file and one fingertip link per finger; UrdfOptions says what URDF
//    cannot (finger names, palm link, coupling names), and
//    shadowHandUrdfSpec() gives those of the shipped Shadow URDF;
//  * INHAND_URDF_DIR (defined by inhand::urdf) names the shipped URDFs'
//    folder, models/urdf/ in a build tree, share/inhand/urdf when installed;
//  * the loaded model equals the built-in shadowHand(): the same joints and
//    the same forward kinematics and contact Jacobians;
//  * resized<F, M>() turns it into a compile-time-sized model (no heap in the
//    control cycle), fits<F, M>() / sizeMismatch<F, M>() say when it cannot;
//  * loading throws inhand::UrdfError: code() classifies, what() names the
//    link or joint (here a fingertip link the URDF does not have).
//
// Run: build/examples/05_urdf_hand   (exit 0 when the URDF model equals the built-in one)
#include <algorithm>
#include <cstdio>
#include <string>

#include <inhand/inhand.hpp>
#include <inhand/io/urdf.hpp>

#ifndef INHAND_URDF_DIR
#error "INHAND_URDF_DIR must be defined (link the inhand::urdf target)"
#endif

namespace {

int failures = 0;

void check(bool ok, const char* what) {
  std::printf("  [%s] %s\n", ok ? "ok" : "FAILED", what);
  if (!ok) ++failures;
}

// Largest difference between the tip frames and the FF-pad contact Jacobians
// of two models at the same q (any sizes; the same joint order is assumed).
template <typename ModelA, typename ModelB>
double largestDifference(const ModelA& a, const ModelB& b, const Eigen::VectorXd& q) {
  inhand::HandData<double, ModelA::kFingers, ModelA::kMaxJoints> da(a);
  inhand::HandData<double, ModelB::kFingers, ModelB::kMaxJoints> db(b);
  if (inhand::forwardKinematics(a, da, q) != inhand::Status::kOk ||
      inhand::forwardKinematics(b, db, q) != inhand::Status::kOk)
    return 1e300;
  double worst = 0;
  for (int f = 0; f < a.numFingers(); ++f) {
    const auto fu = std::size_t(f);
    const auto& ta = da.finger[fu].tip;
    const auto& tb = db.finger[fu].tip;
    worst = std::max({worst, (ta.translation - tb.translation).cwiseAbs().maxCoeff(),
                      (ta.rotation - tb.rotation).cwiseAbs().maxCoeff()});
    // A contact 5 mm out along the tip frame's y, normal along it; its Jacobian.
    const Eigen::Vector3d point = ta.act(Eigen::Vector3d(0, 0.005, 0));
    const Eigen::Vector3d normal = ta.rotation.col(1);
    if (inhand::setContact(a, da, f, point, normal) != inhand::Status::kOk ||
        inhand::setContact(b, db, f, point, normal) != inhand::Status::kOk)
      return 1e300;
  }
  if (inhand::computeContactJacobians(a, da) != inhand::Status::kOk) return 1e300;
  if (inhand::computeContactJacobians(b, db) != inhand::Status::kOk) return 1e300;
  for (int f = 0; f < a.numFingers(); ++f)
    worst = std::max(worst,
                     (da.finger[std::size_t(f)].jacobian - db.finger[std::size_t(f)].jacobian).cwiseAbs().maxCoeff());
  return worst;
}

}  // namespace

int main() {
  const std::string path = std::string(INHAND_URDF_DIR) + "/shadow_hand.urdf";
  const auto builtin = inhand::shadowHand<double>();

  // --- 1. Load the shipped Shadow URDF (loading may throw: do it at start-up). ----
  std::printf("== 1. %s ==\n", path.c_str());
  inhand::HandModel<double, inhand::Dynamic, inhand::Dynamic> loaded;
  try {
    loaded = inhand::handModelFromUrdfFile(path, inhand::shadowHandUrdfSpec());
  } catch (const inhand::UrdfError& e) {
    std::printf("loading failed: %s\n", e.what());
    return 1;
  }
  std::printf("  model '%s': %d fingers, %d joints, %zu couplings, root '%s', palm '%s'\n", loaded.name.c_str(),
              loaded.numFingers(), loaded.nq(), loaded.couplings.size(), loaded.root_name.c_str(),
              loaded.palm_name.c_str());
  for (int f = 0; f < loaded.numFingers(); ++f) {
    const auto& chain = loaded.fingers[std::size_t(f)];
    std::printf("  %-2s:", chain.name.c_str());
    for (const auto& j : chain.joints) std::printf(" %s [%.3f, %.3f]", j.name.c_str(), j.lower, j.upper);
    std::printf("\n");
  }
  bool same_joints = loaded.numFingers() == builtin.numFingers() && loaded.nq() == builtin.nq();
  for (int f = 0; same_joints && f < builtin.numFingers(); ++f) {
    const auto& cl = loaded.fingers[std::size_t(f)];
    const auto& cb = builtin.fingers[std::size_t(f)];
    same_joints = cl.name == cb.name && cl.numJoints() == cb.numJoints();
    for (int j = 0; same_joints && j < cb.numJoints(); ++j) {
      const auto& a = cl.joints[std::size_t(j)];
      const auto& b = cb.joints[std::size_t(j)];
      same_joints = a.name == b.name && a.lower == b.lower && a.upper == b.upper;
    }
  }
  check(same_joints, "same fingers, joints (names, order) and limits as shadowHand()");
  check(loaded.couplings.size() == builtin.couplings.size(), "the J1-mimics-J2 joints became the J0 couplings");

  // --- 2. One forward kinematics beside the built-in model. -----------------------
  Eigen::VectorXd q = builtin.neutralConfiguration();
  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    const std::string p = f;
    q[builtin.jointIndex(p + "J3")] = 0.8;
    q[builtin.jointIndex(p + "J2")] = 0.6;
    q[builtin.jointIndex(p + "J1")] = 0.4;
  }
  q[builtin.jointIndex("THJ4")] = 1.1;
  q[builtin.jointIndex("THJ1")] = 0.3;
  std::printf("\n== 2. forward kinematics at a grasp-like pose ==\n");
  {
    inhand::HandData<double, inhand::Dynamic, inhand::Dynamic> dl(loaded);
    inhand::HandData<double, 5, 5> db(builtin);
    if (inhand::forwardKinematics(loaded, dl, q) != inhand::Status::kOk ||
        inhand::forwardKinematics(builtin, db, q) != inhand::Status::kOk) {
      std::printf("forward kinematics rejected q\n");
      return 1;
    }
    for (int f = 0; f < builtin.numFingers(); ++f) {
      const Eigen::Vector3d a = dl.finger[std::size_t(f)].tip.translation * 1e3;
      const Eigen::Vector3d b = db.finger[std::size_t(f)].tip.translation * 1e3;
      std::printf("  %-2s tip [mm]  URDF (%8.3f %8.3f %8.3f)  built-in (%8.3f %8.3f %8.3f)\n",
                  builtin.fingers[std::size_t(f)].name.c_str(), a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
    }
  }
  const double difference = largestDifference(loaded, builtin, q);
  std::printf("  largest difference of tip frames and contact Jacobians: %.2e\n", difference);
  check(difference < 1e-12, "URDF model == built-in model (to 1e-12)");

  // --- 3. Run-time to compile-time sizes. ----------------------------------------
  std::printf("\n== 3. resized<5, 5>() ==\n");
  const std::string why = loaded.sizeMismatch<5, 4>();
  std::printf("  fits<5, 4>() = %d: %s\n", int(loaded.fits<5, 4>()), why.c_str());
  check(!loaded.fits<5, 4>() && !why.empty(), "4 joints per chain is too few (LF and TH have 5)");
  check(loaded.fits<5, 5>(), "fits<5, 5>()");
  const inhand::HandModel<double, 5, 5> fixed = loaded.resized<5, 5>();  // the controller's type for this hand
  const double fixed_difference = largestDifference(fixed, builtin, q);
  std::printf("  HandModel<double, 5, 5>: largest difference to shadowHand() %.2e\n", fixed_difference);
  check(fixed_difference < 1e-12, "the compile-time-sized copy is the same hand");

  // --- 4. A clear error: a fingertip link the URDF does not have. ----------------
  std::printf("\n== 4. a missing fingertip link ==\n");
  inhand::UrdfHandSpec bad = inhand::shadowHandUrdfSpec();
  bad.fingertips[0] = "rh_ffnail";
  try {
    (void)inhand::handModelFromUrdfFile(path, bad);
    check(false, "loading with a missing link throws");
  } catch (const inhand::UrdfError& e) {
    std::printf("  UrdfError, code '%s':\n    %s\n", inhand::toString(e.code()), e.what());
    check(e.code() == inhand::UrdfErrorCode::kMissingLink, "code kMissingLink");
    check(std::string(e.what()).find("rh_ffnail") != std::string::npos, "what() names the link");
  }

  std::printf("\n%s\n", failures == 0 ? "all checks passed" : "SOME CHECKS FAILED");
  return failures == 0 ? 0 : 1;
}
