#pragma once
// Forwarding header: path.hpp moved to coopdyn/task/path.hpp (include that path).
#include "coopdyn/task/path.hpp"
