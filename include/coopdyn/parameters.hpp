#pragma once
// Forwarding header: parameters.hpp moved to coopdyn/core/parameters.hpp (include that path).
#include "coopdyn/core/parameters.hpp"
