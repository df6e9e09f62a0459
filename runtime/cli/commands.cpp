#include "commands.hpp"

#include <map>

#include "adhroll/exact.hpp"
#include "adhroll/cylinder.hpp"
#include "adhroll/table.hpp"
#include "adhroll/detail/check.hpp"
#include "args.hpp"
#include "figures.hpp"
#include "json.hpp"

namespace adhroll::cli {
namespace {

const std::map<std::string, CommandSpec>& command_specs() {
  static const std::map<std::string, CommandSpec> specs = {
      {"asperity", {{"gamma", "p0", "source", "table", "c"}, {}}},
      {"info", {{"table"}, {}}},
      {"figures", {{"out"}, {}}},
      {"cylinder", {{"gamma", "p0", "rho-over-R", "N", "c", "load", "sigma-over-R", "source", "table"},
                    {"profile", "paper-gaussian"}}},
  };
  return specs;
}

void write_state_pair(Json& j, double c, const AsperityState& r, const AsperityState& l) {
  j.open('{').field("c", c).field("q_r", r.q_over_Estar_rho2).field("a_r", r.a_over_rho);
  j.field("q_l", l.q_over_Estar_rho2).field("a_l", l.a_over_rho).close('}');
}

TableSet table_of(const Args& a) { return a.has("table") ? TableSet::open(a.get("table")) : TableSet::embedded(); }

/// --source: "table" (default) or "exact".
bool use_exact(const Args& a) {
  const std::string source = a.has("source") ? a.get("source") : "table";
  if (source != "exact" && source != "table")
    detail::fail(ErrorKind::bad_argument, "--source = '" + source + "' is invalid: use table or exact");
  if (source == "exact" && a.has("table"))
    detail::fail(ErrorKind::bad_argument, "--table is meaningless with --source exact");
  return source == "exact";
}

template <class Model>
std::string asperity_json(const Model& e, const std::vector<double>& cs) {
  Json j;
  j.open('{').field("lambda", e.lambda()).field("c_r", e.c_r()).field("c_l", e.c_l());
  j.field("dw", e.dw()).field("pull_off", e.pull_off());
  j.key("points").open('[');
  for (double c : cs) write_state_pair(j, c, e.approach(c), e.withdrawal(c));
  j.close(']').close('}');
  return j.text();
}

std::string asperity(const Args& a) {
  const bool exact = use_exact(a);
  const double g = a.number("gamma"), p0 = a.number("p0");
  const std::vector<double> cs = a.numbers("c");
  if (exact) return asperity_json(ExactAsperity(Material(g, p0)), cs);
  return asperity_json(table_of(a).asperity(g, p0), cs);
}

// ---- cylinder: R units (c/R, P/(E* R^2), S/R^2, M/(E* R^3)) -------------------------------------
template <class Model>
void cylinder_state(Json& j, const BasicCylinder<Model>& cyl, double c, const Args& a) {
  const CylinderState st = cyl.state(c);
  double M;
  if (a.has("sigma-over-R")) {
    GaussianHeights h;
    h.sigma_over_R = a.number("sigma-over-R");
    h.n1 = a.switches.count("paper-gaussian") ? GaussianN1::paper : GaussianN1::shifted_by_c_r;
    M = cyl.moment_over_EstarR3(c, h);
  } else {
    M = cyl.moment_over_EstarR3(c);
  }
  j.open('{').field("c", c).field("P", st.load_over_EstarR2).key("N_r").integer(st.N_r).key("N_l").integer(st.N_l);
  j.field("S_r", st.real_area_over_R2).field("S_n", st.nominal_area_over_R2).field("M", M);
  if (a.switches.count("profile")) {
    j.key("asperities").open('[');
    for (const ProfilePoint& p : cyl.profile(c)) {
      j.open('{').field("x", p.x_over_R).field("c", p.c_over_R).field("q", p.q_over_EstarR2).field("a", p.a_over_R);
      j.key("branch").string(p.side == Side::right ? "approach" : p.side == Side::left ? "withdrawal" : "center");
      j.key("state").string(to_string(p.branch)).close('}');
    }
    j.close(']');
  }
  j.close('}');
}

template <class Model>
std::string cylinder_json(const Model& model, const Args& a) {
  Geometry g;
  g.rho_over_R = a.number("rho-over-R");
  g.N = a.count("N");
  if (a.switches.count("paper-gaussian") && !a.has("sigma-over-R"))
    detail::fail(ErrorKind::bad_argument, "--paper-gaussian needs --sigma-over-R");
  const BasicCylinder<Model> cyl(model, g);
  Json j;
  if (a.has("c") == a.has("load"))
    detail::fail(ErrorKind::bad_argument, "adhroll cylinder: give exactly one of --c C and --load P");
  if (a.has("c")) {
    cylinder_state(j, cyl, a.number("c"), a);
    return j.text();
  }
  const LoadSolutions sol = cyl.solve_load(a.number("load"));
  j.open('{').field("load", sol.load_over_EstarR2).key("solutions").open('[');
  for (double c : sol.c_over_R) cylinder_state(j, cyl, c, a);
  j.close(']').key("gaps").open('[');
  for (const LoadGap& gp : sol.gaps)
    j.open('{').field("c", gp.c_over_R).field("P_below", gp.load_below_over_EstarR2).field("P_above", gp.load_above_over_EstarR2).close('}');
  j.close(']').key("zero_without_contact").boolean(sol.zero_without_contact).close('}');
  return j.text();
}

std::string cylinder(const Args& a) {
  const bool exact = use_exact(a);
  const double g = a.number("gamma"), p0 = a.number("p0");
  if (exact) return cylinder_json(ExactAsperity(Material(g, p0)), a);
  return cylinder_json(table_of(a).asperity(g, p0), a);
}

std::string info(const Args& a) {
  const TableSet t = table_of(a);
  const TableInfo& i = t.info();
  const TableDomain& d = t.domain();
  Json j;
  j.open('{').key("source").string(i.source).key("format").string(i.format).key("format_version").integer(i.format_version);
  j.key("model").string(i.model).key("library_version").string(i.library_version).key("created").string(i.created);
  j.key("spec_hash").string(i.spec_hash).key("spec").string(i.spec);
  j.key("grid").open('{').key("n_gamma").integer(static_cast<long long>(i.n_gamma)).key("n_p0").integer(static_cast<long long>(i.n_p0)).close('}');
  j.key("family").open('{').key("n_lambda").integer(static_cast<long long>(i.n_lambda)).key("n_x").integer(static_cast<long long>(i.n_x));
  j.key("bytes").integer(static_cast<long long>(i.bytes)).close('}');
  j.key("domain").open('{').field("gamma_min", d.gamma_bar_min).field("gamma_max", d.gamma_bar_max);
  j.field("p0_min", d.p0_bar_min).field("p0_max", d.p0_bar_max).field("lambda_min", d.lambda_min).field("lambda_max", d.lambda_max);
  j.field("c_max", d.c_max_over_rho).close('}').close('}');
  return j.text();
}

}  // namespace

std::string run(int argc, const char* const* argv) {
  const Args a = parse(argc, argv, command_specs());
  if (a.command == "asperity") return asperity(a);
  if (a.command == "info") return info(a);
  if (a.command == "figures") return write_figures(a.get("out"));
  if (a.command == "cylinder") return cylinder(a);
  detail::fail(ErrorKind::internal, "command '" + a.command + "' has no handler");
}

}  // namespace adhroll::cli
