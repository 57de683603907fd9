// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// The constant description of a hand: a palm, optional mount (wrist) joints
/// and F finger chains of revolute joints.
#pragma once

#include <cmath>
#include <stdexcept>
#include <string>
#include <vector>

#include "inhand/core/bounded_array.hpp"
#include "inhand/core/scalar.hpp"
#include "inhand/kinematics/joint.hpp"

namespace inhand {

/// One finger: a serial chain of revolute joints from the palm to the distal
/// link, a tip frame and the fingertip contact sphere (both in the distal link
/// frame, i.e. the child frame of the last joint).
template <typename Scalar, int MaxJoints>
struct Chain {
  std::string name;                                       ///< Finger name, e.g. "FF".
  BoundedArray<RevoluteJoint<Scalar>, MaxJoints> joints;  ///< From the palm outward.
  Pose<Scalar> tip;                                       ///< Tip frame in the distal link frame.
  ContactSphere<Scalar> fingertip;                        ///< Pad approximation in the distal link frame.

  /// Number of joints of this chain.
  int numJoints() const { return static_cast<int>(joints.size()); }

  /// The same chain in another scalar type and/or capacity.
  template <typename NewScalar, int NewMaxJoints = MaxJoints>
  Chain<NewScalar, NewMaxJoints> cast() const {
    Chain<NewScalar, NewMaxJoints> out;
    out.name = name;
    for (const auto& j : joints) out.joints.push_back(j.template cast<NewScalar>());
    out.tip = tip.template cast<NewScalar>();
    out.fingertip = fingertip.template cast<NewScalar>();
    return out;
  }
};

/// Constant model of a hand, generic over the scalar type, the number of
/// fingers and the maximum number of joints per finger chain.
///
/// @tparam Scalar     float, double or an autodiff scalar.
/// @tparam Fingers    number of finger chains, or inhand::Dynamic (run time).
/// @tparam MaxJoints  most joints in any one chain (and in the mount), or
///                    inhand::Dynamic. Chains of different lengths (Shadow:
///                    4, 4, 4, 5, 5) share the bound and store joints inline.
///
/// The reference frame R of every result is the model's root: the palm when
/// `mount` is empty, otherwise the frame the first mount joint hangs from (the
/// Shadow forearm). The joint vector q is ordered: mount joints, then finger 0's
/// joints from the palm outward, then finger 1's, and so on.
///
/// A model is built once (construction may allocate and throw); the kinematics
/// functions only read it, so one model can be shared by many HandData.
template <typename Scalar_, int Fingers, int MaxJoints>
class HandModel {
  static_assert(Fingers == Dynamic || Fingers > 0, "HandModel: Fingers must be > 0 or Dynamic");
  static_assert(MaxJoints == Dynamic || MaxJoints > 0, "HandModel: MaxJoints must be > 0 or Dynamic");

 public:
  using Scalar = Scalar_;                       ///< Scalar type.
  static constexpr int kFingers = Fingers;      ///< Finger count (or Dynamic).
  static constexpr int kMaxJoints = MaxJoints;  ///< Joints per chain bound (or Dynamic).
  /// Bound on the total number of joints (mount + all fingers), or Dynamic.
  static constexpr int kMaxDofs = detail::plusOrDynamic(detail::timesOrDynamic(Fingers, MaxJoints), MaxJoints);
  /// Bound on the rows of the stacked translational contact Jacobian (3 per finger).
  static constexpr int kMaxContactRows = detail::timesOrDynamic(3, Fingers);

  using ChainType = Chain<Scalar, MaxJoints>;                  ///< One finger chain.
  using JointVector = BoundedVector<Scalar, kMaxDofs>;         ///< Whole-hand joint vector.
  using FingerJointVector = BoundedVector<Scalar, MaxJoints>;  ///< One chain's joints.

