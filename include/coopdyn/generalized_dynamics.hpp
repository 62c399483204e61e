#pragma once
// Forwarding header: generalized_dynamics.hpp moved to coopdyn/core/generalized_dynamics.hpp (include that path).
#include "coopdyn/core/generalized_dynamics.hpp"
