// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The Shadow Dexterous Hand E3M5 (right) as data.
///
/// Kinematics: google-deepmind/mujoco_menagerie `shadow_hand/right_hand.xml`
/// (Apache-2.0); tip frames, velocity and effort limits: shadow-robot/sr_common
/// `sr_description` (BSD-3-Clause), as tabulated in shared/reference/hand_kinematics.md.
/// Fingertip contact spheres are an approximation made here (see docs/conventions.md).
#pragma once

#include "inhand/kinematics/hand_model.hpp"
#include "inhand/models/model_builder.hpp"

namespace inhand {

/// Shadow hand model type: 5 chains of at most 5 joints.
template <typename Scalar = double>
using ShadowHandModel = HandModel<Scalar, 5, 5>;

/// Finger order of shadowHand(): first finger, middle, ring, little, thumb.
enum ShadowFinger : int { kShadowFF = 0, kShadowMF = 1, kShadowRF = 2, kShadowLF = 3, kShadowTH = 4 };

/// Where the finger tip frames sit on the distal links.
enum class ShadowTipFrame {
  kUrdf,  ///< 26 mm (thumb 27.5 mm) along the distal link: sr_description's fftip/thtip.
  kPad,   ///< 29.5 mm for the fingers (on the pad surface, sr_common 2019 branch); thumb 27.5 mm.
};

/// Options of shadowHand().
struct ShadowHandOptions {
  /// Include WRJ2 and WRJ1 as mount joints; the reference frame is then the
  /// forearm (rh_forearm) instead of the palm.
  bool with_wrist = false;
  /// Tip frame convention.
  ShadowTipFrame tip_frame = ShadowTipFrame::kUrdf;
};

/// The Shadow Dexterous Hand E3M5, right hand: fingers FF, MF, RF (4 joints:
/// J4 abduction, J3, J2, J1 flexion), LF (5 joints, LFJ5 metacarpal first) and
/// TH (5 joints: THJ5..THJ1); q in that order, each chain from the palm outward
/// (Shadow numbers from the tip: J1 is distal). Includes the four J0 = J1 + J2
/// couplings as data.
///
/// Fingertip contact spheres (approximation of the pad meshes): fingers
/// r = 8.5 mm centred 23.5 mm along the distal link (the sphere's far point
/// meets the mesh's z extent of 32.0 mm), thumb r = 10 mm centred at 25 mm (the
/// thumb mesh reaches 35.0 mm). Radii match the meshes' half-widths (8.6 mm,
/// 10.6 mm).
template <typename Scalar = double>
ShadowHandModel<Scalar> shadowHand(const ShadowHandOptions& options = {}) {
  // Child link masses [kg] from M-SH: knuckle 0.008, proximal 0.030, middle 0.017,
  // distal 0.013; wrist links unknown (0): the palm is held in every use here.
  ShadowHandModel<Scalar> m;
  m.name = "shadow_hand_e3m5_right";
  m.palm_name = "rh_palm";
  m.root_name = options.with_wrist ? "rh_forearm" : "rh_palm";
  if (options.with_wrist) {
    m.mount.push_back(makeJoint<Scalar>(
        {"WRJ2", "rh_wrist", {0.01, 0, 0.21301}, {1, 0, 0, 1}, {0, 1, 0}, -0.523599, 0.174533, 2.0, 10.0, 0.0}));
    m.mount.push_back(makeJoint<Scalar>(
        {"WRJ1", "rh_palm", {0, 0, 0.034}, {1, 0, 0, 0}, {1, 0, 0}, -0.698132, 0.488692, 2.0, 30.0, 0.0}));
  }
  const double tip = options.tip_frame == ShadowTipFrame::kPad ? 0.0295 : 0.026;

  const JointSpec ff[] = {
      {"FFJ4", "rh_ffknuckle", {0.033, 0, 0.095}, {1, 0, 0, 0}, {0, -1, 0}, -0.349066, 0.349066, 2.0, 2.0, 0.008},
      {"FFJ3", "rh_ffproximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.261799, 1.5708, 2.0, 2.0, 0.030},
      {"FFJ2", "rh_ffmiddle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.017},
      {"FFJ1", "rh_ffdistal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.013}};
  const JointSpec mf[] = {
      {"MFJ4", "rh_mfknuckle", {0.011, 0, 0.099}, {1, 0, 0, 0}, {0, -1, 0}, -0.349066, 0.349066, 2.0, 2.0, 0.008},
      {"MFJ3", "rh_mfproximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.261799, 1.5708, 2.0, 2.0, 0.030},
      {"MFJ2", "rh_mfmiddle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.017},
      {"MFJ1", "rh_mfdistal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.013}};
  const JointSpec rf[] = {
      {"RFJ4", "rh_rfknuckle", {-0.011, 0, 0.095}, {1, 0, 0, 0}, {0, 1, 0}, -0.349066, 0.349066, 2.0, 2.0, 0.008},
      {"RFJ3", "rh_rfproximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.261799, 1.5708, 2.0, 2.0, 0.030},
      {"RFJ2", "rh_rfmiddle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.017},
      {"RFJ1", "rh_rfdistal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.013}};
  const JointSpec lf[] = {
      {"LFJ5",
       "rh_lfmetacarpal",
       {-0.033, 0, 0.02071},
       {1, 0, 0, 0},
       {0.573576, 0, 0.819152},
       0,
       0.785398,
       2.0,
       2.0,
       0.030},
      {"LFJ4", "rh_lfknuckle", {0, 0, 0.06579}, {1, 0, 0, 0}, {0, 1, 0}, -0.349066, 0.349066, 2.0, 2.0, 0.008},
      {"LFJ3", "rh_lfproximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.261799, 1.5708, 2.0, 2.0, 0.030},
      {"LFJ2", "rh_lfmiddle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.017},
      {"LFJ1", "rh_lfdistal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.5708, 2.0, 2.0, 0.013}};
  const JointSpec th[] = {
      {"THJ5",
       "rh_thbase",
       {0.034, -0.00858, 0.029},
       {0.92388, 0, 0.382683, 0},
       {0, 0, -1},
       -1.0472,
       1.0472,
       4.0,
       5.0,
       0.010},
      {"THJ4", "rh_thproximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.22173, 4.0, 3.0, 0.040},
      {"THJ3", "rh_thhub", {0, 0, 0.038}, {1, 0, 0, 0}, {1, 0, 0}, -0.20944, 0.20944, 4.0, 2.0, 0.005},
      {"THJ2", "rh_thmiddle", {0, 0, 0}, {1, 0, 0, 0}, {0, -1, 0}, -0.698132, 0.698132, 2.0, 2.0, 0.020},
      {"THJ1", "rh_thdistal", {0, 0, 0.032}, {1, 0, 0, -1}, {1, 0, 0}, -0.261799, 1.5708, 4.0, 1.0, 0.017}};

  const auto fill = [&](int f, const char* name, const JointSpec* specs, int n, double tip_z, double sphere_z,
                        double radius) {
    auto& c = m.fingers[static_cast<std::size_t>(f)];
    c.name = name;
    for (int j = 0; j < n; ++j) c.joints.push_back(makeJoint<Scalar>(specs[j]));
    c.tip.translation = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(tip_z));
    c.fingertip.center = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(sphere_z));
    c.fingertip.radius = Scalar(radius);
  };
  fill(kShadowFF, "FF", ff, 4, tip, 0.0235, 0.0085);
  fill(kShadowMF, "MF", mf, 4, tip, 0.0235, 0.0085);
  fill(kShadowRF, "RF", rf, 4, tip, 0.0235, 0.0085);
  fill(kShadowLF, "LF", lf, 5, tip, 0.0235, 0.0085);
  fill(kShadowTH, "TH", th, 5, 0.0275, 0.025, 0.010);

  for (const char* f : {"FF", "MF", "RF", "LF"}) {
    JointCoupling<Scalar> k;
    const std::string p = f;
    k.name = p + "J0";
    k.joints = {m.jointIndex(p + "J2"), m.jointIndex(p + "J1")};
    k.coefficients = {Scalar(1), Scalar(1)};
    k.lower = Scalar(0);
    k.upper = Scalar(3.1415);
    m.couplings.push_back(k);
  }
  return m;
}

}  // namespace inhand
