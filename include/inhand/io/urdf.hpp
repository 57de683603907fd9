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

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <system_error>
#include <vector>

#include "inhand/io/urdf_build.hpp"
#include "inhand/io/urdf_parse.hpp"
#include "inhand/io/urdf_types.hpp"
#include "inhand/kinematics/hand_model.hpp"

namespace inhand {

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
    detail::urdf_io::fail(UrdfErrorCode::kFileUnreadable, "cannot read URDF file '" + path + "': it is a directory");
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
