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
  if (path.is_none()) return PyTable{AsperityTable::embedded(), ""};
  py::object p = path;  // str, or an os.PathLike (pathlib.Path) of str
  if (!py::isinstance<py::str>(p) && py::hasattr(p, "__fspath__")) p = p.attr("__fspath__")();
  if (!py::isinstance<py::str>(p)) wrong_type("path = " + short_repr(path) + " is not a str or an os.PathLike of str");
  const std::string file = p.cast<std::string>();
  return PyTable{AsperityTable::open(file), file};
}

PyAsperity bind_asperity(const PyTable& t, double g, double p, const std::string& fallback,
                         const std::string& law = "md") {
  const ModelSource source = parse_fallback(fallback);
  try {
    if (parse_adhesion_law(law) == AdhesionLaw::lennard_jones)  // its own built-in table, not t
      return PyAsperity(AsperityModel::bind(AdhesionLaw::lennard_jones, source, g, p), t, source);
    return PyAsperity(AsperityModel::bind(source, t.table, g, p), t, source);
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

// A state at a jump as the tuple (c, q, a), rho units.
py::tuple jump_state(const AsperityState& s) { return py::make_tuple(s.c_over_rho, s.q_over_Estar_rho2, s.a_over_rho); }

/// (c, q, b) on the contact branch at contact radii a/rho: the exact model's curve (a table model's own).
py::tuple at_contact_radius(const PyAsperity& self, py::handle a) {
  const Points p = broadcast({{a, "a"}});
  const ExactAsperity* bound = self.model.exact_model();
  const ExactAsperity own = bound ? *bound : ExactAsperity(self.model.material());
  const std::vector<AsperityState> s = compute_points<AsperityState>(
      p, [&](const Points& x, std::size_t i) { return own.at_contact_radius(x.at(0, i)); });
  return py::make_tuple(as_array(p, s, [](const AsperityState& v) { return v.c_over_rho; }),
                        as_array(p, s, [](const AsperityState& v) { return v.q_over_Estar_rho2; }),
                        as_array(p, s, [](const AsperityState& v) { return v.b_over_rho; }));
}

void register_table(py::module_& m) {
  py::class_<PyTable>(m, "Table",
                      "An immutable, validated asperity table: the embedded default (Table()), or an HDF5 table "
                      "file (Table(path), a str or os.PathLike). It pickles as its path (the embedded one as itself).")
      .def(py::init(&open_table), py::arg("path") = py::none(),
           "path: an HDF5 table file (tables/README.md); None (the default) for the table built into adhroll.")
      .def("asperity", &bind_asperity, py::arg("gamma_bar"), py::arg("p0_bar"), py::arg("fallback") = "none",
           py::arg("law") = "md",
           "Binds one material: gamma_bar = gamma/(p0 rho) (the adhesive range over the asperity radius), "
           "p0_bar = p0/E* (the adhesive stress over the contact modulus), both > 0. Outside the table's domain "
           "raises DomainError, unless fallback='exact' (the exact model serves it). law='md' (the Maugis-Dugdale "
           "step, on this table) or 'lj' (the self-consistent Lennard-Jones law, on its own built-in table).")
      .def_property_readonly("domain", &domain,
                             "{'gamma_bar': (lo, hi), 'p0_bar': (lo, hi), 'lambda': (lo, hi), 'c_max': c/rho}")
      .def_property_readonly(
          "source", [](const PyTable& t) { return t.table.info().source; },
          "The file it was read from, or 'embedded:default'.")
      .def("__repr__", [](const PyTable& t) { return repr_of(t); })
      .def(py::pickle(
          [](const PyTable& t) { return py::make_tuple(t.path.empty() ? py::object(py::none()) : py::str(t.path)); },
          [](const py::tuple& s) { return open_table(s[0]); }));
}

void register_models(py::module_& m) {
  using Self = const PyAsperity&;
  py::class_<PyAsperity>(m, "Asperity",
                         "One material bound to a table, in rho units: c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3). "
                         "Made by Table.asperity(); immutable, picklable.")
      .def_property_readonly(
          "lam", [](Self a) { return a.model.lambda(); }, "Maugis' parameter lambda.")
      .def_property_readonly(
          "c_r",
          [](Self a) -> py::object {
            const LJAsperity* l = a.model.lj_model();
            if (l && l->single_valued()) return py::none();
            return py::float_(a.model.c_r());
          },
          "Jump-in penetration c^r/rho (= -gamma_bar under law 'md'); None where the Lennard-Jones curve has no "
          "jump.")
      .def_property_readonly(
          "c_l",
          [](Self a) -> py::object {
            const LJAsperity* l = a.model.lj_model();
            if (l && l->single_valued()) return py::none();
            return py::float_(a.model.c_l());
          },
          "Jump-out penetration c^l/rho; None where the Lennard-Jones curve has no jump.")
      .def_property_readonly(
          "law", [](Self a) { return std::string(to_string(a.model.law())); }, "The adhesion law: 'md' or 'lj'.")
      .def_property_readonly(
          "mu", [](Self a) { return a.model.mu(); }, "Tabor's mu of the material (lambda = 1.1570 mu).")
      .def_property_readonly(
          "dw", [](Self a) { return a.model.dw(); }, "Loss per approach-withdrawal cycle, dw/(E* rho^3).")
      .def_property_readonly(
          "pull_off", [](Self a) { return a.model.pull_off(); },
          "The most tensile force on the curve, min q/(E* rho^2) (< 0).")
      .def_property_readonly(
          "jump_out_state", [](Self a) { return jump_state(a.model.jump_out_state()); },
          "(c, q, a) at the jump-out c^l, rho units: the fold, solved exactly (the reference at the jump, also on "
          "a table; an evaluation at a rounded c^l is accurate only to about the square root of its rounding).")
      .def_property_readonly(
          "jump_in_state", [](Self a) { return jump_state(a.model.jump_in_state()); },
          "(c, q, a) at the jump-in c^r, rho units: where the jump lands on the stable branch, solved exactly.")
      .def_property_readonly(
          "gamma_bar", [](Self a) { return a.model.material().gamma_bar(); }, "gamma/(p0 rho).")
      .def_property_readonly(
          "p0_bar", [](Self a) { return a.model.material().p0_bar(); }, "p0/E*.")
      .def_property_readonly(
          "exact", [](Self a) { return a.model.evaluates_exactly(); },
          "True when states are root solves (the exact model or the table's exact fallback).")
      .def(
          "q", [](Self a, py::handle c, const std::string& b) { return asperity_eval(a, c, b, true); }, py::arg("c"),
          py::arg("branch") = "approach",
          "Force q/(E* rho^2) (> 0 compressive) at penetration c/rho (a number or an array, <= 10) on the branch "
          "'approach' (nothing below c^r) or 'withdrawal' (attached down to c^l).")
      .def(
          "a", [](Self a, py::handle c, const std::string& b) { return asperity_eval(a, c, b, false); }, py::arg("c"),
          py::arg("branch") = "approach",
          "Contact radius a/rho at penetration c/rho (a number or an array) on one branch.")
      .def("at_contact_radius", &at_contact_radius, py::arg("a"),
           "The contact-branch state with contact radius a/rho (a number or an array, >= 0), stable or not "
           "(Maugis' curve by its contact radius, from the exact model): the tuple (c/rho, q/(E* rho^2), b/rho), "
           "b the outer radius of the adhesive zone. Below the fold's radius (the jump-out) the state is unstable "
           "under displacement control, below the pull-off's under load control.")
      .def("__repr__", [](Self a) { return repr_of(a); })
      .def(py::pickle(
          [](Self a) {
            return py::make_tuple(py::cast(*a.table), a.model.material().gamma_bar(), a.model.material().p0_bar(),
                                  a.source == ModelSource::table ? "none" : "exact", to_string(a.model.law()));
          },
          [](const py::tuple& s) {
            return bind_asperity(s[0].cast<const PyTable&>(), s[1].cast<double>(), s[2].cast<double>(),
                                 s[3].cast<std::string>(), s.size() > 4 ? s[4].cast<std::string>() : "md");
          }));

  py::class_<PyExactAsperity, PyAsperity>(m, "ExactAsperity",
                                          "The exact Maugis-Dugdale model for one material (rho units): every state "
                                          "a root solve. Immutable, picklable.")
      .def(py::init([](double g, double p, const std::string& law) {
             return PyExactAsperity(g, p, parse_adhesion_law(law));
           }),
           py::arg("gamma_bar"), py::arg("p0_bar"), py::arg("law") = "md",
           "gamma_bar = gamma/(p0 rho) and p0_bar = p0/E*, both finite and > 0; law='md' (Maugis-Dugdale) or "
           "'lj' (the exact self-consistent Lennard-Jones model, docs/model.md §15).")
      .def(py::pickle(
          [](const PyExactAsperity& a) {
            return py::make_tuple(a.model.material().gamma_bar(), a.model.material().p0_bar(),
                                  to_string(a.model.law()));
          },
          [](const py::tuple& s) {
            return PyExactAsperity(s[0].cast<double>(), s[1].cast<double>(),
                                   parse_adhesion_law(s.size() > 2 ? s[2].cast<std::string>() : "md"));
          }));
}

}  // namespace

std::string repr_of(const PyTable& t) {
  return t.path.empty() ? "adhroll.Table()" : "adhroll.Table(" + py::repr(py::str(t.path)).cast<std::string>() + ")";
}

std::string repr_of(const PyAsperity& a) {
  const std::string args =
      "gamma_bar=" + float_repr(a.model.material().gamma_bar()) + ", p0_bar=" + float_repr(a.model.material().p0_bar());
  const std::string law = a.model.law() == AdhesionLaw::lennard_jones ? ", law='lj'" : "";
  if (!a.table) return "adhroll.ExactAsperity(" + args + law + ")";
  return repr_of(*a.table) + ".asperity(" + args + (a.source == ModelSource::table ? "" : ", fallback='exact'") + law +
         ")";
}

void register_asperity(py::module_& m) {
  register_table(m);
  register_models(m);
}

}  // namespace adhroll::python
