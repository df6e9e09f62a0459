// adhroll._core: the Python binding (pybind11 + NumPy). python/adhroll/__init__.py re-exports it as `adhroll`;
// python/README.md documents the module. Units as the C++ library: rho units for an asperity, R units for the
// cylinder, SI in adhroll.si.
//
// Arguments that take c (or a penetration) accept a number (-> float) or anything NumPy turns into a real or
// integer array of any shape, 0-d included (-> a float64 ndarray of that shape). Arrays are converted to
// contiguous float64 once and evaluated with the GIL released. Errors: adhroll::Error maps to ValueError
// (bad_argument), adhroll.DomainError (out_of_domain, a ValueError), adhroll.TableError (bad_table) or
// RuntimeError (internal); wrong types raise adhroll.ArgumentTypeError, both a TypeError and a ValueError.
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <cmath>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/detail/any_model.hpp"
#include "adhroll/detail/check.hpp"
#include "adhroll/si.hpp"
#include "adhroll/table.hpp"
#include "adhroll/version.hpp"

namespace py = pybind11;
using adhroll::Branch;
using adhroll::detail::AnyAsperity;
using adhroll::detail::AnyCylinder;

namespace {

// --- errors ----------------------------------------------------------------------------------------

PyObject* domain_error = nullptr;         // adhroll.DomainError(ValueError)
PyObject* table_error = nullptr;          // adhroll.TableError(RuntimeError)
PyObject* argument_type_error = nullptr;  // adhroll.ArgumentTypeError(TypeError, ValueError)

/// Raised for an argument of the wrong type (an object or string array, a bool): TypeError and ValueError.
struct ArgumentTypeError {
  std::string what;
};

[[noreturn]] void wrong_type(const std::string& what) { throw ArgumentTypeError{what}; }

std::string short_repr(py::handle h) {
  std::string r = py::repr(h).cast<std::string>();
  return r.size() > 80 ? r.substr(0, 77) + "..." : r;
}

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const adhroll::Error& e) {
    switch (e.kind()) {
      case adhroll::ErrorKind::bad_argument: PyErr_SetString(PyExc_ValueError, e.what()); return;
      case adhroll::ErrorKind::out_of_domain: PyErr_SetString(domain_error, e.what()); return;
      case adhroll::ErrorKind::bad_table: PyErr_SetString(table_error, e.what()); return;
      case adhroll::ErrorKind::internal: PyErr_SetString(PyExc_RuntimeError, e.what()); return;
      case adhroll::ErrorKind::io: PyErr_SetString(PyExc_OSError, e.what()); return;  // the tools' kind only
    }
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } catch (const ArgumentTypeError& e) {
    PyErr_SetString(argument_type_error, e.what.c_str());
  }
}

[[noreturn]] void bad_value(const std::string& what) { throw adhroll::Error(adhroll::ErrorKind::bad_argument, what); }

Branch parse_branch(const std::string& b) {
  if (b == "approach") return Branch::approach;
  if (b == "withdrawal") return Branch::withdrawal;
  bad_value("branch = '" + b + "' is invalid: it must be 'approach' or 'withdrawal'");
}

// --- numbers and arrays ----------------------------------------------------------------------------

/// A count such as N: an integer (Python's or NumPy's) or a float with an integral value (N=1e4), as
/// long long; a bool, a fractional or non-finite float, or a non-number is refused naming the value. The
/// range is the model's to check.
long long count_arg(py::handle v, const char* name) {
  const auto refuse = [&] {
    bad_value(std::string(name) + " = " + short_repr(v) +
              " is invalid: it must be a whole number (an int, or an "
              "integral float such as 1e4) within the 64-bit integer range");
  };
  if (PyBool_Check(v.ptr())) refuse();
  if (PyIndex_Check(v.ptr())) {
    long long n = PyLong_AsLongLong(py::reinterpret_steal<py::object>(PyNumber_Index(v.ptr())).ptr());
    if (n == -1 && PyErr_Occurred()) {
      PyErr_Clear();
      refuse();
    }
    return n;
  }
  if (!PyFloat_Check(v.ptr()) && !py::hasattr(v, "__float__")) refuse();
  const double x = py::cast<double>(v);
  if (!std::isfinite(x) || x != std::floor(x) || std::fabs(x) > 9.0e18) refuse();
  return static_cast<long long>(x);
}

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A c argument: a number, or a contiguous float64 array (`shape` kept for the result).
struct Input {
  std::optional<double> scalar;
  Array array;
  std::vector<py::ssize_t> shape;
  std::size_t size() const { return scalar ? 1 : static_cast<std::size_t>(array.size()); }
};

