#pragma once
// Forwarding header: tracking_simulation.hpp moved to coopdyn/simulation/tracking_simulation.hpp (include that path).
#include "coopdyn/simulation/tracking_simulation.hpp"
