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
  double phase;  ///< the lattice phase in [0, 1): asperities at angles (i + phase) 2 pi/N
};

PyCylinder* make(const PyAsperity& a, double rho_over_R, py::handle N, double phase) {
  validate(Evaluation{Heights::single, 0.0, GaussianN1::shifted_by_c_r, phase});
  return new PyCylinder{Cylinder(a.model, Geometry{rho_over_R, count_arg(N, "N")}), phase};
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

}  // namespace

void register_cylinder(py::module_& m) {
  using Self = const PyCylinder&;
  const auto heights = py::arg("heights") = "single";
  const auto average = py::arg("phase_average") = false;
  py::class_<PyCylinder>(m, "Cylinder", "A rough cylinder of N asperities per cross-section (R units, per row).")
      .def(py::init(&make), py::arg("asperity"), py::arg("rho_over_R"), py::arg("N"), py::arg("phase") = 0.0,
           "phase in [0, 1): the asperities sit at angles (i + phase) 2 pi/N from the bottom (0: one at the bottom).")
      .def_property_readonly("rho_over_R", [](Self c) { return c.cylinder.geometry().rho_over_R; })
      .def_property_readonly("N", [](Self c) { return c.cylinder.geometry().N; })
      .def_property_readonly("phase", [](Self c) { return c.phase; })
      .def_property_readonly("c_r", [](Self c) { return c.cylinder.c_r_over_R(); })
      .def_property_readonly("c_l", [](Self c) { return c.cylinder.c_l_over_R(); })
      .def_property_readonly("max_c", [](Self c) { return c.cylinder.max_c_over_R(); })
      .def_property_readonly("dw", [](Self c) { return c.cylinder.dw_over_EstarR3(); })
      .def_property_readonly(
          "scene_warnings", [](Self c) { return messages(c.cylinder.scene_warnings()); },
          "The warnings that hold at every c (the geometry's own: a long adhesive range).")
      .def(
          "load",
          [](Self self, py::handle c, const std::string& h, double sigma, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            return map_each(c, "c_over_R", [&](double x) { return self.cylinder.load_over_EstarR2(x, e); });
          },
          py::arg("c_over_R"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
          "P/(E* R^2) at c/R: single-level, expected over Gaussian heights (heights='gaussian'), and/or averaged "
          "over the lattice phase (phase_average=True).")
      .def(
          "moment",
          [](Self self, py::handle c, double sigma) {
            const Evaluation e = evaluation("single", sigma, self.phase, false);
            return map_each(c, "c_over_R", [&](double x) { return self.cylinder.moment_over_EstarR3(x, e); });
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0,
          "M/(E* R^3) at c/R: single-level heights for sigma_over_R = 0, Gaussian for > 0.")
      .def(
          "state",
          [](Self self, double c, double sigma, const std::string& h, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            return state_dict(self.cylinder.state(c, e), e);
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "{c, P, N_r, N_l, S_r, S_n, M} at c/R (as adhroll cylinder --c; its warnings are warnings()).")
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
          "Every state with P(c) = P, ascending in c (an empty list: never reached; see load_gaps).")
      .def(
          "load_gaps",
          [](Self self, double P, const std::string& h, double sigma, bool avg) {
            const Evaluation e = evaluation(h, sigma, self.phase, avg);
            return gaps_list(without_gil([&] { return self.cylinder.solve_load(P, e); }));
          },
          py::arg("P"), py::kw_only(), heights, py::arg("sigma_over_R") = 0.0, average,
          "Every jump of P(c) over P: {c, P_below, P_above}.")
      .def(
          "warnings",
          [](Self self, double c, double sigma, const std::string& h, bool avg) {
            return messages(self.cylinder.warnings(c, evaluation(h, sigma, self.phase, avg)));
          },
          py::arg("c_over_R"), py::arg("sigma_over_R") = 0.0, py::kw_only(), heights, average,
          "The model assumptions stretched at c/R, as messages (the command line's \"warnings\" for the same "
          "arguments): empty when nothing is stretched.")
      .def(
          "phase_range",
          [](Self self, double P) { return range_dict(without_gil([&] { return self.cylinder.phase_range(P); })); },
          py::arg("P"),
          "How much the cylinder bobs rolling under P: {P, reached, c_min, c_max, phase_at_min, phase_at_max}, the "
          "lowest and highest single-level root over every lattice phase (None when no phase reaches P).");
}

}  // namespace adhroll::python
