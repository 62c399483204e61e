#pragma once
// Forwarding header: velocity_profile.hpp moved to coopdyn/task/velocity_profile.hpp (include that path).
#include "coopdyn/task/velocity_profile.hpp"
