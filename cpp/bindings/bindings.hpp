#pragma once
// One bind_*() per concept; module.cpp calls them in dependency order.
#include <pybind11/pybind11.h>

namespace mlcbs::python {

void bind_instance(pybind11::module_& m);
void bind_solver(pybind11::module_& m);
void bind_svmrank(pybind11::module_& m);

}  // namespace mlcbs::python
