#pragma once
/// @file pinned.hpp
/// @brief Umbrella header of pinned/: the pinned-beam model (namespace coopdyn::pinned):
/// a rigid beam on a pin above each robot's axle midpoint, the mechanism as
/// it is built (docs/model.md, "The pinned beam"). PinnedModelT / PinnedStateT
/// (pinned_model.hpp) hold the model and one evaluation per state; the free
/// functions of the other headers wrap them.

#include "coopdyn/pinned/beam_frame_terms.hpp"
#include "coopdyn/pinned/energy.hpp"
#include "coopdyn/pinned/forces.hpp"
#include "coopdyn/pinned/forward_dynamics.hpp"
#include "coopdyn/pinned/inverse_dynamics.hpp"
#include "coopdyn/pinned/kinematics.hpp"
#include "coopdyn/pinned/pinned_model.hpp"
#include "coopdyn/pinned/robot_dynamics.hpp"
#include "coopdyn/pinned/solution_types.hpp"
