// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Hand models from URDF (optional: needs urdfdom, Debian's liburdfdom-dev;
/// link the CMake target inhand::urdf). The rest of inhand needs Eigen alone.
///
/// handModelFromUrdf() / handModelFromUrdfFile() build a run-time-sized
/// HandModel from a URDF and one fingertip link per finger; resized() turns it
/// into a compile-time-sized model when the sizes fit. What is read and what is
/// rejected is listed in docs/urdf.md. Like every model construction in inhand,
/// loading throws (UrdfError); nothing here is meant for the control cycle.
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

#include "inhand/kinematics/hand_model.hpp"

namespace inhand {

/// What went wrong while building a hand model from URDF (UrdfError::code()).
enum class UrdfErrorCode : int {
  kFileUnreadable,    ///< The file does not exist, is a directory or cannot be read.
  kMalformed,         ///< Not XML, not a URDF urdfdom accepts (its messages quoted), or a zero joint axis.
  kMissingLink,       ///< A fingertip, root or palm link name is not a link of the URDF.
  kUnsupportedJoint,  ///< A chain joint is prismatic, floating, planar (or continuous, when not allowed).
  kLoop,              ///< A link has two parent joints, or the parent links form a cycle.
  kSharedJoint,       ///< Two fingertips share a moving joint below the palm.
  kNotBelowRoot,      ///< A fingertip is not below the palm link, or the palm not below the root link.
  kEmptyChain,        ///< Only fixed joints between the palm and a fingertip.
  kInvalidMimic,    ///< A mimic follows a joint not in the URDF or not in the model, or mimics form a cycle.
  kInvalidOptions,  ///< Fingertips or UrdfOptions inconsistent (empty, duplicates, sizes, unknown keys).
  kInvalidModel,    ///< The model built fails HandModel::validate() (e.g. lower > upper), message quoted.
};

// clang-format off
/// Name of an error code (static string, never null).
constexpr const char* toString(UrdfErrorCode code) {
  switch (code) {
    case UrdfErrorCode::kFileUnreadable: return "file unreadable";
    case UrdfErrorCode::kMalformed: return "malformed URDF";
    case UrdfErrorCode::kMissingLink: return "missing link";
    case UrdfErrorCode::kUnsupportedJoint: return "unsupported joint";
    case UrdfErrorCode::kLoop: return "kinematic loop";
    case UrdfErrorCode::kSharedJoint: return "shared joint";
    case UrdfErrorCode::kNotBelowRoot: return "not below root";
    case UrdfErrorCode::kEmptyChain: return "empty chain";
    case UrdfErrorCode::kInvalidMimic: return "invalid mimic";
    case UrdfErrorCode::kInvalidOptions: return "invalid options";
    case UrdfErrorCode::kInvalidModel: return "invalid model";
  }
  return "unknown URDF error";
}
// clang-format on

/// The exception thrown by the URDF loaders: what() names the link or joint at
/// fault, code() classifies the error.
class UrdfError : public std::runtime_error {
 public:
  /// Creates the error; what() is @p message prefixed with "inhand URDF (<code>): ".
  UrdfError(UrdfErrorCode code, const std::string& message)
      : std::runtime_error(std::string("inhand URDF (") + toString(code) + "): " + message),
        code_(code),
        message_(message) {}
  /// The kind of error.
  UrdfErrorCode code() const noexcept { return code_; }
  /// The message without the prefix.
  const std::string& message() const noexcept { return message_; }

