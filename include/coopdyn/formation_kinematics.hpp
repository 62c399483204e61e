#pragma once
// Forwarding header: formation_kinematics.hpp moved to coopdyn/task/formation_kinematics.hpp (include that path).
#include "coopdyn/task/formation_kinematics.hpp"
