#pragma once
// Forwarding header: rolling_resistance.hpp moved to coopdyn/core/rolling_resistance.hpp (include that path).
#include "coopdyn/core/rolling_resistance.hpp"