 private:
  UrdfErrorCode code_;
  std::string message_;
};

/// Name and range of the JointCoupling made from a group of mimic joints
/// (URDF cannot express either): see UrdfOptions::couplings.
struct UrdfCoupling {
  std::string name;  ///< Actuator name, e.g. "FFJ0".
  double lower = 0;  ///< Lower limit of the actuated coordinate [rad].
  double upper = 0;  ///< Upper limit of the actuated coordinate [rad].
};

/// Options of handModelFromUrdf(): what URDF cannot say, and the frames to use.
struct UrdfOptions {
  /// Model name; empty: the URDF robot name.
  std::string name;
  /// Reference frame R of the model; empty: the URDF's root link. Links above
  /// it are ignored.
  std::string root_link;
  /// Palm link; empty: the root link. When it differs from the root, the
  /// revolute joints from the root down to the palm become the model's mount
  /// joints (shared by every finger, e.g. the Shadow wrist).
  std::string palm_link;
  /// Finger names, one per fingertip link in the same order; empty: the
  /// fingertip link names.
  std::vector<std::string> finger_names;
  /// Contact sphere per fingertip link name, centre in that fingertip link's
  /// frame [m]; it replaces the sphere taken from the URDF collision geometry.
  std::map<std::string, ContactSphere<double>> fingertip_spheres;
  /// Name and range of the coupling of each mimic group, keyed by the name of
  /// the joint the group follows. Without an entry the coupling is called
  /// "<leader>_coupling" and its range is the range of sum c_k q_k over the
  /// joints' limits.
  std::map<std::string, UrdfCoupling> couplings;
  /// Accept `continuous` joints as revolute joints with limits
  /// [-continuous_limit, continuous_limit]; when false they are rejected
  /// (UrdfErrorCode::kUnsupportedJoint).
  bool allow_continuous = true;
  /// Joint limit given to continuous joints [rad].
  double continuous_limit = 3.14159265358979323846;
};

/// A fingertip list and options that go together (see shadowHandUrdfSpec()).
struct UrdfHandSpec {
  std::vector<std::string> fingertips;  ///< Fingertip link names, one per finger, in finger order.
  UrdfOptions options;                  ///< Options of handModelFromUrdf().
};

/// Fingertips and options that make handModelFromUrdfFile() on the shipped
/// `models/urdf/shadow_hand.urdf` equal shadowHand() (ShadowTipFrame::kUrdf):
/// fingers FF, MF, RF, LF, TH, root `rh_palm` (or `rh_forearm` with the wrist
/// joints WRJ2, WRJ1 as mount when @p with_wrist), couplings FFJ0 ... LFJ0 on
/// [0, 3.1415] rad from the J1-mimics-J2 joints.
inline UrdfHandSpec shadowHandUrdfSpec(bool with_wrist = false) {
  UrdfHandSpec spec;
  spec.fingertips = {"rh_fftip", "rh_mftip", "rh_rftip", "rh_lftip", "rh_thtip"};
  spec.options.finger_names = {"FF", "MF", "RF", "LF", "TH"};
  spec.options.root_link = with_wrist ? "rh_forearm" : "rh_palm";
  spec.options.palm_link = "rh_palm";
  for (const char* f : {"FF", "MF", "RF", "LF"})
    spec.options.couplings[std::string(f) + "J2"] = UrdfCoupling{std::string(f) + "J0", 0.0, 3.1415};
  return spec;
}

/// Fingertips and options that make handModelFromUrdfFile() on the shipped
/// `models/urdf/allegro_hand.urdf` equal allegroHand(): fingers ff, mf, rf, th.
inline UrdfHandSpec allegroHandUrdfSpec() {
  UrdfHandSpec spec;
  spec.fingertips = {"ff_tip", "mf_tip", "rf_tip", "th_tip"};
  spec.options.finger_names = {"ff", "mf", "rf", "th"};
  spec.options.root_link = "palm";
  return spec;
}

namespace detail {
namespace urdf_io {

[[noreturn]] inline void fail(UrdfErrorCode code, const std::string& message) {
  throw UrdfError(code, message);
}

inline std::string inQuotes(const std::string& s) { return "'" + s + "'"; }

/// One message urdfdom logged while parsing.
struct LogMessage {
  std::string text;
  console_bridge::LogLevel level;
  std::string file;
  int line;
};

/// console_bridge handler that records urdfdom's messages while `sink` is set
/// and otherwise passes them on to `forward`. One static instance, so that
/// console_bridge never keeps a pointer to a destroyed handler.
class CapturingHandler : public console_bridge::OutputHandler {
 public:
  void log(const std::string& text, console_bridge::LogLevel level, const char* filename, int line) override {
    if (sink) {
      sink->push_back({text, level, filename ? filename : "", line});
    } else if (forward) {
      forward->log(text, level, filename, line);
    }
  }
  std::vector<LogMessage>* sink = nullptr;
  console_bridge::OutputHandler* forward = nullptr;
};

inline CapturingHandler& capturingHandler() {
  static CapturingHandler handler;
  return handler;
}

/// Installs the capturing handler for its lifetime (restores the previous one
/// on every path out, exceptions included).
class CaptureScope {
 public:
  explicit CaptureScope(std::vector<LogMessage>& sink) : previous_(console_bridge::getOutputHandler()) {
    CapturingHandler& h = capturingHandler();
    if (previous_ != &h) h.forward = previous_;
    h.sink = &sink;
    console_bridge::useOutputHandler(&h);
  }
  ~CaptureScope() {
    console_bridge::useOutputHandler(previous_);
    capturingHandler().sink = nullptr;
  }
  CaptureScope(const CaptureScope&) = delete;
  CaptureScope& operator=(const CaptureScope&) = delete;
  /// The handler that was active before.
  console_bridge::OutputHandler* previous() const { return previous_; }

