#pragma once
// Forwarding header: types.hpp moved to coopdyn/core/types.hpp (include that path).
#include "coopdyn/core/types.hpp"
