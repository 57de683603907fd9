// Copyright (c) 2026 the inhand authors. SPDX-License-Identifier: BSD-3-Clause
/// @file
/// Umbrella header: everything in inhand that needs Eigen alone.
#pragma once

#include "inhand/control/composite_controller.hpp"
#include "inhand/control/finger_motion.hpp"
#include "inhand/control/force_planner.hpp"
#include "inhand/control/hierarchical_controller.hpp"
#include "inhand/control/pose_error.hpp"
#include "inhand/control/state_monitor.hpp"
#include "inhand/control/trajectory.hpp"
#include "inhand/core/bounded_array.hpp"
#include "inhand/core/pose.hpp"
#include "inhand/core/scalar.hpp"
#include "inhand/core/so3.hpp"
#include "inhand/core/status.hpp"
#include "inhand/core/types.hpp"
#include "inhand/ik/hand_ik.hpp"
#include "inhand/ik/wdls.hpp"
#include "inhand/kinematics/contact_jacobian.hpp"
#include "inhand/kinematics/forward_kinematics.hpp"
#include "inhand/kinematics/hand_data.hpp"
#include "inhand/kinematics/hand_model.hpp"
#include "inhand/kinematics/joint.hpp"
#include "inhand/models/allegro_hand.hpp"
#include "inhand/models/model_builder.hpp"
#include "inhand/models/shadow_hand.hpp"
#include "inhand/version.hpp"