  std::string name;                ///< Model name, e.g. "shadow_hand_e3m5_right".
  std::string root_name = "palm";  ///< Name of the reference (root) frame.
  std::string palm_name = "palm";  ///< Name of the palm link (equals root without mount).
  /// Joints between the root and the palm (e.g. the Shadow wrist); empty when the
  /// palm is the root. Shared by every finger: they add columns to all contact Jacobians.
  BoundedArray<RevoluteJoint<Scalar>, MaxJoints> mount;
  FixedOrDynamicArray<ChainType, Fingers> fingers;  ///< The finger chains.
  std::vector<JointCoupling<Scalar>> couplings;     ///< Actuator couplings (data only).

  HandModel() = default;
  /// Run-time finger count: creates @p num_fingers empty chains. For a
  /// compile-time finger count @p num_fingers must equal Fingers.
  explicit HandModel(int num_fingers) {
    if constexpr (Fingers == Dynamic) {
      if (num_fingers <= 0) throw std::invalid_argument("inhand::HandModel: need at least one finger");
      fingers.resize(static_cast<std::size_t>(num_fingers));
    } else if (num_fingers != Fingers) {
      throw std::invalid_argument("inhand::HandModel: finger count differs from the template's");
    }
  }

  /// Number of finger chains.
  int numFingers() const { return static_cast<int>(fingers.size()); }
  /// Number of mount (wrist) joints.
  int numMountJoints() const { return static_cast<int>(mount.size()); }
  /// Total number of joints nq (length of q).
  int nq() const {
    int n = numMountJoints();
    for (const auto& c : fingers) n += c.numJoints();
    return n;
  }
  /// Number of actuators of a valid model: nq less, per coupling, its joints
  /// but one (Shadow: 24 joints, 20 actuators). See Actuation.
  int numActuators() const {
    int n = nq();
    for (const auto& k : couplings) n -= static_cast<int>(k.joints.size()) - 1;
    return n;
  }
  /// Index in q of the first joint of finger @p finger.
  int fingerOffset(int finger) const {
    int n = numMountJoints();
    for (int f = 0; f < finger; ++f) n += fingers[static_cast<std::size_t>(f)].numJoints();
    return n;
  }
  /// Index in q of the joint called @p joint_name, or -1.
  int jointIndex(const std::string& joint_name) const {
    int idx = 0;
    for (const auto& j : mount) {
      if (j.name == joint_name) return idx;
      ++idx;
    }
    for (const auto& c : fingers)
      for (const auto& j : c.joints) {
        if (j.name == joint_name) return idx;
        ++idx;
      }
    return -1;
  }
  /// Finger whose chain holds joint @p joint (index in q), or -1 for a mount
  /// joint or an index out of range.
  int fingerOfJoint(int joint) const {
    int start = numMountJoints();
    if (joint < start) return -1;
    for (int f = 0; f < numFingers(); ++f) {
      start += fingers[static_cast<std::size_t>(f)].numJoints();
      if (joint < start) return f;
    }
    return -1;
  }
  /// Index of the finger called @p finger_name, or -1.
  int fingerIndex(const std::string& finger_name) const {
    for (int f = 0; f < numFingers(); ++f)
      if (fingers[static_cast<std::size_t>(f)].name == finger_name) return f;
    return -1;
  }

  /// Lower joint limits in q order [rad].
  JointVector lowerLimits() const {
    return gather([](const RevoluteJoint<Scalar>& j) { return j.lower; });
  }
  /// Upper joint limits in q order [rad].
  JointVector upperLimits() const {
    return gather([](const RevoluteJoint<Scalar>& j) { return j.upper; });
  }
  /// Joint velocity limits in q order [rad/s] (+inf where unknown).
  JointVector velocityLimits() const {
    return gather([](const RevoluteJoint<Scalar>& j) { return j.velocity_limit; });
  }
  /// q = 0 clamped into the joint limits.
  JointVector neutralConfiguration() const {
    return gather([](const RevoluteJoint<Scalar>& j) { return clamp(Scalar(0), j.lower, j.upper); });
  }

