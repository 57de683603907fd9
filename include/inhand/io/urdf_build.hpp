// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Internals of URDF loading: the chains from the palm to the fingertips,
/// fixed joints folded, and the hand model built from them.
#pragma once

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <stdexcept>
#include <string>
#include <system_error>
#include <utility>
#include <vector>

#include <console_bridge/console.h>
#include <urdf_model/model.h>
#include <urdf_parser/urdf_parser.h>

#include "inhand/io/urdf_parse.hpp"
#include "inhand/io/urdf_types.hpp"
#include "inhand/kinematics/hand_model.hpp"

namespace inhand {
namespace detail {
namespace urdf_io {

/// The joints from @p ancestor down to @p link (root outward).
/// @param role  what @p link is, for the messages ("fingertip link", "palm link").
inline std::vector<urdf::JointConstSharedPtr> pathFrom(const urdf::ModelInterface& model, const std::string& ancestor,
                                                       const std::string& link, const std::string& role) {
  std::vector<urdf::JointConstSharedPtr> path;
  std::string current = link;
  const std::size_t max_steps = model.links_.size();
  while (current != ancestor) {
    const urdf::LinkConstSharedPtr l = model.getLink(current);
    const urdf::JointConstSharedPtr j = l ? l->parent_joint : urdf::JointConstSharedPtr();
    if (!j)
      fail(UrdfErrorCode::kNotBelowRoot, role + " " + inQuotes(link) + " is not below " + inQuotes(ancestor) +
                                             " (reached " + inQuotes(current) + ", which has no parent joint)");
    if (path.size() >= max_steps)
      fail(UrdfErrorCode::kLoop, "the parent links above " + role + " " + inQuotes(link) +
                                     " form a cycle (through joint " + inQuotes(j->name) + ")");
    path.push_back(j);
    current = j->parent_link_name;
  }
  std::reverse(path.begin(), path.end());
  return path;
}

/// Mass of @p link and of every link rigidly attached to it by fixed joints [kg].
inline double rigidBodyMass(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link, int depth = 0) {
  double m = link->inertial ? link->inertial->mass : 0.0;
  if (depth > static_cast<int>(model.links_.size())) return m;  // cycles are reported elsewhere
  for (const auto& j : link->child_joints)
    if (j->type == urdf::Joint::FIXED)
      if (const auto child = model.getLink(j->child_link_name)) m += rigidBodyMass(model, child, depth + 1);
  return m;
}

/// Revolute joints of a path with the fixed joints folded into the next
/// joint's origin; `trailing` is what is left after the last moving joint
/// (pose of the path's last link in the last moving joint's child frame), and
/// `trailing_links` the links after the last moving joint with their poses in
/// that frame (the child link first).
struct FoldedPath {
  std::vector<RevoluteJoint<double>> joints;
  Pose<double> trailing;
  std::vector<std::pair<urdf::LinkConstSharedPtr, Pose<double>>> trailing_links;
};

inline FoldedPath fold(const urdf::ModelInterface& model, const std::vector<urdf::JointConstSharedPtr>& path,
                       const UrdfOptions& options, const std::string& start_link) {
  FoldedPath out;
  Pose<double> pending;
  out.trailing_links.emplace_back(model.getLink(start_link), Pose<double>());
  for (const auto& j : path) {
    const Pose<double> t = toPose(j->parent_to_joint_origin_transform);
    if (j->type == urdf::Joint::FIXED) {
      pending = pending * t;
      out.trailing_links.emplace_back(model.getLink(j->child_link_name), pending);
      continue;
    }
    const bool continuous = j->type == urdf::Joint::CONTINUOUS;
    if (j->type != urdf::Joint::REVOLUTE && !(continuous && options.allow_continuous))
      fail(UrdfErrorCode::kUnsupportedJoint, "joint " + inQuotes(j->name) + " is " + typeName(j->type) +
                                                 (continuous ? " (UrdfOptions::allow_continuous is false)" : "") +
                                                 "; inhand models revolute joints only (fixed joints are folded)");
    RevoluteJoint<double> r;
    r.name = j->name;
    r.link_name = j->child_link_name;
    r.origin = pending * t;
    const Vector3<double> axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-12)) fail(UrdfErrorCode::kMalformed, "joint " + inQuotes(j->name) + " has a zero axis");
    r.axis = axis.normalized();
    const double inf = std::numeric_limits<double>::infinity();
    if (continuous) {
      r.lower = -options.continuous_limit;
      r.upper = options.continuous_limit;
    } else {
      r.lower = j->limits->lower;  // urdfdom requires <limit> on revolute joints
      r.upper = j->limits->upper;
    }
    r.velocity_limit = j->limits && j->limits->velocity > 0 ? j->limits->velocity : inf;
    r.effort_limit = j->limits && j->limits->effort > 0 ? j->limits->effort : inf;
    const urdf::LinkConstSharedPtr child = model.getLink(j->child_link_name);
    r.link_mass = child ? rigidBodyMass(model, child) : 0.0;
    out.joints.push_back(r);
    pending = Pose<double>();
    out.trailing_links.clear();
    out.trailing_links.emplace_back(child, Pose<double>());
  }
  out.trailing = pending;
  return out;
}

/// The first collision sphere on the fingertip link, then on the links above
/// it up to the distal link; its centre in the distal link frame.
inline bool findSphere(const FoldedPath& chain, ContactSphere<double>& sphere) {
  for (auto it = chain.trailing_links.rbegin(); it != chain.trailing_links.rend(); ++it) {
    if (!it->first) continue;
    for (const auto& c : it->first->collision_array) {
      if (!c || !c->geometry || c->geometry->type != urdf::Geometry::SPHERE) continue;
      const auto& s = static_cast<const urdf::Sphere&>(*c->geometry);
      const auto& p = c->origin.position;
      sphere.center = it->second.act(Vector3<double>(p.x, p.y, p.z));
      sphere.radius = s.radius;
      return true;
    }
  }
  return false;
}

/// Every link with two parent joints is a closed kinematic chain.
inline void checkNoClosedChains(const urdf::ModelInterface& model) {
  std::map<std::string, std::string> parent_joint_of;
  for (const auto& [name, joint] : model.joints_) {
    const auto [it, inserted] = parent_joint_of.emplace(joint->child_link_name, name);
    if (!inserted)
      fail(UrdfErrorCode::kLoop, "link " + inQuotes(joint->child_link_name) + " has two parent joints (" +
                                     inQuotes(it->second) + " and " + inQuotes(name) +
                                     "): closed kinematic chains are not supported");
  }
}

inline HandModel<double, Dynamic, Dynamic> build(const urdf::ModelInterface& urdf_model,
                                                 const std::vector<std::string>& fingertips,
                                                 const UrdfOptions& options) {
  // --- options --------------------------------------------------------------
  if (fingertips.empty()) fail(UrdfErrorCode::kInvalidOptions, "no fingertip links given");
  if (!options.finger_names.empty() && options.finger_names.size() != fingertips.size())
    fail(UrdfErrorCode::kInvalidOptions, "UrdfOptions::finger_names has " +
                                             std::to_string(options.finger_names.size()) + " names for " +
                                             std::to_string(fingertips.size()) + " fingertip links");
  for (std::size_t a = 0; a < fingertips.size(); ++a)
    for (std::size_t b = a + 1; b < fingertips.size(); ++b)
      if (fingertips[a] == fingertips[b])
        fail(UrdfErrorCode::kInvalidOptions, "fingertip link " + inQuotes(fingertips[a]) + " is listed twice");
  for (const auto& [link, sphere] : options.fingertip_spheres)
    if (std::find(fingertips.begin(), fingertips.end(), link) == fingertips.end())
      fail(UrdfErrorCode::kInvalidOptions,
           "UrdfOptions::fingertip_spheres names " + inQuotes(link) + ", which is not a fingertip link");

  // --- links and tree ---------------------------------------------------------
  checkNoClosedChains(urdf_model);
  const urdf::LinkConstSharedPtr urdf_root = urdf_model.getRoot();
  const std::string root = options.root_link.empty() ? (urdf_root ? urdf_root->name : "") : options.root_link;
  const std::string palm = options.palm_link.empty() ? root : options.palm_link;
  if (!urdf_model.getLink(root))
    fail(UrdfErrorCode::kMissingLink, "root link " + inQuotes(root) + " is not in the URDF");
  if (!urdf_model.getLink(palm))
    fail(UrdfErrorCode::kMissingLink, "palm link " + inQuotes(palm) + " is not in the URDF");
  for (const auto& tip : fingertips)
    if (!urdf_model.getLink(tip))
      fail(UrdfErrorCode::kMissingLink, "fingertip link " + inQuotes(tip) + " is not in the URDF");

  // --- mount: root -> palm ----------------------------------------------------
  const FoldedPath mount = fold(urdf_model, pathFrom(urdf_model, root, palm, "palm link"), options, root);
  HandModel<double, Dynamic, Dynamic> m(static_cast<int>(fingertips.size()));
  m.name = options.name.empty() ? urdf_model.getName() : options.name;
  m.root_name = root;
  m.palm_name = mount.joints.empty() ? root : mount.joints.back().link_name;
  for (const auto& j : mount.joints) m.mount.push_back(j);

  // --- fingers: palm -> fingertip ----------------------------------------------
  std::map<std::string, std::string> owner;  // moving joint -> fingertip that uses it
  for (std::size_t f = 0; f < fingertips.size(); ++f) {
    const std::string& tip = fingertips[f];
    if (tip == palm) fail(UrdfErrorCode::kNotBelowRoot, "fingertip link " + inQuotes(tip) + " is the palm link itself");
    FoldedPath chain = fold(urdf_model, pathFrom(urdf_model, palm, tip, "fingertip link"), options, palm);
    if (chain.joints.empty())
      fail(UrdfErrorCode::kEmptyChain,
           "only fixed joints between palm link " + inQuotes(palm) + " and fingertip link " + inQuotes(tip));
    for (const auto& j : chain.joints) {
      const auto [it, inserted] = owner.emplace(j.name, tip);
      if (!inserted)
        fail(UrdfErrorCode::kSharedJoint,
             "moving joint " + inQuotes(j.name) + " is shared by fingertip links " + inQuotes(it->second) + " and " +
                 inQuotes(tip) +
                 "; choose UrdfOptions::root_link below it, or set UrdfOptions::palm_link below it "
                 "to make it a mount joint");
    }
    chain.joints.front().origin = mount.trailing * chain.joints.front().origin;
    auto& c = m.fingers[f];
    c.name = options.finger_names.empty() ? tip : options.finger_names[f];
    for (const auto& j : chain.joints) c.joints.push_back(j);
    c.tip = chain.trailing;
    const auto given = options.fingertip_spheres.find(tip);
    if (given != options.fingertip_spheres.end()) {
      c.fingertip.center = c.tip.act(given->second.center);
      c.fingertip.radius = given->second.radius;
    } else if (!findSphere(chain, c.fingertip)) {
      c.fingertip = ContactSphere<double>();  // not modelled
    }
  }

  // --- mimic joints -> couplings ----------------------------------------------------
  struct Group {
    int leader;
    std::vector<std::pair<int, double>> followers;  // (q index, multiplier)
  };
  std::map<int, Group> groups;  // by leader index
  const auto all_joints = [&] {
    std::vector<const RevoluteJoint<double>*> v;
    for (const auto& j : m.mount) v.push_back(&j);
    for (const auto& c : m.fingers)
      for (const auto& j : c.joints) v.push_back(&j);
    return v;
  }();
  for (int idx = 0; idx < static_cast<int>(all_joints.size()); ++idx) {
    const std::string& name = all_joints[static_cast<std::size_t>(idx)]->name;
    urdf::JointConstSharedPtr j = urdf_model.getJoint(name);
    if (!j->mimic) continue;
    double multiplier = 1.0;
    std::size_t steps = 0;
    while (j->mimic) {
      const std::string leader_name = j->mimic->joint_name;
      multiplier *= j->mimic->multiplier;
      const urdf::JointConstSharedPtr leader = urdf_model.getJoint(leader_name);
      if (!leader)
        fail(UrdfErrorCode::kInvalidMimic,
             "joint " + inQuotes(j->name) + " mimics " + inQuotes(leader_name) + ", which is not a joint of the URDF");
      if (++steps > urdf_model.joints_.size())
        fail(UrdfErrorCode::kInvalidMimic, "the mimic joints from " + inQuotes(name) + " form a cycle");
      j = leader;
    }
    const int leader = m.jointIndex(j->name);
    if (leader < 0)
      fail(UrdfErrorCode::kInvalidMimic, "joint " + inQuotes(name) + " mimics " + inQuotes(j->name) +
                                             ", which is not on the model's chains (root to fingertips)");
    auto& g = groups[leader];
    g.leader = leader;
    g.followers.emplace_back(idx, multiplier);
  }
  std::vector<std::string> used_coupling_keys;
  for (const auto& [leader, g] : groups) {
    const std::string& leader_name = all_joints[static_cast<std::size_t>(leader)]->name;
    JointCoupling<double> k;
    k.name = leader_name + "_coupling";
    k.joints.push_back(leader);
    k.coefficients.push_back(1.0);
    for (const auto& [idx, mult] : g.followers) {
      k.joints.push_back(idx);
      k.coefficients.push_back(mult);
    }
    k.lower = k.upper = 0.0;
    for (std::size_t i = 0; i < k.joints.size(); ++i) {
      const auto& jt = *all_joints[static_cast<std::size_t>(k.joints[i])];
      const double a = k.coefficients[i] * jt.lower, b = k.coefficients[i] * jt.upper;
      k.lower += std::min(a, b);
      k.upper += std::max(a, b);
    }
    const auto given = options.couplings.find(leader_name);
    if (given != options.couplings.end()) {
      k.name = given->second.name;
      k.lower = given->second.lower;
      k.upper = given->second.upper;
      used_coupling_keys.push_back(leader_name);
    }
    m.couplings.push_back(k);
  }
  for (const auto& [key, value] : options.couplings)
    if (std::find(used_coupling_keys.begin(), used_coupling_keys.end(), key) == used_coupling_keys.end())
      fail(UrdfErrorCode::kInvalidOptions,
           "UrdfOptions::couplings names joint " + inQuotes(key) + ", which no mimic joint of the model follows");

  const std::string invalid = m.validate();
  if (!invalid.empty()) fail(UrdfErrorCode::kInvalidModel, "model " + inQuotes(m.name) + ": " + invalid);
  return m;
}

}  // namespace urdf_io
}  // namespace detail
}  // namespace inhand
