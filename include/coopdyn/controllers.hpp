#pragma once
// Forwarding header: controllers.hpp moved to coopdyn/control/controllers.hpp (include that path).
#include "coopdyn/control/controllers.hpp"