 private:
  console_bridge::OutputHandler* previous_;
};

/// Parses @p xml with urdfdom. Its messages are captured: on failure they go
/// into the error, on success they are passed on to the previous handler.
inline urdf::ModelInterfaceSharedPtr parse(const std::string& xml) {
  std::vector<LogMessage> messages;
  urdf::ModelInterfaceSharedPtr model;
  std::string exception_text;
  console_bridge::OutputHandler* previous = nullptr;
  {
    CaptureScope scope(messages);
    previous = scope.previous();
    try {
      model = urdf::parseURDF(xml);
    } catch (const std::exception& e) {
      exception_text = e.what();
    }
  }
  if (!model) {
    std::string why;
    for (const auto& m : messages)
      if (m.level >= console_bridge::CONSOLE_BRIDGE_LOG_ERROR) why += (why.empty() ? "" : "; ") + m.text;
    if (!exception_text.empty()) why += (why.empty() ? "" : "; ") + exception_text;
    fail(UrdfErrorCode::kMalformed, "urdfdom could not parse the URDF" + (why.empty() ? "" : ": " + why));
  }
  if (previous)
    for (const auto& m : messages)
      if (m.level >= console_bridge::getLogLevel()) previous->log(m.text, m.level, m.file.c_str(), m.line);
  return model;
}

/// Owns a parsed model; on destruction it empties the links' child lists. urdfdom
/// links own their children through shared_ptr, so a URDF whose links form a
/// cycle of parents would otherwise never be freed.
struct ParsedModel {
  urdf::ModelInterfaceSharedPtr model;  ///< The parsed model (never null).
  ParsedModel(const ParsedModel&) = delete;
  ParsedModel& operator=(const ParsedModel&) = delete;
  explicit ParsedModel(urdf::ModelInterfaceSharedPtr m) : model(std::move(m)) {}
  ~ParsedModel() {
    if (!model) return;
    for (auto& entry : model->links_) {
      if (!entry.second) continue;
      entry.second->child_links.clear();
      entry.second->child_joints.clear();
    }
  }
};

inline Pose<double> toPose(const urdf::Pose& p) {
  return poseFromQuaternion<double>(Vector3<double>(p.position.x, p.position.y, p.position.z), p.rotation.w,
                                    p.rotation.x, p.rotation.y, p.rotation.z);
}

inline const char* typeName(int type) {
  switch (type) {
    case urdf::Joint::REVOLUTE:
      return "revolute";
    case urdf::Joint::CONTINUOUS:
      return "continuous";
    case urdf::Joint::PRISMATIC:
      return "prismatic";
    case urdf::Joint::FLOATING:
      return "floating";
    case urdf::Joint::PLANAR:
      return "planar";
    case urdf::Joint::FIXED:
      return "fixed";
    default:
      return "unknown";
  }
}

/// The joints from @p ancestor down to @p link (root outward).
/// @param role  what @p link is, for the messages ("fingertip link", "palm link").
inline std::vector<urdf::JointConstSharedPtr> pathFrom(const urdf::ModelInterface& model,
                                                       const std::string& ancestor, const std::string& link,
                                                       const std::string& role) {
  std::vector<urdf::JointConstSharedPtr> path;
  std::string current = link;
  const std::size_t max_steps = model.links_.size();
  while (current != ancestor) {
    const urdf::LinkConstSharedPtr l = model.getLink(current);
    const urdf::JointConstSharedPtr j = l ? l->parent_joint : urdf::JointConstSharedPtr();
    if (!j)
      fail(UrdfErrorCode::kNotBelowRoot, role + " " + inQuotes(link) + " is not below " + inQuotes(ancestor) +
                                             " (reached " + inQuotes(current) +
                                             ", which has no parent joint)");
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
inline double rigidBodyMass(const urdf::ModelInterface& model, const urdf::LinkConstSharedPtr& link,
                            int depth = 0) {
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
      fail(UrdfErrorCode::kUnsupportedJoint,
           "joint " + inQuotes(j->name) + " is " + typeName(j->type) +
               (continuous ? " (UrdfOptions::allow_continuous is false)" : "") +
               "; inhand models revolute joints only (fixed joints are folded)");
    RevoluteJoint<double> r;
    r.name = j->name;
    r.link_name = j->child_link_name;
    r.origin = pending * t;
    const Vector3<double> axis(j->axis.x, j->axis.y, j->axis.z);
    if (!(axis.norm() > 1e-12))
      fail(UrdfErrorCode::kMalformed, "joint " + inQuotes(j->name) + " has a zero axis");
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
        fail(UrdfErrorCode::kInvalidOptions,
             "fingertip link " + inQuotes(fingertips[a]) + " is listed twice");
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
    if (tip == palm)
      fail(UrdfErrorCode::kNotBelowRoot, "fingertip link " + inQuotes(tip) + " is the palm link itself");
    FoldedPath chain = fold(urdf_model, pathFrom(urdf_model, palm, tip, "fingertip link"), options, palm);
    if (chain.joints.empty())
      fail(UrdfErrorCode::kEmptyChain,
           "only fixed joints between palm link " + inQuotes(palm) + " and fingertip link " + inQuotes(tip));
    for (const auto& j : chain.joints) {
      const auto [it, inserted] = owner.emplace(j.name, tip);
      if (!inserted)
        fail(UrdfErrorCode::kSharedJoint,
             "moving joint " + inQuotes(j.name) + " is shared by fingertip links " + inQuotes(it->second) +
                 " and " + inQuotes(tip) +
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
        fail(UrdfErrorCode::kInvalidMimic, "joint " + inQuotes(j->name) + " mimics " + inQuotes(leader_name) +
                                               ", which is not a joint of the URDF");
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
      fail(UrdfErrorCode::kInvalidOptions, "UrdfOptions::couplings names joint " + inQuotes(key) +
                                               ", which no mimic joint of the model follows");

  const std::string invalid = m.validate();
  if (!invalid.empty()) fail(UrdfErrorCode::kInvalidModel, "model " + inQuotes(m.name) + ": " + invalid);
  return m;
}

}  // namespace urdf_io
}  // namespace detail

/// Builds a run-time-sized hand model from the URDF text @p urdf_xml.
///
/// Each finger is the chain from the palm link (UrdfOptions::palm_link, default
/// the root link) down to one link of @p fingertip_links, in that order; q is
/// ordered mount joints, then finger 0's joints from the palm outward, and so
/// on. Fixed joints are folded into the next joint's origin, or into the tip
/// frame (the fingertip link's frame in the distal link frame). Revolute joints
/// keep their name, child link, axis (normalised), limits, velocity and effort
/// limits (0 read as unknown: +inf) and the mass of their child link plus the
/// links fixed to it. Continuous joints: see UrdfOptions::allow_continuous.
/// Each group of joints that mimic one leader joint becomes a JointCoupling
/// over (leader, followers...) with coefficients (1, multiplier...) (the mimic
/// offset is not part of it): the Shadow hand's J1 mimicking J2 gives J0 = J2 + J1.
/// The fingertip contact sphere is the first `<collision>` sphere on the
/// fingertip link, else on the links above it up to the distal link, unless
/// UrdfOptions::fingertip_spheres gives one; none found: radius 0.
///
/// @tparam Scalar  scalar type of the model (built in double, then cast).
/// @throws UrdfError naming the link or joint at fault (see UrdfErrorCode).
template <typename Scalar = double>
HandModel<Scalar, Dynamic, Dynamic> handModelFromUrdf(const std::string& urdf_xml,
                                                      const std::vector<std::string>& fingertip_links,
                                                      const UrdfOptions& options = {}) {
  const detail::urdf_io::ParsedModel parsed(detail::urdf_io::parse(urdf_xml));
  return detail::urdf_io::build(*parsed.model, fingertip_links, options).template cast<Scalar>();
}

/// handModelFromUrdf() on the contents of the file @p path.
/// @throws UrdfError with UrdfErrorCode::kFileUnreadable when the file cannot
///         be read (the message names the path), otherwise as handModelFromUrdf().
template <typename Scalar = double>
HandModel<Scalar, Dynamic, Dynamic> handModelFromUrdfFile(const std::string& path,
                                                          const std::vector<std::string>& fingertip_links,
                                                          const UrdfOptions& options = {}) {
  std::error_code ec;
  if (std::filesystem::is_directory(path, ec))
    detail::urdf_io::fail(UrdfErrorCode::kFileUnreadable,
                          "cannot read URDF file '" + path + "': it is a directory");
  std::ifstream in(path, std::ios::binary);
  if (!in) detail::urdf_io::fail(UrdfErrorCode::kFileUnreadable, "cannot open URDF file '" + path + "'");
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) detail::urdf_io::fail(UrdfErrorCode::kFileUnreadable, "cannot read URDF file '" + path + "'");
  try {
    return handModelFromUrdf<Scalar>(text.str(), fingertip_links, options);
  } catch (const UrdfError& e) {
    throw UrdfError(e.code(), "file '" + path + "': " + e.message());
  }
}

/// handModelFromUrdfFile() with a UrdfHandSpec (fingertips and options), e.g.
/// `handModelFromUrdfFile(path, shadowHandUrdfSpec())`.
template <typename Scalar = double>
HandModel<Scalar, Dynamic, Dynamic> handModelFromUrdfFile(const std::string& path, const UrdfHandSpec& spec) {
  return handModelFromUrdfFile<Scalar>(path, spec.fingertips, spec.options);
}

}  // namespace inhand