bool is_real_or_integer_kind(char kind) { return kind == 'f' || kind == 'i' || kind == 'u'; }

Input to_input(py::handle obj, const char* name) {
  Input in;
  if (PyBool_Check(obj.ptr()))
    wrong_type(std::string(name) + " = " + short_repr(obj) + " is a bool: pass a real number or a real/integer array");
  if (PyFloat_Check(obj.ptr()) || PyLong_Check(obj.ptr())) {
    const double v = PyFloat_AsDouble(obj.ptr());
    if (v == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      bad_value(std::string(name) + " = " + short_repr(obj) + " does not fit in a double");
    }
    in.scalar = v;
    return in;
  }
  static PyObject* const numpy_generic =
      py::object(py::module_::import("numpy").attr("generic")).release().ptr();  // kept
  const bool numpy_scalar = PyObject_IsInstance(obj.ptr(), numpy_generic) == 1;
  py::array a = py::array::ensure(obj);  // numpy.asarray: lists, tuples, scalars, arrays (no copy)
  if (!a) {
    PyErr_Clear();
    wrong_type(std::string(name) + " = " + short_repr(obj) + " is not a number or an array of numbers");
  }
  const char kind = a.dtype().kind();
  if (!is_real_or_integer_kind(kind))
    wrong_type(std::string(name) + " = " + short_repr(obj) + " has dtype " + py::str(a.dtype()).cast<std::string>() +
               ": pass real or integer numbers (float64 is used)");
  if (numpy_scalar) {  // a NumPy scalar (numpy.float32(0.1), numpy.int64(2)): a number, like a float
    in.scalar = *Array::ensure(a).data();
    return in;
  }
  in.array = Array::ensure(a);
  if (!in.array) throw py::error_already_set();
  in.shape.assign(a.shape(), a.shape() + a.ndim());
  return in;
}

/// f(c, n, out) on the input's values; the scalar case returns a float, the array case an ndarray.
template <class F>
py::object map_input(const Input& in, F&& f) {
  if (in.scalar) {
    double out = 0;
    f(&*in.scalar, std::size_t{1}, &out);
    return py::float_(out);
  }
  py::array_t<double> out(in.shape);
  const double* c = in.array.data();
  double* o = out.mutable_data();
  const std::size_t n = in.size();
  {
    py::gil_scoped_release nogil;
    f(c, n, o);
  }
  return std::move(out);
}

/// Element by element (cylinder calls): out[i] = g(c[i]).
template <class G>
py::object map_each(py::handle obj, const char* name, G&& g) {
  return map_input(to_input(obj, name), [&](const double* c, std::size_t n, double* out) {
    // Compute into a scratch vector first, so that a failure part-way writes nothing the caller sees.
    std::vector<double> tmp(n);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = g(c[i]);
    std::copy(tmp.begin(), tmp.end(), out);
  });
}

// --- the classes -------------------------------------------------------------------------------------

struct PyTable {
  adhroll::AsperityTable table;
};

/// adhroll.Asperity (bound on a table) and its subclass adhroll.ExactAsperity.
struct PyAsperity {
  AnyAsperity model;
};
struct PyExactAsperity : PyAsperity {
  PyExactAsperity(double g, double p) : PyAsperity{AnyAsperity::bind(nullptr, g, p, adhroll::Fallback::none)} {}
};

