// The Python module's shared conversions (common.hpp).
#include "common.hpp"

#include <cmath>

namespace adhroll::python {
namespace {

PyObject* domain_error = nullptr;         // adhroll.DomainError(ValueError)
PyObject* table_error = nullptr;          // adhroll.TableError(RuntimeError)
PyObject* argument_type_error = nullptr;  // adhroll.ArgumentTypeError(TypeError, ValueError)

/// Raised for an argument of the wrong type (an object or string array, a bool): TypeError and ValueError.
struct ArgumentTypeError {
  std::string what;
};

void translate(std::exception_ptr p) {
  try {
    if (p) std::rethrow_exception(p);
  } catch (const Error& e) {
    switch (e.kind()) {
      case ErrorKind::bad_argument: PyErr_SetString(PyExc_ValueError, e.what()); return;
      case ErrorKind::out_of_domain: PyErr_SetString(domain_error, e.what()); return;
      case ErrorKind::bad_table: PyErr_SetString(table_error, e.what()); return;
      case ErrorKind::internal: PyErr_SetString(PyExc_RuntimeError, e.what()); return;
    }
    PyErr_SetString(PyExc_RuntimeError, e.what());
  } catch (const ArgumentTypeError& e) {
    PyErr_SetString(argument_type_error, e.what.c_str());
  }
}

PyObject* new_exception(py::module_& m, const char* name, PyObject* base, const char* doc) {
  PyObject* e = PyErr_NewExceptionWithDoc((std::string("adhroll.") + name).c_str(), doc, base, nullptr);
  if (!e) throw py::error_already_set();
  m.add_object(name, py::handle(e));  // the module keeps the reference; the pointer stays valid
  return e;
}

bool is_real_or_integer_kind(char kind) { return kind == 'f' || kind == 'i' || kind == 'u'; }

/// "3, 4" for a shape (3, 4), "3," for (3,).
std::string shape_text(const std::vector<py::ssize_t>& shape) {
  std::string s;
  for (std::size_t d = 0; d < shape.size(); ++d) s += (d ? ", " : "") + std::to_string(shape[d]);
  return shape.size() == 1 ? s + "," : s;  // as Python writes a 1-tuple
}

/// "3" for a 1-d array, "1, 2" for a 2-d one: the element at flat C-order index i.
std::string flat_index(const std::vector<py::ssize_t>& shape, py::ssize_t i) {
  std::vector<py::ssize_t> idx(shape.size());
  for (std::size_t d = shape.size(); d-- > 0;) {
    idx[d] = i % shape[d];
    i /= shape[d];
  }
  std::string s;
  for (std::size_t d = 0; d < idx.size(); ++d) s += (d ? ", " : "") + std::to_string(idx[d]);
  return s;
}

}  // namespace

void register_errors(py::module_& m) {
  domain_error = new_exception(m, "DomainError", PyExc_ValueError, "A material outside the table's domain.");
  table_error = new_exception(m, "TableError", PyExc_RuntimeError, "A table file is missing, unreadable or bad.");
  py::tuple bases = py::make_tuple(py::handle(PyExc_TypeError), py::handle(PyExc_ValueError));
  argument_type_error =
      PyErr_NewExceptionWithDoc("adhroll.ArgumentTypeError",
                                "An argument of the wrong type (both TypeError and ValueError).", bases.ptr(), nullptr);
  if (!argument_type_error) throw py::error_already_set();
  m.add_object("ArgumentTypeError", py::handle(argument_type_error));
  py::register_exception_translator(&translate);
}

void bad_value(const std::string& what) { throw Error(ErrorKind::bad_argument, what); }
void wrong_type(const std::string& what) { throw ArgumentTypeError{what}; }

std::string short_repr(py::handle h) {
  std::string r = py::repr(h).cast<std::string>();
  return r.size() > 80 ? r.substr(0, 77) + "..." : r;
}

std::string float_repr(double v) { return py::repr(py::float_(v)).cast<std::string>(); }

Branch parse_branch(const std::string& b) {
  if (b == "approach") return Branch::approach;
  if (b == "withdrawal") return Branch::withdrawal;
  bad_value("branch = '" + b + "' is invalid: it must be 'approach' or 'withdrawal'");
}

ModelSource parse_fallback(const std::string& f) {
  if (f == "none") return ModelSource::table;
  if (f == "exact") return ModelSource::table_or_exact;
  bad_value("fallback = '" + f + "' is invalid: it must be 'none' or 'exact'");
}

ModelSource parse_source(const std::string& s) {
  if (s == "auto" || s == "table_or_exact") return ModelSource::table_or_exact;
  if (s == "table") return ModelSource::table;
  if (s == "exact") return ModelSource::exact;
  bad_value("source = '" + s + "' is invalid: it must be 'auto', 'table' or 'exact'");
}

Heights parse_heights(const std::string& h) {
  if (h == "single") return Heights::single;
  if (h == "gaussian") return Heights::gaussian;
  bad_value("heights = '" + h + "' is invalid: it must be 'single' or 'gaussian'");
}

Evaluation evaluation(const std::string& heights, double sigma_over_R, double phase, bool phase_average) {
  Evaluation e;
  e.heights = parse_heights(heights);
  e.sigma_over_R = sigma_over_R;
  e.phase = phase;
  e.phase_average = phase_average;
  validate(e);
  return e;
}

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
    if (std::isnan(v)) bad_value(std::string(name) + " = nan is not a number");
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
    if (std::isnan(*in.scalar)) bad_value(std::string(name) + " = nan is not a number");
    return in;
  }
  in.array = Array::ensure(a);
  if (!in.array) throw py::error_already_set();
  in.shape.assign(a.shape(), a.shape() + a.ndim());
  const double* x = in.array.data();
  for (py::ssize_t i = 0; i < in.array.size(); ++i)
    if (std::isnan(x[i])) bad_value(std::string(name) + "[" + flat_index(in.shape, i) + "] = nan is not a number");
  return in;
}

Points broadcast(const std::vector<std::pair<py::handle, const char*>>& args) {
  Points p;
  for (const auto& [obj, name] : args) {
    p.inputs.push_back(to_input(obj, name));
    p.scalar = p.scalar && p.inputs.back().scalar.has_value();
  }
  if (p.scalar) return p;
  py::list arrays;
  for (const Input& in : p.inputs) arrays.append(in.scalar ? py::object(py::float_(*in.scalar)) : py::object(in.array));
  py::object common;
  try {
    common = py::module_::import("numpy").attr("broadcast_arrays")(*arrays);
  } catch (const py::error_already_set&) {
    std::string shapes;
    for (std::size_t k = 0; k < args.size(); ++k)
      shapes += (k ? ", " : "") + std::string(args[k].second) + " " +
                (p.inputs[k].scalar ? std::string("a number") : "of shape (" + shape_text(p.inputs[k].shape) + ")");
    bad_value("the arguments do not broadcast to one shape: " + shapes);
  }
  const py::list out = common;
  for (std::size_t k = 0; k < p.inputs.size(); ++k) {
    p.inputs[k].scalar.reset();
    p.inputs[k].array = Array::ensure(out[k]);  // a broadcast view is copied once into a contiguous array
    if (!p.inputs[k].array) throw py::error_already_set();
  }
  const py::array first = out[0];
  p.shape.assign(first.shape(), first.shape() + first.ndim());
  for (Input& in : p.inputs) in.shape = p.shape;
  return p;
}

}  // namespace adhroll::python
