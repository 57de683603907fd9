// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The hands the harness simulates: a hand model in the harness's palm frame
/// and what the grasp routine needs to know that the model does not say
/// (which fingers grasp, which one opposes them, where the pads face, where
/// the palm's face is, where the planner's search starts). Built in for the
/// Shadow, Allegro and three-finger hands; any hand from a description file
/// that names its URDF (docs/simulation.md, "Hand description files").
#pragma once

#include <string>
#include <vector>

#include "inhand_sim/engine.hpp"

namespace inhand_sim {

/// What the grasp needs of a hand beyond its kinematics.
struct GraspHand {
  /// The fingers that grasp (the thumb among them), in the order the planner
  /// visits them; the others stay out of the way.
  std::vector<int> fingers;
  int thumb = -1;  ///< The finger that opposes the others.
  /// Joint angles (q order) the planner's inverse kinematics starts from: the
  /// grasping fingers half closed, the thumb across the palm.
  Eigen::VectorXd start_posture;
  /// Per finger of the model, the unit direction its pad faces, in its distal
  /// link frame: a plan's contact normal must come within 60 degrees of it.
  std::vector<Eigen::Vector3d> pad_normal;
  /// The palm's front face: the palm fills y > palm_face_y (palm frame) [m].
  double palm_face_y = -0.011;
  /// The heights (palm z) of the object's centre the planner searches [m]:
  /// where the thumb and the fingers can meet in front of the palm.
  double object_z_min = 0.06, object_z_max = 0.15;
  /// The gaps between the object and the palm's face (beyond
  /// GraspPlanOptions::min_clearance) the planner searches [m].
  double object_gap_min = 0.002, object_gap_max = 0.03;
  /// The shifts along palm x of the object's centre, and with it of the
  /// contacts, from the middle finger's knuckle that the planner searches [m]
  /// (+x toward the thumb): for a thumb that reaches the fingers' midline only
  /// with the object moved toward it.
  std::vector<double> object_x_shifts{0.0};
  /// The shifts along palm x of the thumb's contact from the fingers' mean
  /// that the planner searches [m] (a thumb off the fingers' midline leaves
  /// a moment, on a round object a net force, that friction has to carry).
  std::vector<double> thumb_x_shifts{0.0, 0.005, 0.01};
};

/// A hand the harness simulates.
///
/// The harness's palm frame: the fingers point along +z, the palm's front face
/// (where objects are held) faces -y, the thumb is on the +x side (the Shadow
/// hand's own palm frame). A hand modelled in another frame is re-expressed
/// in it (mount).
struct SimHand {
  /// A built-in hand's name, or the path it was loaded from (loadSimHand()).
  std::string name;
  SimModel model;  ///< The hand in the harness's palm frame.
  /// The model's own root frame in the harness's palm frame (identity for
  /// the Shadow hand): the model's joint origins are carried by it.
  inhand::Pose<double> mount;
  GraspHand grasp;  ///< What the grasp routine needs.
  /// Empty when the hand is usable: fingers, thumb, posture and pad normals
  /// sized for the model and within it; otherwise what is wrong.
  std::string validate() const;
};

/// @p model with its root frame moved to @p mount (palm frame): the origins
/// of its first joints (the mount joints' first, or every finger's first)
/// are composed with it.
SimModel mountedModel(const SimModel& model, const inhand::Pose<double>& mount);

/// The Shadow Dexterous Hand (inhand::shadowHand(), no wrist): FF, MF, RF
/// opposed by TH; LF stays out of the way.
SimHand shadowSimHand();
/// The Allegro hand v3 (inhand::allegroHand()), turned into the harness's
/// palm frame (its palm faces +x, its thumb is on its +y side): ff, mf, rf
/// opposed by th.
SimHand allegroSimHand();
/// The three-finger hand (inhand::threeFingerHand(), in the harness's frame
/// conventions already): F1 and F2 opposed by TH.
SimHand threeFingerSimHand();

/// Names of the built-in hands ("shadow", "allegro", "three_finger").
std::vector<std::string> builtInHands();

/// The description file of @p path: @p path itself, or for a URDF file
/// `X.urdf` the file `X.hand.json` beside it.
std::string handDescriptionPath(const std::string& path);

/// The hand a description file describes (docs/simulation.md, "Hand
/// description files"): the URDF it names (relative to the file), read with
/// its fingertips, finger names, root and palm links, couplings and contact
/// spheres, carried by its mount into the harness's palm frame, and its grasp
/// (fingers, thumb, start posture, pad directions, palm face, search ranges).
/// @p path is the description or its URDF (handDescriptionPath()). False, and
/// @p error names the file and what is wrong, when it cannot be read, is not
/// a description, names what the model lacks, or describes an unusable hand
/// (SimHand::validate()); @p hand is then unchanged.
bool loadSimHand(const std::string& path, SimHand& hand, std::string& error);

/// The hand @p name names: a built-in hand's name (builtInHands()), else a
/// description file or its URDF (loadSimHand()). False, and @p error says
/// why, when it is neither.
bool findSimHand(const std::string& name, SimHand& hand, std::string& error);

}  // namespace inhand_sim