py::object asperity_eval(const PyAsperity& self, py::handle c, const std::string& branch, bool want_q) {
  const Branch d = parse_branch(branch);
  return map_input(to_input(c, "c"), [&](const double* x, std::size_t n, double* out) {
    self.model.evaluate(d, x, n, want_q ? out : nullptr, want_q ? nullptr : out);
  });
}

struct PyContact {
  AnyAsperity model;
  adhroll::ContactHistory history;
};

py::object contact_step(PyContact& self, py::handle c) {
  const Input in = to_input(c, "c");
  if (in.scalar) {
    const adhroll::AsperityState s = self.model.step(self.history, *in.scalar);
    return py::make_tuple(s.q_over_Estar_rho2, s.a_over_rho);
  }
  // A path: stepped in order (C order for arrays of several dimensions) on a copy of the history, without
  // the GIL; the Contact's history is read and written back with the GIL held, and only if every step succeeds.
  py::array_t<double> q(in.shape), a(in.shape);
  const double* x = in.array.data();
  double *qo = q.mutable_data(), *ao = a.mutable_data();
  const std::size_t n = in.size();
  adhroll::ContactHistory h = self.history;
  {
    py::gil_scoped_release nogil;
    for (std::size_t i = 0; i < n; ++i) {
      const adhroll::AsperityState s = self.model.step(h, x[i]);
      qo[i] = s.q_over_Estar_rho2;
      ao[i] = s.a_over_rho;
    }
  }
  self.history = h;
  return py::make_tuple(std::move(q), std::move(a));
}

/// adhroll.Cylinder's options: its geometry, fixed at construction, and the keywords of each call (heights,
/// sigma_over_R, phase_average, as the command line's --heights, --sigma-over-R and --phase-average), in one
/// struct so that a new option is added in one place; every state is built from them by state_dict().
struct CylinderOptions {
  double rho_over_R = 0;
  long long N = 0;
  double phase = 0;            ///< the lattice phase in [0, 1): asperities at angles (i + phase) 2 pi/N
  bool gaussian = false;       ///< heights="gaussian": P, S_r, S_n, N_r, N_l are expectations over the heights
  double sigma_over_R = 0;     ///< the heights' r.m.s.; with heights="single" only the moment uses it
  bool phase_average = false;  ///< P, S_r, S_n, N_r, N_l averaged over the lattice phase
  /// How the load, areas and counts are evaluated.
  adhroll::detail::Averaging averaging() const { return {gaussian ? sigma_over_R : 0.0, phase_average}; }
};

struct PyCylinder {
  PyCylinder(const PyAsperity& a, const CylinderOptions& o)
      : options(o), cylinder(a.model, adhroll::Geometry{o.rho_over_R, o.N, o.phase}) {}
  CylinderOptions options;
  AnyCylinder cylinder;
};

/// The cylinder's options with one call's keywords, all checked before anything is computed.
CylinderOptions call_options(const PyCylinder& self, const std::string& heights, double sigma, bool phase_average) {
  CylinderOptions o = self.options;
  if (heights != "single" && heights != "gaussian")
    bad_value("heights = '" + heights + "' is invalid: it must be 'single' or 'gaussian'");
  o.gaussian = heights == "gaussian";
  if (o.gaussian && !(std::isfinite(sigma) && sigma > 0.0))
    bad_value("sigma_over_R = " + adhroll::detail::format_double(sigma) +
              " is invalid with heights='gaussian': it must be finite and > 0");
  o.sigma_over_R = sigma;
  o.phase_average = phase_average;
  self.cylinder.check({sigma, phase_average});  // sigma >= 0; the phase average only at phase 0
  return o;
}

py::list messages(const std::vector<adhroll::Warning>& warnings) {
  py::list out;
  for (const adhroll::Warning& w : warnings) out.append(w.message);
  return out;
}

