#pragma once
// Forwarding header: reference_dynamics.hpp moved to coopdyn/paper/reference_dynamics.hpp (include that path).
#include "coopdyn/paper/reference_dynamics.hpp"
