#pragma once
// Forwarding header: regressor.hpp moved to coopdyn/control/regressor.hpp (include that path).
#include "coopdyn/control/regressor.hpp"
