#pragma once
// Forwarding header: reference_dynamics.hpp moved to coopdyn/paper/generic_products.hpp (include that path).
#include "coopdyn/paper/generic_products.hpp"
