// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The Allegro Hand v3 (right) as data.
///
/// Kinematics: google-deepmind/mujoco_menagerie `wonik_allegro/right_hand.xml`
/// (BSD-2-Clause), as tabulated in shared/reference/hand_kinematics.md. The
/// source gives no velocity or effort limits and no link masses: they are left
/// unknown (+inf / 0).
#pragma once

#include "inhand/kinematics/hand_model.hpp"
#include "inhand/models/model_builder.hpp"

namespace inhand {

/// Allegro hand model type: 4 chains of 4 joints.
template <typename Scalar = double>
using AllegroHandModel = HandModel<Scalar, 4, 4>;

/// Finger order of allegroHand(): index (ff), middle (mf), ring (rf), thumb (th).
enum AllegroFinger : int { kAllegroFF = 0, kAllegroMF = 1, kAllegroRF = 2, kAllegroTH = 3 };

/// The Allegro Hand v3, right hand: four 4-joint chains ff, mf, rf, th, root
/// `palm`. Tip frames at the tip-mesh origins (fingers 26.7 mm, thumb 42.3 mm
/// along the distal link). Fingertip contact spheres: the hemispherical end of
/// the source's collision capsules, r = 12 mm centred at 29 mm (fingers) and
/// 43 mm (thumb) along the distal link.
template <typename Scalar = double>
AllegroHandModel<Scalar> allegroHand() {
  constexpr double inf = kUnknownLimit;
  const JointSpec ff[] = {
      {"ffj0", "ff_base", {0, 0.0435, -0.001542}, {0.999048, -0.0436194, 0, 0}, {0, 0, 1}, -0.47, 0.47, inf, inf, 0},
      {"ffj1", "ff_proximal", {0, 0, 0.0164}, {1, 0, 0, 0}, {0, 1, 0}, -0.196, 1.61, inf, inf, 0},
      {"ffj2", "ff_medial", {0, 0, 0.054}, {1, 0, 0, 0}, {0, 1, 0}, -0.174, 1.709, inf, inf, 0},
      {"ffj3", "ff_distal", {0, 0, 0.0384}, {1, 0, 0, 0}, {0, 1, 0}, -0.227, 1.618, inf, inf, 0}};
  const JointSpec mf[] = {{"mfj0", "mf_base", {0, 0, 0.0007}, {1, 0, 0, 0}, {0, 0, 1}, -0.47, 0.47, inf, inf, 0},
                          {"mfj1", "mf_proximal", {0, 0, 0.0164}, {1, 0, 0, 0}, {0, 1, 0}, -0.196, 1.61, inf, inf, 0},
                          {"mfj2", "mf_medial", {0, 0, 0.054}, {1, 0, 0, 0}, {0, 1, 0}, -0.174, 1.709, inf, inf, 0},
                          {"mfj3", "mf_distal", {0, 0, 0.0384}, {1, 0, 0, 0}, {0, 1, 0}, -0.227, 1.618, inf, inf, 0}};
  const JointSpec rf[] = {
      {"rfj0", "rf_base", {0, -0.0435, -0.001542}, {0.999048, 0.0436194, 0, 0}, {0, 0, 1}, -0.47, 0.47, inf, inf, 0},
      {"rfj1", "rf_proximal", {0, 0, 0.0164}, {1, 0, 0, 0}, {0, 1, 0}, -0.196, 1.61, inf, inf, 0},
      {"rfj2", "rf_medial", {0, 0, 0.054}, {1, 0, 0, 0}, {0, 1, 0}, -0.174, 1.709, inf, inf, 0},
      {"rfj3", "rf_distal", {0, 0, 0.0384}, {1, 0, 0, 0}, {0, 1, 0}, -0.227, 1.618, inf, inf, 0}};
  const JointSpec th[] = {
      {"thj0",
       "th_base",
       {-0.0182, 0.019333, -0.045987},
       {0.477714, -0.521334, -0.521334, -0.477714},
       {-1, 0, 0},
       0.263,
       1.396,
       inf,
       inf,
       0},
      {"thj1", "th_proximal", {-0.027, 0.005, 0.0399}, {1, 0, 0, 0}, {0, 0, 1}, -0.105, 1.163, inf, inf, 0},
      {"thj2", "th_medial", {0, 0, 0.0177}, {1, 0, 0, 0}, {0, 1, 0}, -0.189, 1.644, inf, inf, 0},
      {"thj3", "th_distal", {0, 0, 0.0514}, {1, 0, 0, 0}, {0, 1, 0}, -0.162, 1.719, inf, inf, 0}};

  AllegroHandModel<Scalar> m;
  m.name = "allegro_v3_right";
  m.root_name = "palm";
  m.palm_name = "palm";
  const auto fill = [&](int f, const char* name, const JointSpec* specs, double tip_z, double sphere_z) {
    auto& c = m.fingers[static_cast<std::size_t>(f)];
    c.name = name;
    for (int j = 0; j < 4; ++j) c.joints.push_back(makeJoint<Scalar>(specs[j]));
    c.tip.translation = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(tip_z));
    c.fingertip.center = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(sphere_z));
    c.fingertip.radius = Scalar(0.012);
  };
  fill(kAllegroFF, "ff", ff, 0.0267, 0.029);
  fill(kAllegroMF, "mf", mf, 0.0267, 0.029);
  fill(kAllegroRF, "rf", rf, 0.0267, 0.029);
  fill(kAllegroTH, "th", th, 0.0423, 0.043);
  return m;
}

}  // namespace inhand
