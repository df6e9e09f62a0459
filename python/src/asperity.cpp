// adhroll.Table, adhroll.Asperity and adhroll.ExactAsperity: a table, and one material bound on it or on the
// exact model (rho units).
#include <string>

#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

py::object asperity_eval(const PyAsperity& self, py::handle c, const std::string& branch, bool want_q) {
  const Branch b = parse_branch(branch);
  return map_input(to_input(c, "c"), [&](const double* x, std::size_t n, double* out) {
    self.model.evaluate(b, x, n, want_q ? out : nullptr, want_q ? nullptr : out);
  });
}

PyTable open_table(py::object path) {
  if (path.is_none()) return PyTable{AsperityTable::embedded()};
  py::object p = path;  // str, or an os.PathLike (pathlib.Path) of str
  if (!py::isinstance<py::str>(p) && py::hasattr(p, "__fspath__")) p = p.attr("__fspath__")();
  if (!py::isinstance<py::str>(p)) wrong_type("path = " + short_repr(path) + " is not a str or an os.PathLike of str");
  return PyTable{AsperityTable::open(p.cast<std::string>())};
}

PyAsperity bind(const PyTable& t, double g, double p, const std::string& fallback) {
  try {
    return PyAsperity{AsperityModel::bind(parse_fallback(fallback), t.table, g, p)};
  } catch (const Error& e) {
    throw with_hint(e, "pass fallback='exact' to use the exact model");
  }
}

py::dict domain(const PyTable& t) {
  const TableDomain& d = t.table.domain();
  py::dict r;
  r["gamma_bar"] = py::make_tuple(d.gamma_bar_min, d.gamma_bar_max);
  r["p0_bar"] = py::make_tuple(d.p0_bar_min, d.p0_bar_max);
  r["lambda"] = py::make_tuple(d.lambda_min, d.lambda_max);
  r["c_max"] = d.c_max_over_rho;
  return r;
}

std::string repr(const PyAsperity& a) {
  return std::string(a.model.exact_model() ? "adhroll.ExactAsperity" : "adhroll.Asperity") +
         "(gamma_bar=" + py::repr(py::float_(a.model.material().gamma_bar())).cast<std::string>() +
         ", p0_bar=" + py::repr(py::float_(a.model.material().p0_bar())).cast<std::string>() + ")";
}

}  // namespace

void register_asperity(py::module_& m) {
  py::class_<PyTable>(m, "Table", "An immutable, validated asperity table: the embedded default, or a file.")
      .def(py::init(&open_table), py::arg("path") = py::none(),
           "Table() is the embedded default table; Table(path) opens a file.")
      .def("asperity", &bind, py::arg("gamma_bar"), py::arg("p0_bar"), py::arg("fallback") = "none",
           "Binds gamma/(p0 rho), p0/E*; outside the domain raises DomainError unless fallback='exact'.")
      .def_property_readonly("domain", &domain)
      .def_property_readonly("source", [](const PyTable& t) { return t.table.info().source; });

  py::class_<PyAsperity>(m, "Asperity", "One material bound to a table (rho units). Made by Table.asperity().")
      .def_property_readonly("lam", [](const PyAsperity& a) { return a.model.lambda(); })
      .def_property_readonly("c_r", [](const PyAsperity& a) { return a.model.c_r(); })
      .def_property_readonly("c_l", [](const PyAsperity& a) { return a.model.c_l(); })
      .def_property_readonly("dw", [](const PyAsperity& a) { return a.model.dw(); })
      .def_property_readonly("pull_off", [](const PyAsperity& a) { return a.model.pull_off(); })
      .def_property_readonly("gamma_bar", [](const PyAsperity& a) { return a.model.material().gamma_bar(); })
      .def_property_readonly("p0_bar", [](const PyAsperity& a) { return a.model.material().p0_bar(); })
      .def_property_readonly(
          "exact", [](const PyAsperity& a) { return a.model.evaluates_exactly(); },
          "True when states are root solves (the exact model or the table's exact fallback)")
      .def(
          "q", [](const PyAsperity& a, py::handle c, const std::string& b) { return asperity_eval(a, c, b, true); },
          py::arg("c"), py::arg("branch") = "approach", "Force q/(E* rho^2) at c/rho on one branch.")
      .def(
          "a", [](const PyAsperity& a, py::handle c, const std::string& b) { return asperity_eval(a, c, b, false); },
          py::arg("c"), py::arg("branch") = "approach", "Contact radius a/rho at c/rho on one branch.")
      .def("__repr__", &repr);

  py::class_<PyExactAsperity, PyAsperity>(m, "ExactAsperity", "The exact model for one material (rho units).")
      .def(py::init<double, double>(), py::arg("gamma_bar"), py::arg("p0_bar"));
}

}  // namespace adhroll::python
