// `adhroll asperity`: one asperity's states in rho units (c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3)).
#include "commands.hpp"
#include "flags.hpp"

namespace adhroll::cli {
namespace {

/// c_r or c_l as the output gives them: null where the Lennard-Jones curve has no jump.
Json jump(const std::optional<double>& c) { return c ? Json(*c) : Json(nullptr); }

Report asperity_report(const AsperityModel& e, const std::vector<double>& cs, bool with_law) {
  Report r;
  Table t;
  t.header = {"c [rho]", "q_r [E* rho^2]", "a_r [rho]", "q_l [E* rho^2]", "a_l [rho]"};
  Json points = Json::array();
  for (double c : cs) {
    const AsperityState ap = e.approach(c), wd = e.withdrawal(c);
    points.push_back(Json{{"c", c},
                          {"q_r", ap.q_over_Estar_rho2},
                          {"a_r", ap.a_over_rho},
                          {"q_l", wd.q_over_Estar_rho2},
                          {"a_l", wd.a_over_rho}});
    t.rows.push_back({c, ap.q_over_Estar_rho2, ap.a_over_rho, wd.q_over_Estar_rho2, wd.a_over_rho});
  }
  const LJAsperity* lj = e.lj_model();
  const Json c_r = lj ? jump(lj->jump_in_c()) : Json(e.c_r()), c_l = lj ? jump(lj->jump_out_c()) : Json(e.c_l());
  r.json = Json{{"lambda", e.lambda()},     {"c_r", c_r},      {"c_l", c_l}, {"dw", e.dw()},
                {"pull_off", e.pull_off()}, {"points", points}};
  if (with_law) {
    r.json["law"] = to_string(e.law());
    r.json["mu"] = e.mu();
  }
  r.scalars = {{"lambda", e.lambda()},
               {"c_r [rho]", c_r},
               {"c_l [rho]", c_l},
               {"dw [E* rho^3]", e.dw()},
               {"pull_off [E* rho^2]", e.pull_off()}};
  r.tables.push_back(std::move(t));
  return r;
}

}  // namespace

Command asperity_command() {
  Command c;
  c.name = "asperity";
  c.summary =
      "One asperity: its approach (q^r, a^r) and withdrawal (q^l, a^l) states at each penetration c, with the "
      "material's lambda, jump-in c^r, jump-out c^l, loss per cycle dw and pull-off force.\n"
      "Prints {\"lambda\",\"c_r\",\"c_l\",\"dw\",\"pull_off\",\"points\":[{\"c\",\"q_r\",\"a_r\",\"q_l\",\"a_l\"}]} in "
      "rho "
      "units: c/rho, q/(E* rho^2), a/rho, dw/(E* rho^3); c > 0 is pressed in, q > 0 compressive. The material is "
      "--gamma and --p0, or in SI --radius, --modulus, --work-of-adhesion and --cohesive-stress (the output stays "
      "in rho units). With --law, \"law\" and Tabor's \"mu\" follow; under --law lj, c_r and c_l are null and "
      "dw is 0 where the curve is single-valued (mu below about 0.70).";
  c.example = "adhroll asperity --gamma 0.01 --p0 0.1 --c=-0.017,-0.015,0,0.05";
  c.add_flags = [](CLI::App& s) {
    add_material_flags(s);
    add_value(s, "c", "C1[,C2,...]",
              "penetrations c/rho, comma-separated, each <= 10 (write a list that starts with "
              "'-' as --c -0.015,0 or --c=-0.015,0)");
    add_source_flags(s);
  };
  c.run = [](const Args& a) {
    const AsperityModel model = model_of(a);
    return asperity_report(model, a.numbers("c"), a.has("law"));
  };
  return c;
}

}  // namespace adhroll::cli
