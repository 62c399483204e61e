#pragma once
// Forwarding header: errors.hpp moved to coopdyn/core/errors.hpp (include that path).
#include "coopdyn/core/errors.hpp"
