#include "commands.hpp"

#include <map>

#include "adhroll/exact.hpp"
#include "adhroll/table.hpp"
#include "adhroll/detail/check.hpp"
#include "args.hpp"
#include "json.hpp"

namespace adhroll::cli {
namespace {

const std::map<std::string, CommandSpec>& command_specs() {
  static const std::map<std::string, CommandSpec> specs = {
      {"asperity", {{"gamma", "p0", "source", "table", "c"}, {}}},
      {"info", {{"table"}, {}}},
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
  detail::fail(ErrorKind::internal, "command '" + a.command + "' has no handler");
}

}  // namespace adhroll::cli
