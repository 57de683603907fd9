// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
//
// 01_kinematics: forward kinematics and contact Jacobians of the Shadow hand.
//
// What it teaches:
//  * a hand is a constant model (inhand::shadowHand()) plus a workspace
//    (inhand::HandData) that every algorithm writes into;
//  * forwardKinematics() fills every link frame; the result is in the palm
//    frame (the model's reference frame);
//  * a measured contact point is attached to a fingertip with setContact()
//    (point and normal in the palm frame), and computeContactJacobians() gives
//    the 3 x n_i Jacobian of that point, the matrix the controller inverts.
//
// Run: build/examples/01_kinematics   (prints the zero pose and a grasp-like pose;
//      exit 1 if the model rejects a joint vector or a contact)
#include <cstdio>

#include <inhand/inhand.hpp>

namespace {

bool printPose(const char* title, const inhand::ShadowHandModel<double>& model, inhand::HandData<double, 5, 5>& data,
               const Eigen::VectorXd& q) {
  if (inhand::forwardKinematics(model, data, q) != inhand::Status::kOk) {
    std::printf("forward kinematics rejected the joint vector\n");
    return false;
  }
  std::printf("\n== %s ==\n", title);
  std::printf("fingertip (tip frame) positions in the palm frame [mm]:\n");
  for (int f = 0; f < model.numFingers(); ++f) {
    const Eigen::Vector3d p = data.finger[std::size_t(f)].tip.translation * 1e3;
    std::printf("  %-3s tip  x %8.3f  y %8.3f  z %8.3f\n", model.fingers[std::size_t(f)].name.c_str(), p.x(), p.y(),
                p.z());
  }
  // Attach a contact at the pad of every finger: the point of the fingertip
  // sphere facing the palm side (-y of the distal link), normal pointing out of
  // the pad (from the fingertip into an object it would touch).
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& chain = model.fingers[std::size_t(f)];
    const auto& distal = data.finger[std::size_t(f)].link.back();
    const Eigen::Vector3d pad_local = chain.fingertip.center - chain.fingertip.radius * Eigen::Vector3d::UnitY();
    const inhand::Status s =
        inhand::setContact(model, data, f, distal.act(pad_local), (-distal.rotation.col(1)).eval());
    if (s != inhand::Status::kOk) {
      std::printf("setContact(%d): %s\n", f, inhand::toString(s));
      return false;
    }
  }
  if (inhand::computeContactJacobians(model, data) != inhand::Status::kOk) return false;
  std::printf("contact Jacobians dc/dq [m/rad] (rows x, y, z; columns from the palm outward):\n");
  for (int f = 0; f < model.numFingers(); ++f) {
    const auto& fd = data.finger[std::size_t(f)];
    const auto& chain = model.fingers[std::size_t(f)];
    std::printf("  %s: contact at (%.1f, %.1f, %.1f) mm, normal (%.3f, %.3f, %.3f)\n", chain.name.c_str(),
                fd.contact_point.x() * 1e3, fd.contact_point.y() * 1e3, fd.contact_point.z() * 1e3,
                fd.contact_normal.x(), fd.contact_normal.y(), fd.contact_normal.z());
    for (int r = 0; r < 3; ++r) {
      std::printf("      ");
      for (int j = 0; j < fd.jacobian.cols(); ++j) std::printf(" %9.5f", fd.jacobian(r, j));
      std::printf("\n");
    }
  }
  return true;
}

}  // namespace

int main() {
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  std::printf("model %s: %d fingers, %d joints\n", model.name.c_str(), model.numFingers(), model.nq());

  if (!printPose("zero pose (fingers stretched)", model, data, model.neutralConfiguration())) return 1;

  // A grasp-like pose: fingers flexed, thumb rotated to oppose them.
  Eigen::VectorXd q = model.neutralConfiguration();
  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    const std::string p = f;
    q[model.jointIndex(p + "J3")] = 0.8;
    q[model.jointIndex(p + "J2")] = 0.6;
    q[model.jointIndex(p + "J1")] = 0.4;
  }
  q[model.jointIndex("THJ5")] = 0.6;
  q[model.jointIndex("THJ4")] = 1.1;
  q[model.jointIndex("THJ2")] = -0.3;
  q[model.jointIndex("THJ1")] = 0.3;
  return printPose("grasp-like pose", model, data, q) ? 0 : 1;
}