  /// Checks the model; returns an empty string when it is valid, otherwise a
  /// message naming the first problem (finger, joint and what is wrong).
  std::string validate() const {
    const auto bad = [](const std::string& where, const std::string& what) { return where + ": " + what; };
    const auto check_joint = [&](const RevoluteJoint<Scalar>& j, const std::string& where) -> std::string {
      using std::abs;
      if (!allFinite(j.origin.rotation) || !allFinite(j.origin.translation) || !allFinite(j.axis))
        return bad(where, "non-finite origin or axis");
      const Matrix3<Scalar> rtr = j.origin.rotation.transpose() * j.origin.rotation;
      if (!((rtr - Matrix3<Scalar>::Identity()).cwiseAbs().maxCoeff() < Scalar(1e-5)))
        return bad(where, "origin rotation is not orthonormal");
      if (!(abs(j.axis.norm() - Scalar(1)) < Scalar(1e-5))) return bad(where, "axis is not a unit vector");
      if (!isFinite(j.lower) || !isFinite(j.upper) || !(j.lower <= j.upper))
        return bad(where, "joint limits must be finite with lower <= upper");
      if (!(j.velocity_limit > Scalar(0))) return bad(where, "velocity limit must be > 0 (or +inf)");
      return {};
    };
    if (fingers.empty()) return "model has no fingers";
    for (const auto& j : mount) {
      const std::string e = check_joint(j, "mount joint '" + j.name + "'");
      if (!e.empty()) return e;
    }
    for (const auto& c : fingers) {
      if (c.joints.empty()) return bad("finger '" + c.name + "'", "has no joints");
      for (const auto& j : c.joints) {
        const std::string e = check_joint(j, "finger '" + c.name + "' joint '" + j.name + "'");
        if (!e.empty()) return e;
      }
      if (!allFinite(c.tip.translation) || !allFinite(c.tip.rotation) || !allFinite(c.fingertip.center) ||
          !isFinite(c.fingertip.radius) || c.fingertip.radius < Scalar(0))
        return bad("finger '" + c.name + "'", "bad tip frame or fingertip sphere");
    }
    const int n = nq();
    std::vector<int> owner(static_cast<std::size_t>(n), -1);  // coupling of each joint
    for (std::size_t i = 0; i < couplings.size(); ++i) {
      using std::abs;
      const auto& k = couplings[i];
      const std::string where = "coupling '" + k.name + "'";
      if (k.joints.empty() || k.joints.size() != k.coefficients.size())
        return bad(where, "needs one coefficient per joint");
      if (!k.split.empty() && k.split.size() != k.joints.size()) return bad(where, "needs one split entry per joint");
      if (!isFinite(k.lower) || !isFinite(k.upper) || !(k.lower <= k.upper))
        return bad(where, "limits must be finite with lower <= upper");
      int finger = -2;
      Scalar norm2 = Scalar(0), gain = Scalar(0);
      for (std::size_t j = 0; j < k.joints.size(); ++j) {
        const int idx = k.joints[j];
        if (idx < 0 || idx >= n) return bad(where, "joint index out of range");
        if (owner[static_cast<std::size_t>(idx)] >= 0)
          return bad(where, "joint " + std::to_string(idx) + " is already in coupling '" +
                                couplings[static_cast<std::size_t>(owner[static_cast<std::size_t>(idx)])].name + "'");
        owner[static_cast<std::size_t>(idx)] = static_cast<int>(i);
        const int f = fingerOfJoint(idx);
        if (f < 0) return bad(where, "couples a mount joint (only finger joints can be coupled)");
        if (finger != -2 && f != finger) return bad(where, "couples joints of different fingers");
        finger = f;
        const Scalar c = k.coefficients[j];
        if (!isFinite(c) || c == Scalar(0)) return bad(where, "coefficients must be finite and non-zero");
        norm2 += c * c;
        if (!k.split.empty()) {
          if (!isFinite(k.split[j])) return bad(where, "split entries must be finite");
          gain += c * k.split[j];
        }
      }
      if (!isFinite(norm2)) return bad(where, "coefficients too large");
      if (!k.split.empty() && !(abs(gain - Scalar(1)) < Scalar(1e-4)))
        return bad(where, "split must satisfy sum(coefficients * split) = 1");
    }
    return {};
  }
  /// Throws std::invalid_argument with validate()'s message when the model is invalid.
  void checkValid() const {
    const std::string e = validate();
    if (!e.empty()) throw std::invalid_argument("inhand::HandModel '" + name + "': " + e);
  }

