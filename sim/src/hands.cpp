// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
#include "inhand_sim/hands.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <system_error>
#include <utility>
#include <vector>

namespace inhand_sim {

std::string SimHand::validate() const {
  const std::string problem = model.validate();
  if (!problem.empty()) return "hand '" + name + "': " + problem;
  const int nf = model.numFingers();
  if (grasp.thumb < 0 || grasp.thumb >= nf) return "hand '" + name + "': no thumb among its fingers";
  if (grasp.fingers.size() < 2) return "hand '" + name + "': fewer than two grasping fingers";
  for (std::size_t k = 0; k < grasp.fingers.size(); ++k) {
    const int f = grasp.fingers[k];
    if (f < 0 || f >= nf) return "hand '" + name + "': grasping finger " + std::to_string(f) + " out of range";
    if (std::count(grasp.fingers.begin(), grasp.fingers.end(), f) != 1)
      return "hand '" + name + "': grasping finger " + std::to_string(f) + " listed twice";
  }
  if (std::find(grasp.fingers.begin(), grasp.fingers.end(), grasp.thumb) == grasp.fingers.end())
    return "hand '" + name + "': the thumb is not among the grasping fingers";
  if (grasp.start_posture.size() != model.nq() || !grasp.start_posture.allFinite())
    return "hand '" + name + "': the start posture needs " + std::to_string(model.nq()) + " finite joint angles";
  if (int(grasp.pad_normal.size()) != nf) return "hand '" + name + "': one pad normal per finger needed";
  for (const Eigen::Vector3d& n : grasp.pad_normal)
    if (!n.allFinite() || std::abs(n.norm() - 1) > 1e-6) return "hand '" + name + "': pad normals must be unit";
  if (!std::isfinite(grasp.palm_face_y)) return "hand '" + name + "': palm face not finite";
  if (!(grasp.object_z_min <= grasp.object_z_max) || !std::isfinite(grasp.object_z_min) ||
      !std::isfinite(grasp.object_z_max))
    return "hand '" + name + "': the object heights to search need min <= max";
  if (!(0 <= grasp.object_gap_min && grasp.object_gap_min <= grasp.object_gap_max) ||
      !std::isfinite(grasp.object_gap_max))
    return "hand '" + name + "': the object gaps to search need 0 <= min <= max";
  if (grasp.object_x_shifts.empty() || grasp.thumb_x_shifts.empty())
    return "hand '" + name + "': the object's and the thumb's shifts along x to search need one value or more";
  for (const auto* shifts : {&grasp.object_x_shifts, &grasp.thumb_x_shifts})
    for (double s : *shifts)
      if (!std::isfinite(s)) return "hand '" + name + "': the shifts along x to search must be finite";
  return {};
}

SimModel mountedModel(const SimModel& model, const inhand::Pose<double>& mount) {
  SimModel out = model;
  if (!out.mount.empty()) {
    out.mount[0].origin = mount * out.mount[0].origin;
    return out;
  }
  for (auto& chain : out.fingers)
    if (chain.numJoints() > 0) chain.joints[0].origin = mount * chain.joints[0].origin;
  return out;
}

namespace {

/// @p m's neutral configuration with each listed finger's joint angles set,
/// from its first joint on (the form of a description file's start_posture).
Eigen::VectorXd startPosture(const SimModel& m, const std::vector<std::pair<int, std::vector<double>>>& fingers) {
  Eigen::VectorXd q = m.neutralConfiguration();
  for (const auto& [f, angles] : fingers)
    for (std::size_t k = 0; k < angles.size(); ++k) q[m.fingerOffset(f) + Eigen::Index(k)] = angles[k];
  return q;
}

}  // namespace

SimHand shadowSimHand() {
  SimHand hand;
  hand.name = "shadow";
  hand.model = simModel(inhand::shadowHand<double>());
  const SimModel& m = hand.model;
  hand.grasp.fingers = {inhand::kShadowFF, inhand::kShadowMF, inhand::kShadowRF, inhand::kShadowTH};
  hand.grasp.thumb = inhand::kShadowTH;
  hand.grasp.start_posture = startPosture(m, {{inhand::kShadowFF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kShadowMF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kShadowRF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kShadowTH, {0.3, 1.0, 0.0, 0.3, 0.4}}});
  // The pads face -y of every distal link (the thumb's included).
  hand.grasp.pad_normal.assign(std::size_t(m.numFingers()), Eigen::Vector3d(0, -1, 0));
  hand.grasp.palm_face_y = -0.011;  // the knuckles' radius in front of the joint axes
  return hand;
}

SimHand allegroSimHand() {
  SimHand hand;
  hand.name = "allegro";
  // The Allegro palm frame: the palm faces +x, the thumb and the index
  // finger are on +y. Into the harness's: x -> -y, y -> +x (a -90 degree
  // turn about z).
  hand.mount.rotation << 0, 1, 0, -1, 0, 0, 0, 0, 1;
  hand.model = mountedModel(simModel(inhand::allegroHand<double>()), hand.mount);
  const SimModel& m = hand.model;
  hand.grasp.fingers = {inhand::kAllegroFF, inhand::kAllegroMF, inhand::kAllegroRF, inhand::kAllegroTH};
  hand.grasp.thumb = inhand::kAllegroTH;
  hand.grasp.start_posture = startPosture(m, {{inhand::kAllegroFF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kAllegroMF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kAllegroRF, {0, 0.6, 0.8, 0.6}},
                                              {inhand::kAllegroTH, {1.2, 0.6, 0.4, 0.4}}});
  // The flexion joints turn about the links' y: the pads face +x of the distal links.
  hand.grasp.pad_normal.assign(std::size_t(m.numFingers()), Eigen::Vector3d(1, 0, 0));
  // The palm's collision box ends 11.1 mm in front of the knuckle axes.
  hand.grasp.palm_face_y = -0.0111;
  // The thumb meets the fingertips far in front of the palm, level with the knuckles.
  hand.grasp.object_z_min = -0.03;
  hand.grasp.object_z_max = 0.06;
  hand.grasp.object_gap_min = 0.03;
  hand.grasp.object_gap_max = 0.11;
  return hand;
}

SimHand threeFingerSimHand() {
  SimHand hand;
  hand.name = "three_finger";
  hand.model = simModel(inhand::threeFingerHand<double>());  // in the Shadow's frame conventions
  const SimModel& m = hand.model;
  hand.grasp.fingers = {inhand::kThreeFingerF1, inhand::kThreeFingerF2, inhand::kThreeFingerTH};
  hand.grasp.thumb = inhand::kThreeFingerTH;
  hand.grasp.start_posture = startPosture(m, {{inhand::kThreeFingerF1, {0, 0.0, 1.0, 0.8}},
                                              {inhand::kThreeFingerF2, {0, 0.0, 1.0, 0.8}},
                                              {inhand::kThreeFingerTH, {1.2, -0.6, 1.0, 0.0}}});
  hand.grasp.pad_normal.assign(std::size_t(m.numFingers()), Eigen::Vector3d(0, -1, 0));
  hand.grasp.palm_face_y = -0.011;
  // The thumb (base 59 mm beyond F1's knuckle in x) meets the fingers' midline
  // only with the object moved toward it: search the object's x up to 5 mm
  // toward the thumb (10 mm stretches the fingers back to their J1 limits)
  // and keep the thumb on the fingers' midline. A thumb off
  // it (the planner's 5 and 10 mm otherwise) leaves a moment on a box or a
  // cylinder, a net force on a sphere, that the contacts' friction carries
  // on top of the weight.
  hand.grasp.object_x_shifts = {0.0, 0.005};
  hand.grasp.thumb_x_shifts = {0.0};
  return hand;
}

std::vector<std::string> builtInHands() { return {"shadow", "allegro", "three_finger"}; }

bool findSimHand(const std::string& name, SimHand& hand, std::string& error) {
  if (name == "shadow") {
    hand = shadowSimHand();
  } else if (name == "allegro") {
    hand = allegroSimHand();
  } else if (name == "three_finger") {
    hand = threeFingerSimHand();
  } else if (std::error_code ec; std::filesystem::exists(handDescriptionPath(name), ec)) {
    return loadSimHand(name, hand, error);
  } else {
    error = "unknown hand '" + name + "': neither built in (shadow, allegro, three_finger) nor a hand description file";
    if (handDescriptionPath(name) != name) error += " (none at " + handDescriptionPath(name) + ")";
    return false;
  }
  error = hand.validate();
  return error.empty();
}

}  // namespace inhand_sim
