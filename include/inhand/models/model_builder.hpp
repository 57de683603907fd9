// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Small helpers to write hand models as data tables (used by the built-in
/// models; handy for your own hand).
#pragma once

#include <limits>
#include <string>

#include "inhand/kinematics/joint.hpp"

namespace inhand {

/// Numbers of one revolute joint as they appear in MJCF/URDF-like tables:
/// origin position [m], origin quaternion (w, x, y, z, need not be normalised),
/// axis in the child frame, limits [rad], velocity limit [rad/s], effort [N m],
/// child link mass [kg].
struct JointSpec {
  const char* name;       ///< Joint name.
  const char* link;       ///< Child link name.
  double pos[3];          ///< Origin position in the parent link frame [m].
  double quat[4];         ///< Origin rotation quaternion, w x y z.
  double axis[3];         ///< Rotation axis in the child frame (normalised on use).
  double lower;           ///< Lower limit [rad].
  double upper;           ///< Upper limit [rad].
  double velocity_limit;  ///< [rad/s]; +inf when unknown.
  double effort_limit;    ///< [N m]; +inf when unknown.
  double link_mass;       ///< [kg]; 0 when unknown.
};

/// Builds a RevoluteJoint from a JointSpec.
template <typename Scalar>
RevoluteJoint<Scalar> makeJoint(const JointSpec& s) {
  RevoluteJoint<Scalar> j;
  j.name = s.name;
  j.link_name = s.link;
  j.origin = poseFromQuaternion<double>(Vector3<double>(s.pos[0], s.pos[1], s.pos[2]), s.quat[0], s.quat[1], s.quat[2],
                                        s.quat[3])
                 .template cast<Scalar>();
  j.axis = Vector3<double>(s.axis[0], s.axis[1], s.axis[2]).normalized().template cast<Scalar>();
  j.lower = Scalar(s.lower);
  j.upper = Scalar(s.upper);
  j.velocity_limit = Scalar(s.velocity_limit);
  j.effort_limit = Scalar(s.effort_limit);
  j.link_mass = Scalar(s.link_mass);
  return j;
}

/// +infinity, for "unknown" limits in JointSpec tables.
inline constexpr double kUnknownLimit = std::numeric_limits<double>::infinity();

}  // namespace inhand
