#pragma once
/// @file coopdyn.hpp
/// @brief Umbrella header of the header-only floor (needs Eigen only): the
/// closed-form dynamics of two differential-drive robots carrying a beam
/// (Burghardt, Gierlak, Skwarek; docs/model.md), the paper's task and the
/// control layer. The CVODE simulations (coopdyn/simulation.hpp) need the
/// compiled coopdyn::integrator and are not included here.

#include "coopdyn/core.hpp"
#include "coopdyn/paper.hpp"
#include "coopdyn/pinned.hpp"
#include "coopdyn/task.hpp"
#include "coopdyn/control.hpp"