/// {c, P, N_r, N_l, S_r, S_n, M} at c/R, as `adhroll cylinder --c` prints them: the counts are ints for
/// single-level heights at one phase, floats for expectations or phase averages. (The command line's "warnings"
/// are Cylinder.warnings(), so that a state keeps exactly these keys.)
template <class State>  // CylinderState (int counts) or MeanCylinderState (real counts)
py::dict state_dict(const State& s, double M) {
  py::dict d;
  d["c"] = s.c_over_R;
  d["P"] = s.load_over_EstarR2;
  d["N_r"] = s.N_r;
  d["N_l"] = s.N_l;
  d["S_r"] = s.real_area_over_R2;
  d["S_n"] = s.nominal_area_over_R2;
  d["M"] = M;
  return d;
}

py::dict state_dict(const PyCylinder& self, double c, const CylinderOptions& o) {
  const adhroll::detail::Averaging avg = o.averaging();
  const double M = self.cylinder.moment_over_EstarR3(c, o.sigma_over_R);
  return avg.single() ? state_dict(self.cylinder.state(c), M) : state_dict(self.cylinder.mean_state(c, avg), M);
}

/// f() with the GIL released (f touches no Python object).
template <class F>
auto without_gil(F&& f) {
  py::gil_scoped_release nogil;
  return f();
}

/// The roots (or gaps) of the load the options choose, solved without the GIL.
adhroll::LoadSolutions solve(const PyCylinder& self, double P, const CylinderOptions& o) {
  return without_gil([&] { return self.cylinder.solve_load(P, o.averaging()); });
}

/// A phase range as {load, reached, lowest, highest, phase_at_min, phase_at_max} under the given key names; the
/// last four are None when no phase reaches the load.
using Entry = std::pair<const char*, double>;
py::dict range_dict(bool reached, Entry load, Entry lowest, Entry highest, double phase_at_min, double phase_at_max) {
  const auto value = [&](double v) { return reached ? py::object(py::float_(v)) : py::object(py::none()); };
  py::dict d;
  d[load.first] = load.second;
  d["reached"] = reached;
  d[lowest.first] = value(lowest.second);
  d[highest.first] = value(highest.second);
  d["phase_at_min"] = value(phase_at_min);
  d["phase_at_max"] = value(phase_at_max);
  return d;
}

template <class State>  // si::CylinderState, or ExpectedCylinderState (real counts)
py::dict si_state_dict(const State& s) {
  py::dict d;
  d["penetration"] = s.penetration;
  d["load_per_ring"] = s.load_per_ring;
  d["load_per_length"] = s.load_per_length;
  d["moment_per_ring"] = s.moment_per_ring;
  d["moment_per_length"] = s.moment_per_length;
  d["N_r"] = s.N_r;
  d["N_l"] = s.N_l;
  d["real_area_per_ring"] = s.real_area_per_ring;
  d["nominal_area_per_ring"] = s.nominal_area_per_ring;
  return d;
}

adhroll::si::Source parse_source(const std::string& s) {
  if (s == "auto") return adhroll::si::Source::automatic;
  if (s == "table") return adhroll::si::Source::table;
  if (s == "exact") return adhroll::si::Source::exact;
  bad_value("source = '" + s + "' is invalid: it must be 'auto', 'table' or 'exact'");
}

adhroll::Fallback parse_fallback(const std::string& f) {
  if (f == "none") return adhroll::Fallback::none;
  if (f == "exact") return adhroll::Fallback::exact;
  bad_value("fallback = '" + f + "' is invalid: it must be 'none' or 'exact'");
}

