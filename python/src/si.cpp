// adhroll.si: the asperity, the rough cylinder and the rough sphere in SI units (adhroll/si.hpp), and Maugis'
// parameter. Every argument named penetration, contact_radius, load_per_length, force or sigma takes a number or an
// array (broadcast against the call's other arrays), and the result has its shape.
#include <string>

#include "adhroll/si.hpp"
#include "common.hpp"
#include "module.hpp"

namespace adhroll::python {
namespace {

/// adhroll.si.Sphere, with what it was made from (for repr and pickling).
struct PySphere {
  si::Sphere sphere;
  std::string source;            ///< as asked for: "auto", "table" or "exact"
  std::optional<PyTable> table;  ///< a table given by the caller (none: the embedded default)
  std::string law = "md";        ///< "md" or "lj"
};

/// adhroll.si.Cylinder, with the Python Sphere it was made on.
struct PySiCylinder {
  si::Cylinder cylinder;
  py::object sphere;
};

PySphere make_sphere(double r, double E, double w, double p0, const std::string& source, const PyTable* table,
                     const std::string& law) {
  const ModelSource s = parse_source(source);
  const AdhesionLaw l = parse_adhesion_law(law);
  if (l == AdhesionLaw::lennard_jones) {
    if (table)
      throw py::value_error("table = " + repr_of(*table) +
                            " is a Maugis-Dugdale table: law='lj' uses the built-in Lennard-Jones table");
    return PySphere{si::Sphere(l, r, E, w, p0, s), source, std::nullopt, law};
  }
  return PySphere{table ? si::Sphere(table->table, r, E, w, p0, s) : si::Sphere(r, E, w, p0, s), source,
                  table ? std::optional<PyTable>(*table) : std::nullopt, law};
}

std::string repr(const PySphere& p) {
  const si::Sphere& s = p.sphere;
  return "adhroll.si.Sphere(radius=" + float_repr(s.radius()) + ", elastic_modulus=" + float_repr(s.elastic_modulus()) +
         ", work_of_adhesion=" + float_repr(s.work_of_adhesion()) +
         ", cohesive_stress=" + float_repr(s.cohesive_stress()) +
         (p.source != "auto" ? ", source='" + p.source + "'" : "") + (p.table ? ", table=" + repr_of(*p.table) : "") +
         (p.law != "md" ? ", law='" + p.law + "'" : "") + ")";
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

/// sigma > 0 chooses Gaussian heights (expected_at_penetration and warnings).
si::Evaluation by_sigma(double sigma, bool phase_average) {
  return si_evaluation(sigma, sigma > 0.0 ? Heights::gaussian : Heights::single, phase_average);
}

/// The state dict at every point: floats and ints for numbers, arrays of the points' shape otherwise.
py::dict state_dict(const Points& p, const std::vector<si::CylinderState>& s, bool whole_counts) {
  const auto col = [&](double si::CylinderState::*field) {
    return as_array(p, s, [&](const si::CylinderState& x) { return x.*field; });
  };
  const auto count = [&](double si::CylinderState::*field) {
    if (p.scalar) return count_value(s.front().*field, whole_counts);
    if (!whole_counts) return col(field);
    py::array_t<long long> out(p.shape);
    for (std::size_t i = 0; i < s.size(); ++i) out.mutable_data()[i] = static_cast<long long>(s[i].*field);
    return py::object(std::move(out));
  };
  py::dict d;
  d["penetration"] = col(&si::CylinderState::penetration);
  d["load_per_ring"] = col(&si::CylinderState::load_per_ring);
  d["load_per_length"] = col(&si::CylinderState::load_per_length);
  d["moment_per_ring"] = col(&si::CylinderState::moment_per_ring);
  d["moment_per_length"] = col(&si::CylinderState::moment_per_length);
  d["N_r"] = count(&si::CylinderState::N_r);
  d["N_l"] = count(&si::CylinderState::N_l);
  d["real_area_per_ring"] = col(&si::CylinderState::real_area_per_ring);
  d["nominal_area_per_ring"] = col(&si::CylinderState::nominal_area_per_ring);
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

/// f(x, sigma) -> CylinderState over the broadcast (x, sigma) points, as a state dict.
template <class F>
py::dict states(py::handle x, const char* x_name, py::handle sigma, bool whole_counts, F&& f) {
  const Points p = broadcast({{x, x_name}, {sigma, "sigma"}});
  const auto s =
      compute_points<si::CylinderState>(p, [&](const Points& q, std::size_t i) { return f(q.at(0, i), q.at(1, i)); });
  return state_dict(p, s, whole_counts);
}

/// f(x, sigma) -> double over the broadcast (x, sigma) points.
template <class F>
py::object values(py::handle x, const char* x_name, py::handle sigma, F&& f) {
  const Points p = broadcast({{x, x_name}, {sigma, "sigma"}});
  const auto v = compute_points<double>(p, [&](const Points& q, std::size_t i) { return f(q.at(0, i), q.at(1, i)); });
  return as_array(p, v, [](double d) { return d; });
}

// --- Sphere -----------------------------------------------------------------------------------------------

py::object sphere_eval(const PySphere& s, py::handle pen, const std::string& branch, bool want_force) {
  const Branch d = parse_branch(branch);
  return map_input(to_input(pen, "penetration"), [&](const double* x, std::size_t n, double* out) {
    s.sphere.evaluate(d, x, n, want_force ? out : nullptr, want_force ? nullptr : out);
  });
}

py::tuple force_and_penetration(const PySphere& s, py::handle a) {
  const Points p = broadcast({{a, "contact_radius"}});
  if (p.scalar) {
    const si::SphereState st = s.sphere.at_contact_radius(p.at(0, 0));
    return py::make_tuple(st.force, st.penetration);
  }
  py::array_t<double> force(p.shape), pen(p.shape);
  const double* radius = p.inputs[0].array.data();
  double *f = force.mutable_data(), *x = pen.mutable_data();
  {
    py::gil_scoped_release nogil;
    s.sphere.at_contact_radius(radius, p.size(), x, f);  // validates every radius before writing
  }
  return py::make_tuple(std::move(force), std::move(pen));
}

py::tuple sphere_state(const PySphere& p) {
  const si::Sphere& s = p.sphere;
  return py::make_tuple(s.radius(), s.elastic_modulus(), s.work_of_adhesion(), s.cohesive_stress(), p.source,
                        p.table ? py::cast(*p.table) : py::object(py::none()), p.law);
}

PySphere sphere_restore(const py::tuple& t) {
  const py::object table = t[5];
  const PyTable* tp = table.is_none() ? nullptr : &table.cast<const PyTable&>();
  return make_sphere(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>(),
                     t[4].cast<std::string>(), tp, t.size() > 6 ? t[6].cast<std::string>() : std::string("md"));
}

void register_sphere(py::module_& si) {
  using Self = const PySphere&;
  py::class_<PySphere>(si, "Sphere",
                       "A Maugis-Dugdale sphere (one asperity) in SI units, with the parameters named as "
                       "ContactEngineering/Adhesion's MaugisDugdale names them. Immutable, picklable.")
      .def(py::init(&make_sphere), py::arg("radius"), py::arg("elastic_modulus"), py::arg("work_of_adhesion"),
           py::arg("cohesive_stress"), py::kw_only(), py::arg("source") = "auto", py::arg("table") = nullptr,
           py::arg("law") = "md",
           "radius rho [m], elastic_modulus: the contact modulus E* [Pa], work_of_adhesion w [J/m^2], "
           "cohesive_stress p0 [Pa], all finite and > 0. source='auto' (the table, the exact model outside its "
           "domain), 'table' (refuses materials outside it) or 'exact'; table: a Table (default: the embedded one). "
           "law='md' "
           "(the Maugis-Dugdale step, the default) or 'lj' (the self-consistent Lennard-Jones law with the same w "
           "and peak stress p0, on its built-in table or the exact Lennard-Jones model).")
      .def_property_readonly(
          "law", [](const PySphere& s) { return s.law; }, "The adhesion law: 'md' or 'lj'.")
      .def_property_readonly(
          "radius", [](Self s) { return s.sphere.radius(); }, "rho [m].")
      .def_property_readonly(
          "elastic_modulus", [](Self s) { return s.sphere.elastic_modulus(); }, "E* [Pa].")
      .def_property_readonly(
          "work_of_adhesion", [](Self s) { return s.sphere.work_of_adhesion(); }, "w [J/m^2].")
      .def_property_readonly(
          "cohesive_stress", [](Self s) { return s.sphere.cohesive_stress(); }, "p0 [Pa].")
      .def_property_readonly(
          "source", [](Self s) { return s.source; }, "The source asked for: 'auto', 'table' or 'exact'.")
      .def_property_readonly(
          "gamma_bar", [](Self s) { return s.sphere.gamma_over_p0rho(); }, "The model's gamma/(p0 rho) = w/(p0 rho).")
      .def_property_readonly(
          "p0_bar", [](Self s) { return s.sphere.p0_over_Estar(); }, "The model's p0/E*.")
      .def_property_readonly(
          "lam", [](Self s) { return s.sphere.lambda(); }, "Maugis' parameter lambda.")
      .def_property_readonly(
          "exact", [](Self s) { return s.sphere.evaluates_exactly(); }, "True when states are root solves.")
      .def_property_readonly(
          "jump_in_penetration", [](Self s) { return s.sphere.jump_in_penetration(); },
          "c^r [m] (< 0: the gap closes before contact).")
      .def_property_readonly(
          "jump_out_penetration", [](Self s) { return s.sphere.jump_out_penetration(); }, "c^l [m].")
      .def_property_readonly(
          "pull_off_force", [](Self s) { return s.sphere.pull_off_force(); },
          "The most tensile force on the curve [N] (< 0).")
      .def_property_readonly(
          "loss_per_cycle", [](Self s) { return s.sphere.loss_per_cycle(); },
          "Energy lost per approach-withdrawal cycle [J] (> 0).")
      .def_property_readonly(
          "max_penetration", [](Self s) { return s.sphere.max_penetration(); },
          "The largest supported penetration [m] (10 rho).")
      .def(
          "force", [](Self s, py::handle pen, const std::string& b) { return sphere_eval(s, pen, b, true); },
          py::arg("penetration"), py::arg("branch") = "approach",
          "Force [N] (> 0 compressive) at a penetration [m] (a number or an array) on the branch 'approach' or "
          "'withdrawal'.")
      .def(
          "contact_radius", [](Self s, py::handle pen, const std::string& b) { return sphere_eval(s, pen, b, false); },
          py::arg("penetration"), py::arg("branch") = "approach",
          "Contact radius [m] at a penetration [m] (a number or an array) on one branch.")
      .def("force_and_penetration", &force_and_penetration, py::arg("contact_radius"),
           "The contact-branch state with contact_radius [m] (a number or an array, >= 0), stable or not: "
           "the tuple (force [N], penetration [m]), as Adhesion's MaugisDugdale.load_and_displacement gives "
           "(load, displacement). Always the exact model's curve.")
      .def("__repr__", &repr)
      .def(py::pickle(&sphere_state, &sphere_restore));
}

// --- Cylinder ---------------------------------------------------------------------------------------------

PySiCylinder* make_cylinder(const PySphere& s, double radius, py::handle N, double phase) {
  return new PySiCylinder{si::Cylinder(s.sphere, radius, count_arg(N, "N"), phase),
                          py::cast(&s, py::return_value_policy::reference)};
}

std::string repr_cylinder(const PySiCylinder& c) {
  return "adhroll.si.Cylinder(" + repr(c.sphere.cast<const PySphere&>()) +
         ", radius=" + float_repr(c.cylinder.radius()) + ", N=" + std::to_string(c.cylinder.asperities_per_ring()) +
         (c.cylinder.phase() != 0.0 ? ", phase=" + float_repr(c.cylinder.phase()) : "") + ")";
}

void register_cylinder_states(py::class_<PySiCylinder>& cls) {
  using Self = const PySiCylinder&;
  const auto single = [](double sigma) { return si_evaluation(sigma, Heights::single, false); };
  cls.def(
         "state",
         [](Self c, py::handle pen, py::handle sigma, const std::string& h, bool avg) {
           const Heights heights = parse_heights(h);
           return states(pen, "penetration", sigma, heights == Heights::single && !avg,
                         [&](double x, double s) { return c.cylinder.state(x, si_evaluation(s, heights, avg)); });
         },
         py::arg("penetration"), py::arg("sigma") = 0.0, py::kw_only(), py::arg("heights") = "single",
         py::arg("phase_average") = false,
         "The state at a penetration [m]: {penetration, load_per_ring [N], load_per_length [N/m], moment_per_ring "
         "[N m], moment_per_length [N m/m], N_r, N_l, real_area_per_ring [m^2], nominal_area_per_ring [m^2]}. "
         "sigma [m]: the r.m.s. of Gaussian asperity heights (with heights='single' only the moment uses it; "
         "heights='gaussian' needs sigma > 0); phase_average=True averages over the lattice phase. The counts "
         "are ints at one level and one phase. Arrays in (penetration and sigma broadcast): arrays out.")
      .def(
          "at_penetration",
          [=](Self c, py::handle pen, py::handle sigma) {
            return states(pen, "penetration", sigma, true,
                          [&](double x, double s) { return c.cylinder.state(x, single(s)); });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "state(penetration, sigma): single-level heights (sigma [m] changes only the moment).")
      .def(
          "expected_at_penetration",
          [](Self c, py::handle pen, py::handle sigma, bool avg) {
            return states(pen, "penetration", sigma, false,
                          [&](double x, double s) { return c.cylinder.state(x, by_sigma(s, avg)); });
          },
          py::arg("penetration"), py::arg("sigma"), py::arg("phase_average") = false,
          "The state at a penetration [m] (at_penetration's keys) with the load, counts (floats) and areas as "
          "expectations over Gaussian heights of r.m.s. sigma [m] (> 0; 0: single level), averaged over the lattice "
          "phase with phase_average=True.")
      .def(
          "at_load",
          [=](Self c, py::handle W, py::handle sigma) {
            return states(W, "load_per_length", sigma, true,
                          [&](double x, double s) { return c.cylinder.at_load(x, single(s)); });
          },
          py::arg("load_per_length"), py::arg("sigma") = 0.0,
          "The state where the cylinder, lowered under load_per_length [N/m] (> 0), first reaches equilibrium "
          "(the smallest root); sigma [m] as for at_penetration. Arrays in: arrays out.")
      .def(
          "rolling_resistance",
          [=](Self c, py::handle W, py::handle sigma) {
            return values(W, "load_per_length", sigma,
                          [&](double x, double s) { return c.cylinder.rolling_resistance(x, single(s)); });
          },
          py::arg("load_per_length"), py::arg("sigma") = 0.0,
          "The rolling-resistance coefficient mu_r = M/(P R) (dimensionless) at load_per_length [N/m] (> 0; "
          "at_load's state); sigma [m]: Gaussian heights for the moment. Arrays in: arrays out.");
}

void register_cylinder_rest(py::class_<PySiCylinder>& cls) {
  using Self = const PySiCylinder&;
  const auto single = [](double sigma) { return si_evaluation(sigma, Heights::single, false); };
  cls.def(
         "warnings",
         [](Self c, double pen, double sigma) { return messages(c.cylinder.warnings(pen, by_sigma(sigma, false))); },
         py::arg("penetration"), py::arg("sigma") = 0.0,
         "The model assumptions stretched at a penetration [m] (sigma [m] > 0: the r.m.s. spot over Gaussian "
         "heights), as messages: empty when nothing is stretched.")
      .def(
          "phase_range",
          [](Self c, double W) { return range_dict(without_gil([&] { return c.cylinder.phase_range(W); })); },
          py::arg("load_per_length"),
          "How much the cylinder bobs rolling under a load per length [N/m]: {load_per_length, reached, "
          "penetration_min, penetration_max, phase_at_min, phase_at_max} over every lattice phase (None: never "
          "reached).")
      .def(
          "load_per_length",
          [](Self c, py::handle pen) {
            return map_each(pen, "penetration", [&](double x) { return c.cylinder.load_per_length(x); });
          },
          py::arg("penetration"), "Load per length [N/m] at a penetration [m] (a number or an array).")
      .def(
          "moment_per_length",
          [=](Self c, py::handle pen, py::handle sigma) {
            return values(pen, "penetration", sigma,
                          [&](double x, double s) { return c.cylinder.moment_per_length(x, single(s)); });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "Rolling-resistance moment per length [N m/m] at a penetration [m]; sigma [m] > 0: Gaussian heights.")
      .def("__repr__", &repr_cylinder)
      .def(py::pickle(
          [](Self c) {
            return py::make_tuple(c.sphere, c.cylinder.radius(), c.cylinder.asperities_per_ring(), c.cylinder.phase());
          },
          [](const py::tuple& t) {
            PySiCylinder* c =
                make_cylinder(t[0].cast<const PySphere&>(), t[1].cast<double>(), t[2], t[3].cast<double>());
            c->sphere = t[0];
            return c;
          }));
}

void register_si_cylinder(py::module_& si) {
  using Self = const PySiCylinder&;
  py::class_<PySiCylinder> cls(si, "Cylinder",
                               "A rough cylinder in SI units: radius R [m] with N Sphere asperities per "
                               "cross-section; a ring is one row of N asperities, ring_length = 2 pi R/N long. "
                               "Immutable, picklable.");
  cls.def(py::init(&make_cylinder), py::arg("asperity"), py::arg("radius"), py::arg("N"), py::arg("phase") = 0.0,
          "asperity: a Sphere; radius R [m] (> the asperity's radius); N: asperities per cross-section, a whole "
          "number in [1, 1e7]; phase in [0, 1): the asperities sit at angles (i + phase) 2 pi/N from the bottom.")
      .def_property_readonly(
          "asperity", [](Self c) { return c.sphere; }, "The Sphere it was made on.")
      .def_property_readonly(
          "radius", [](Self c) { return c.cylinder.radius(); }, "R [m].")
      .def_property_readonly(
          "phase", [](Self c) { return c.cylinder.phase(); }, "The lattice phase in [0, 1).")
      .def_property_readonly(
          "N", [](Self c) { return c.cylinder.asperities_per_ring(); }, "Asperities per cross-section.")
      .def_property_readonly(
          "ring_length", [](Self c) { return c.cylinder.ring_length(); }, "l = 2 pi R/N [m].")
      .def_property_readonly(
          "max_penetration", [](Self c) { return c.cylinder.max_penetration(); },
          "The largest supported penetration [m].");
  register_cylinder_states(cls);
  register_cylinder_rest(cls);
}

// --- RoughSphere -----------------------------------------------------------------------------------------

/// adhroll.si.RoughSphere, with the Python Sphere (its asperity) it made.
struct PyRoughSphereSI {
  si::RoughSphere sphere;
  py::object asperity;
};

PyRoughSphereSI* make_rough_sphere(double R, double rho, double eta, double E, double w, double p0,
                                   const std::string& source, const PyTable* table, const std::string& law) {
  py::object asperity = py::cast(make_sphere(rho, E, w, p0, source, table, law));
  return new PyRoughSphereSI{si::RoughSphere(asperity.cast<const PySphere&>().sphere, R, eta), asperity};
}

std::string repr_rough_sphere(const PyRoughSphereSI& s) {
  const PySphere& a = s.asperity.cast<const PySphere&>();
  return "adhroll.si.RoughSphere(radius=" + float_repr(s.sphere.radius()) +
         ", tip_radius=" + float_repr(a.sphere.radius()) +
         ", asperity_density=" + float_repr(s.sphere.asperity_density()) +
         ", elastic_modulus=" + float_repr(a.sphere.elastic_modulus()) +
         ", work_of_adhesion=" + float_repr(a.sphere.work_of_adhesion()) +
         ", cohesive_stress=" + float_repr(a.sphere.cohesive_stress()) +
         (a.source != "auto" ? ", source='" + a.source + "'" : "") + (a.table ? ", table=" + repr_of(*a.table) : "") +
         (a.law != "md" ? ", law='" + a.law + "'" : "") + ")";
}

/// The rough sphere's states at every point: floats for numbers, arrays of the points' shape otherwise; with
/// mu_r the rolling-resistance coefficient (defined at every compressive load's state).
py::dict rough_state_dict(const Points& p, const std::vector<si::RoughSphereState>& s, bool mu_r) {
  const auto col = [&](double si::RoughSphereState::*field) {
    return as_array(p, s, [&](const si::RoughSphereState& x) { return x.*field; });
  };
  py::dict d;
  d["penetration"] = col(&si::RoughSphereState::penetration);
  d["force"] = col(&si::RoughSphereState::force);
  d["moment"] = col(&si::RoughSphereState::moment);
  d["real_area"] = col(&si::RoughSphereState::real_area);
  d["N"] = col(&si::RoughSphereState::N);
  if (mu_r)
    d["rolling_resistance"] = as_array(p, s, [](const si::RoughSphereState& x) { return x.mu_r.value_or(0.0); });
  return d;
}

/// f(x, sigma) -> RoughSphereState over the broadcast (x, sigma) points.
template <class F>
std::pair<Points, std::vector<si::RoughSphereState>> rough_states(py::handle x, const char* x_name, py::handle sigma,
                                                                  F&& f) {
  Points p = broadcast({{x, x_name}, {sigma, "sigma"}});
  auto s = compute_points<si::RoughSphereState>(
      p, [&](const Points& q, std::size_t i) { return f(q.at(0, i), q.at(1, i)); });
  return {std::move(p), std::move(s)};
}

void register_rough_sphere_queries(py::class_<PyRoughSphereSI>& cls) {
  using Self = const PyRoughSphereSI&;
  cls.def(
         "state",
         [](Self s, py::handle pen, py::handle sigma) {
           const auto [p, st] =
               rough_states(pen, "penetration", sigma, [&](double x, double g) { return s.sphere.state(x, g); });
           return rough_state_dict(p, st, false);
         },
         py::arg("penetration"), py::arg("sigma") = 0.0,
         "The steady rolling state at a penetration [m]: {penetration [m], force [N], moment [N m] (resisting "
         "rolling), real_area [m^2], N (expected interacting asperities)}; sigma [m] > 0: expectations over Gaussian "
         "asperity heights of that r.m.s. Arrays in (penetration and sigma broadcast): arrays out.")
      .def(
          "force",
          [](Self s, py::handle pen, py::handle sigma) {
            return values(pen, "penetration", sigma, [&](double x, double g) { return s.sphere.state(x, g).force; });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "The force [N] (> 0 compressive) in steady rolling at a penetration [m]; sigma [m] as for state().")
      .def(
          "moment",
          [](Self s, py::handle pen, py::handle sigma) {
            return values(pen, "penetration", sigma, [&](double x, double g) { return s.sphere.state(x, g).moment; });
          },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "The moment resisting steady rolling [N m] at a penetration [m]; sigma [m] as for state().")
      .def(
          "at_load",
          [](Self s, py::handle F, py::handle sigma) {
            const auto [p, st] =
                rough_states(F, "force", sigma, [&](double x, double g) { return s.sphere.at_load(x, g); });
            return rough_state_dict(p, st, true);
          },
          py::arg("force"), py::arg("sigma") = 0.0,
          "The steady rolling state under a compressive force [N] (> 0; it has exactly one equilibrium): state()'s "
          "keys and rolling_resistance = M/(P R); sigma [m] as for state(). Arrays in: arrays out.")
      .def(
          "rolling_resistance",
          [](Self s, py::handle F, py::handle sigma) {
            return values(F, "force", sigma, [&](double x, double g) { return s.sphere.rolling_resistance(x, g); });
          },
          py::arg("force"), py::arg("sigma") = 0.0,
          "The rolling-resistance coefficient mu_r = M/(P R) (dimensionless) under a compressive force [N] (> 0); "
          "sigma [m] as for state(). Arrays in: arrays out.")
      .def(
          "warnings", [](Self s, double pen, double sigma) { return messages(s.sphere.warnings(pen, sigma)); },
          py::arg("penetration"), py::arg("sigma") = 0.0,
          "The model assumptions stretched by the rolling state at a penetration [m] (sigma [m] > 0: the r.m.s. spot "
          "over Gaussian heights), as messages: empty when nothing is stretched.");
}

void register_si_rough_sphere(py::module_& si) {
  using Self = const PyRoughSphereSI&;
  py::class_<PyRoughSphereSI> cls(si, "RoughSphere",
                                  "A rigid rough sphere in SI units: radius R [m] carrying Maugis-Dugdale asperities "
                                  "of tip radius rho [m] at asperity_density eta [1/m^2], as a continuum (expectations "
                                  "over their positions), in steady rolling. Immutable, picklable.");
  cls.def(py::init(&make_rough_sphere), py::arg("radius"), py::arg("tip_radius"), py::arg("asperity_density"),
          py::arg("elastic_modulus"), py::arg("work_of_adhesion"), py::arg("cohesive_stress"), py::kw_only(),
          py::arg("source") = "auto", py::arg("table") = nullptr, py::arg("law") = "md",
          "radius R [m] (> tip_radius), tip_radius rho [m], asperity_density eta [1/m^2], elastic_modulus: the "
          "contact modulus E* [Pa], work_of_adhesion w [J/m^2], cohesive_stress p0 [Pa], all finite and > 0; source, "
          "table and law as for Sphere.")
      .def_property_readonly(
          "radius", [](Self s) { return s.sphere.radius(); }, "R [m].")
      .def_property_readonly(
          "tip_radius", [](Self s) { return s.sphere.asperity().radius(); }, "rho [m].")
      .def_property_readonly(
          "asperity_density", [](Self s) { return s.sphere.asperity_density(); }, "eta [1/m^2].")
      .def_property_readonly(
          "elastic_modulus", [](Self s) { return s.sphere.asperity().elastic_modulus(); }, "E* [Pa].")
      .def_property_readonly(
          "work_of_adhesion", [](Self s) { return s.sphere.asperity().work_of_adhesion(); }, "w [J/m^2].")
      .def_property_readonly(
          "cohesive_stress", [](Self s) { return s.sphere.asperity().cohesive_stress(); }, "p0 [Pa].")
      .def_property_readonly(
          "asperity", [](Self s) { return s.asperity; }, "The asperity, a Sphere.")
      .def_property_readonly(
          "rho_over_R", [](Self s) { return s.sphere.model().geometry().rho_over_R; }, "The model's rho/R.")
      .def_property_readonly(
          "density", [](Self s) { return s.sphere.model().geometry().density; }, "The model's eta R^2.")
      .def_property_readonly(
          "max_penetration", [](Self s) { return s.sphere.max_penetration(); },
          "The largest supported penetration [m].")
      .def("__repr__", &repr_rough_sphere)
      .def(py::pickle(
          [](Self s) {
            const PySphere& a = s.asperity.cast<const PySphere&>();
            return py::make_tuple(s.sphere.radius(), a.sphere.radius(), s.sphere.asperity_density(),
                                  a.sphere.elastic_modulus(), a.sphere.work_of_adhesion(), a.sphere.cohesive_stress(),
                                  a.source, a.table ? py::cast(*a.table) : py::object(py::none()), a.law);
          },
          [](const py::tuple& t) {
            const py::object table = t[7];
            return make_rough_sphere(t[0].cast<double>(), t[1].cast<double>(), t[2].cast<double>(), t[3].cast<double>(),
                                     t[4].cast<double>(), t[5].cast<double>(), t[6].cast<std::string>(),
                                     table.is_none() ? nullptr : &table.cast<const PyTable&>(),
                                     t[8].cast<std::string>());
          }));
  register_rough_sphere_queries(cls);
}

void register_lambda(py::module_& si) {
  si.def(
      "maugis_parameter",
      [](py::handle r, py::handle E, py::handle w, py::handle p0) {
        const Points p =
            broadcast({{r, "radius"}, {E, "elastic_modulus"}, {w, "work_of_adhesion"}, {p0, "cohesive_stress"}});
        const auto v = compute_points<double>(p, [](const Points& x, std::size_t i) {
          return si::maugis_parameter(x.at(0, i), x.at(1, i), x.at(2, i), x.at(3, i));
        });
        return as_array(p, v, [](double d) { return d; });
      },
      py::arg("radius"), py::arg("elastic_modulus"), py::arg("work_of_adhesion"), py::arg("cohesive_stress"),
      "Maugis' parameter lambda = 2 p0 (9 rho/(16 pi w E*^2))^(1/3) (dimensionless) of a sphere of radius [m], "
      "contact modulus elastic_modulus [Pa], work_of_adhesion [J/m^2] and cohesive_stress [Pa]: the lam of "
      "Sphere(...) with them. Numbers or arrays (broadcast).");
  si.def(
      "cohesive_stress",
      [](py::handle lam, py::handle r, py::handle E, py::handle w) {
        const Points p =
            broadcast({{lam, "maugis_parameter"}, {r, "radius"}, {E, "elastic_modulus"}, {w, "work_of_adhesion"}});
        const auto v = compute_points<double>(p, [](const Points& x, std::size_t i) {
          return si::cohesive_stress(x.at(0, i), x.at(1, i), x.at(2, i), x.at(3, i));
        });
        return as_array(p, v, [](double d) { return d; });
      },
      py::arg("maugis_parameter"), py::arg("radius"), py::arg("elastic_modulus"), py::arg("work_of_adhesion"),
      "The cohesive stress p0 [Pa] that gives Maugis' parameter lambda (> 0) to a sphere of radius [m], "
      "elastic_modulus [Pa] and work_of_adhesion [J/m^2]: p0 = (lambda/2) (16 pi w E*^2/(9 rho))^(1/3), the "
      "inverse of maugis_parameter. Numbers or arrays (broadcast).");
}

}  // namespace

void register_si(py::module_& m) {
  py::module_ si = m.def_submodule("si", "SI units: metres, newtons, pascals, joules.");
  register_sphere(si);
  register_si_cylinder(si);
  register_si_rough_sphere(si);
  register_lambda(si);
}

}  // namespace adhroll::python
