#pragma once
/// @file core.hpp
/// @brief Umbrella header of core/: the types, parameters and the bodies' kinetic energy (E, M, C) shared by
/// every model.

#include "coopdyn/core/errors.hpp"
#include "coopdyn/core/format.hpp"
#include "coopdyn/core/generalized_dynamics.hpp"
#include "coopdyn/core/inline.hpp"
#include "coopdyn/core/parameters.hpp"
#include "coopdyn/core/robot_velocities.hpp"
#include "coopdyn/core/rolling_resistance.hpp"
#include "coopdyn/core/scalar.hpp"
#include "coopdyn/core/sin_cos.hpp"
#include "coopdyn/core/types.hpp"
#include "coopdyn/core/validation.hpp"
