// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Revolute joints, fingertip contact geometry and joint couplings: the
/// constant parts of a hand description.
#pragma once

#include <limits>
#include <string>
#include <vector>

#include "inhand/core/pose.hpp"

namespace inhand {

/// A revolute joint and the link it moves (its child).
///
/// Convention (as MJCF): the joint sits at the origin of its child link frame.
/// At q = 0 the child frame is `origin` in the parent link frame; at angle q it
/// is `origin * Rot(axis, q)`.
template <typename Scalar>
struct RevoluteJoint {
  std::string name;                                 ///< Joint name, e.g. "FFJ3".
  std::string link_name;                            ///< Name of the child link, e.g. "rh_ffproximal".
  Pose<Scalar> origin;                              ///< Child frame in the parent link frame at q = 0 [m].
  Vector3<Scalar> axis = Vector3<Scalar>::UnitZ();  ///< Unit rotation axis, child frame.
  Scalar lower = Scalar(-3.14159265358979323846);   ///< Lower joint limit [rad].
  Scalar upper = Scalar(3.14159265358979323846);    ///< Upper joint limit [rad].
  /// Joint velocity limit [rad/s]; +infinity when unknown or unlimited.
  Scalar velocity_limit = Scalar(std::numeric_limits<double>::infinity());
  /// Joint effort limit [N m]; +infinity when unknown.
  Scalar effort_limit = Scalar(std::numeric_limits<double>::infinity());
  /// Mass of the child link [kg]; 0 when unknown (kinematics do not need it).
  Scalar link_mass = Scalar(0);

  /// The same joint in another scalar type.
  template <typename NewScalar>
  RevoluteJoint<NewScalar> cast() const {
    RevoluteJoint<NewScalar> out;
    out.name = name;
    out.link_name = link_name;
    out.origin = origin.template cast<NewScalar>();
    out.axis = axis.template cast<NewScalar>();
    out.lower = NewScalar(lower);
    out.upper = NewScalar(upper);
    out.velocity_limit = NewScalar(velocity_limit);
    out.effort_limit = NewScalar(effort_limit);
    out.link_mass = NewScalar(link_mass);
    return out;
  }
};

/// Sphere approximating a fingertip pad for contact, in the distal link frame.
template <typename Scalar>
struct ContactSphere {
  Vector3<Scalar> center = Vector3<Scalar>::Zero();  ///< Centre in the distal link frame [m].
  Scalar radius = Scalar(0);                         ///< Radius [m]; 0 when not modelled.

  /// The same sphere in another scalar type.
  template <typename NewScalar>
  ContactSphere<NewScalar> cast() const {
    ContactSphere<NewScalar> out;
    out.center = center.template cast<NewScalar>();
    out.radius = NewScalar(radius);
    return out;
  }
};

/// A linear coupling of joints driven by one actuator: the actuated coordinate
/// is a = sum_k coefficients[k] * q[joints[k]] (the Shadow hand's J0 = J1 + J2).
/// The kinematics ignore it; the actuated inverse kinematics (Actuation,
/// HandIkOptions::use_couplings) move the joints by the rigid split model
/// q_dot[joints[k]] = split[k] * a_dot, with sum_k coefficients[k] * split[k] = 1.
/// All joints of one coupling belong to one finger chain.
template <typename Scalar>
struct JointCoupling {
  std::string name;                  ///< Actuator name, e.g. "FFJ0".
  std::vector<int> joints;           ///< Indices into the hand's joint vector q.
  std::vector<Scalar> coefficients;  ///< One coefficient per joint.
  Scalar lower = Scalar(0);          ///< Lower limit of the actuated coordinate [rad].
  Scalar upper = Scalar(0);          ///< Upper limit of the actuated coordinate [rad].
  /// Rigid split model, one entry per joint; empty (the default): the
  /// minimum-norm split coefficients[k] / sum(coefficients^2) (J1 = J2 for the Shadow J0).
  std::vector<Scalar> split;

  /// The same coupling in another scalar type.
  template <typename NewScalar>
  JointCoupling<NewScalar> cast() const {
    JointCoupling<NewScalar> out;
    out.name = name;
    out.joints = joints;
    out.coefficients.reserve(coefficients.size());
    for (const Scalar& c : coefficients) out.coefficients.push_back(NewScalar(c));
    out.lower = NewScalar(lower);
    out.upper = NewScalar(upper);
    out.split.reserve(split.size());
    for (const Scalar& s : split) out.split.push_back(NewScalar(s));
    return out;
  }
};

}  // namespace inhand
