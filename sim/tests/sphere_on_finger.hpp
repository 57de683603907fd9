// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
// The contact tests' rig: a sphere on the first finger's pad.
#pragma once

#include <gtest/gtest.h>

#include <inhand/inhand.hpp>

#include "inhand_sim/engine.hpp"

namespace inhand_test {

/// Neutral hand (fingers straight up, pads facing -y); a 2.5 cm sphere
/// touching the FF pad sphere with @p penetration [m]; no gravity.
inline inhand_sim::SimOptions sphereOnFirstFinger(double penetration) {
  const auto model = inhand::shadowHand<double>();
  inhand::HandData<double, 5, 5> data(model);
  EXPECT_EQ(inhand::forwardKinematics(model, data, model.neutralConfiguration()), inhand::Status::kOk);
  const auto& tip = model.fingers[0].fingertip;
  const Eigen::Vector3d centre = data.finger[0].link.back().act(tip.center);
  inhand_sim::SimOptions config;
  config.gravity = false;
  config.object.shape = inhand_sim::ObjectShape::kSphere;
  config.object.pose.translation = centre - Eigen::Vector3d::UnitY() * (tip.radius + 0.025 - penetration);
  return config;
}

}  // namespace inhand_test
