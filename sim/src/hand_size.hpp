// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Internal: runs harness code on a hand model at its compile-time size.
#pragma once

#include "inhand_sim/engine.hpp"

namespace inhand_sim::detail {

/// Calls @p f with @p model at the compile-time size it fits exactly, among
/// those the harness compiles in (5 fingers of at most 5 joints: the
/// controller and the planner then run their fixed-size code, as a robot's
/// program would for its hand), else with @p model itself (run-time sized).
/// The two calls must return the same type.
template <typename F>
decltype(auto) withHandSize(const SimModel& model, F&& f) {
  if (model.fits<5, 5>()) return f(model.resized<5, 5>());
  return f(model);
}

}  // namespace inhand_sim::detail
