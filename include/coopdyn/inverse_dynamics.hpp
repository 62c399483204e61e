#pragma once
// Forwarding header: inverse_dynamics.hpp moved to coopdyn/paper/inverse_dynamics.hpp (include that path).
#include "coopdyn/paper/inverse_dynamics.hpp"
