#pragma once
// Forwarding header: constraint_forces.hpp moved to coopdyn/paper/constraint_forces.hpp (include that path).
#include "coopdyn/paper/constraint_forces.hpp"
