// The finishing pass over the module (common.hpp, finish_module): every pybind11 function gets a text
// signature built from its own py::arg list (so that inspect.signature and help() work), and every call is
// checked before pybind11's dispatcher sees it, so that a wrong keyword, a missing or repeated argument, a
// NaN or a wrong type is reported in the module's words. pybind11 keeps each function's names, defaults and
// argument counts in its function_record (the capsule a pybind11 function carries as its `self`); this file
// reads them there, so a function needs nothing beyond its py::arg list.
#include <array>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <set>
#include <string>
#include <vector>

#include "adhroll_tools/edit_distance.hpp"
#include "common.hpp"

namespace adhroll::python {
namespace {

namespace pd = pybind11::detail;
using Record = pd::function_record;

PyCFunctionWithKeywords pybind11_dispatch = nullptr;  // pybind11's dispatcher: one for every function
PyObject* argument_type_error = nullptr;              // adhroll.ArgumentTypeError, kept by the module

Record* record_of(PyObject* f) {
  if (f == nullptr || !PyCFunction_Check(f)) return nullptr;
  PyObject* self = PyCFunction_GET_SELF(f);
  if (self == nullptr || !PyCapsule_CheckExact(self)) return nullptr;
  const auto cap = py::reinterpret_borrow<py::capsule>(self);
  return pd::is_function_record_capsule(cap) ? cap.get_pointer<Record>() : nullptr;
}

// --- names ----------------------------------------------------------------------------------------------

/// "adhroll._core.si" as users import it: "adhroll.si".
std::string public_name(std::string s) {
  const std::string core = "adhroll._core";
  if (s.compare(0, core.size(), core) == 0) s = "adhroll" + s.substr(core.size());
  return s;
}

/// How a message names the function: "adhroll.si.Sphere()", "adhroll.Asperity.q()", "adhroll.si.cohesive_stress()".
std::string function_name(const Record& r) {
  const py::handle scope = r.scope;
  if (!PyType_Check(scope.ptr())) return public_name(py::str(scope.attr("__name__"))) + "." + r.name + "()";
  const std::string cls =
      public_name(py::str(scope.attr("__module__"))) + "." + std::string(py::str(scope.attr("__qualname__")));
  return std::strcmp(r.name, "__init__") == 0 ? cls + "()" : cls + "." + r.name + "()";
}

/// The number of named arguments (self included, *args and **kwargs not).
std::size_t named_count(const Record& r) { return r.nargs - r.has_args - r.has_kwargs; }

std::string arg_name(const Record& r, std::size_t i) {
  if (i < r.args.size() && r.args[i].name) return r.args[i].name;
  if (i == 0 && r.is_method) return "self";
  return "arg" + std::to_string(i - (r.is_method ? 1 : 0));
}

bool has_default(const Record& r, std::size_t i) { return i < r.args.size() && r.args[i].value; }

/// "radius, elastic_modulus, ...": the arguments a caller may name.
std::string keyword_list(const Record& r) {
  std::string s;
  for (std::size_t i = r.is_method ? 1 : 0; i < named_count(r); ++i)
    if (i >= r.nargs_pos_only) s += (s.empty() ? "" : ", ") + arg_name(r, i);
  return s;
}

// --- text signatures --------------------------------------------------------------------------------------

/// "(self, c, branch='approach')", with "*" before the keyword-only ones; from `first` on (1: without self).
std::string text_signature(const Record& r, std::size_t first) {
  std::string s = "(";
  for (std::size_t i = first; i < named_count(r); ++i) {
    if (i > first) s += ", ";
    if (i == r.nargs_pos && !r.has_args) s += "*, ";
    s += arg_name(r, i);
    if (i < r.args.size() && r.args[i].descr) s += std::string("=") + r.args[i].descr;
    if (r.nargs_pos_only > 0 && i + 1 == r.nargs_pos_only) s += ", /";
  }
  if (r.has_args) s += std::string(s.size() > 1 ? ", " : "") + "*args";
  if (r.has_kwargs) s += std::string(s.size() > 1 ? ", " : "") + "**kwargs";
  return s + ")";
}

/// Python reads a builtin's signature from its docstring's first line when it reads NAME(...)\n--\n\n.
std::string signed_doc(const std::string& name, const std::string& signature, const char* doc) {
  return name + signature + "\n--\n\n" + (doc ? doc : "");
}

// --- the call check -------------------------------------------------------------------------------------

using tools::edit_distance;

/// The index of the argument called `key` that a caller may name, or -1.
long keyword_index(const Record& r, PyObject* key) {
  for (std::size_t i = r.nargs_pos_only; i < named_count(r); ++i)
    if (i < r.args.size() && r.args[i].name && PyUnicode_CompareWithASCIIString(key, r.args[i].name) == 0)
      return static_cast<long>(i);
  return -1;
}

[[noreturn]] void type_error(const std::string& what) { throw py::type_error(what); }

void refuse_keyword(const Record& r, const std::string& key) {
  std::string best;
  std::size_t best_d = 3;  // suggest a name within two edits, or one that starts the same way
  for (std::size_t i = r.is_method ? 1 : 0; i < named_count(r); ++i) {
    const std::string n = arg_name(r, i);
    const std::size_t d = edit_distance(key, n);
    if (d < best_d || (best.empty() && n.rfind(key, 0) == 0 && key.size() >= 3)) best = n, best_d = d;
  }
  const std::string list = keyword_list(r);
  type_error(function_name(r) + " got an unexpected keyword argument '" + key + "'" +
             (best.empty() ? "" : " (did you mean '" + best + "'?)") +
             (list.empty() ? "; it takes no keyword arguments" : "; its arguments are " + list));
}

void check_nan(const Record& r, std::size_t i, PyObject* v) {
  if (PyFloat_Check(v) && std::isnan(PyFloat_AS_DOUBLE(v)))
    throw py::value_error(function_name(r) + ": " + arg_name(r, i) + " = nan is not a number");
}

/// Counts, keywords and NaNs; throws py::type_error or py::value_error.
void check_call(const Record& r, PyObject* args, PyObject* kwargs) {
  const std::size_t given = static_cast<std::size_t>(PyTuple_GET_SIZE(args)), self = r.is_method ? 1 : 0;
  if (!r.has_args && given > r.nargs_pos)
    type_error(function_name(r) + " takes at most " + std::to_string(r.nargs_pos - self) + " positional argument" +
               (r.nargs_pos - self == 1 ? "" : "s") + " (" + std::to_string(given - self) +
               " given); its arguments are " + keyword_list(r));
  // Which arguments the call gives: on the stack (every function here has far fewer than 64), no allocation.
  constexpr std::size_t kMax = 64;
  const std::size_t n = named_count(r);
  if (n > kMax) return;  // leave such a function's checks to pybind11
  std::array<bool, kMax> seen{};
  for (std::size_t i = 0; i < given && i < n; ++i) {
    seen[i] = true;
    if (i >= self) check_nan(r, i, PyTuple_GET_ITEM(args, static_cast<Py_ssize_t>(i)));
  }
  PyObject *key = nullptr, *value = nullptr;
  for (Py_ssize_t pos = 0; kwargs && PyDict_Next(kwargs, &pos, &key, &value);) {
    const long i = keyword_index(r, key);
    if (i < 0) {
      if (r.has_kwargs) continue;
      refuse_keyword(r, py::str(key));
    }
    if (seen[static_cast<std::size_t>(i)])
      type_error(function_name(r) + " got two values for argument '" + arg_name(r, static_cast<std::size_t>(i)) + "'");
    seen[static_cast<std::size_t>(i)] = true;
    check_nan(r, static_cast<std::size_t>(i), value);
  }
  for (std::size_t i = self; i < n; ++i)
    if (!seen[i] && !has_default(r, i))
      type_error(function_name(r) + " is missing its argument '" + arg_name(r, i) + "'; its arguments are " +
                 keyword_list(r));
}

// --- a wrong type: pybind11's "incompatible function arguments" in words ----------------------------------

/// The type pybind11 wrote for each argument in its signature, "(self: T, c: object, *, branch: str = 'a') -> R".
std::vector<std::string> declared_types(const Record& r) {
  std::vector<std::string> types;
  const std::string s = r.signature ? r.signature : "";
  const auto take = [&](const std::string& token) {
    const std::size_t colon = token.find(": ");
    if (colon == std::string::npos) return;  // the "*" and "/" markers
    const std::string t = token.substr(colon + 2);
    types.push_back(t.substr(0, t.find(" = ")));
  };
  int depth = 0;
  std::string token;
  for (std::size_t k = 1; k < s.size(); ++k) {  // after the opening '('
    const char ch = s[k];
    if (depth == 0 && (ch == ',' || ch == ')')) {
      take(token);
      token.clear();
      if (ch == ')') break;
      continue;
    }
    if (ch == '[' || ch == '(') ++depth;
    if (ch == ']' || ch == ')') --depth;
    if (!(token.empty() && ch == ' ')) token += ch;
  }
  return types;
}

/// True when pybind11 would take v for a parameter of type `t` (as it writes types), or cannot tell.
bool accepts(const std::string& t, PyObject* v) {
  if (t == "float") {
    const double d = PyFloat_AsDouble(v);
    if (d == -1.0 && PyErr_Occurred()) {
      PyErr_Clear();
      return false;
    }
    return true;
  }
  if (t == "int") return PyIndex_Check(v) && !PyFloat_Check(v);
  if (t == "str") return PyUnicode_Check(v) || PyBytes_Check(v);
  const std::string opt = "Optional[";
  if (t.compare(0, opt.size(), opt) == 0)
    return v == Py_None || accepts(t.substr(opt.size(), t.size() - opt.size() - 1), v);
  const std::size_t dot = t.rfind('.');
  if (t.compare(0, 8, "adhroll.") != 0 || dot == std::string::npos) return true;  // object, bool, ...: anything
  const py::object cls = py::module_::import(t.substr(0, dot).c_str()).attr(t.substr(dot + 1).c_str());
  return PyObject_IsInstance(v, cls.ptr()) == 1;
}

std::string type_words(const std::string& t) {
  if (t == "float") return "a real number";
  if (t == "int") return "an int";
  if (t == "str") return "a str";
  const std::string opt = "Optional[";
  if (t.compare(0, opt.size(), opt) == 0)
    return type_words(t.substr(opt.size(), t.size() - opt.size() - 1)) + " or None";
  return "an " + public_name(t);
}

void explain_types(const Record& r, PyObject* args, PyObject* kwargs) {
  const std::vector<std::string> types = declared_types(r);
  const auto check = [&](std::size_t i, PyObject* v) {
    const bool none_default =
        v == Py_None && i < r.args.size() && r.args[i].descr && std::strcmp(r.args[i].descr, "None") == 0;
    if (i < types.size() && !none_default && !accepts(types[i], v))
      throw py::type_error(function_name(r) + ": " + arg_name(r, i) + " = " + short_repr(v) + " is " +
                           std::string(Py_TYPE(v)->tp_name) + ": it must be " + type_words(types[i]));
  };
  for (std::size_t i = r.is_method ? 1 : 0; i < static_cast<std::size_t>(PyTuple_GET_SIZE(args)); ++i)
    check(i, PyTuple_GET_ITEM(args, static_cast<Py_ssize_t>(i)));
  PyObject *key = nullptr, *value = nullptr;
  for (Py_ssize_t pos = 0; kwargs && PyDict_Next(kwargs, &pos, &key, &value);)
    if (const long i = keyword_index(r, key); i >= 0) check(static_cast<std::size_t>(i), value);
  throw py::type_error(function_name(r) + ": the arguments do not match its signature " +
                       text_signature(r, r.is_method ? 1 : 0));
}

bool raised_incompatible_arguments() {
  if (!PyErr_ExceptionMatches(PyExc_TypeError)) return false;
  PyObject *type, *value, *trace;
  PyErr_Fetch(&type, &value, &trace);
  const std::string what = value ? std::string(py::str(value)) : std::string();
  PyErr_Restore(type, value, trace);
  return what.find("(): incompatible function arguments") != std::string::npos ||
         what.find("(): incompatible constructor arguments") != std::string::npos;
}

/// Raises the py::error_already_set or C++ exception `e` as the Python error it stands for.
void restore(const std::exception& e) {
  if (const auto* p = dynamic_cast<const py::error_already_set*>(&e)) {
    const_cast<py::error_already_set*>(p)->restore();
  } else if (const auto* b = dynamic_cast<const py::builtin_exception*>(&e)) {
    b->set_error();
  } else {
    PyErr_SetString(PyExc_RuntimeError, e.what());
  }
}

PyObject* checked_call(PyObject* self, PyObject* args, PyObject* kwargs) {
  const Record& r = *py::reinterpret_borrow<py::capsule>(self).get_pointer<Record>();
  try {
    check_call(r, args, kwargs);
  } catch (const py::value_error& e) {
    e.set_error();
    return nullptr;
  } catch (const std::exception& e) {
    restore(e);
    return nullptr;
  }
  PyObject* result = pybind11_dispatch(self, args, kwargs);
  if (result != nullptr || !raised_incompatible_arguments()) return result;
  PyErr_Clear();
  try {
    explain_types(r, args, kwargs);
  } catch (const py::type_error& e) {
    PyErr_SetString(argument_type_error, e.what());
  } catch (const std::exception& e) {
    restore(e);
  }
  return nullptr;
}

// --- the pass -------------------------------------------------------------------------------------------

/// Signs and checks one function (once; an overload chain keeps pybind11's doc and dispatch).
void finish_function(PyObject* f, std::set<const Record*>& done) {
  Record* r = record_of(f);
  if (r == nullptr || r->next != nullptr || !done.insert(r).second) return;
  PyMethodDef* def = r->def;
  const auto dispatch = reinterpret_cast<PyCFunctionWithKeywords>(reinterpret_cast<void (*)()>(def->ml_meth));
  if (pybind11_dispatch == nullptr) pybind11_dispatch = dispatch;
  if (dispatch != pybind11_dispatch) return;  // not pybind11's usual dispatcher: leave it alone
  const std::string doc = signed_doc(r->name, text_signature(*r, 0), r->doc);
  std::free(const_cast<char*>(def->ml_doc));
  def->ml_doc = strdup(doc.c_str());
  def->ml_meth = reinterpret_cast<PyCFunction>(reinterpret_cast<void (*)()>(&checked_call));
}

/// The class's docstring leads with its __init__'s signature (without self), as Python reads a class's.
void sign_class(py::handle cls) {
  auto* type = reinterpret_cast<PyTypeObject*>(cls.ptr());
  PyObject* init = PyDict_GetItemString(type->tp_dict, "__init__");
  if (init == nullptr || !PyInstanceMethod_Check(init)) return;
  const Record* r = record_of(PyInstanceMethod_GET_FUNCTION(init));
  if (r == nullptr || r->next != nullptr) return;
  const py::object old = cls.attr("__doc__");
  const std::string body = old.is_none() ? std::string() : std::string(py::str(old));
  const std::string doc = signed_doc(std::string(py::str(cls.attr("__name__"))), text_signature(*r, 1), body.c_str());
  char* tp_doc = static_cast<char*>(PyObject_Malloc(doc.size() + 1));  // Python frees a heap type's tp_doc
  if (tp_doc == nullptr) throw std::bad_alloc();
  std::memcpy(tp_doc, doc.c_str(), doc.size() + 1);
  PyObject_Free(const_cast<char*>(type->tp_doc));
  type->tp_doc = tp_doc;
  cls.attr("__doc__") = body;
}

void finish_class(py::handle cls, std::set<const Record*>& done) {
  const py::dict members = py::reinterpret_borrow<py::dict>(reinterpret_cast<PyTypeObject*>(cls.ptr())->tp_dict);
  for (const auto& item : members) {
    PyObject* v = item.second.ptr();
    if (PyInstanceMethod_Check(v))
      finish_function(PyInstanceMethod_GET_FUNCTION(v), done);
    else if (PyCFunction_Check(v))
      finish_function(v, done);
    else if (py::isinstance<py::staticmethod>(item.second))
      finish_function(item.second.attr("__func__").ptr(), done);
  }
  sign_class(cls);
}

void finish(py::module_ m, std::set<const Record*>& done) {
  const std::string name = py::str(m.attr("__name__"));
  for (const auto& item : py::reinterpret_borrow<py::dict>(m.attr("__dict__"))) {
    const py::handle v = item.second;
    if (PyCFunction_Check(v.ptr())) {
      finish_function(v.ptr(), done);
    } else if (PyType_Check(v.ptr()) && py::hasattr(v, "__module__") &&
               std::string(py::str(v.attr("__module__"))) == name) {
      finish_class(v, done);
    } else if (PyModule_Check(v.ptr()) && std::string(py::str(v.attr("__name__"))).rfind(name + ".", 0) == 0) {
      finish(py::reinterpret_borrow<py::module_>(v), done);
    }
  }
}

}  // namespace

void finish_module(py::module_& m) {
  argument_type_error = m.attr("ArgumentTypeError").ptr();  // the module keeps it alive
  std::set<const Record*> done;
  finish(m, done);
}

}  // namespace adhroll::python
