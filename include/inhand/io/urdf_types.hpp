// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The options, errors and hand specifications of URDF loading (urdf.hpp).
#pragma once

#include <limits>
#include <map>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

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
  kInvalidMimic,      ///< A mimic follows a joint not in the URDF or not in the model, or mimics form a cycle.
  kInvalidOptions,    ///< Fingertips or UrdfOptions inconsistent (empty, duplicates, sizes, unknown keys).
  kInvalidModel,      ///< The model built fails HandModel::validate() (e.g. lower > upper), message quoted.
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

/// Fingertips and options that make handModelFromUrdfFile() on the shipped
/// `models/urdf/three_finger_hand.urdf` equal threeFingerHand(): fingers F1, F2, TH.
inline UrdfHandSpec threeFingerHandUrdfSpec() {
  UrdfHandSpec spec;
  spec.fingertips = {"f1_tip", "f2_tip", "th_tip"};
  spec.options.finger_names = {"F1", "F2", "TH"};
  spec.options.root_link = "palm";
  return spec;
}

}  // namespace inhand
