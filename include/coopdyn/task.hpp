#pragma once
/// @file task.hpp
/// @brief Umbrella header of task/: the paper's task: velocity profiles, M's path, the formations' inverse kinematics and the trajectory.
/// Also the old path of task/task.hpp, which it includes.

#include "coopdyn/task/knot_search.hpp"
#include "coopdyn/task/velocity_profile.hpp"
#include "coopdyn/task/path.hpp"
#include "coopdyn/task/formation_kinematics.hpp"
#include "coopdyn/task/task.hpp"
