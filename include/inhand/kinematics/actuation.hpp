// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Actuated coordinates of a hand with coupled joints (the Shadow hand's
/// J0 = J1 + J2): which joints each actuator drives, the map q -> a, and the
/// rigid split a_dot -> q_dot that the actuated inverse kinematics uses.
///
///   a = A q      (A: one row per actuator, the coupling coefficients; 1 for an uncoupled joint)
///   q_dot = S a_dot  (S: the split model, A S = I)
///
/// The contact Jacobian in actuated coordinates is J_act = J S.
#pragma once

#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "inhand/kinematics/hand_model.hpp"

namespace inhand {

/// The joint-to-actuator map of a model, built once (it may allocate and
/// throw); every query and conversion afterwards is allocation-free for
/// compile-time sizes and never throws.
///
/// Actuators are ordered as the joints: an uncoupled joint is its own
/// actuator; a coupling's actuator takes the place of its first joint in q
/// order (Shadow FF: FFJ4, FFJ3, FFJ0 — the order of the hand's actuator list).
template <typename Scalar, int Fingers, int MaxJoints>
class Actuation {
 public:
  using Model = HandModel<Scalar, Fingers, MaxJoints>;      ///< The matching model type.
  using JointVector = typename Model::JointVector;          ///< Joint- or actuator-sized vector.
  using IndexVector = BoundedVector<int, Model::kMaxDofs>;  ///< Joint-sized index vector.

  /// The identity map of a model without couplings, sized 0 (call the other constructor).
  Actuation() = default;

  /// Builds the map of @p model; throws std::invalid_argument (HandModel::validate()'s
  /// message) for an invalid model or coupling.
  explicit Actuation(const Model& model) {
    model.checkValid();
    const int n = model.nq();
    actuator_of_.setConstant(n, -1);
    coefficient_.setOnes(n);
    split_.setOnes(n);
    // Which coupling owns each joint, and its first joint.
    std::vector<int> owner(static_cast<std::size_t>(n), -1);
    for (std::size_t i = 0; i < model.couplings.size(); ++i)
      for (int j : model.couplings[i].joints) owner[static_cast<std::size_t>(j)] = static_cast<int>(i);
    const JointVector lo = model.lowerLimits(), hi = model.upperLimits(), vel = model.velocityLimits();
    std::vector<int> actuator_of_coupling(model.couplings.size(), -1);
    std::vector<Scalar> a_lo, a_hi, a_vel;
    for (int j = 0; j < n; ++j) {
      const int k = owner[static_cast<std::size_t>(j)];
      if (k < 0) {
        actuator_of_[j] = static_cast<int>(a_lo.size());
        a_lo.push_back(lo[j]);
        a_hi.push_back(hi[j]);
        a_vel.push_back(vel[j]);
        names_.push_back(jointName(model, j));
        continue;
      }
      const auto ku = static_cast<std::size_t>(k);
      if (actuator_of_coupling[ku] < 0) {
        const auto& c = model.couplings[ku];
        actuator_of_coupling[ku] = static_cast<int>(a_lo.size());
        a_lo.push_back(c.lower);
        a_hi.push_back(c.upper);
        a_vel.push_back(std::numeric_limits<Scalar>::infinity());
        names_.push_back(c.name);
      }
      actuator_of_[j] = actuator_of_coupling[ku];
    }
    for (std::size_t i = 0; i < model.couplings.size(); ++i) {
      using std::abs;
      const auto& c = model.couplings[i];
      Scalar norm2 = Scalar(0);
      for (const Scalar& v : c.coefficients) norm2 += v * v;
      const int a = actuator_of_coupling[i];
      for (std::size_t m = 0; m < c.joints.size(); ++m) {
        const int j = c.joints[m];
        coefficient_[j] = c.coefficients[m];
        split_[j] = c.split.empty() ? Scalar(c.coefficients[m] / norm2) : c.split[m];
        // The actuator's speed limit: the fastest a_dot that keeps every joint within its own.
        if (split_[j] != Scalar(0)) {
          const Scalar limit = vel[j] / abs(split_[j]);
          if (limit < a_vel[static_cast<std::size_t>(a)]) a_vel[static_cast<std::size_t>(a)] = limit;
        }
      }
    }
    const int na = static_cast<int>(a_lo.size());
    lower_.resize(na);
    upper_.resize(na);
    velocity_limit_.resize(na);
    for (int a = 0; a < na; ++a) {
      lower_[a] = a_lo[static_cast<std::size_t>(a)];
      upper_[a] = a_hi[static_cast<std::size_t>(a)];
      velocity_limit_[a] = a_vel[static_cast<std::size_t>(a)];
    }
  }

