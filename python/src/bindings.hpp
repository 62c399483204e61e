#pragma once
// The parts of the extension coopdyn._core, one per layer of the library.

#include <nanobind/nanobind.h>

namespace coopdyn::python {

void bindErrors(nanobind::module_& m);
void bindParameters(nanobind::module_& m);
void bindModels(nanobind::module_& m);
void bindTask(nanobind::module_& m);
void bindSimulation(nanobind::module_& m);
void bindControl(nanobind::module_& m);

}  // namespace coopdyn::python
