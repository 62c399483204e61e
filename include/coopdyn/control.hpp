#pragma once
/// @file control.hpp
/// @brief Umbrella header of control/: the controller designer's layer: regressor, controllers, linearisation.

#include "coopdyn/control/regressor.hpp"
#include "coopdyn/control/controllers.hpp"
#include "coopdyn/control/linearization.hpp"
