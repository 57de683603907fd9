// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// A three-finger hand designed here (no vendor source): two fingers opposing
/// a thumb, human-sized, in the Shadow hand's palm frame conventions.
#pragma once

#include "inhand/kinematics/hand_model.hpp"
#include "inhand/models/model_builder.hpp"

namespace inhand {

/// Three-finger hand model type: 3 chains of 4 joints.
template <typename Scalar = double>
using ThreeFingerHandModel = HandModel<Scalar, 3, 4>;

/// Finger order of threeFingerHand(): finger 1 (thumb side), finger 2, thumb.
enum ThreeFingerFinger : int { kThreeFingerF1 = 0, kThreeFingerF2 = 1, kThreeFingerTH = 2 };

/// A three-finger hand of this library's own design (right hand, root and palm
/// `palm`): fingers F1 (x = +11 mm, the thumb side) and F2 (x = -11 mm), and a
/// thumb TH that opposes them from below. Frames as the Shadow hand's
/// (docs/conventions.md): fingers point along +z, flexion curls them toward -y
/// (the palm's front face is y = -0.011), +x toward the thumb.
///
/// Fingers: knuckles at z = 80 mm; J0 abduction (positive spreads the fingers
/// apart), then J1, J2, J3 flexion; phalanges 45, 25 and 26 mm (tip frame);
/// contact sphere r = 8.5 mm centred 23.5 mm along the distal link.
/// Thumb: base at (70, -20, 72) mm, in front of the palm's radial edge. THJ0
/// turns the thumb about the palm's z axis (0: pointing straight out of the
/// palm, along -y, pad up; positive swings it across the palm toward -x);
/// THJ1, THJ2, THJ3 flex it toward its pad (positive lifts the tip toward the
/// fingers); phalanges 32, 30 and 27.5 mm (tip frame); contact sphere r = 10 mm
/// centred 25 mm along the distal link. Every distal link's pad faces its -y.
/// Velocity limits 2 rad/s; efforts 2 N m (THJ0, THJ1: 3 N m); link masses
/// 8-30 g. No couplings. Objects are held between the finger pads (above) and
/// the thumb pad (below), centred about 45-55 mm in front of the palm frame and
/// 105-110 mm up (postures: tests/kinematics/test_hand_model.cpp).
template <typename Scalar = double>
ThreeFingerHandModel<Scalar> threeFingerHand() {
  // Fingers: knuckle 8 g, proximal 30 g, middle 17 g, distal 13 g (as the Shadow's).
  const JointSpec f1[] = {
      {"F1J0", "f1_knuckle", {0.011, 0, 0.08}, {1, 0, 0, 0}, {0, 1, 0}, -0.35, 0.35, 2.0, 2.0, 0.008},
      {"F1J1", "f1_proximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.35, 1.57, 2.0, 2.0, 0.030},
      {"F1J2", "f1_middle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.75, 2.0, 2.0, 0.017},
      {"F1J3", "f1_distal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.57, 2.0, 2.0, 0.013}};
  const JointSpec f2[] = {
      {"F2J0", "f2_knuckle", {-0.011, 0, 0.08}, {1, 0, 0, 0}, {0, -1, 0}, -0.35, 0.35, 2.0, 2.0, 0.008},
      {"F2J1", "f2_proximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -0.35, 1.57, 2.0, 2.0, 0.030},
      {"F2J2", "f2_middle", {0, 0, 0.045}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.75, 2.0, 2.0, 0.017},
      {"F2J3", "f2_distal", {0, 0, 0.025}, {1, 0, 0, 0}, {1, 0, 0}, 0, 1.57, 2.0, 2.0, 0.013}};
  // Thumb base frame: z along -y of the palm (pointing out of the palm), x
  // along -x, y along -z; THJ0 turns about its y (the palm's -z).
  const JointSpec th[] = {
      {"THJ0", "th_base", {0.07, -0.02, 0.072}, {0, 0, 1, -1}, {0, 1, 0}, -0.5, 1.6, 2.0, 3.0, 0.010},
      {"THJ1", "th_proximal", {0, 0, 0}, {1, 0, 0, 0}, {1, 0, 0}, -1.4, 1.0, 2.0, 3.0, 0.030},
      {"THJ2", "th_middle", {0, 0, 0.032}, {1, 0, 0, 0}, {1, 0, 0}, -0.3, 1.6, 2.0, 2.0, 0.020},
      {"THJ3", "th_distal", {0, 0, 0.030}, {1, 0, 0, 0}, {1, 0, 0}, -0.35, 1.6, 2.0, 2.0, 0.016}};

  ThreeFingerHandModel<Scalar> m;
  m.name = "three_finger_hand_right";
  m.root_name = "palm";
  m.palm_name = "palm";
  const auto fill = [&](int f, const char* name, const JointSpec* specs, double tip_z, double sphere_z, double radius) {
    auto& c = m.fingers[static_cast<std::size_t>(f)];
    c.name = name;
    for (int j = 0; j < 4; ++j) c.joints.push_back(makeJoint<Scalar>(specs[j]));
    c.tip.translation = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(tip_z));
    c.fingertip.center = Vector3<Scalar>(Scalar(0), Scalar(0), Scalar(sphere_z));
    c.fingertip.radius = Scalar(radius);
  };
  fill(kThreeFingerF1, "F1", f1, 0.026, 0.0235, 0.0085);
  fill(kThreeFingerF2, "F2", f2, 0.026, 0.0235, 0.0085);
  fill(kThreeFingerTH, "TH", th, 0.0275, 0.025, 0.010);
  return m;
}

}  // namespace inhand