  /// Number of joints nq.
  int numJoints() const { return static_cast<int>(actuator_of_.size()); }
  /// Number of actuators (nq minus, per coupling, its joints less one).
  int numActuators() const { return static_cast<int>(lower_.size()); }
  /// True when some actuator drives more than one joint.
  bool coupled() const { return numActuators() < numJoints(); }
  /// Actuator driving joint @p joint (index in q).
  int actuatorOf(int joint) const { return actuator_of_[joint]; }
  /// Row entry of A for joint @p joint: a[actuatorOf(joint)] += coefficient(joint) q[joint].
  Scalar coefficient(int joint) const { return coefficient_[joint]; }
  /// Column entry of S for joint @p joint: q_dot[joint] = split(joint) a_dot[actuatorOf(joint)].
  Scalar split(int joint) const { return split_[joint]; }
  /// Limits of the actuated coordinates [rad]: the coupling's range, or the joint's.
  const JointVector& lowerLimits() const { return lower_; }
  /// Upper limits of the actuated coordinates [rad].
  const JointVector& upperLimits() const { return upper_; }
  /// Actuator velocity limits [rad/s]: a coupling's is the largest a_dot whose
  /// split keeps every joint within its own limit.
  const JointVector& velocityLimits() const { return velocity_limit_; }
  /// Actuator names: the coupling's name (e.g. "FFJ0") or the joint's.
  const std::vector<std::string>& names() const { return names_; }

  /// a = A q (actuated coordinates of the joint angles @p q, or of velocities).
  /// @return false, @p a untouched, when q has the wrong size.
  template <typename Derived>
  [[nodiscard]] bool toActuators(const Eigen::MatrixBase<Derived>& q, JointVector& a) const {
    if (q.size() != numJoints()) return false;
    a.setZero(numActuators());
    for (int j = 0; j < numJoints(); ++j) a[actuator_of_[j]] += coefficient_[j] * q[j];
    return true;
  }
  /// q_dot = S a_dot (joint velocities of actuator velocities; also the rigid
  /// split of actuator positions into joint angles).
  /// @return false, @p q untouched, when a has the wrong size.
  template <typename Derived>
  bool split(const Eigen::MatrixBase<Derived>& a, JointVector& q) const {
    if (a.size() != numActuators()) return false;
    q.resize(numJoints());
    for (int j = 0; j < numJoints(); ++j) q[j] = split_[j] * a[actuator_of_[j]];
    return true;
  }
  /// q <- S A q: onto the rigid split (coupled joints in their split ratio,
  /// the sum a kept; uncoupled joints unchanged). False for a wrong size.
  [[nodiscard]] bool project(JointVector& q) const {
    JointVector a;
    if (!toActuators(q, a)) return false;
    return split(a, q);
  }

 private:
  static std::string jointName(const Model& model, int joint) {
    int i = 0;
    for (const auto& j : model.mount)
      if (i++ == joint) return j.name;
    for (const auto& c : model.fingers)
      for (const auto& j : c.joints)
        if (i++ == joint) return j.name;
    return {};
  }

  IndexVector actuator_of_;
  JointVector coefficient_, split_;
  JointVector lower_, upper_, velocity_limit_;
  std::vector<std::string> names_;
};

}  // namespace inhand
