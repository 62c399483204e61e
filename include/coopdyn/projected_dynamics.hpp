#pragma once
// Forwarding header: projected_dynamics.hpp moved to coopdyn/paper/projected_dynamics.hpp (include that path).
#include "coopdyn/paper/projected_dynamics.hpp"
