#pragma once
// Forwarding header: linearization.hpp moved to coopdyn/control/linearization.hpp (include that path).
#include "coopdyn/control/linearization.hpp"
