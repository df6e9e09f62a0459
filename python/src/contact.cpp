// adhroll.Contact: one contact's hysteresis on a bound asperity (adhroll/contact.hpp), as a DEM code keeps it.
#include <cmath>
#include <string>

#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

struct PyContact {
  py::object asperity;  ///< the Python Asperity it was made on (for repr and pickling)
  AsperityModel model;
  ContactHistory history;
};

PyContact make(const PyAsperity& a) {
  // The caller's own object (its class, e.g. ExactAsperity), not a copy.
  return PyContact{py::cast(&a, py::return_value_policy::reference), a.model, {}};
}

py::object contact_step(PyContact& self, py::handle c) {
  const Input in = to_input(c, "c");
  if (in.scalar) {
    const AsperityState s = self.model.step(self.history, *in.scalar);
    return py::make_tuple(s.q_over_Estar_rho2, s.a_over_rho);
  }
  // A path: stepped in order (C order for arrays of several dimensions) on a copy of the history, without
  // the GIL; the Contact's history is read and written back with the GIL held, and only if every step succeeds.
  py::array_t<double> q(in.shape), a(in.shape);
  const double* x = in.array.data();
  double *qo = q.mutable_data(), *ao = a.mutable_data();
  const std::size_t n = in.size();
  ContactHistory h = self.history;
  {
    py::gil_scoped_release nogil;
    for (std::size_t i = 0; i < n; ++i) {
      const AsperityState s = self.model.step(h, x[i]);
      qo[i] = s.q_over_Estar_rho2;
      ao[i] = s.a_over_rho;
    }
  }
  self.history = h;
  return py::make_tuple(std::move(q), std::move(a));
}

std::string repr(const PyContact& c) {
  const long long loops = static_cast<long long>(c.history.detachments);
  return "<adhroll.Contact on " + repr_of(c.asperity.cast<const PyAsperity&>()) + ": " +
         (attached(c.history) ? "attached" : "detached") + ", " + std::to_string(loops) +
         (loops == 1 ? " detachment>" : " detachments>");
}

PyContact restore(const py::tuple& s) {
  PyContact c = make(s[0].cast<const PyAsperity&>());
  c.asperity = s[0];
  c.history = ContactHistory{s[1].cast<double>(), s[2].cast<double>()};
  if (!((c.history.attached == 0.0 || c.history.attached == 1.0) && std::isfinite(c.history.detachments) &&
        c.history.detachments >= 0.0))
    bad_value("Contact state (" + float_repr(c.history.attached) + ", " + float_repr(c.history.detachments) +
              ") is invalid: attached must be 0 or 1 and detachments a finite count >= 0");
  return c;
}

}  // namespace

void register_contact(py::module_& m) {
  py::class_<PyContact>(m, "Contact",
                        "Per-contact hysteresis on one asperity, as a DEM code keeps it: starts never touched. "
                        "Picklable (with its history).")
      .def(py::init(&make), py::arg("asperity"), "asperity: an Asperity or ExactAsperity (rho units).")
      .def("step", &contact_step, py::arg("c"),
           "Advances to penetration c/rho (a number, or an array stepped in order) and returns (q, a) there: "
           "q/(E* rho^2) and a/rho, floats or arrays of c's shape. The branch follows from the history.")
      .def_property_readonly(
          "attached", [](const PyContact& c) { return attached(c.history); },
          "True while attached (jumped in at c^r, not yet out at c^l).")
      .def_property_readonly(
          "detachments", [](const PyContact& c) { return static_cast<long long>(c.history.detachments); },
          "Completed attach-detach loops, each of which dissipated dw.")
      .def_property_readonly(
          "asperity", [](const PyContact& c) { return c.asperity; }, "The asperity it was made on.")
      .def(
          "reset", [](PyContact& c) { c.history = {}; }, "Back to never touched.")
      .def("__repr__", &repr)
      .def(py::pickle(
          [](const PyContact& c) { return py::make_tuple(c.asperity, c.history.attached, c.history.detachments); },
          &restore));
}

}  // namespace adhroll::python
