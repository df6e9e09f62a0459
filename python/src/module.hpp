// The Python module's objects that more than one registration file uses, and the registration functions,
// one per concept (module.cpp calls them in order, then finish_module, common.hpp, for the signatures and argument
// checks).
#pragma once
#include <pybind11/pybind11.h>

#include <optional>
#include <string>
#include <utility>

#include "adhroll/model.hpp"
#include "adhroll/table.hpp"

namespace adhroll::python {

/// adhroll.Table: an immutable, validated table.
struct PyTable {
  AsperityTable table;
  std::string path;  ///< the file it was opened from, as given; empty for the embedded default
};

/// adhroll.Asperity (a model bound on a table) and its subclass adhroll.ExactAsperity. What it was bound
/// from is kept, so that it pickles and prints as it was made.
/// Polymorphic, so that pybind11 finds the Python object of a PyAsperity& that is an ExactAsperity (the
/// cylinder and the contact keep the object they were made on).
struct PyAsperity {
  PyAsperity(AsperityModel m, std::optional<PyTable> t, ModelSource s)
      : model(std::move(m)), table(std::move(t)), source(s) {}
  virtual ~PyAsperity() = default;
  PyAsperity(const PyAsperity&) = default;
  PyAsperity(PyAsperity&&) = default;
  PyAsperity& operator=(const PyAsperity&) = default;
  PyAsperity& operator=(PyAsperity&&) = default;

  AsperityModel model;
  std::optional<PyTable> table;  ///< the table it was bound on (none: the exact model)
  ModelSource source;            ///< as asked for: table (fallback="none"), table_or_exact or exact
};
struct PyExactAsperity : PyAsperity {
  PyExactAsperity(double g, double p, AdhesionLaw law = AdhesionLaw::maugis_dugdale)
      : PyAsperity(AsperityModel::bind(law, ModelSource::exact, g, p), {}, ModelSource::exact) {}
};

/// The expressions that make them again: "adhroll.Table()", "adhroll.Table('t.h5').asperity(gamma_bar=0.01,
/// p0_bar=0.1)", "adhroll.ExactAsperity(gamma_bar=0.01, p0_bar=0.1)".
std::string repr_of(const PyTable& t);
std::string repr_of(const PyAsperity& a);

void register_errors(pybind11::module_& m);        // common.cpp
void register_asperity(pybind11::module_& m);      // asperity.cpp: Table, Asperity, ExactAsperity
void register_contact(pybind11::module_& m);       // contact.cpp: Contact
void register_cylinder(pybind11::module_& m);      // cylinder.cpp: Cylinder
void register_rough_sphere(pybind11::module_& m);  // sphere.cpp: RoughSphere
void register_si(pybind11::module_& m);  // si.cpp: the submodule si (Sphere, Cylinder, RoughSphere, lambda helpers)

}  // namespace adhroll::python
