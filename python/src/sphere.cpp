// adhroll.RoughSphere: the rough sphere in R units (adhroll/sphere.hpp; docs/model.md §12). Each call's
// keywords become the core's Motion (motion, c_max_over_R) and Evaluation (heights, sigma_over_R); the core
// checks them (validate(Motion), validate_for_sphere).
#include <pybind11/stl.h>

#include <optional>
#include <string>

#include "adhroll/sphere.hpp"
#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

struct PyRoughSphere {
  RoughSphere sphere;
  py::object asperity;  ///< the Python Asperity it was made on (for repr and pickling)
};

PyRoughSphere* make(const PyAsperity& a, double rho_over_R, double density) {
  // The caller's own object (its class, e.g. ExactAsperity), not a copy.
  return new PyRoughSphere{RoughSphere(a.model, SphereGeometry{rho_over_R, density}),
                           py::cast(&a, py::return_value_policy::reference)};
}

std::string repr(const PyRoughSphere& s) {
  return "adhroll.RoughSphere(" + repr_of(s.asperity.cast<const PyAsperity&>()) +
         ", rho_over_R=" + float_repr(s.sphere.geometry().rho_over_R) +
         ", density=" + float_repr(s.sphere.geometry().density) + ")";
}

py::tuple state_of(const PyRoughSphere& s) {
  return py::make_tuple(s.asperity, s.sphere.geometry().rho_over_R, s.sphere.geometry().density);
}

PyRoughSphere* restore(const py::tuple& t) {
  PyRoughSphere* s = make(t[0].cast<const PyAsperity&>(), t[1].cast<double>(), t[2].cast<double>());
  s->asperity = t[0];
  return s;
}

/// motion="rolling" | "approach" | "withdrawal", and c_max_over_R (withdrawal only, which needs it).
Motion motion_of(const std::string& motion, std::optional<double> c_max_over_R) {
  return Motion{parse_motion(motion), c_max_over_R};
}

/// heights="single" | "gaussian" with sigma_over_R (> 0 for gaussian); the sphere has no lattice phase.
Evaluation heights_of(const std::string& heights, double sigma_over_R) {
  return evaluation(heights, sigma_over_R, 0.0, false);
}

/// {c, P, M, S_r, N, mu_r} as `adhroll sphere` prints a point: mu_r is None where P <= 0.
py::dict state_dict(const SphereState& s) {
  py::dict d;
  d["c"] = s.c_over_R;
  d["P"] = s.load_over_EstarR2;
  d["M"] = s.moment_over_EstarR3;
  d["S_r"] = s.real_area_over_R2;
  d["N"] = s.N;
  d["mu_r"] = s.mu_r ? py::object(py::float_(*s.mu_r)) : py::object(py::none());
  return d;
}

using Class = py::class_<PyRoughSphere>;
using Self = const PyRoughSphere&;

void register_properties(Class& cls) {
  cls.def(py::init(&make), py::arg("asperity"), py::arg("rho_over_R"), py::arg("density"),
          "asperity: an Asperity or ExactAsperity (tip radius rho); rho_over_R = rho/R in (0, 1); density = eta R^2, "
          "the asperities per R^2 of the sphere's surface, finite and > 0.")
      .def_property_readonly(
          "rho_over_R", [](Self s) { return s.sphere.geometry().rho_over_R; }, "rho/R.")
      .def_property_readonly(
          "density", [](Self s) { return s.sphere.geometry().density; }, "eta R^2: asperities per R^2.")
      .def_property_readonly(
          "asperity", [](Self s) { return s.asperity; }, "The asperity it was made on.")
      .def_property_readonly(
          "c_r", [](Self s) { return s.sphere.c_r_over_R(); }, "The asperities' jump-in c^r/R.")
      .def_property_readonly(
          "c_l", [](Self s) { return s.sphere.c_l_over_R(); }, "The asperities' jump-out c^l/R.")
      .def_property_readonly(
          "max_c", [](Self s) { return s.sphere.max_c_over_R(); }, "The largest supported c/R.")
      .def_property_readonly(
          "dw", [](Self s) { return s.sphere.dw_over_EstarR3(); }, "One asperity's loss per cycle, dw/(E* R^3).")
      .def_property_readonly(
          "scene_warnings", [](Self s) { return messages(s.sphere.scene_warnings()); },
          "The warnings that hold at every c (a long adhesive range).")
      .def("__repr__", &repr)
      .def(py::pickle(&state_of, &restore));
}

