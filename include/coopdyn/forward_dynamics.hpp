#pragma once
// Forwarding header: forward_dynamics.hpp moved to coopdyn/paper/forward_dynamics.hpp (include that path).
#include "coopdyn/paper/forward_dynamics.hpp"