  /// The same model in another scalar type (e.g. float, or an autodiff scalar).
  template <typename NewScalar>
  HandModel<NewScalar, Fingers, MaxJoints> cast() const {
    return convert<NewScalar, Fingers, MaxJoints>();
  }

  /// Why this model does not fit the size parameters @p NewFingers and
  /// @p NewMaxJoints: an empty string when it fits (resized() then succeeds),
  /// otherwise a message naming the finger count or the first finger (or the
  /// mount) with more joints than @p NewMaxJoints. Dynamic always fits.
  template <int NewFingers, int NewMaxJoints>
  std::string sizeMismatch() const {
    const auto target = [] {
      const auto str = [](int v) { return v == Dynamic ? std::string("Dynamic") : std::to_string(v); };
      return "HandModel<Scalar, " + str(NewFingers) + ", " + str(NewMaxJoints) + ">";
    };
    if (NewFingers != Dynamic && numFingers() != NewFingers)
      return "the model has " + std::to_string(numFingers()) + " fingers, " + target() + " holds exactly " +
             std::to_string(NewFingers);
    if (NewMaxJoints == Dynamic) return {};
    if (numMountJoints() > NewMaxJoints)
      return "the mount has " + std::to_string(numMountJoints()) + " joints, " + target() + " holds at most " +
             std::to_string(NewMaxJoints);
    for (const auto& c : fingers)
      if (c.numJoints() > NewMaxJoints)
        return "finger '" + c.name + "' has " + std::to_string(c.numJoints()) + " joints, " + target() +
               " holds at most " + std::to_string(NewMaxJoints) + " per chain";
    return {};
  }
  /// True when the model fits the size parameters (see sizeMismatch()).
  template <int NewFingers, int NewMaxJoints>
  bool fits() const {
    return sizeMismatch<NewFingers, NewMaxJoints>().empty();
  }

  /// The same model with other size parameters (e.g. Dynamic, Dynamic for a
  /// run-time-sized model, or a run-time-sized model, such as one loaded from
  /// URDF, to compile-time sizes). Throws std::length_error with
  /// sizeMismatch()'s message when the hand does not fit the new bounds.
  template <int NewFingers, int NewMaxJoints>
  HandModel<Scalar, NewFingers, NewMaxJoints> resized() const {
    return convert<Scalar, NewFingers, NewMaxJoints>();
  }

  /// Scalar and size conversion in one (what cast() and resized() call);
  /// throws std::length_error as resized() does.
  template <typename NewScalar, int NewFingers, int NewMaxJoints>
  HandModel<NewScalar, NewFingers, NewMaxJoints> convert() const {
    const std::string mismatch = sizeMismatch<NewFingers, NewMaxJoints>();
    if (!mismatch.empty()) throw std::length_error("inhand::HandModel '" + name + "' does not fit: " + mismatch);
    HandModel<NewScalar, NewFingers, NewMaxJoints> out;
    if constexpr (NewFingers == Dynamic) out.fingers.resize(fingers.size());
    out.name = name;
    out.root_name = root_name;
    out.palm_name = palm_name;
    for (const auto& j : mount) out.mount.push_back(j.template cast<NewScalar>());
    for (std::size_t f = 0; f < fingers.size(); ++f)
      out.fingers[f] = fingers[f].template cast<NewScalar, NewMaxJoints>();
    for (const auto& k : couplings) out.couplings.push_back(k.template cast<NewScalar>());
    return out;
  }

 private:
  template <typename Getter>
  JointVector gather(Getter get) const {
    JointVector v(nq());
    int i = 0;
    for (const auto& j : mount) v[i++] = get(j);
    for (const auto& c : fingers)
      for (const auto& j : c.joints) v[i++] = get(j);
    return v;
  }
};

}  // namespace inhand
