#pragma once
// Forwarding header: robot_velocities.hpp moved to coopdyn/core/robot_velocities.hpp (include that path).
#include "coopdyn/core/robot_velocities.hpp"
