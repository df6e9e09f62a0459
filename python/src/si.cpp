// adhroll.si: the asperity and the rough cylinder in SI units (adhroll/si.hpp).
#include <string>

#include "adhroll/si.hpp"
#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

using si::Cylinder;
using si::Sphere;

Sphere make_sphere(double r, double E, double w, double p0, const std::string& source, const PyTable* table) {
  const ModelSource s = parse_source(source);
  return table ? Sphere(table->table, r, E, w, p0, s) : Sphere(r, E, w, p0, s);
}

/// The SI keywords of a cylinder call: sigma [m] (> 0 with heights="gaussian"; with "single", the moment's
/// alone), and the phase average.
si::Evaluation si_evaluation(double sigma, Heights heights, bool phase_average) {
  si::Evaluation e;
  e.heights = heights;
  e.sigma = sigma;
  e.phase_average = phase_average;
  return e;
}

py::dict state_dict(const si::CylinderState& s, bool whole_counts) {
  py::dict d;
  d["penetration"] = s.penetration;
  d["load_per_ring"] = s.load_per_ring;
  d["load_per_length"] = s.load_per_length;
  d["moment_per_ring"] = s.moment_per_ring;
  d["moment_per_length"] = s.moment_per_length;
  d["N_r"] = count_value(s.N_r, whole_counts);
  d["N_l"] = count_value(s.N_l, whole_counts);
  d["real_area_per_ring"] = s.real_area_per_ring;
  d["nominal_area_per_ring"] = s.nominal_area_per_ring;
  return d;
}

py::dict range_dict(const si::PhaseRange& r) {
  const auto value = [&](double v) { return r.reached ? py::object(py::float_(v)) : py::object(py::none()); };
  py::dict d;
  d["load_per_length"] = r.load_per_length;
  d["reached"] = r.reached;
  d["penetration_min"] = value(r.penetration_min);
  d["penetration_max"] = value(r.penetration_max);
  d["phase_at_min"] = value(r.phase_at_min);
  d["phase_at_max"] = value(r.phase_at_max);
  return d;
}

void register_sphere(py::module_& si) {
  py::class_<Sphere>(si, "Sphere", "A Maugis-Dugdale sphere in SI units.")
      .def(py::init(&make_sphere), py::arg("radius"), py::arg("elastic_modulus"), py::arg("work_of_adhesion"),
           py::arg("cohesive_stress"), py::kw_only(), py::arg("source") = "auto", py::arg("table") = nullptr)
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
}

void register_si_cylinder(py::module_& si) {
  const auto single = [](double sigma) { return si_evaluation(sigma, Heights::single, false); };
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
          [=](const Cylinder& c, double pen, double sigma) { return state_dict(c.state(pen, single(sigma)), true); },
          py::arg("penetration"), py::arg("sigma") = 0.0)
      .def(
          "at_load",
          [=](const Cylinder& c, double W, double sigma) { return state_dict(c.at_load(W, single(sigma)), true); },
          py::arg("load_per_length"), py::arg("sigma") = 0.0,
          "The first equilibrium reached when lowered under load_per_length [N/m] (the smallest root).")
      .def(
          "rolling_resistance",
          [=](const Cylinder& c, double W, double sigma) { return c.rolling_resistance(W, single(sigma)); },
          py::arg("load_per_length"), py::arg("sigma") = 0.0, "mu_r = M/(P R) at a load per length [N/m].")
      .def(
          "expected_at_penetration",
          [](const Cylinder& c, double pen, double sigma, bool avg) {
            const si::Evaluation e = si_evaluation(sigma, sigma > 0.0 ? Heights::gaussian : Heights::single, avg);
            return state_dict(c.state(pen, e), false);
          },
          py::arg("penetration"), py::arg("sigma"), py::arg("phase_average") = false,
          "at_penetration's keys with load, counts (floats) and areas as expectations over Gaussian heights of "
          "r.m.s. sigma [m] (> 0; 0: single level), averaged over the lattice phase with phase_average=True.")
      .def(
          "warnings",
          [](const Cylinder& c, double pen, double sigma) {
            return messages(
                c.warnings(pen, si_evaluation(sigma, sigma > 0.0 ? Heights::gaussian : Heights::single, false)));
          },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "The model assumptions stretched at a penetration [m] (sigma [m] > 0: the r.m.s. spot over Gaussian "
          "heights), as messages: empty when nothing is stretched.")
      .def(
          "phase_range",
          [](const Cylinder& c, double W) { return range_dict(without_gil([&] { return c.phase_range(W); })); },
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
          [=](const Cylinder& c, py::handle pen, double sigma) {
            return map_each(pen, "penetration", [&](double x) { return c.moment_per_length(x, single(sigma)); });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0);
}

}  // namespace

void register_si(py::module_& m) {
  py::module_ si = m.def_submodule("si", "SI units: metres, newtons, pascals, joules.");
  register_sphere(si);
  register_si_cylinder(si);
}

}  // namespace adhroll::python
