#pragma once
// Forwarding header: forward_simulation.hpp moved to coopdyn/simulation/forward_simulation.hpp (include that path).
#include "coopdyn/simulation/forward_simulation.hpp"
