#pragma once
// Forwarding header: kinematics.hpp moved to coopdyn/paper/kinematics.hpp (include that path).
#include "coopdyn/paper/kinematics.hpp"
