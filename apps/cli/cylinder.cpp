// `adhroll cylinder`: the rough cylinder in R units (c/R, P/(E* R^2), S/R^2, M/(E* R^3)), per row.
#include <algorithm>

#include "adhroll/cylinder.hpp"
#include "adhroll/evaluation.hpp"
#include "commands.hpp"
#include "flags.hpp"

namespace adhroll::cli {
namespace {

/// --heights single|gaussian, --sigma-over-R, --paper-gaussian, --phase and --phase-average as the core's
/// Evaluation (its rules are the core's: adhroll::validate(Evaluation)).
Evaluation evaluation_of(const Args& a) {
  Evaluation e;
  const std::string heights = a.has("heights") ? a.get("heights") : "single";
  if (heights != "single" && heights != "gaussian")
    usage_error(a.command(), "--heights = '" + heights + "' is invalid: use single or gaussian");
  e.heights = heights == "gaussian" ? Heights::gaussian : Heights::single;
  if (a.has("sigma-over-R")) {
    e.sigma_over_R = a.number("sigma-over-R");
    if (!(e.sigma_over_R > 0.0))
      usage_error(a.command(), "--sigma-over-R = " + a.get("sigma-over-R") +
                                   " is invalid: it must be > 0 (leave it out for single-level heights)");
  }
  if (a.on("paper-gaussian")) e.n1 = GaussianN1::paper;
  if (a.has("phase")) e.phase = a.number("phase");
  e.phase_average = a.on("phase-average");
  validate(e);
  return e;
}

Json messages(const std::vector<Warning>& w) {
  Json list = Json::array();
  for (const Warning& x : w) list.push_back(x.message);
  return list;
}

/// A count as the contract prints it: a whole number at one level and one phase, else a real number.
Json count(double n, const Evaluation& e) { return e.single_level() ? Json(static_cast<long long>(n)) : Json(n); }

const std::vector<std::string> kStateHeader = {"c [R]",     "P [E* R^2]", "N_r",       "N_l",
                                               "S_r [R^2]", "S_n [R^2]",  "M [E* R^3]"};

/// One state: its JSON object (the contract's) and its row.
struct State {
  Json json;
  std::vector<Json> row;
  std::vector<std::string> warnings;
  Table profile;
};

Json profile_json(const std::vector<ProfilePoint>& pr, Table& t) {
  Json list = Json::array();
  t.header = {"x [R]", "c [R]", "q [E* R^2]", "a [R]", "branch", "state"};
  for (const ProfilePoint& p : pr) {
    const char* branch = p.side == Side::right ? "approach" : p.side == Side::left ? "withdrawal" : "center";
    list.push_back(Json{{"x", p.x_over_R},
                        {"c", p.c_over_R},
                        {"q", p.q_over_EstarR2},
                        {"a", p.a_over_R},
                        {"branch", branch},
                        {"state", to_string(p.kind)}});
    t.rows.push_back({p.x_over_R, p.c_over_R, p.q_over_EstarR2, p.a_over_R, branch, to_string(p.kind)});
  }
  return list;
}

State cylinder_state(const Cylinder& cyl, double c, const Args& a, const Evaluation& e) {
  const CylinderState st = cyl.state(c, e);
  State s;
  s.json = Json{{"c", c},
                {"P", st.load_over_EstarR2},
                {"N_r", count(st.N_r, e)},
                {"N_l", count(st.N_l, e)},
                {"S_r", st.real_area_over_R2},
                {"S_n", st.nominal_area_over_R2},
                {"M", st.moment_over_EstarR3}};
  for (const char* k : {"c", "P", "N_r", "N_l", "S_r", "S_n", "M"}) s.row.push_back(s.json[k]);
  if (a.on("profile")) {
    s.json["asperities"] = profile_json(cyl.profile(c, e), s.profile);
    s.profile.title = "the interacting asperities at c = " + json_text(Json(c)) + " R:";
  }
  const std::vector<Warning> w = cyl.warnings(c, e);
  s.json["warnings"] = messages(w);
  for (const Warning& x : w) s.warnings.push_back(x.message);
  return s;
}

/// The states as the main table, each with its warnings if `notes` (and their profiles as further tables).
void add_states(Report& r, std::vector<State>& states, bool notes) {
  Table t;
  t.header = kStateHeader;
  for (State& s : states) {
    t.rows.push_back(s.row);
    if (notes) t.notes.push_back(s.warnings);
  }
  r.tables.push_back(std::move(t));
  for (State& s : states)
    if (!s.profile.header.empty()) r.tables.push_back(std::move(s.profile));
}

/// With --c: one state prints as the contract's object, several as {"points":[...]}.
Report at_penetrations(const Cylinder& cyl, const std::vector<double>& cs, const Args& a, const Evaluation& e) {
  std::vector<State> states;
  for (double c : cs) states.push_back(cylinder_state(cyl, c, a, e));
  Report r;
  if (states.size() == 1) {
    r.json = states.front().json;
  } else {
    r.json = Json{{"points", Json::array()}};
    for (const State& s : states) r.json["points"].push_back(s.json);
  }
  add_states(r, states, true);
  return r;
}

/// The scene's warnings: the geometry's own, and for each kind the worst of the solutions'.
std::vector<Warning> worst_warnings(const Cylinder& cyl, const LoadSolutions& sol, const Evaluation& e) {
  std::vector<Warning> worst = cyl.scene_warnings();
  for (double c : sol.c_over_R)
    for (const Warning& w : cyl.warnings(c, e)) {
      const auto same = std::find_if(worst.begin(), worst.end(), [&](const Warning& x) { return x.kind == w.kind; });
      if (same == worst.end())
        worst.push_back(w);
      else if (w.value > same->value)
        *same = w;
    }
  return worst;
}

Report at_load(const Cylinder& cyl, double load, const Args& a, const Evaluation& e) {
  const LoadSolutions sol = cyl.solve_load(load, e);
  std::vector<State> states;
  Json solutions = Json::array(), gaps = Json::array();
  for (double c : sol.c_over_R) {
    states.push_back(cylinder_state(cyl, c, a, e));
    solutions.push_back(states.back().json);
  }
  Table g;
  g.title = "jumps of P(c) over the load:";
  g.header = {"c [R]", "P_below [E* R^2]", "P_above [E* R^2]"};
  for (const LoadGap& gp : sol.gaps) {
    gaps.push_back(
        Json{{"c", gp.c_over_R}, {"P_below", gp.load_below_over_EstarR2}, {"P_above", gp.load_above_over_EstarR2}});
    g.rows.push_back({gp.c_over_R, gp.load_below_over_EstarR2, gp.load_above_over_EstarR2});
  }
  const Json warnings = messages(worst_warnings(cyl, sol, e));
  Report r;
  r.json = Json{{"load", sol.load_over_EstarR2},
                {"solutions", solutions},
                {"gaps", gaps},
                {"zero_without_contact", sol.zero_without_contact},
                {"warnings", warnings}};
  r.scalars = {{"load [E* R^2]", sol.load_over_EstarR2}, {"zero_without_contact", sol.zero_without_contact}};
  add_states(r, states, false);  // the scene's warnings below say each once
  r.tables.front().title = "every state that carries the load:";
  r.tables.insert(r.tables.begin() + 1, std::move(g));
  for (const Json& w : warnings) r.notes.push_back(w.get<std::string>());
  return r;
}

Report cylinder_report(const Args& a) {
  if (a.has("c") == a.has("load")) usage_error(a.command(), "give exactly one of --c C and --load P");
  if (a.on("profile") && a.format() == "csv")
    usage_error(a.command(),
                "--profile lists each state's asperities, which a CSV table cannot hold: use --format "
                "json or table");
  const MaterialInput m = material_of(a);
  const AsperityModel model = model_of(a);
  const Geometry g{rho_over_R_of(a, m), a.count("N", Geometry::max_N)};
  const Evaluation e = evaluation_of(a);
  const Cylinder cyl(model, g);
  return a.has("c") ? at_penetrations(cyl, a.numbers("c"), a, e) : at_load(cyl, a.number("load"), a, e);
}

}  // namespace

Command cylinder_command() {
  Command c;
  c.name = "cylinder";
  c.summary =
      "A rigid cylinder on an elastic half-space in steady rolling, N asperities per row around its circumference. "
      "With --c: its load, the interacting asperities on the approach (N_r) and withdrawal (N_l) sides, the real and "
      "nominal contact areas and the rolling-resistance moment. With --load: every penetration that carries the load, "
      "and the jumps of P(c) over it.\n"
      "Prints {\"c\",\"P\",\"N_r\",\"N_l\",\"S_r\",\"S_n\",\"M\",\"warnings\"} with one --c value ({\"points\":[...]} "
      "of "
      "such objects with several), and {\"load\",\"solutions\":[{...the same...}],\"gaps\":[{\"c\",\"P_below\","
      "\"P_above\"}],\"zero_without_contact\",\"warnings\"} with --load, in R units: c/R, P/(E* R^2), S/R^2, "
      "M/(E* R^3), per row. \"warnings\" lists each model assumption the scene stretches, with its values (empty "
      "when none): contact spots wider than half the pitch, a/rho > 0.2, |c^l|/R > 0.01. With --heights gaussian or "
      "--phase-average the counts are real numbers.";
  c.example = "adhroll cylinder --gamma 0.01 --p0 0.1 --rho-over-R 0.01 --N 5000 --load 1.25e-4";
  c.add_flags = [](CLI::App& s) {
    add_material_flags(s);
    add_size_flags(s);
    add_value(s, "N", "N", "asperities around the circumference, a whole number in [1, 1e7] (pitch l = 2 pi R/N)");
    add_value(s, "c", "C1[,C2,...]",
              "the cylinder's penetrations c/R, comma-separated (give exactly one of --c and --load); one value "
              "prints one state object, several {\"points\":[...]}");
    add_value(s, "load", "P", "the load P/(E* R^2) per row: prints every c/R that carries it");
    add_value(s, "sigma-over-R", "S",
              "sigma/R > 0: r.m.s. of Gaussian asperity heights. With --heights single "
              "(default) only the moment M uses them; with --heights gaussian everything does");
    add_value(s, "heights", "single|gaussian",
              "single (default: single-level heights): every asperity at one level, as the paper computes P, S and "
              "N; gaussian: P, S_r, S_n, N_r, N_l are expectations over independent Gaussian heights of r.m.s. "
              "--sigma-over-R (needs it; c/R + 8 sigma/R must stay in the domain)");
    add_value(s, "phase", "F",
              "lattice phase 0 <= F < 1 (default 0): the asperities sit at angles (i + F) 2 pi/N "
              "from the bottom; 0 puts one at the bottom, as the paper does");
    add_switch(s, "phase-average",
               "P, S_r, S_n, N_r, N_l averaged over the lattice phase (the continuum integral "
               "over the contact arc); with --load, every c/R where the averaged P meets it");
    add_switch(s, "paper-gaussian",
               "with --sigma-over-R: N1 = N Phi(c/sigma), as the paper prints it (default: "
               "N Phi((c - c^r)/sigma))");
    add_switch(s, "profile",
               "adds \"asperities\":[{\"x\",\"c\",\"q\",\"a\",\"branch\",\"state\"}], one per interacting "
               "asperity (R units; not with --format csv)");
    add_source_flags(s);
  };
  c.run = cylinder_report;
  return c;
}

}  // namespace adhroll::cli
