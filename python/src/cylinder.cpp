// adhroll.Cylinder: the rough cylinder in R units, per row (adhroll/cylinder.hpp). Each call's keywords
// (heights, sigma_over_R, phase_average, with the cylinder's own phase) become one adhroll::Evaluation.
#include <string>

#include "adhroll/cylinder.hpp"
#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

struct PyCylinder {
  Cylinder cylinder;
  double phase;         ///< the lattice phase in [0, 1): asperities at angles (i + phase) 2 pi/N
  py::object asperity;  ///< the Python Asperity it was made on (for repr and pickling)
};

PyCylinder* make(const PyAsperity& a, double rho_over_R, py::handle N, double phase) {
  validate(Evaluation{Heights::single, 0.0, GaussianN1::shifted_by_c_r, phase});
  // The caller's own object (its class, e.g. ExactAsperity), not a copy.
  return new PyCylinder{Cylinder(a.model, Geometry{rho_over_R, count_arg(N, "N")}), phase,
                        py::cast(&a, py::return_value_policy::reference)};
}

std::string repr(const PyCylinder& c) {
  return "adhroll.Cylinder(" + repr_of(c.asperity.cast<const PyAsperity&>()) +
         ", rho_over_R=" + float_repr(c.cylinder.geometry().rho_over_R) +
         ", N=" + std::to_string(c.cylinder.geometry().N) + (c.phase != 0.0 ? ", phase=" + float_repr(c.phase) : "") +
         ")";
}

py::tuple state_of(const PyCylinder& c) {
  return py::make_tuple(c.asperity, c.cylinder.geometry().rho_over_R, c.cylinder.geometry().N, c.phase);
}

PyCylinder* restore(const py::tuple& s) {
  PyCylinder* c = make(s[0].cast<const PyAsperity&>(), s[1].cast<double>(), s[2], s[3].cast<double>());
  c->asperity = s[0];
  return c;
}

/// {c, P, N_r, N_l, S_r, S_n, M} at c/R, as `adhroll cylinder --c` prints them: the counts are ints for
/// single-level heights at one phase, floats for expectations or phase averages. (The command line's
/// "warnings" are Cylinder.warnings(), so that a state keeps exactly these keys.)
py::dict state_dict(const CylinderState& s, const Evaluation& e) {
  py::dict d;
  d["c"] = s.c_over_R;
  d["P"] = s.load_over_EstarR2;
  d["N_r"] = count_value(s.N_r, e.single_level());
  d["N_l"] = count_value(s.N_l, e.single_level());
  d["S_r"] = s.real_area_over_R2;
  d["S_n"] = s.nominal_area_over_R2;
  d["M"] = s.moment_over_EstarR3;
  return d;
}

py::list gaps_list(const LoadSolutions& sol) {
  py::list out;
  for (const LoadGap& g : sol.gaps) {
    py::dict d;
    d["c"] = g.c_over_R;
    d["P_below"] = g.load_below_over_EstarR2;
    d["P_above"] = g.load_above_over_EstarR2;
    out.append(d);
  }
  return out;
}

py::dict range_dict(const PhaseRange& r) {
  const auto value = [&](double v) { return r.reached ? py::object(py::float_(v)) : py::object(py::none()); };
  py::dict d;
  d["P"] = r.load_over_EstarR2;
  d["reached"] = r.reached;
  d["c_min"] = value(r.c_min_over_R);
  d["c_max"] = value(r.c_max_over_R);
  d["phase_at_min"] = value(r.phase_at_min);
  d["phase_at_max"] = value(r.phase_at_max);
  return d;
}

using Class = py::class_<PyCylinder>;
using Self = const PyCylinder&;

void register_properties(Class& cls) {
  cls.def(py::init(&make), py::arg("asperity"), py::arg("rho_over_R"), py::arg("N"), py::arg("phase") = 0.0,
          "asperity: an Asperity or ExactAsperity; rho_over_R = rho/R in (0, 1); N: asperities per "
          "cross-section, a whole number in [1, 1e7] (an int or an integral float); phase in [0, 1): the asperities "
          "sit at angles (i + phase) 2 pi/N from the bottom (0: one at the bottom).")
      .def_property_readonly(
          "rho_over_R", [](Self c) { return c.cylinder.geometry().rho_over_R; }, "rho/R.")
      .def_property_readonly(
          "N", [](Self c) { return c.cylinder.geometry().N; }, "Asperities per cross-section.")
      .def_property_readonly(
          "phase", [](Self c) { return c.phase; }, "The lattice phase in [0, 1).")
      .def_property_readonly(
          "asperity", [](Self c) { return c.asperity; }, "The asperity it was made on.")
      .def_property_readonly(
          "c_r", [](Self c) { return c.cylinder.c_r_over_R(); }, "The asperities' jump-in c^r/R.")
      .def_property_readonly(
          "c_l", [](Self c) { return c.cylinder.c_l_over_R(); }, "The asperities' jump-out c^l/R.")
      .def_property_readonly(
          "max_c", [](Self c) { return c.cylinder.max_c_over_R(); }, "The largest supported c/R.")
      .def_property_readonly(
          "dw", [](Self c) { return c.cylinder.dw_over_EstarR3(); }, "One asperity's loss per cycle, dw/(E* R^3).")
      .def_property_readonly(
          "scene_warnings", [](Self c) { return messages(c.cylinder.scene_warnings()); },
          "The warnings that hold at every c (the geometry's own: a long adhesive range).")
      .def("__repr__", &repr)
      .def(py::pickle(&state_of, &restore));
}