void bind_asperities(py::module_& m) {
  py::class_<PyTable>(m, "Table", "An immutable, validated asperity table: the embedded default, or a file.")
      .def(py::init([](py::object path) {
             if (path.is_none()) return PyTable{adhroll::AsperityTable::embedded()};
             py::object p = path;  // str, or an os.PathLike (pathlib.Path) of str
             if (!py::isinstance<py::str>(p) && py::hasattr(p, "__fspath__")) p = p.attr("__fspath__")();
             if (!py::isinstance<py::str>(p))
               wrong_type("path = " + short_repr(path) + " is not a str or an os.PathLike of str");
             return PyTable{adhroll::AsperityTable::open(p.cast<std::string>())};
           }),
           py::arg("path") = py::none(), "Table() is the embedded default table; Table(path) opens a file.")
      .def(
          "asperity",
          [](const PyTable& t, double g, double p, const std::string& fallback) {
            return PyAsperity{AnyAsperity::bind(&t.table, g, p, parse_fallback(fallback), "fallback='exact'")};
          },
          py::arg("gamma_bar"), py::arg("p0_bar"), py::arg("fallback") = "none",
          "Binds gamma/(p0 rho), p0/E*; outside the domain raises DomainError unless fallback='exact'.")
      .def_property_readonly("domain",
                             [](const PyTable& t) {
                               const adhroll::TableDomain& d = t.table.domain();
                               py::dict r;
                               r["gamma_bar"] = py::make_tuple(d.gamma_bar_min, d.gamma_bar_max);
                               r["p0_bar"] = py::make_tuple(d.p0_bar_min, d.p0_bar_max);
                               r["lambda"] = py::make_tuple(d.lambda_min, d.lambda_max);
                               r["c_max"] = d.c_max_over_rho;
                               return r;
                             })
      .def_property_readonly("source", [](const PyTable& t) { return t.table.info().source; });

  py::class_<PyAsperity> asp(m, "Asperity", "One material bound to a table (rho units). Made by Table.asperity().");
  asp.def_property_readonly("lam", [](const PyAsperity& a) { return a.model.lambda(); })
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
      .def("__repr__", [](const PyAsperity& a) {
        return std::string(a.model.is_exact_model() ? "adhroll.ExactAsperity" : "adhroll.Asperity") +
               "(gamma_bar=" + py::repr(py::float_(a.model.material().gamma_bar())).cast<std::string>() +
               ", p0_bar=" + py::repr(py::float_(a.model.material().p0_bar())).cast<std::string>() + ")";
      });
  py::class_<PyExactAsperity, PyAsperity>(m, "ExactAsperity", "The exact model for one material (rho units).")
      .def(py::init<double, double>(), py::arg("gamma_bar"), py::arg("p0_bar"));

  py::class_<PyContact>(m, "Contact", "Per-contact hysteresis on one asperity: starts never touched.")
      .def(py::init([](const PyAsperity& a) {
             return PyContact{a.model, {}};
           }),
           py::arg("asperity"))
      .def("step", &contact_step, py::arg("c"),
           "Advances to c/rho (a number, or an array stepped in order) and returns (q, a) there.")
      .def_property_readonly("attached", [](const PyContact& c) { return adhroll::attached(c.history); })
      .def_property_readonly("detachments",
                             [](const PyContact& c) { return static_cast<long long>(c.history.detachments); })
      .def(
          "reset", [](PyContact& c) { c.history = {}; }, "Back to never touched.");
}

