#include "bindings.hpp"
#include "mlcbs/error.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "mlcbs C++ core: MovingAI instances and optimal CBS.";
  // Bad input raises mlcbs.InputError, a subclass of ValueError.
  pybind11::register_exception<mlcbs::InputError>(m, "InputError", PyExc_ValueError);
  mlcbs::python::bind_instance(m);
  mlcbs::python::bind_solver(m);
  mlcbs::python::bind_svmrank(m);
}
