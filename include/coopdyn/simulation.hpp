#pragma once
/// @file simulation.hpp
/// @brief Umbrella header of simulation/: the CVODE simulations; needs the compiled coopdyn::integrator (link coopdyn::integrator), not part of the header-only floor.

#include "coopdyn/simulation/forward_simulation.hpp"
#include "coopdyn/simulation/tracking_simulation.hpp"