void bind_cylinder(py::module_& m) {
  // The keywords that choose how the load, areas and counts are evaluated (call_options()).
  const auto heights = py::arg("heights") = "single";
  const auto average = py::arg("phase_average") = false;
  py::class_<PyCylinder>(m, "Cylinder", "A rough cylinder of N asperities per cross-section (R units, per row).")
      .def(py::init([](const PyAsperity& a, double rho_over_R, py::handle N, double phase) {
             return new PyCylinder(a, CylinderOptions{rho_over_R, count_arg(N, "N"), phase});
           }),
           py::arg("asperity"), py::arg("rho_over_R"), py::arg("N"), py::arg("phase") = 0.0,
           "phase in [0, 1): the asperities sit at angles (i + phase) 2 pi/N from the bottom (0: one at the bottom).")
      .def_property_readonly("rho_over_R", [](const PyCylinder& c) { return c.options.rho_over_R; })
      .def_property_readonly("N", [](const PyCylinder& c) { return c.options.N; })
      .def_property_readonly("phase", [](const PyCylinder& c) { return c.options.phase; })
      .def_property_readonly("c_r", [](const PyCylinder& c) { return c.cylinder.c_r_over_R(); })
      .def_property_readonly("c_l", [](const PyCylinder& c) { return c.cylinder.c_l_over_R(); })
      .def_property_readonly("max_c", [](const PyCylinder& c) { return c.cylinder.max_c_over_R(); })
      .def_property_readonly("dw", [](const PyCylinder& c) { return c.cylinder.dw_over_EstarR3(); })
      .def_property_readonly(
          "scene_warnings", [](const PyCylinder& c) { return messages(c.cylinder.scene_warnings()); },
          "The warnings that hold at every c (the geometry's own: a long adhesive range).")
      .def(
          "load",
          [](const PyCylinder& self, py::handle c, const std::string& h, double sigma, bool avg) {
            const CylinderOptions o = call_options(self, h, sigma, avg);
            if (!o.gaussian && sigma != 0.0)
              bad_value("sigma_over_R = " + adhroll::detail::format_double(sigma) +
                        " does not change the load with heights='single' (only the moment uses it): pass "
                        "heights='gaussian' for the expected load");
            const adhroll::detail::Averaging a = o.averaging();
            return map_each(c, "c_over_R", [&](double x) { return self.cylinder.load_over_EstarR2(x, a); });
          },
          py::arg("c_over_R"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
          "P/(E* R^2) at c/R: single-level, expected over Gaussian heights (heights='gaussian'), and/or averaged "
          "over the lattice phase (phase_average=True).")
      .def(
          "moment",
          [](const PyCylinder& self, py::handle c, double sigma) {
            return map_each(c, "c_over_R", [&](double x) { return self.cylinder.moment_over_EstarR3(x, sigma); });
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0,
          "M/(E* R^3) at c/R: single-level heights for sigma_over_R = 0, Gaussian for > 0.")
      .def(
          "state",
          [](const PyCylinder& self, double c, double sigma, const std::string& h, bool avg) {
            return state_dict(self, c, call_options(self, h, sigma, avg));
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "{c, P, N_r, N_l, S_r, S_n, M} at c/R (as adhroll cylinder --c; its warnings are warnings()).")
      .def(
          "solve_load",
          [](const PyCylinder& self, double P, double sigma, const std::string& h, bool avg) {
            const CylinderOptions o = call_options(self, h, sigma, avg);
            py::list out;
            for (double c : solve(self, P, o).c_over_R) out.append(state_dict(self, c, o));
            return out;
          },
          py::arg("P"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "Every state with P(c) = P, ascending in c (an empty list: never reached; see load_gaps).")
      .def(
          "load_gaps",
          [](const PyCylinder& self, double P, const std::string& h, double sigma, bool avg) {
            py::list out;
            for (const adhroll::LoadGap& g : solve(self, P, call_options(self, h, sigma, avg)).gaps) {
              py::dict d;
              d["c"] = g.c_over_R;
              d["P_below"] = g.load_below_over_EstarR2;
              d["P_above"] = g.load_above_over_EstarR2;
              out.append(d);
            }
            return out;
          },
          py::arg("P"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
          "Every jump of P(c) over P: {c, P_below, P_above}.")
      .def(
          "warnings",
          [](const PyCylinder& self, double c, double sigma, const std::string& h, bool avg) {
            return messages(self.cylinder.warnings(c, call_options(self, h, sigma, avg).averaging().sigma_over_R));
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "The model assumptions stretched at c/R, as messages (the command line's \"warnings\" for the same "
          "arguments): empty when nothing is stretched.")
      .def(
          "phase_range",
          [](const PyCylinder& self, double P) {
            const adhroll::PhaseRange r = without_gil([&] { return self.cylinder.phase_range(P); });
            return range_dict(r.reached, {"P", r.load_over_EstarR2}, {"c_min", r.c_min_over_R},
                              {"c_max", r.c_max_over_R}, r.phase_at_min, r.phase_at_max);
          },
          py::arg("P"),
          "How much the cylinder bobs rolling under P: {P, reached, c_min, c_max, phase_at_min, phase_at_max}, the "
          "lowest and highest single-level root over every lattice phase (None when no phase reaches P).");
}

void bind_si(py::module_& m) {
  py::module_ si = m.def_submodule("si", "SI units: metres, newtons, pascals, joules.");
  using adhroll::si::Sphere;
  py::class_<Sphere>(si, "Sphere", "A Maugis-Dugdale sphere in SI units.")
      .def(py::init([](double r, double E, double w, double p0, const std::string& source, const PyTable* table) {
             const adhroll::si::Source s = parse_source(source);
             return table ? Sphere(table->table, r, E, w, p0, s) : Sphere(r, E, w, p0, s);
           }),
           py::arg("radius"), py::arg("elastic_modulus"), py::arg("work_of_adhesion"), py::arg("cohesive_stress"),
           py::kw_only(), py::arg("source") = "auto", py::arg("table") = nullptr)
      .def_property_readonly("radius", &Sphere::radius)
      .def_property_readonly("elastic_modulus", &Sphere::elastic_modulus)
      .def_property_readonly("work_of_adhesion", &Sphere::work_of_adhesion)
      .def_property_readonly("cohesive_stress", &Sphere::cohesive_stress)
      .def_property_readonly("gamma_bar", &Sphere::gamma_over_p0rho)
      .def_property_readonly("p0_bar", &Sphere::p0_over_Estar)
      .def_property_readonly("lam", &Sphere::lambda)
      .def_property_readonly("exact", &Sphere::evaluates_exactly)
      .def_property_readonly("jump_in_penetration", &Sphere::jump_in_penetration)
      .def_property_readonly("jump_out_penetration", &Sphere::jump_out_penetration)
      .def_property_readonly("pull_off_force", &Sphere::pull_off_force)
      .def_property_readonly("loss_per_cycle", &Sphere::loss_per_cycle)
      .def_property_readonly("max_penetration", &Sphere::max_penetration)
      .def(
          "force",
          [](const Sphere& s, py::handle pen, const std::string& b) {
            const Branch d = parse_branch(b);
            return map_input(to_input(pen, "penetration"),
                             [&](const double* x, std::size_t n, double* out) { s.evaluate(d, x, n, out, nullptr); });
          },
          py::arg("penetration"), py::arg("branch") = "approach", "Force [N] at a penetration [m].")
      .def(
          "contact_radius",
          [](const Sphere& s, py::handle pen, const std::string& b) {
            const Branch d = parse_branch(b);
            return map_input(to_input(pen, "penetration"),
                             [&](const double* x, std::size_t n, double* out) { s.evaluate(d, x, n, nullptr, out); });
          },
          py::arg("penetration"), py::arg("branch") = "approach", "Contact radius [m] at a penetration [m].");

  using adhroll::si::Cylinder;
  py::class_<Cylinder>(si, "Cylinder", "A rough cylinder in SI units; a ring is one row of N asperities.")
      .def(py::init([](const Sphere& a, double radius, py::handle N, double phase) {
             return new Cylinder(a, radius, count_arg(N, "N"), phase);
           }),
           py::arg("asperity"), py::arg("radius"), py::arg("N"), py::arg("phase") = 0.0,
           "phase in [0, 1): the asperities sit at angles (i + phase) 2 pi/N from the bottom.")
      .def_property_readonly("radius", &Cylinder::radius)
      .def_property_readonly("phase", &Cylinder::phase)
      .def_property_readonly("N", &Cylinder::asperities_per_ring)
      .def_property_readonly("ring_length", &Cylinder::ring_length)
      .def_property_readonly("max_penetration", &Cylinder::max_penetration)
      .def(
          "at_penetration",
          [](const Cylinder& c, double pen, double sigma) { return si_state_dict(c.at_penetration(pen, sigma)); },
          py::arg("penetration"), py::arg("sigma") = 0.0)
      .def(
          "at_load", [](const Cylinder& c, double W, double sigma) { return si_state_dict(c.at_load(W, sigma)); },
          py::arg("load_per_length"), py::arg("sigma") = 0.0,
          "The first equilibrium reached when lowered under load_per_length [N/m] (the smallest root).")
      .def("rolling_resistance", &Cylinder::rolling_resistance, py::arg("load_per_length"), py::arg("sigma") = 0.0,
           "mu_r = M/(P R) at a load per length [N/m].")
      .def(
          "expected_at_penetration",
          [](const Cylinder& c, double pen, double sigma, bool avg) {
            return si_state_dict(c.expected_at_penetration(pen, sigma, avg));
          },
          py::arg("penetration"), py::arg("sigma"), py::arg("phase_average") = false,
          "at_penetration's keys with load, counts (floats) and areas as expectations over Gaussian heights of "
          "r.m.s. sigma [m] (> 0; 0: single level), averaged over the lattice phase with phase_average=True.")
      .def(
          "warnings", [](const Cylinder& c, double pen, double sigma) { return messages(c.warnings(pen, sigma)); },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "The model assumptions stretched at a penetration [m] (sigma [m] > 0: the r.m.s. spot over Gaussian "
          "heights), as messages: empty when nothing is stretched.")
      .def(
          "phase_range",
          [](const Cylinder& c, double W) {
            const adhroll::si::PhaseRange r = without_gil([&] { return c.phase_range(W); });
            return range_dict(r.reached, {"load_per_length", r.load_per_length}, {"penetration_min", r.penetration_min},
                              {"penetration_max", r.penetration_max}, r.phase_at_min, r.phase_at_max);
          },
          py::arg("load_per_length"),
          "How much the cylinder bobs rolling under a load per length [N/m]: {load_per_length, reached, "
          "penetration_min, penetration_max, phase_at_min, phase_at_max} over every lattice phase (None: never "
          "reached).")
      .def(
          "load_per_length",
          [](const Cylinder& c, py::handle pen) {
            return map_each(pen, "penetration", [&](double x) { return c.load_per_length(x); });
          },
          py::arg("penetration"))
      .def(
          "moment_per_length",
          [](const Cylinder& c, py::handle pen, double sigma) {
            return map_each(pen, "penetration", [&](double x) { return c.moment_per_length(x, sigma); });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0);
}

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  PyObject* e = PyErr_NewExceptionWithDoc((std::string("adhroll.") + name).c_str(), doc, base, nullptr);
  if (!e) throw py::error_already_set();
  m.add_object(name, py::handle(e));  // the module keeps the reference; the pointer stays valid
  return e;
}

}  // namespace

PYBIND11_MODULE(_core, m) {
  m.doc() = "adhroll: adhesive rolling resistance of a rough cylinder (Maugis-Dugdale asperities)";
  m.attr("__version__") = ADHROLL_VERSION_STRING;
  domain_error = new_exception(m, "DomainError", PyExc_ValueError, "A material outside the table's domain.");
  table_error = new_exception(m, "TableError", PyExc_RuntimeError, "A table file is missing, unreadable or bad.");
  {
    py::tuple bases = py::make_tuple(py::handle(PyExc_TypeError), py::handle(PyExc_ValueError));
    argument_type_error = PyErr_NewExceptionWithDoc("adhroll.ArgumentTypeError",
                                                    "An argument of the wrong type (both TypeError and ValueError).",
                                                    bases.ptr(), nullptr);
    if (!argument_type_error) throw py::error_already_set();
    m.add_object("ArgumentTypeError", py::handle(argument_type_error));
  }
  py::register_exception_translator(&translate);
  bind_asperities(m);
  bind_cylinder(m);
  bind_si(m);
}
