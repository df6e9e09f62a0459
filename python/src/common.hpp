// What every registration file of the Python module shares: the translation of adhroll::Error into
// Python's exceptions, the parsing of the module's keywords into the core's values, the conversion of a
// number or array argument into doubles (and back), and the finishing pass over the module (named
// signatures, argument errors in the module's own words). python/README.md documents the conventions.
#pragma once
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>

#include <algorithm>
#include <cstddef>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "adhroll/error.hpp"
#include "adhroll/evaluation.hpp"
#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"

namespace adhroll::python {

namespace py = pybind11;

// --- errors ----------------------------------------------------------------------------------------

/// Creates adhroll.DomainError, adhroll.TableError and adhroll.ArgumentTypeError and registers the
/// translation of adhroll::Error: bad_argument -> ValueError, out_of_domain -> DomainError (a ValueError),
/// bad_table -> TableError, internal -> RuntimeError; a wrong type -> ArgumentTypeError (TypeError, ValueError).
void register_errors(py::module_& m);

/// Raises ValueError with this message (through adhroll::Error, bad_argument).
[[noreturn]] void bad_value(const std::string& what);
/// Raises adhroll.ArgumentTypeError with this message.
[[noreturn]] void wrong_type(const std::string& what);
/// repr(h), cut to 80 characters.
std::string short_repr(py::handle h);
/// repr(float(v)): the shortest text that reads back as v, as Python writes it.
std::string float_repr(double v);

// --- the finishing pass (module.cpp calls it last) -----------------------------------------------------

/// For every function and method of `m` and its submodules (classes included): a text signature made from
/// its py::arg names and defaults, so that inspect.signature and help() show them (and each class gets its
/// __init__'s); and a check of every call before pybind11 sees it, which raises
///   - TypeError naming an unknown keyword (with the closest valid one and the list of them), a missing
///     argument, a repeated one or too many positional ones,
///   - ValueError "NAME = nan is not a number" for a NaN float argument,
///   - adhroll.ArgumentTypeError naming the argument and the type it needs, instead of pybind11's
///     "incompatible function arguments".
/// A function added later by any registration file gets all three without further code.
void finish_module(py::module_& m);

// --- keywords as the core's values ------------------------------------------------------------------

/// branch="approach" | "withdrawal".
Branch parse_branch(const std::string& branch);
/// fallback="none" | "exact" on a table: ModelSource::table or table_or_exact.
ModelSource parse_fallback(const std::string& fallback);
/// source="auto" (or "table_or_exact") | "table" | "exact".
ModelSource parse_source(const std::string& source);
/// heights="single" | "gaussian".
Heights parse_heights(const std::string& heights);
/// The keywords of a cylinder call as the core's Evaluation (validated by the core).
Evaluation evaluation(const std::string& heights, double sigma_over_R, double phase, bool phase_average);
/// A count such as N: an int (Python's or NumPy's) or an integral float (N=1e4); a bool, a fractional or
/// non-finite float, or a non-number is refused naming the value.
long long count_arg(py::handle v, const char* name);

// --- numbers and arrays ----------------------------------------------------------------------------

using Array = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// A c argument: a number, or a contiguous float64 array (`shape` kept for the result).
struct Input {
  std::optional<double> scalar;
  Array array;
  std::vector<py::ssize_t> shape;
  std::size_t size() const { return scalar ? 1 : static_cast<std::size_t>(array.size()); }
  double at(std::size_t i) const { return scalar ? *scalar : array.data()[i]; }
};

/// A number (Python's or NumPy's) or anything numpy.asarray turns into a real or integer array. A NaN is
/// refused as "NAME = nan is not a number" (an array's element as "NAME[i] = nan").
Input to_input(py::handle obj, const char* name);

/// f(c, n, out) on the input's values, the array case without the GIL; a float or an ndarray of the
/// input's shape.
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

/// Element by element: out[i] = g(c[i]), computed into scratch first so that a failure part-way writes
/// nothing the caller sees.
template <class G>
py::object map_each(py::handle obj, const char* name, G&& g) {
  return map_input(to_input(obj, name), [&](const double* c, std::size_t n, double* out) {
    std::vector<double> tmp(n);
    for (std::size_t i = 0; i < n; ++i) tmp[i] = g(c[i]);
    std::copy(tmp.begin(), tmp.end(), out);
  });
}

/// Several number-or-array arguments broadcast against each other (NumPy's rules): all numbers, or arrays of
/// one common shape.
struct Points {
  std::vector<Input> inputs;       ///< each argument; arrays already broadcast to `shape`
  std::vector<py::ssize_t> shape;  ///< the common shape (empty and `scalar` for numbers only)
  bool scalar = true;
  std::size_t size() const { return scalar ? 1 : inputs.front().size(); }
  /// The k-th argument at point i.
  double at(std::size_t k, std::size_t i) const { return inputs[k].at(i); }
};

/// The arguments as Points; a shape mismatch is a ValueError naming the arguments and their shapes.
Points broadcast(const std::vector<std::pair<py::handle, const char*>>& args);

/// g(points, i) -> T at every point, computed without the GIL for arrays into a vector (a failure part-way
/// leaves nothing behind).
template <class T, class G>
std::vector<T> compute_points(const Points& p, G&& g) {
  std::vector<T> out(p.size());
  const auto run = [&] {
    for (std::size_t i = 0; i < out.size(); ++i) out[i] = g(p, i);
  };
  if (p.scalar) {
    run();
  } else {
    py::gil_scoped_release nogil;
    run();
  }
  return out;
}

/// A float for numbers, else a float64 ndarray of the points' shape, of value(x) for each result x.
template <class T, class V>
py::object as_array(const Points& p, const std::vector<T>& xs, V&& value) {
  if (p.scalar) return py::float_(value(xs.front()));
  py::array_t<double> out(p.shape);
  double* o = out.mutable_data();
  for (std::size_t i = 0; i < xs.size(); ++i) o[i] = value(xs[i]);
  return std::move(out);
}

/// f() with the GIL released (f touches no Python object).
template <class F>
auto without_gil(F&& f) {
  py::gil_scoped_release nogil;
  return f();
}

/// Warnings (anything with .message) as a list of strings.
template <class List>
py::list messages(const List& warnings) {
  py::list out;
  for (const auto& w : warnings) out.append(w.message);
  return out;
}

/// A count as the command line prints it: an int at one level and one phase, else a float.
inline py::object count_value(double n, bool whole) {
  return whole ? py::object(py::int_(static_cast<long long>(n))) : py::object(py::float_(n));
}

}  // namespace adhroll::python
