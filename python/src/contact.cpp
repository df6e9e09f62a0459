// adhroll.Contact: one contact's hysteresis on a bound asperity (adhroll/contact.hpp), as a DEM code keeps it.
#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

struct PyContact {
  AsperityModel model;
  ContactHistory history;
};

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

}  // namespace

void register_contact(py::module_& m) {
  py::class_<PyContact>(m, "Contact", "Per-contact hysteresis on one asperity: starts never touched.")
      .def(py::init([](const PyAsperity& a) {
             return PyContact{a.model, {}};
           }),
           py::arg("asperity"))
      .def("step", &contact_step, py::arg("c"),
           "Advances to c/rho (a number, or an array stepped in order) and returns (q, a) there.")
      .def_property_readonly("attached", [](const PyContact& c) { return attached(c.history); })
      .def_property_readonly("detachments",
                             [](const PyContact& c) { return static_cast<long long>(c.history.detachments); })
      .def(
          "reset", [](PyContact& c) { c.history = {}; }, "Back to never touched.");
}

}  // namespace adhroll::python
