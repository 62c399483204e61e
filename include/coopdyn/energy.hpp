#pragma once
// Forwarding header: energy.hpp moved to coopdyn/paper/energy.hpp (include that path).
#include "coopdyn/paper/energy.hpp"