/// f(state) at every c_over_R (a number or an array) in the keywords' motion and heights.
template <class F>
py::object each_state(Self self, py::handle c, const std::string& motion, std::optional<double> c_max,
                      const std::string& heights, double sigma, F&& f) {
  const Motion m = motion_of(motion, c_max);
  const Evaluation e = heights_of(heights, sigma);
  return map_each(c, "c_over_R", [&](double x) { return f(self.sphere.state(x, m, e)); });
}

void register_queries(Class& cls) {
  const auto motion = py::arg("motion") = "rolling";
  const auto c_max = py::arg("c_max_over_R") = py::none();
  const auto heights = py::arg("heights") = "single";
  const auto sigma = py::arg("sigma_over_R") = 0.0;
  cls.def(
         "load",
         [](Self self, py::handle c, const std::string& m, std::optional<double> cm, const std::string& h, double s) {
           return each_state(self, c, m, cm, h, s, [](const SphereState& st) { return st.load_over_EstarR2; });
         },
         py::arg("c_over_R"), motion, c_max, py::kw_only(), heights, sigma,
         "P/(E* R^2) at c_over_R = c/R (a number or an array) in the motion 'rolling' (steady, along +x), "
         "'approach' (pressed in from far away) or 'withdrawal' (pulled back after pressing to c_max_over_R, which "
         "it needs and the others refuse); single-level heights, or with heights='gaussian' the expectation over "
         "independent Gaussian heights of r.m.s. sigma_over_R = sigma/R (> 0).")
      .def(
          "moment",
          [](Self self, py::handle c, const std::string& m, std::optional<double> cm, const std::string& h, double s) {
            return each_state(self, c, m, cm, h, s, [](const SphereState& st) { return st.moment_over_EstarR3; });
          },
          py::arg("c_over_R"), motion, c_max, py::kw_only(), heights, sigma,
          "The moment resisting rolling M/(E* R^3) at c_over_R = c/R (a number or an array): 0 unless rolling; the "
          "motion, c_max_over_R, heights and sigma_over_R as for load().")
      .def(
          "state",
          [](Self self, double c, const std::string& m, std::optional<double> cm, const std::string& h, double s) {
            return state_dict(self.sphere.state(c, motion_of(m, cm), heights_of(h, s)));
          },
          py::arg("c_over_R"), motion, c_max, py::kw_only(), heights, sigma,
          "{c, P, M, S_r, N, mu_r} at c_over_R = c/R, as adhroll sphere --c prints a point: P/(E* R^2), M/(E* R^3), "
          "the real contact area S_r/R^2, the expected number of interacting asperities N (a float) and "
          "mu_r = M/(P R) (None where P <= 0); the motion, c_max_over_R, heights and sigma_over_R as for load().")
      .def(
          "solve_load",
          [](Self self, double P, const std::string& m, std::optional<double> cm, const std::string& h, double s) {
            const Motion mo = motion_of(m, cm);
            const Evaluation e = heights_of(h, s);
            py::list out;
            for (double c : without_gil([&] { return self.sphere.solve_load(P, mo, e); }).c_over_R)
              out.append(state_dict(self.sphere.state(c, mo, e)));
            return out;
          },
          py::arg("P"), motion, c_max, py::kw_only(), heights, sigma,
          "Every state with P(c) = P (P/(E* R^2)), ascending in c, as state() dicts: at most two (P(c) falls, then "
          "rises, and never jumps); an empty list when P is never reached. The motion, c_max_over_R, heights and "
          "sigma_over_R as for load().")
      .def(
          "warnings",
          [](Self self, double c, const std::string& m, std::optional<double> cm, const std::string& h, double s) {
            return messages(self.sphere.warnings(c, motion_of(m, cm), heights_of(h, s)));
          },
          py::arg("c_over_R"), motion, c_max, py::kw_only(), heights, sigma,
          "The model assumptions stretched at c_over_R = c/R, as messages (empty when nothing is stretched): "
          "contact spots wider than half the mean spacing, a/rho > 0.2, |c^l|/R > 0.01, an interaction radius "
          "r/R > 0.2. The motion, c_max_over_R, heights and sigma_over_R as for load().");
}

}  // namespace

void register_rough_sphere(py::module_& m) {
  Class cls(m, "RoughSphere",
            "A rigid rough sphere of radius R on an elastic half-space, carrying asperities of tip radius rho at "
            "density eta R^2 per R^2, as a continuum (every result is an expectation over their positions), in R "
            "units: c/R, P/(E* R^2), M/(E* R^3), S_r/R^2. Immutable, picklable.");
  register_properties(cls);
  register_queries(cls);
}

}  // namespace adhroll::python
