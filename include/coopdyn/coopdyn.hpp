#pragma once
/// @file coopdyn.hpp
/// @brief Umbrella header: the closed-form dynamics of two differential-drive
/// robots carrying a beam (Burghardt, Gierlak, Skwarek; docs/model.md).

#include "coopdyn/constraint_forces.hpp"
#include "coopdyn/energy.hpp"
#include "coopdyn/errors.hpp"
#include "coopdyn/forward_dynamics.hpp"
#include "coopdyn/generalized_dynamics.hpp"
#include "coopdyn/inverse_dynamics.hpp"
#include "coopdyn/kinematics.hpp"
#include "coopdyn/parameters.hpp"
#include "coopdyn/projected_dynamics.hpp"
#include "coopdyn/reference_dynamics.hpp"
#include "coopdyn/robot_velocities.hpp"
#include "coopdyn/rolling_resistance.hpp"
#include "coopdyn/scalar.hpp"
#include "coopdyn/types.hpp"
#include "coopdyn/velocity_profile.hpp"
#include "coopdyn/path.hpp"
#include "coopdyn/formation_kinematics.hpp"
#include "coopdyn/task.hpp"
#include "coopdyn/regressor.hpp"
#include "coopdyn/controllers.hpp"
#include "coopdyn/linearization.hpp"