void register_queries(Class& cls) {
  const auto heights = py::arg("heights") = "single";
  const auto average = py::arg("phase_average") = false;
  cls.def(
         "load",
         [](Self self, py::handle c, const std::string& h, double sigma, bool avg) {
           const Evaluation e = evaluation(h, sigma, self.phase, avg);
           return map_each(c, "c_over_R", [&](double x) { return self.cylinder.load_over_EstarR2(x, e); });
         },
         py::arg("c_over_R"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
         "P/(E* R^2) per row at c_over_R = c/R (a number or an array): single-level heights, or with "
         "heights='gaussian' the expectation over independent Gaussian heights of r.m.s. sigma_over_R = sigma/R "
         "(> 0), and/or with phase_average=True the average over the lattice phase.")
      .def(
          "moment",
          [](Self self, py::handle c, double sigma) {
            const Evaluation e = evaluation("single", sigma, self.phase, false);
            return map_each(c, "c_over_R", [&](double x) { return self.cylinder.moment_over_EstarR3(x, e); });
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0,
          "The rolling-resistance moment M/(E* R^3) per row at c_over_R = c/R (a number or an array): "
          "single-level heights for sigma_over_R = 0, Gaussian heights of r.m.s. sigma_over_R = sigma/R for > 0.")
      .def(
          "state",
          [](Self self, double c, double sigma, const std::string& h, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            return state_dict(self.cylinder.state(c, e), e);
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "{c, P, N_r, N_l, S_r, S_n, M} at c_over_R = c/R, as adhroll cylinder --c prints them (its warnings are "
          "warnings()): heights, sigma_over_R and phase_average as for load(), except that with heights='single' "
          "sigma_over_R changes only M (the paper's mixed model). The counts are ints at one level and one phase.")
      .def(
          "solve_load",
          [](Self self, double P, double sigma, const std::string& h, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            py::list out;
            for (double c : without_gil([&] { return self.cylinder.solve_load(P, e); }).c_over_R)
              out.append(state_dict(self.cylinder.state(c, e), e));
            return out;
          },
          py::arg("P"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "Every state with P(c) = P (P/(E* R^2) per row), ascending in c, as state() dicts; heights, sigma_over_R "
          "and phase_average choose the load as for load(). An empty list: P is never reached (see load_gaps).")
      .def(
          "load_gaps",
          [](Self self, double P, const std::string& h, double sigma, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            return gaps_list(without_gil([&] { return self.cylinder.solve_load(P, e); }));
          },
          py::arg("P"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
          "Every jump of P(c) over P (P/(E* R^2)): a list of {c, P_below, P_above}; heights, sigma_over_R and "
          "phase_average as for load().")
      .def(
          "warnings",
          [](Self self, double c, double sigma, const std::string& h, bool avg) {
            return messages(self.cylinder.warnings(c, evaluation(h, sigma, self.phase, avg)));
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "The model assumptions stretched at c_over_R = c/R, as messages (the command line's \"warnings\" for the "
          "same arguments; heights, sigma_over_R and phase_average as for state()): empty when nothing is stretched.")
      .def(
          "phase_range",
          [](Self self, double P) { return range_dict(without_gil([&] { return self.cylinder.phase_range(P); })); },
          py::arg("P"),
          "How much the cylinder bobs rolling under P: {P, reached, c_min, c_max, phase_at_min, phase_at_max}, the "
          "lowest and highest single-level root over every lattice phase (None when no phase reaches P).");
}

}  // namespace

void register_cylinder(py::module_& m) {
  Class cls(m, "Cylinder",
            "A rigid rough cylinder of radius R on an elastic half-space, with N asperities of radius rho per "
            "cross-section, in R units per row: c/R, P/(E* R^2), S/R^2, M/(E* R^3). Immutable, picklable.");
  register_properties(cls);
  register_queries(cls);
}

}  // namespace adhroll::python
