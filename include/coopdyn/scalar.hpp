#pragma once
// Forwarding header: scalar.hpp moved to coopdyn/core/scalar.hpp (include that path).
#include "coopdyn/core/scalar.hpp"
