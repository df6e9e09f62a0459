// The Python module's objects that more than one registration file uses, and the registration functions,
// one per concept (module.cpp calls them in order).
#pragma once
#include <pybind11/pybind11.h>

#include "adhroll/model.hpp"
#include "adhroll/table.hpp"

namespace adhroll::python {

/// adhroll.Table: an immutable, validated table.
struct PyTable {
  AsperityTable table;
};

/// adhroll.Asperity (a model bound on a table) and its subclass adhroll.ExactAsperity.
struct PyAsperity {
  AsperityModel model;
};
struct PyExactAsperity : PyAsperity {
  PyExactAsperity(double g, double p) : PyAsperity{AsperityModel::bind(ModelSource::exact, g, p)} {}
};

void register_errors(pybind11::module_& m);    // common.cpp
void register_asperity(pybind11::module_& m);  // asperity.cpp: Table, Asperity, ExactAsperity
void register_contact(pybind11::module_& m);   // contact.cpp: Contact
void register_cylinder(pybind11::module_& m);  // cylinder.cpp: Cylinder
void register_si(pybind11::module_& m);        // si.cpp: the submodule si (Sphere, Cylinder)

}  // namespace adhroll::python
