// `adhroll sphere`: the rough sphere (adhroll/sphere.hpp; docs/model.md §12) in R units (c/R, P/(E* R^2),
// M/(E* R^3), S_r/R^2, N a real count), in one of its three motions.
#include <algorithm>

#include "adhroll/evaluation.hpp"
#include "adhroll/sphere.hpp"
#include "commands.hpp"
#include "flags.hpp"

namespace adhroll::cli {
namespace {

/// --motion and --c-max as the core's Motion, in the tool's words: --c-max belongs to --motion withdrawal alone,
/// which needs it. (The core checks c_max against c and the domain.)
Motion motion_of(const Args& a) {
  const std::string name = a.has("motion") ? a.get("motion") : "rolling";
  if (name != "rolling" && name != "approach" && name != "withdrawal")
    usage_error(a.command(), "--motion = '" + name + "' is invalid: use rolling, approach or withdrawal");
  const MotionKind kind = parse_motion(name);
  if (kind != MotionKind::withdrawal) {
    if (a.has("c-max"))
      usage_error(a.command(), "--c-max = " + a.get("c-max") + " is given with --motion " + name +
                                   ": it is the penetration a withdrawal starts from, so it needs --motion "
                                   "withdrawal");
    return Motion{kind, std::nullopt};
  }
  if (!a.has("c-max"))
    usage_error(a.command(),
                "--motion withdrawal needs --c-max CM, the penetration c_max/R the sphere was pressed "
                "to (c <= CM)");
  return Motion::withdrawal(a.number("c-max"));
}

/// --heights single|gaussian and --sigma-over-R as the core's Evaluation (its rules: validate_for_sphere).
Evaluation evaluation_of(const Args& a) {
  const std::string heights = a.has("heights") ? a.get("heights") : "single";
  if (heights != "single" && heights != "gaussian")
    usage_error(a.command(), "--heights = '" + heights + "' is invalid: use single or gaussian");
  Evaluation e;
  e.heights = heights == "gaussian" ? Heights::gaussian : Heights::single;
  if (e.heights == Heights::gaussian && !a.has("sigma-over-R"))
    usage_error(a.command(), "--heights gaussian needs --sigma-over-R S, the heights' r.m.s. sigma/R > 0");
  if (e.heights == Heights::single && a.has("sigma-over-R"))
    usage_error(a.command(), "--sigma-over-R = " + a.get("sigma-over-R") +
                                 " needs --heights gaussian: the sphere's results are then expectations over the "
                                 "heights (it has no single-level model with a Gaussian moment)");
  if (a.has("sigma-over-R")) e.sigma_over_R = a.number("sigma-over-R");
  validate_for_sphere(e);
  return e;
}

/// The scene's warnings: the sphere's own, and for each kind the worst at the given penetrations.
Json worst_warnings(const RoughSphere& sp, const std::vector<double>& cs, const Motion& m, const Evaluation& e) {
  std::vector<SphereWarning> worst = sp.scene_warnings();
  for (double c : cs)
    for (const SphereWarning& w : sp.warnings(c, m, e)) {
      const auto same = std::find_if(worst.begin(), worst.end(), [&](const auto& x) { return x.kind == w.kind; });
      if (same == worst.end())
        worst.push_back(w);
      else if (w.value > same->value)
        *same = w;
    }
  Json list = Json::array();
  for (const SphereWarning& w : worst) list.push_back(w.message);
  return list;
}

/// The states at each c as the contract's objects and as the main table.
Json states(const RoughSphere& sp, const std::vector<double>& cs, const Motion& m, const Evaluation& e, Table& t) {
  t.header = {"c [R]", "P [E* R^2]", "M [E* R^3]", "S_r [R^2]", "N", "mu_r"};
  Json list = Json::array();
  for (double c : cs) {
    const SphereState s = sp.state(c, m, e);
    const Json mu = s.mu_r ? Json(*s.mu_r) : Json(nullptr);  // M/(P R) is undefined where P <= 0
    list.push_back(Json{{"c", c},
                        {"P", s.load_over_EstarR2},
                        {"M", s.moment_over_EstarR3},
                        {"S_r", s.real_area_over_R2},
                        {"N", s.N},
                        {"mu_r", mu}});
    t.rows.push_back({c, s.load_over_EstarR2, s.moment_over_EstarR3, s.real_area_over_R2, s.N, mu});
  }
  return list;
}

Report sphere_report(const Args& a) {
  if (a.has("c") == a.has("load")) usage_error(a.command(), "give exactly one of --c C1[,C2,...] and --load L");
  const MaterialInput mat = material_of(a);
  const SphereGeometry g = sphere_geometry_of(a, mat);
  validate(g);  // before binding the model: a bad geometry is reported whatever the material
  const Motion m = motion_of(a);
  const Evaluation e = evaluation_of(a);
  const RoughSphere sp(model_of(a), g);
  Report r;
  r.scalars = {{"motion", to_string(m.kind)}};
  if (m.c_max_over_R) r.scalars.emplace_back("c_max [R]", *m.c_max_over_R);
  Table t;
  if (a.has("c")) {
    const std::vector<double> cs = a.numbers("c");
    const Json points = states(sp, cs, m, e, t);
    const Json warnings = worst_warnings(sp, cs, m, e);
    r.json = Json{{"points", points}, {"warnings", warnings}};
    for (const Json& w : warnings) r.notes.push_back(w.get<std::string>());
  } else {
    const LoadSolutions sol = sp.solve_load(a.number("load"), m, e);
    const Json solutions = states(sp, sol.c_over_R, m, e, t);
    const Json warnings = worst_warnings(sp, sol.c_over_R, m, e);
    r.json = Json{{"load", sol.load_over_EstarR2},
                  {"solutions", solutions},
                  {"gaps", Json::array()},  // P(c) is continuous in every motion (adhroll/sphere.hpp)
                  {"zero_without_contact", sol.zero_without_contact},
                  {"warnings", warnings}};
    r.scalars.insert(r.scalars.begin(), {"load [E* R^2]", sol.load_over_EstarR2});
    r.scalars.emplace_back("zero_without_contact", sol.zero_without_contact);
    t.title = "every state that carries the load:";
    for (const Json& w : warnings) r.notes.push_back(w.get<std::string>());
  }
  r.tables.push_back(std::move(t));
  return r;
}

}  // namespace

Command sphere_command() {
  Command c;
  c.name = "sphere";
  c.summary =
      "A rigid rough sphere on an elastic half-space: asperities of tip radius rho at areal density eta over a "
      "sphere of radius R, all at one level (or Gaussian heights), as a continuum: every result is an expectation "
      "over the asperities' positions. Motions: rolling (steady, along +x; the default), approach (pressed in from "
      "far away) and withdrawal (pulled back after pressing to --c-max). With --c: the load, the moment resisting "
      "rolling, the real contact area, the expected number of interacting asperities and mu_r. With --load: every "
      "penetration that carries the load.\n"
      "Prints {\"points\":[{\"c\",\"P\",\"M\",\"S_r\",\"N\",\"mu_r\"}],\"warnings\":[...]} with --c and "
      "{\"load\",\"solutions\":[{...the same...}],\"gaps\":[],\"zero_without_contact\",\"warnings\"} with --load, in "
      "R units: c/R, P/(E* R^2), M/(E* R^3), S_r/R^2, N (a real count) and mu_r = M/(P R) (null where P <= 0). "
      "\"warnings\" lists each model assumption stretched at any of the states (empty when none): contact spots "
      "wider than half the mean spacing, a/rho > 0.2, |c^l|/R > 0.01, an interaction radius r/R > 0.2.";
  c.example = "adhroll sphere --gamma 0.01 --p0 0.1 --rho-over-R 0.001 --density 1e5 --c 5e-4,1e-3";
  c.add_flags = [](CLI::App& s) {
    add_material_flags(s);
    add_sphere_flags(s);
    add_value(s, "c", "C1[,C2,...]",
              "the sphere's penetrations c/R, comma-separated (give exactly one of --c and --load)");
    add_value(s, "load", "L", "the load P/(E* R^2): prints every c/R that carries it");
    add_value(s, "motion", "rolling|approach|withdrawal",
              "rolling (default): steady rolling along +x, approach ahead of the centre and withdrawal behind it; "
              "approach: pressed in from far away; withdrawal: pulled back after pressing to --c-max (M = 0 "
              "without rolling)");
    add_value(s, "c-max", "CM",
              "with --motion withdrawal (and only then, which needs it): the penetration c_max/R the sphere was "
              "pressed to, >= every --c");
    add_value(s, "heights", "single|gaussian",
              "single (default): every asperity at one level; gaussian: every result is an expectation over "
              "independent Gaussian heights of r.m.s. --sigma-over-R (needs it; c/R + 8 sigma/R must stay in the "
              "domain)");
    add_value(s, "sigma-over-R", "S", "with --heights gaussian: sigma/R > 0, the r.m.s. of the asperity heights");
    add_source_flags(s);
  };
  c.run = sphere_report;
  return c;
}

}  // namespace adhroll::cli
