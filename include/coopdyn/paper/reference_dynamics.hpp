#pragma once
// Forwarding header: the generic products are in coopdyn/paper/generic_products.hpp (namespace coopdyn::generic).
#include "coopdyn/paper/generic_products.hpp"
