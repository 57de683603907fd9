// Builds the KDL model of an inhand hand from the same model data: a
// KDL::Tree rooted at the reference frame, one segment per joint, and a fixed
// segment per finger at a given point of its distal link (the contact point).
// Test and benchmark code only: KDL is never a dependency of the headers.
#pragma once

#include <string>
#include <vector>

#include <kdl/tree.hpp>

#include <inhand/inhand.hpp>

namespace inhand_test {

inline KDL::Vector toKdl(const Eigen::Vector3d& v) { return KDL::Vector(v.x(), v.y(), v.z()); }
inline KDL::Rotation toKdl(const Eigen::Matrix3d& r) {
  return KDL::Rotation(r(0, 0), r(0, 1), r(0, 2), r(1, 0), r(1, 1), r(1, 2), r(2, 0), r(2, 1), r(2, 2));
}

/// A revolute joint as a KDL segment. inhand's child frame is
/// parent * origin * Rot(axis, q) = parent * Rot(axis', q) about the point p *
/// origin, with p = origin.translation and axis' = origin.rotation * axis (parent
/// frame). KDL 1.5's RotAxis joint is exactly "rotation about axis' through p"
/// (its pose is the identity at q = 0, measured: the translation is not part of
/// the joint), and a segment's frame is joint.pose(q) * f_tip, so f_tip = origin.
inline KDL::Segment kdlSegment(const inhand::RevoluteJoint<double>& j) {
  const KDL::Joint joint(j.name, toKdl(j.origin.translation), toKdl(Eigen::Vector3d(j.origin.rotation * j.axis)),
                         KDL::Joint::RotAxis);
  return KDL::Segment(j.link_name, joint, KDL::Frame(toKdl(j.origin.rotation), toKdl(j.origin.translation)));
}

/// Name of finger f's contact segment in the KDL tree.
inline std::string kdlContactName(int f) { return "contact_" + std::to_string(f); }

/// The hand as a KDL tree (joints in inhand's q order), with a fixed segment
/// "contact_f" per finger at @p contact_local[f] in the distal link frame.
template <typename Model>
KDL::Tree kdlTree(const Model& model, const std::vector<Eigen::Vector3d>& contact_local) {
  KDL::Tree tree(model.root_name);
  std::string parent = model.root_name;
  for (const auto& j : model.mount) {
    tree.addSegment(kdlSegment(j), parent);
    parent = j.link_name;
  }
  const std::string palm = parent;
  for (int f = 0; f < model.numFingers(); ++f) {
    parent = palm;
    for (const auto& j : model.fingers[std::size_t(f)].joints) {
      tree.addSegment(kdlSegment(j), parent);
      parent = j.link_name;
    }
    tree.addSegment(
        KDL::Segment(kdlContactName(f), KDL::Joint(KDL::Joint::None), KDL::Frame(toKdl(contact_local[std::size_t(f)]))),
        parent);
  }
  return tree;
}

}  // namespace inhand_test
