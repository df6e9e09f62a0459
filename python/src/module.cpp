// adhroll._core: the Python binding (pybind11 + NumPy). python/adhroll/__init__.py re-exports it as `adhroll`;
// python/README.md documents the module. One registration file per concept; common.hpp holds what they share
// (errors, keywords, numbers and arrays).
#include <pybind11/pybind11.h>

#include "adhroll/version.hpp"
#include "common.hpp"
#include "module.hpp"

PYBIND11_MODULE(_core, m) {
  m.doc() = "adhroll: adhesive rolling resistance of a rough cylinder (Maugis-Dugdale asperities)";
  m.attr("__version__") = ADHROLL_VERSION_STRING;
  adhroll::python::register_errors(m);
  adhroll::python::register_asperity(m);
  adhroll::python::register_contact(m);
  adhroll::python::register_cylinder(m);
  adhroll::python::register_si(m);
  adhroll::python::finish_module(m);  // last: signs and checks every function registered above
}
